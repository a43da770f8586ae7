// Conditions (docs/language.md §8) and play modes (§9).
#include <fmt/format.h>

#include "../common/assemble.hpp"
#include "../common/value_limits.hpp"
#include "parser.hpp"

namespace setplay::sexpr {

std::optional<ir::Condition> Parser::condition() {
  ir::Condition cond;
  cond.comments = take_comments();
  CommentSink sink(*this, cond.comments);
  auto head = expect_form(Items::condition);
  if (!head) return std::nullopt;
  const std::string_view h = *head;

  if (assemble::is_constant_condition(h)) {
    auto form = open(Items::none);
    if (!form) return std::nullopt;
    cond.range = form->range(close_strict(*form));
    cond.value = assemble::constant_condition(h);
    return cond;
  }
  if (assemble::is_logical_condition(h)) {
    auto form = open(Items::condition);
    if (!form) return std::nullopt;
    std::vector<ir::Condition> operands;
    bool ok = true;
    std::size_t count = 0;
    while (more(*form)) {
      auto c = condition();
      ok = ok && c.has_value();
      if (c) operands.push_back(std::move(*c));
      ++count;
    }
    cond.range = form->range(close(*form));
    if (h == "not" ? count != 1 : count == 0) {
      report(diag::wrong_arity(loc(form->head_range), h, h == "not" ? "exactly 1 condition" : "at least 1 condition",
                               count));
      return std::nullopt;
    }
    if (!ok) return std::nullopt;
    cond.value = assemble::logical_condition(h, std::move(operands));
    return cond;
  }
  if (h == "playm") {
    auto form = open(Items::none);
    if (!form) return std::nullopt;
    std::optional<ir::PlayMode> mode;
    SourceRange mode_range = tok().range;
    if (kind() == TokenKind::name) {
      mode = ir::parse_play_mode(tok().text);
      if (!mode) {
        auto d = diag::unknown_play_mode(loc(tok().range), tok().text);
        if (auto near = ir::suggest_play_mode(tok().text)) {
          d.message += fmt::format("; did you mean `{}`?", *near);
          d.fix(loc(tok().range), std::string(*near));
        }
        report(std::move(d));
      }
      advance();
    } else if (more(*form)) {
      reject("a play mode");
    } else {
      report(diag::wrong_arity(loc(form->head_range), "playm", "a play mode", 0));
    }
    cond.range = form->range(close_strict(*form));
    if (!mode) return std::nullopt;
    cond.value = ir::CondPlayMode{*mode, mode_range};
    return cond;
  }
  if (assemble::is_comparison_condition(h)) {
    auto form = open(Items::none);
    if (!form) return std::nullopt;
    ir::Comparison cmp;
    bool ok = false;
    cmp.op_range = tok().range;
    if (kind() == TokenKind::op || kind() == TokenKind::name) {
      if (auto op = ir::parse_compare_op(tok().text)) {
        cmp.op = *op;
        advance();
        if (more(*form)) {
          auto value =
              integer(fmt::format("the `{}` value", h), limits::comparison_minimum(h), limits::kMaxCount);
          if (value) {
            cmp.value = *value;
            ok = true;
          }
        } else {
          report(diag::wrong_arity(loc(form->head_range), h, "an operator and an integer", 1));
        }
      } else {
        auto d = diag::unknown_comparison(loc(tok().range), tok().text);
        if (auto near = ir::suggest_compare_op(tok().text)) {
          d.message += fmt::format("; did you mean `{}`?", *near);
          d.fix(loc(tok().range), std::string(*near));
        }
        report(std::move(d));
        advance();
      }
    } else if (kind() == TokenKind::error) {
      advance();  // already reported by the lexer
    } else if (more(*form)) {
      reject("a comparison operator");
    } else {
      report(diag::wrong_arity(loc(form->head_range), h, "an operator and an integer", 0));
    }
    if (!ok) {
      while (more(*form)) skip_datum();  // one error per comparison is enough
    }
    cond.range = form->range(close_strict(*form));
    if (!ok) return std::nullopt;
    cond.value = assemble::comparison_condition(h, cmp);
    return cond;
  }
  if (h == "bpos") {
    auto form = open(Items::none, keys_of(FormId::bpos));
    if (!form) return std::nullopt;
    KeywordArgs args(*this, *form, keys_of(FormId::bpos));
    std::optional<ir::Region> region_value;
    while (args.next()) region_value = region();
    cond.range = form->range(args.finish());
    if (!region_value) return std::nullopt;
    cond.value = ir::CondBallPos{std::move(*region_value)};
    return cond;
  }
  if (h == "ppos") {
    auto form = open(Items::none, keys_of(FormId::ppos));
    if (!form) return std::nullopt;
    KeywordArgs args(*this, *form, keys_of(FormId::ppos));
    ir::CondPlayerPos ppos;
    bool ok = true;
    while (auto key = args.next()) {
      switch (*key) {
        case 0: {
          auto players = player_list(":players");
          ok = ok && players.has_value();
          if (players) ppos.players = std::move(*players);
          break;
        }
        case 1: ppos.min = integer_value("`:min`"); ok = ok && ppos.min.has_value(); break;
        case 2: ppos.max = integer_value("`:max`"); ok = ok && ppos.max.has_value(); break;
        default: {
          auto r = region();
          ok = ok && r.has_value();
          if (r) ppos.region = std::move(*r);
        }
      }
    }
    cond.range = form->range(args.finish());
    if (!ok || !args.seen(0) || !args.seen(3)) return std::nullopt;
    cond.value = std::move(ppos);
    return cond;
  }
  if (assemble::is_players_condition(h)) {
    auto form = open(Items::none, keys_of(FormId::bowner));
    if (!form) return std::nullopt;
    KeywordArgs args(*this, *form, keys_of(FormId::bowner));
    std::optional<ir::PlayerList> players;
    while (args.next()) players = player_list(":players");
    cond.range = form->range(args.finish());
    if (!players) return std::nullopt;
    cond.value = assemble::players_condition(h, std::move(*players));
    return cond;
  }
  // canPassPl / canPassReg
  const bool to_region = h == "canPassReg";
  auto form = open(Items::none, keys_of(FormId::can_pass_pl));
  if (!form) return std::nullopt;
  KeywordArgs args(*this, *form, keys_of(FormId::can_pass_pl));
  std::optional<ir::PlayerList> from, to_players;
  std::optional<ir::Region> to_reg;
  while (auto key = args.next()) {
    if (*key == 0) {
      from = player_list(":from");
    } else if (to_region) {
      to_reg = region();
    } else {
      to_players = player_list(":to");
    }
  }
  cond.range = form->range(args.finish());
  if (!from || (to_region ? !to_reg : !to_players)) return std::nullopt;
  if (to_region) {
    cond.value = ir::CondCanPassRegion{std::move(*from), std::move(*to_reg)};
  } else {
    cond.value = ir::CondCanPassPlayer{std::move(*from), std::move(*to_players)};
  }
  return cond;
}

}  // namespace setplay::sexpr
