// Conditions (docs/language.md §8), read once for both syntaxes against a
// form cursor (cursor.hpp). Play modes (§9) and comparisons are read by the
// cursor, since their arguments are positional in one syntax and attributes
// in the other.
#pragma once

#include <utility>
#include <vector>

#include "cursor.hpp"

namespace setplay::forms {

using ConditionValue = decltype(ir::Condition::value);

template <typename C>
std::optional<ir::Condition> read_condition(C& c) {
  ir::Condition cond;
  auto sink = c.attach(cond.comments);
  auto head = c.head(Kind::condition);
  if (!head) return std::nullopt;
  const std::string_view h = *head;

  if (h == "true" || h == "false") {
    auto range = c.no_arguments();
    if (!range) return std::nullopt;
    cond.range = *range;
    cond.value = h == "true" ? ConditionValue{ir::CondTrue{}} : ConditionValue{ir::CondFalse{}};
    return cond;
  }
  if (h == "and" || h == "or" || h == "not") {
    std::vector<ir::Condition> operands;
    bool ok = true;
    std::size_t count = 0;
    auto append = append_read(operands, read_condition<C>);
    auto range = c.items(Kind::condition, [&](C& item) {
      ok = append(item) && ok;
      ++count;
    });
    if (!range) return std::nullopt;
    cond.range = *range;
    if (h == "not" ? count != 1 : count == 0) {
      c.report(diag::wrong_arity(c.head_loc(), c.form_name(h),
                                 h == "not" ? "exactly 1 condition" : "at least 1 condition", count));
      return std::nullopt;
    }
    if (!ok) return std::nullopt;
    if (h == "not") {
      cond.value = ir::CondNot{std::move(operands.front())};
    } else if (h == "and") {
      cond.value = ir::CondAnd{std::move(operands)};
    } else {
      cond.value = ir::CondOr{std::move(operands)};
    }
    return cond;
  }
  if (h == "playm") {
    auto mode = c.play_mode(cond.range);
    if (!mode) return std::nullopt;
    cond.value = std::move(*mode);
    return cond;
  }
  if (h == "time" || h == "our_goals" || h == "opp_goals" || h == "goal_diff") {
    auto cmp = c.comparison(h, cond.range);
    if (!cmp) return std::nullopt;
    cond.value = [&]() -> ConditionValue {
      if (h == "time") return ir::CondTime{*cmp};
      if (h == "our_goals") return ir::CondOurGoals{*cmp};
      if (h == "opp_goals") return ir::CondOppGoals{*cmp};
      return ir::CondGoalDiff{*cmp};
    }();
    return cond;
  }
  if (h == "bpos") {
    auto r = read_single(c, FormId::bpos, cond.range, [](auto& args) { return args.region(); });
    if (!r) return std::nullopt;
    cond.value = ir::CondBallPos{std::move(*r)};
    return cond;
  }
  if (h == "ppos") {
    typename C::Keywords args(c, FormId::ppos);
    if (!args.opened()) return std::nullopt;
    ir::CondPlayerPos ppos;
    bool ok = true;
    while (auto key = args.next()) {
      switch (*key) {
        case 0: {
          auto players = args.player_list();
          ok = ok && players.has_value();
          if (players) ppos.players = std::move(*players);
          break;
        }
        case 1: ppos.min = args.integer_value(); ok = ok && ppos.min.has_value(); break;
        case 2: ppos.max = args.integer_value(); ok = ok && ppos.max.has_value(); break;
        default: {
          auto r = args.region();
          ok = ok && r.has_value();
          if (r) ppos.region = std::move(*r);
        }
      }
    }
    bool complete = args.finish();
    cond.range = args.range();
    if (!complete || !ok) return std::nullopt;
    cond.value = std::move(ppos);
    return cond;
  }
  if (h == "bowner" || h == "canShoot" || h == "nearOffsideLine") {
    auto players = read_single(c, FormId::bowner, cond.range, [](auto& args) { return args.player_list(); });
    if (!players) return std::nullopt;
    cond.value = [&]() -> ConditionValue {
      if (h == "bowner") return ir::CondBallOwner{std::move(*players)};
      if (h == "canShoot") return ir::CondCanShoot{std::move(*players)};
      return ir::CondNearOffsideLine{std::move(*players)};
    }();
    return cond;
  }
  // canPassPl / canPassReg
  const bool to_region = h == "canPassReg";
  typename C::Keywords args(c, FormId::can_pass_pl);
  if (!args.opened()) return std::nullopt;
  std::optional<ir::PlayerList> from, to_players;
  std::optional<ir::Region> to_reg;
  while (auto key = args.next()) {
    if (*key == 0) {
      from = args.player_list();
    } else if (to_region) {
      to_reg = args.region();
    } else {
      to_players = args.player_list();
    }
  }
  bool complete = args.finish();
  cond.range = args.range();
  if (!complete || !from || (to_region ? !to_reg : !to_players)) return std::nullopt;
  if (to_region) {
    cond.value = ir::CondCanPassRegion{std::move(*from), std::move(*to_reg)};
  } else {
    cond.value = ir::CondCanPassPlayer{std::move(*from), std::move(*to_players)};
  }
  return cond;
}

}  // namespace setplay::forms
