// Actions (docs/language.md §6).
#include <fmt/format.h>

#include "../common/assemble.hpp"
#include "parser.hpp"

namespace setplay::sexpr {

std::optional<ir::Action> Parser::action() {
  ir::Action act;
  act.comments = take_comments();
  CommentSink sink(*this, act.comments);
  auto head = expect_form(Items::action);
  if (!head) return std::nullopt;
  const std::string_view h = *head;

  // Actions without arguments.
  if (assemble::is_plain_action(h)) {
    auto form = open(Items::none);
    if (!form) return std::nullopt;
    act.range = form->range(close_strict(*form));
    act.value = assemble::plain_action(h);
    return act;
  }
  if (h == "seq") {
    auto form = open(Items::action);
    if (!form) return std::nullopt;
    ir::ActSeq seq;
    bool ok = true;
    while (more(*form)) {
      auto a = action();
      ok = ok && a.has_value();
      if (a) seq.actions.push_back(std::move(*a));
    }
    act.range = form->range(close(*form));
    if (ok && seq.actions.empty()) {
      report(diag::wrong_arity(loc(form->head_range), "seq", "at least 1 action", 0));
      return std::nullopt;
    }
    if (!ok) return std::nullopt;
    act.value = std::move(seq);
    return act;
  }
  if (assemble::is_region_action(h)) {
    auto form = open(Items::none, keys_of(FormId::pos));
    if (!form) return std::nullopt;
    KeywordArgs args(*this, *form, keys_of(FormId::pos));
    std::optional<ir::Region> r;
    while (args.next()) r = region();
    act.range = form->range(args.finish());
    if (!r) return std::nullopt;
    act.value = assemble::region_action(h, std::move(*r));
    return act;
  }
  if (assemble::is_players_action(h)) {
    auto form = open(Items::none, keys_of(FormId::mark));
    if (!form) return std::nullopt;
    KeywordArgs args(*this, *form, keys_of(FormId::mark));
    std::optional<ir::PlayerList> players;
    while (args.next()) players = player_list(":players");
    act.range = form->range(args.finish());
    if (!players) return std::nullopt;
    act.value = assemble::players_action(h, std::move(*players));
    return act;
  }
  if (h == "moveToOffSideLine") {
    auto form = open(Items::none, keys_of(FormId::move_to_offside_line));
    if (!form) return std::nullopt;
    KeywordArgs args(*this, *form, keys_of(FormId::move_to_offside_line));
    std::optional<ir::DecimalValue> y;
    while (args.next()) y = decimal("`:y`");
    act.range = form->range(args.finish());
    if (!y) return std::nullopt;
    act.value = ir::ActMoveToOffsideLine{std::move(*y)};
    return act;
  }

  // bto, markl, attentionTo: exactly one of two targets.
  std::span<const KeySpec> keys = h == "bto" ? std::span<const KeySpec>(keys_of(FormId::bto))
                                  : h == "markl" ? std::span<const KeySpec>(keys_of(FormId::markl))
                                                 : std::span<const KeySpec>(keys_of(FormId::attention_to));
  auto form = open(Items::none, keys);
  if (!form) return std::nullopt;
  KeywordArgs args(*this, *form, keys);
  std::optional<ir::Region> r;
  std::optional<ir::PlayerList> players;
  std::optional<ir::Object> object_value;
  std::optional<ir::KickType> type;
  bool ok = true;
  while (auto key = args.next()) {
    if (*key == 0) {
      r = region();
      ok = ok && r.has_value();
    } else if (*key == 1 && h != "attentionTo") {
      players = player_list(":players");
      ok = ok && players.has_value();
    } else if (*key == 1) {
      object_value = object();
      ok = ok && object_value.has_value();
    } else if (auto kick = kind() == TokenKind::name ? ir::parse_kick_type(tok().text) : std::nullopt) {
      type = kick;
      advance();
    } else if (kind() == TokenKind::name || kind() == TokenKind::number) {
      report(diag::unknown_kick_type(loc(tok().range), tok().text));
      advance();
      ok = false;
    } else {
      reject("a ball-move type (`normal`, `fast` or `slow`)");
      ok = false;
    }
  }
  act.range = form->range(args.finish());
  std::string second = fmt::format(":{}", keys[1].name);
  if (args.seen(0) && args.seen(1)) {
    report(diag::conflicting_keywords(loc(args.key_range(1)), h, ":region", second));
    return std::nullopt;
  }
  if (!args.seen(0) && !args.seen(1)) {
    report(diag::missing_alternative(loc(form->head_range), h, ":region", second));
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

}  // namespace setplay::sexpr
