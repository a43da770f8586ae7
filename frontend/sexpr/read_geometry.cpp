// Values, points, regions and attention objects (docs/language.md §3, §6,
// §7): points and regions are read by forms/read_geometry.hpp; here bare
// parameter names, `(+ P P)`, `(pt ...)` and the value tokens.
#include <fmt/format.h>

#include "../common/value_limits.hpp"
#include "../forms/read_geometry.hpp"
#include "cursor.hpp"

namespace setplay::sexpr {

// `(decimal :name N)` and its siblings, at the `(`.
namespace {
std::optional<ir::ParamRef> param_form(Parser& p, ir::ParamType type) {
  auto form = p.open(Items::none, keys_of(FormId::reg_named));
  if (!form) return std::nullopt;
  KeywordArgs args(p, *form, keys_of(FormId::reg_named));
  std::optional<std::string> name;
  while (args.next()) name = p.name_value("a parameter name");
  SourceRange range = form->range(args.finish());
  if (!name) return std::nullopt;
  return ir::ParamRef{*name, type, range};
}
}  // namespace

std::optional<ir::DecimalValue> Parser::decimal(What what) {
  SourceRange start = tok().range;
  if (kind() == TokenKind::number) {
    auto n = number(what, false);
    if (!n) return std::nullopt;
    return ir::DecimalValue{*n, start};
  }
  if (kind() == TokenKind::name) {
    ir::ParamRef ref{std::string(tok().text), std::nullopt, start};
    advance();
    return ir::DecimalValue{std::move(ref), start};
  }
  if (kind() == TokenKind::lparen && peek_head() == "decimal") {
    auto ref = param_form(*this, ir::ParamType::decimal);
    if (!ref) return std::nullopt;
    SourceRange range = ref->range;
    return ir::DecimalValue{std::move(*ref), range};
  }
  reject(fmt::format("a number or decimal parameter for {}", what.str()));
  return std::nullopt;
}

std::optional<ir::IntegerValue> Parser::integer_value(What what) {
  SourceRange start = tok().range;
  if (kind() == TokenKind::number) {
    auto n = integer(what, 0, limits::kMaxPlayerCount);
    if (!n) return std::nullopt;
    return ir::IntegerValue{*n, start};
  }
  if (kind() == TokenKind::name) {
    ir::ParamRef ref{std::string(tok().text), std::nullopt, start};
    advance();
    return ir::IntegerValue{std::move(ref), start};
  }
  if (kind() == TokenKind::lparen && peek_head() == "integer") {
    auto ref = param_form(*this, ir::ParamType::integer);
    if (!ref) return std::nullopt;
    SourceRange range = ref->range;
    return ir::IntegerValue{std::move(*ref), range};
  }
  reject(fmt::format("an integer or integer parameter for {}", what.str()));
  return std::nullopt;
}

std::optional<ir::Point> Parser::point() {
  Cursor c(*this);
  return forms::read_point(c);
}

std::optional<ir::Region> Parser::region() {
  Cursor c(*this);
  return forms::read_region(c);
}

bool Cursor::bare_param(std::optional<ir::ParamRef>& out) {
  if (p_.kind() != TokenKind::name) return false;
  out = ir::ParamRef{std::string(p_.tok().text), std::nullopt, p_.tok().range};
  p_.advance();
  return true;
}

std::optional<ir::ParamRef> Cursor::param_form(ir::ParamType type) { return sexpr::param_form(p_, type); }

std::optional<ir::Point> Cursor::point_sum() {
  auto form = p_.open(Items::point);
  if (!form) return std::nullopt;
  std::optional<ir::Point> lhs, rhs;
  std::size_t count = 0;
  while (p_.more(*form) && count < 2) {
    (count == 0 ? lhs : rhs) = p_.point();
    ++count;
  }
  SourceRange range = form->range(p_.close_strict(*form, "point"));
  if (count < 2) {
    p_.report(diag::wrong_arity(p_.loc(form->head_range), "+", "2 points", count));
    return std::nullopt;
  }
  if (!lhs || !rhs) return std::nullopt;
  return ir::Point{ir::PtSum{std::move(*lhs), std::move(*rhs)}, range};
}

// (pt ball) | (pt :x D :y D) | (pt :player REF)
std::optional<ir::Point> Cursor::pt() {
  auto form = p_.open(Items::none, keys_of(FormId::pt));
  if (!form) return std::nullopt;
  if (p_.kind() == TokenKind::name && p_.tok().text == "ball") {
    p_.advance();
    if (p_.kind() == TokenKind::keyword && !p_.recover_unclosed(*form)) {
      p_.report(diag::conflicting_keywords(p_.loc(p_.tok().range), "pt", "ball", ":x`, `:y` or `:player"));
      while (p_.more(*form)) p_.skip_datum();
      p_.close(*form);
      return std::nullopt;
    }
    SourceRange range = form->range(p_.close_strict(*form));
    return ir::Point{ir::PtBall{}, range};
  }
  KeywordArgs args(p_, *form, keys_of(FormId::pt));
  std::optional<ir::DecimalValue> x, y;
  std::optional<ir::PlayerRef> player;
  while (auto key = args.next()) {
    if (*key == 0) x = p_.decimal("`:x`");
    if (*key == 1) y = p_.decimal("`:y`");
    if (*key == 2) player = p_.player_ref();
  }
  SourceRange range = form->range(args.finish());
  if (args.seen(2)) {
    if (args.seen(0) || args.seen(1)) {
      p_.report(diag::conflicting_keywords(p_.loc(args.key_range(args.seen(0) ? 0 : 1)), "pt", ":player", ":x/:y"));
      return std::nullopt;
    }
    if (!player) return std::nullopt;
    return ir::Point{ir::PtPlayer{std::move(*player)}, range};
  }
  if (!args.seen(0) && !args.seen(1)) {
    p_.report(diag::missing_alternative(p_.loc(form->head_range), "pt", ":x :y", ":player` or `ball"));
    return std::nullopt;
  }
  if (!args.seen(0) || !args.seen(1)) {
    p_.report(diag::missing_keyword(p_.loc(form->head_range), "pt", args.seen(0) ? ":y" : ":x"));
    return std::nullopt;
  }
  if (!x || !y) return std::nullopt;
  return ir::Point{ir::PtFixed{std::move(*x), std::move(*y)}, range};
}

std::optional<ir::Object> Parser::object() {
  SourceRange start = tok().range;
  if (kind() == TokenKind::lparen) {
    std::string_view head = peek_head();
    if (head == "ball" || head == "oppGoal" || head == "ownGoal") {
      auto form = open(Items::none);
      if (!form) return std::nullopt;
      SourceRange range = form->range(close_strict(*form));
      if (head == "ball") return ir::Object{ir::ObjBall{}, range};
      if (head == "oppGoal") return ir::Object{ir::ObjOppGoal{}, range};
      return ir::Object{ir::ObjOwnGoal{}, range};
    }
  }
  auto p = player_ref();
  if (!p) return std::nullopt;
  SourceRange range = p->range;
  (void)start;
  return ir::Object{std::move(*p), range};
}

}  // namespace setplay::sexpr
