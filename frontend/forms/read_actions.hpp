// Actions (docs/language.md §6), read once for both syntaxes against a form
// cursor (cursor.hpp).
#pragma once

#include <utility>

#include "../common/assemble.hpp"
#include "cursor.hpp"

namespace setplay::forms {

template <typename C>
std::optional<ir::Action> read_action(C& c) {
  ir::Action act;
  auto sink = c.attach(act.comments);
  auto head = c.head(Kind::action);
  if (!head) return std::nullopt;
  const std::string_view h = *head;

  if (auto plain = assemble::plain_action(h)) {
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
  if (assemble::is_region_action(h)) {
    return single(
        FormId::pos, [](auto& args) { return args.region(); },
        [&](ir::Region r) { return assemble::region_action(h, std::move(r)); });
  }
  if (assemble::is_players_action(h)) {
    return single(
        FormId::mark, [](auto& args) { return args.player_list(); },
        [&](ir::PlayerList p) { return assemble::players_action(h, std::move(p)); });
  }
  if (h == "moveToOffSideLine") {
    return single(
        FormId::move_to_offside_line, [](auto& args) { return args.decimal(); },
        [](ir::DecimalValue y) { return assemble::ActionValue{ir::ActMoveToOffsideLine{std::move(y)}}; });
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
  // targeted_action gives nothing (found by fuzzing: building from the empty
  // target was undefined behaviour).
  if (!ok) return std::nullopt;
  auto value = assemble::targeted_action(h, std::move(r), std::move(players), std::move(object_value), type);
  if (!value) return std::nullopt;
  act.value = std::move(*value);
  return act;
}

}  // namespace setplay::forms
