// The construct readers (forms/read_*.hpp) at the current token: their
// entry points, and what is spelled in tokens rather than keywords: the
// setplay's `:version` and `:comment`, participants (which may be bare
// players), play modes and comparisons (positional), bare players and
// `(list ...)`s of players.
#include "../common/value_limits.hpp"
#include "../forms/read_actions.hpp"
#include "../forms/read_conditions.hpp"
#include "../forms/read_players.hpp"
#include "../forms/read_setplay.hpp"
#include "cursor.hpp"

namespace setplay::sexpr {

std::optional<ir::Setplay> Parser::setplay() {
  Cursor c(*this);
  return forms::read_setplay(c);
}

std::optional<std::string> Cursor::Keywords::version() {
  if (p_.kind() == TokenKind::name || p_.kind() == TokenKind::number) {
    std::string text(p_.tok().text);
    p_.advance();
    return text;
  }
  p_.reject("a version token");
  return std::nullopt;
}

std::optional<ir::FreeText> Cursor::Keywords::free_text() {
  if (p_.kind() == TokenKind::free_text) {
    ir::FreeText text{std::string(p_.tok().text), p_.tok().range};
    p_.advance();
    return text;
  }
  p_.reject("a parenthesised free text");
  return std::nullopt;
}

std::optional<ir::Participation> Parser::participation() {
  ir::Participation part;
  part.comments = take_comments();
  CommentSink sink(*this, part.comments);
  SourceRange start = tok().range;
  if (kind() == TokenKind::lparen && peek_head() == "at") {
    Cursor c(*this);
    if (!forms::read_at(c, part)) return std::nullopt;
    return part;
  }
  if (kind() == TokenKind::lparen && !head_fits(Items::participation, peek_head())) {
    expect_form(Items::participation);  // reports
    return std::nullopt;
  }
  auto who = player_ref();
  if (!who) return std::nullopt;
  part.player = std::move(*who);
  part.range = {start.begin, tok().prev_end};
  return part;
}

std::optional<ir::Action> Parser::action() {
  Cursor c(*this);
  return forms::read_action(c);
}

std::optional<ir::Condition> Parser::condition() {
  Cursor c(*this);
  return forms::read_condition(c);
}

std::optional<ir::CondPlayMode> Cursor::play_mode(SourceRange& range) {
  auto form = p_.open(Items::none);
  if (!form) return std::nullopt;
  std::optional<ir::PlayMode> mode;
  SourceRange mode_range = p_.tok().range;
  if (p_.kind() == TokenKind::name) {
    mode = forms::play_mode_word(*this, p_.tok().text, p_.loc(p_.tok().range));
    p_.advance();
  } else if (p_.more(*form)) {
    p_.reject("a play mode");
  } else {
    p_.report(diag::wrong_arity(p_.loc(form->head_range), "playm", "a play mode", 0));
  }
  range = form->range(p_.close_strict(*form));
  if (!mode) return std::nullopt;
  return ir::CondPlayMode{*mode, mode_range};
}

std::optional<ir::Comparison> Cursor::comparison(std::string_view head, SourceRange& range) {
  auto form = p_.open(Items::none);
  if (!form) return std::nullopt;
  ir::Comparison cmp;
  bool ok = false;
  cmp.op_range = p_.tok().range;
  if (p_.kind() == TokenKind::op || p_.kind() == TokenKind::name) {
    auto op = forms::compare_op_word(*this, p_.tok().text, p_.loc(p_.tok().range));
    p_.advance();
    if (op && p_.more(*form)) {
      cmp.op = *op;
      auto value = p_.integer(What(head, What::Style::value_of), limits::comparison_minimum(head),
                              limits::kMaxCount);
      ok = value.has_value();
      if (value) cmp.value = *value;
    } else if (op) {
      p_.report(diag::wrong_arity(p_.loc(form->head_range), head, "an operator and an integer", 1));
    }
  } else if (p_.kind() == TokenKind::error) {
    p_.advance();  // already reported by the lexer
  } else if (p_.more(*form)) {
    p_.reject("a comparison operator");
  } else {
    p_.report(diag::wrong_arity(p_.loc(form->head_range), head, "an operator and an integer", 0));
  }
  if (!ok) {
    while (p_.more(*form)) p_.skip_datum();  // one error per comparison is enough
  }
  range = form->range(p_.close_strict(*form));
  if (!ok) return std::nullopt;
  return cmp;
}

// Bare names in `:players` are a semantic error, not a syntax one.
std::optional<ir::PlayerRef> Parser::player_ref(bool in_players_list) {
  Cursor c(*this);
  return forms::read_player_ref(c, in_players_list);
}

bool Cursor::bare_player(std::optional<ir::PlayerRef>& out) {
  SourceRange start = p_.tok().range;
  if (p_.kind() == TokenKind::name) {
    ir::RoleRef role{std::string(p_.tok().text), true, start};
    p_.advance();
    out = ir::PlayerRef{std::move(role), start};
    return true;
  }
  if (p_.kind() == TokenKind::number) {
    if (auto n = p_.integer("a player number", 0, limits::kMaxJersey)) {
      out = ir::PlayerRef{ir::FixedPlayer{ir::Team::our, n->value, true, start}, start};
    }
    return true;
  }
  return false;
}

std::optional<ir::Integer> Cursor::Keywords::player_number() {
  auto number = p_.integer("a player number", 0, limits::kMaxJersey);
  if (number && p_.kind() == TokenKind::rparen && p_.tok().range.begin > number->range.end) {
    p_.note_spelling(ir::SpellingNote::Kind::space_before_paren, {number->range.end, p_.tok().range.begin});
  }
  return number;
}

std::optional<ir::PlayerList> Parser::player_list(What key, bool in_players_list) {
  ir::PlayerList list;
  auto append = forms::append_read(list.items, [in_players_list](Parser& p) { return p.player_ref(in_players_list); });
  bool ok = list_of(Items::player, key, false, list.bare_single, list.range, [&] { return append(*this); });
  if (!ok && list.items.empty()) return std::nullopt;
  return list;
}

}  // namespace setplay::sexpr
