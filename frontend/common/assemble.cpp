#include "assemble.hpp"

#include <algorithm>
#include <utility>
#include <vector>

#include "setplay/syntax/empty_forms.hpp"
#include "setplay/syntax/forms.hpp"

namespace setplay::assemble {

namespace {
// The action rows in table order, each with its place in the IR variant and
// whether that alternative is empty: worked out once, so that reading an
// action does not search the whole table twice (issue 16's slowdown).
struct ActionRow {
  std::string_view sexpr, xml;
  std::size_t place;
  bool empty;
};

const std::vector<ActionRow>& action_rows() {
  static const std::vector<ActionRow> rows = [] {
    std::vector<ActionRow> out;
    for (const syntax::Form& f : syntax::kForms) {
      if (f.kind != syntax::Kind::action) continue;
      ActionValue probe;
      std::size_t place = syntax::place_in_kind(f.id);
      out.push_back({f.head, f.xml, place, syntax::emplace_empty(probe, place)});
    }
    return out;
  }();
  return rows;
}
}  // namespace

std::optional<ActionValue> plain_action(std::string_view h) {
  const auto& rows = action_rows();
  // The s-expression spelling first, then the XML one, as syntax::find would.
  auto row = std::find_if(rows.begin(), rows.end(), [&](const ActionRow& r) { return r.sexpr == h; });
  if (row == rows.end()) row = std::find_if(rows.begin(), rows.end(), [&](const ActionRow& r) { return r.xml == h; });
  ActionValue value;
  if (row == rows.end() || !row->empty || !syntax::emplace_empty(value, row->place)) return std::nullopt;
  return value;
}

bool is_region_action(std::string_view h) { return h == "pos" || h == "oline" || h == "clear" || h == "dribble"; }

ActionValue region_action(std::string_view h, ir::Region r) {
  if (h == "pos") return ir::ActPos{std::move(r)};
  if (h == "oline") return ir::ActOline{std::move(r)};
  if (h == "clear") return ir::ActClear{std::move(r)};
  return ir::ActDribble{std::move(r)};
}

bool is_players_action(std::string_view h) { return h == "mark" || h == "tackle"; }

ActionValue players_action(std::string_view h, ir::PlayerList players) {
  if (h == "mark") return ir::ActMark{std::move(players)};
  return ir::ActTackle{std::move(players)};
}

namespace {
// An action of `Node` aimed at the region, else at the other target.
template <typename Node, typename Other>
std::optional<Node> aimed(std::optional<ir::Region>& r, std::optional<Other>& other) {
  if (!r && !other) return std::nullopt;
  Node node;
  if (r) {
    node.target = std::move(*r);
  } else {
    node.target = std::move(*other);
  }
  return node;
}
}  // namespace

std::optional<ActionValue> targeted_action(std::string_view h, std::optional<ir::Region> r,
                                           std::optional<ir::PlayerList> players, std::optional<ir::Object> object,
                                           std::optional<ir::KickType> type) {
  if (h == "attentionTo") return aimed<ir::ActAttentionTo>(r, object);
  if (h == "markl") return aimed<ir::ActMarkLine>(r, players);
  auto bto = aimed<ir::ActBto>(r, players);
  if (bto) bto->type = type;
  return bto;
}

bool is_constant_condition(std::string_view h) { return h == "true" || h == "false"; }

ConditionValue constant_condition(std::string_view h) {
  if (h == "true") return ir::CondTrue{};
  return ir::CondFalse{};
}

bool is_logical_condition(std::string_view h) { return h == "and" || h == "or" || h == "not"; }

ConditionValue logical_condition(std::string_view h, std::vector<ir::Condition> operands) {
  if (h == "and") return ir::CondAnd{std::move(operands)};
  if (h == "or") return ir::CondOr{std::move(operands)};
  return ir::CondNot{std::move(operands.front())};
}

bool is_comparison_condition(std::string_view h) {
  return h == "time" || h == "our_goals" || h == "opp_goals" || h == "goal_diff";
}

ConditionValue comparison_condition(std::string_view h, ir::Comparison cmp) {
  if (h == "time") return ir::CondTime{cmp};
  if (h == "our_goals") return ir::CondOurGoals{cmp};
  if (h == "opp_goals") return ir::CondOppGoals{cmp};
  return ir::CondGoalDiff{cmp};
}

bool is_players_condition(std::string_view h) { return h == "bowner" || h == "canShoot" || h == "nearOffsideLine"; }

ConditionValue players_condition(std::string_view h, ir::PlayerList players) {
  if (h == "bowner") return ir::CondBallOwner{std::move(players)};
  if (h == "canShoot") return ir::CondCanShoot{std::move(players)};
  return ir::CondNearOffsideLine{std::move(players)};
}

}  // namespace setplay::assemble
