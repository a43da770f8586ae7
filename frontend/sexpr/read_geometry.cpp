// Values, points, regions and attention objects (docs/language.md §3, §6, §7).
#include <fmt/format.h>

#include "../common/value_limits.hpp"
#include "parser.hpp"

namespace setplay::sexpr {

// `(decimal :name N)` and its siblings, at the `(`.
static std::optional<ir::ParamRef> param_form(Parser& p, ir::ParamType type) {
  auto form = p.open(Items::none, keys_of(FormId::reg_named));
  if (!form) return std::nullopt;
  KeywordArgs args(p, *form, keys_of(FormId::reg_named));
  std::optional<std::string> name;
  while (args.next()) name = p.name_value("a parameter name");
  SourceRange range = form->range(args.finish());
  if (!name) return std::nullopt;
  return ir::ParamRef{*name, type, range};
}

std::optional<ir::DecimalValue> Parser::decimal(std::string_view what) {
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
  reject(fmt::format("a number or decimal parameter for {}", what));
  return std::nullopt;
}

std::optional<ir::IntegerValue> Parser::integer_value(std::string_view what) {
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
  reject(fmt::format("an integer or integer parameter for {}", what));
  return std::nullopt;
}

std::optional<ir::Point> Parser::point() {
  SourceRange start = tok().range;
  if (kind() == TokenKind::name) {
    ir::ParamRef ref{std::string(tok().text), std::nullopt, start};
    advance();
    return ir::Point{std::move(ref), start};
  }
  auto head = expect_form(Items::point);
  if (!head) return std::nullopt;
  if (*head == "ptVar") {
    auto ref = param_form(*this, ir::ParamType::point);
    if (!ref) return std::nullopt;
    SourceRange range = ref->range;
    return ir::Point{std::move(*ref), range};
  }
  if (*head == "+") {
    auto form = open(Items::point);
    if (!form) return std::nullopt;
    std::optional<ir::Point> lhs, rhs;
    std::size_t count = 0;
    while (more(*form) && count < 2) {
      (count == 0 ? lhs : rhs) = point();
      ++count;
    }
    SourceRange range = form->range(close_strict(*form, "point"));
    if (count < 2) {
      report(diag::wrong_arity(loc(form->head_range), "+", "2 points", count));
      return std::nullopt;
    }
    if (!lhs || !rhs) return std::nullopt;
    return ir::Point{ir::PtSum{std::move(*lhs), std::move(*rhs)}, range};
  }
  if (*head == "ptRel") {
    auto form = open(Items::none, keys_of(FormId::pt_rel));
    if (!form) return std::nullopt;
    KeywordArgs args(*this, *form, keys_of(FormId::pt_rel));
    std::optional<ir::DecimalValue> x, y;
    std::optional<ir::Point> base;
    while (auto key = args.next()) {
      if (*key == 0) x = decimal("`:x`");
      if (*key == 1) y = decimal("`:y`");
      if (*key == 2) base = point();
    }
    SourceRange range = form->range(args.finish());
    if (!x || !y || !base) return std::nullopt;
    return ir::Point{ir::PtRel{std::move(*x), std::move(*y), std::move(*base)}, range};
  }
  // (pt ball) | (pt :x D :y D) | (pt :player REF)
  auto form = open(Items::none, keys_of(FormId::pt));
  if (!form) return std::nullopt;
  if (kind() == TokenKind::name && tok().text == "ball") {
    advance();
    if (kind() == TokenKind::keyword && !recover_unclosed(*form)) {
      report(diag::conflicting_keywords(loc(tok().range), "pt", "ball", ":x`, `:y` or `:player"));
      while (more(*form)) skip_datum();
      close(*form);
      return std::nullopt;
    }
    SourceRange range = form->range(close_strict(*form));
    return ir::Point{ir::PtBall{}, range};
  }
  KeywordArgs args(*this, *form, keys_of(FormId::pt));
  std::optional<ir::DecimalValue> x, y;
  std::optional<ir::PlayerRef> player;
  while (auto key = args.next()) {
    if (*key == 0) x = decimal("`:x`");
    if (*key == 1) y = decimal("`:y`");
    if (*key == 2) player = player_ref();
  }
  SourceRange range = form->range(args.finish());
  if (args.seen(2)) {
    if (args.seen(0) || args.seen(1)) {
      report(diag::conflicting_keywords(loc(args.key_range(args.seen(0) ? 0 : 1)), "pt", ":player", ":x/:y"));
      return std::nullopt;
    }
    if (!player) return std::nullopt;
    return ir::Point{ir::PtPlayer{std::move(*player)}, range};
  }
  if (!args.seen(0) && !args.seen(1)) {
    report(diag::missing_alternative(loc(form->head_range), "pt", ":x :y", ":player` or `ball"));
    return std::nullopt;
  }
  if (!args.seen(0) || !args.seen(1)) {
    report(diag::missing_keyword(loc(form->head_range), "pt", args.seen(0) ? ":y" : ":x"));
    return std::nullopt;
  }
  if (!x || !y) return std::nullopt;
  return ir::Point{ir::PtFixed{std::move(*x), std::move(*y)}, range};
}

std::optional<ir::Region> Parser::region() {
  SourceRange start = tok().range;
  if (kind() == TokenKind::name) {
    ir::ParamRef ref{std::string(tok().text), std::nullopt, start};
    advance();
    return ir::Region{std::move(ref), start};
  }
  auto head = expect_form(Items::region);
  if (!head) return std::nullopt;
  if (head_fits(Items::point, *head)) {
    auto p = point();
    if (!p) return std::nullopt;
    SourceRange range = p->range;
    return ir::Region{std::move(*p), range};
  }
  if (*head == "regVar") {
    auto ref = param_form(*this, ir::ParamType::region);
    if (!ref) return std::nullopt;
    SourceRange range = ref->range;
    return ir::Region{std::move(*ref), range};
  }
  if (*head == "regNamed") {
    auto form = open(Items::none, keys_of(FormId::reg_named));
    if (!form) return std::nullopt;
    KeywordArgs args(*this, *form, keys_of(FormId::reg_named));
    std::optional<std::string> name;
    SourceRange name_range;
    while (args.next()) {
      name_range = tok().range;
      name = name_value("a region name");
    }
    SourceRange range = form->range(args.finish());
    if (!name) return std::nullopt;
    return ir::Region{ir::RegNamed{*name, name_range}, range};
  }
  if (*head == "arc") {
    auto form = open(Items::none, keys_of(FormId::arc));
    if (!form) return std::nullopt;
    KeywordArgs args(*this, *form, keys_of(FormId::arc));
    std::optional<ir::Point> center;
    std::optional<ir::DecimalValue> values[4];
    bool ok = true;
    while (auto key = args.next()) {
      if (*key == 0) {
        center = point();
        ok = ok && center.has_value();
      } else {
        constexpr std::string_view names[] = {"`:radius_small`", "`:radius_large`", "`:angle_begin`",
                                              "`:angle_span`"};
        values[*key - 1] = decimal(names[*key - 1]);
        ok = ok && values[*key - 1].has_value();
      }
    }
    SourceRange range = form->range(args.finish());
    if (!ok || !center || !values[1]) return std::nullopt;
    return ir::Region{ir::Arc{std::move(*center), std::move(values[0]), std::move(*values[1]),
                              std::move(values[2]), std::move(values[3])},
                      range};
  }
  // triang / rec: `:points (list P...)` with a fixed count
  const std::size_t want = *head == "triang" ? 3 : 2;
  auto form = open(Items::none, keys_of(FormId::triang));
  if (!form) return std::nullopt;
  std::string_view shape = form->head;
  KeywordArgs args(*this, *form, keys_of(FormId::triang));
  std::vector<ir::Point> points;
  bool ok = true;
  while (args.next()) {
    if (kind() != TokenKind::lparen || peek_head() != "list") {
      reject(fmt::format("a `(list ...)` of {} points", want));
      ok = false;
      continue;
    }
    auto list = open(Items::point);
    if (!list) {
      ok = false;
      continue;
    }
    std::size_t count = 0;
    while (more(*list)) {
      auto p = point();
      if (p) points.push_back(std::move(*p));
      ok = ok && p.has_value();
      ++count;
    }
    close(*list);
    if (count != want) {
      report(diag::wrong_arity(loc(list->paren), shape, fmt::format("{} points", want), count));
      ok = false;
    }
  }
  SourceRange range = form->range(args.finish());
  if (!ok || points.size() != want) return std::nullopt;
  if (want == 3) return ir::Region{ir::Triang{{std::move(points[0]), std::move(points[1]), std::move(points[2])}}, range};
  return ir::Region{ir::Rec{{std::move(points[0]), std::move(points[1])}}, range};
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
