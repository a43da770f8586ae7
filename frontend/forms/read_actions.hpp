// Actions (docs/language.md §6), read once for both syntaxes against a form
// cursor (cursor.hpp).
#pragma once

#include <algorithm>
#include <utility>
#include <vector>

#include "cursor.hpp"
#include "setplay/syntax/empty_forms.hpp"

namespace setplay::forms {

using ActionValue = decltype(ir::Action::value);

// An action without arguments (shoot, hold, …): any action row of the
// language table whose IR alternative is an empty struct, so a new one needs
// no code here. Nothing for any other head. The rows, each with its place in
// the IR variant and whether that alternative is empty, are worked out once,
// so that reading an action does not search the whole table twice (issue 16's
// slowdown).
inline std::optional<ActionValue> plain_action(std::string_view h) {
  struct Row {
    std::string_view sexpr, xml;
    std::size_t place;
    bool empty;
  };
  static const std::vector<Row> rows = [] {
    std::vector<Row> out;
    for (const syntax::Form& f : syntax::kForms) {
      if (f.kind != syntax::Kind::action) continue;
      ActionValue probe;
      std::size_t place = syntax::place_in_kind(f.id);
      out.push_back({f.head, f.xml, place, syntax::emplace_empty(probe, place)});
    }
    return out;
  }();
  // The s-expression spelling first, then the XML one, as syntax::find would.
  auto row = std::find_if(rows.begin(), rows.end(), [&](const Row& r) { return r.sexpr == h; });
  if (row == rows.end()) row = std::find_if(rows.begin(), rows.end(), [&](const Row& r) { return r.xml == h; });
  ActionValue value;
  if (row == rows.end() || !row->empty || !syntax::emplace_empty(value, row->place)) return std::nullopt;
  return value;
}

// bto, markl, attentionTo: a `Node` aimed at the region, else at the other
// target; nothing when neither was read.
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
inline std::optional<ActionValue> targeted_action(std::string_view h, std::optional<ir::Region>& r,
                                                  std::optional<ir::PlayerList>& players,
                                                  std::optional<ir::Object>& object, std::optional<ir::KickType> type) {
  if (h == "attentionTo") return aimed<ir::ActAttentionTo>(r, object);
  if (h == "markl") return aimed<ir::ActMarkLine>(r, players);
  auto bto = aimed<ir::ActBto>(r, players);
  if (bto) bto->type = type;
  return bto;
}

template <typename C>
std::optional<ir::Action> read_action(C& c) {
  ir::Action act;
  auto sink = c.attach(act.comments);
  auto head = c.head(Kind::action);
  if (!head) return std::nullopt;
  const std::string_view h = *head;

  if (auto plain = plain_action(h)) {
    auto range = c.no_arguments();
    if (!range) return std::nullopt;
    act.range = *range;
    act.value = std::move(*plain);
    return act;
  }
  if (h == "seq") {
    ir::ActSeq seq;
    bool ok = true;
    auto append = append_read(seq.actions, read_action<C>);
    auto range = c.items(Kind::action, [&](C& item) { ok = append(item) && ok; });
    if (!range) return std::nullopt;
    act.range = *range;
    if (ok && seq.actions.empty()) {
      c.report(diag::wrong_arity(c.head_loc(), c.form_name(h), "at least 1 action", 0));
      return std::nullopt;
    }
    if (!ok) return std::nullopt;
    act.value = std::move(seq);
    return act;
  }
  // The forms of one keyword: a region, players or a decimal.
  auto single = [&](FormId id, auto read, auto make) -> std::optional<ir::Action> {
    auto value = read_single(c, id, act.range, read);
    if (!value) return std::nullopt;
    act.value = make(std::move(*value));
    return std::move(act);
  };
  if (h == "pos" || h == "oline" || h == "clear" || h == "dribble") {
    return single(FormId::pos, [](auto& args) { return args.region(); }, [&](ir::Region r) -> ActionValue {
      if (h == "pos") return ir::ActPos{std::move(r)};
      if (h == "oline") return ir::ActOline{std::move(r)};
      if (h == "clear") return ir::ActClear{std::move(r)};
      return ir::ActDribble{std::move(r)};
    });
  }
  if (h == "mark" || h == "tackle") {
    return single(FormId::mark, [](auto& args) { return args.player_list(); }, [&](ir::PlayerList p) -> ActionValue {
      if (h == "mark") return ir::ActMark{std::move(p)};
      return ir::ActTackle{std::move(p)};
    });
  }
  if (h == "moveToOffSideLine") {
    return single(
        FormId::move_to_offside_line, [](auto& args) { return args.decimal(); },
        [](ir::DecimalValue y) { return ir::ActMoveToOffsideLine{std::move(y)}; });
  }

  // bto, markl, attentionTo: exactly one of two targets.
  const FormId id = h == "bto" ? FormId::bto : h == "markl" ? FormId::markl : FormId::attention_to;
  const auto& keys = syntax::form(id).keys;
  typename C::Keywords args(c, id);
  if (!args.opened()) return std::nullopt;
  std::optional<ir::Region> r;
  std::optional<ir::PlayerList> players;
  std::optional<ir::Object> object_value;
  std::optional<ir::KickType> type;
  bool ok = true;
  while (auto key = args.next()) {
    if (*key == 0) {
      r = args.region();
      ok = ok && r.has_value();
    } else if (*key == 1 && h != "attentionTo") {
      players = args.player_list();
      ok = ok && players.has_value();
    } else if (*key == 1) {
      object_value = args.object();
      ok = ok && object_value.has_value();
    } else {
      type = args.word(
          ir::parse_kick_type, [](Location at, std::string_view t) { return diag::unknown_kick_type(at, t); },
          "a ball-move type (`normal`, `fast` or `slow`)");
      ok = ok && type.has_value();
    }
  }
  args.finish();
  act.range = args.range();
  if (args.seen(0) && args.seen(1)) {
    c.report(diag::conflicting_keywords(args.key_loc(1), c.form_name(h), c.key_name(keys[0]), c.key_name(keys[1])));
    return std::nullopt;
  }
  if (!args.seen(0) && !args.seen(1)) {
    c.report(diag::missing_alternative(c.head_loc(), c.form_name(h), c.key_name(keys[0]), c.key_name(keys[1])));
    return std::nullopt;
  }
  // A key written without a value (`(attentionTo :object)`) counts as seen,
  // but only missing_value was reported and there is no target: then
  // targeted_action gives nothing (found by fuzzing: building from the empty target
  // was undefined behaviour).
  if (!ok) return std::nullopt;
  auto value = targeted_action(h, r, players, object_value, type);
  if (!value) return std::nullopt;
  act.value = std::move(*value);
  return act;
}

}  // namespace setplay::forms
