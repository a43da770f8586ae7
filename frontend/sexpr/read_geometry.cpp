// Values, points, regions and attention objects (docs/language.md §3, §6,
// §7): points and regions are read by forms/read_geometry.hpp; here bare
// parameter names, `(+ P P)`, `(pt ...)` and the value tokens.
#include <fmt/format.h>

#include "../common/value_limits.hpp"
#include "../forms/read_geometry.hpp"
#include "cursor.hpp"

namespace setplay::sexpr {

namespace {
// A number (read by `read_number`), a bare parameter name or `(HEAD :name N)`;
// `expected` names them all when none is there.
template <typename Value, typename ReadNumber, typename Expected>
std::optional<Value> number_or_param(Parser& p, ir::ParamType type, std::string_view head, ReadNumber read_number,
                                     Expected expected) {
  SourceRange start = p.tok().range;
  if (p.kind() == TokenKind::number) {
    auto n = read_number();
    if (!n) return std::nullopt;
    return Value{*n, start};
  }
  if (p.kind() == TokenKind::name) {
    ir::ParamRef ref{std::string(p.tok().text), std::nullopt, start};
    p.advance();
    return Value{std::move(ref), start};
  }
  if (p.kind() == TokenKind::lparen && p.peek_head() == head) {
    auto ref = Cursor(p).param_form(type);
    if (!ref) return std::nullopt;
    SourceRange range = ref->range;
    return Value{std::move(*ref), range};
  }
  p.reject(expected());
  return std::nullopt;
}
}  // namespace

std::optional<ir::DecimalValue> Parser::decimal(What what) {
  return number_or_param<ir::DecimalValue>(
      *this, ir::ParamType::decimal, "decimal", [&] { return number(what, false); },
      [&] { return fmt::format("a number or decimal parameter for {}", what.str()); });
}

std::optional<ir::IntegerValue> Parser::integer_value(What what) {
  return number_or_param<ir::IntegerValue>(
      *this, ir::ParamType::integer, "integer", [&] { return integer(what, 0, limits::kMaxPlayerCount); },
      [&] { return fmt::format("an integer or integer parameter for {}", what.str()); });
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

// `(decimal :name N)` and its siblings, at the `(`: a form of the one key `:name`.
std::optional<ir::ParamRef> Cursor::param_form(ir::ParamType type) {
  SourceRange range;
  auto name = forms::read_single(*this, FormId::reg_named, range,
                                 [](auto& args) { return args.name_value("a parameter name"); });
  if (!name) return std::nullopt;
  return ir::ParamRef{*name, type, range};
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
  const bool seen[3] = {args.seen(0), args.seen(1), args.seen(2)};
  return forms::finish_pt(*this, seen, p_.loc(args.key_range(seen[0] ? 0 : 1)), p_.loc(form->head_range), "ball", x, y,
                          player, range);
}

std::optional<ir::Object> Parser::object() {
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
  return ir::Object{std::move(*p), range};
}

}  // namespace setplay::sexpr
