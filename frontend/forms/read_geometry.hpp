// Points and regions (docs/language.md §7), read once for both syntaxes
// against a form cursor (cursor.hpp). The cursor reads what is spelled
// differently: bare parameter names (s-expressions), `(+ P P)` / `<sum>`,
// and `pt`, whose `ball` is a bare word in one syntax and an element in the
// other.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "cursor.hpp"

namespace setplay::forms {

template <typename C>
std::optional<ir::Point> read_point(C& c);

// `part` (a parameter, or a point where a region stands) as a `Node` of its range.
template <typename Node, typename Part>
std::optional<Node> holding(std::optional<Part> part) {
  if (!part) return std::nullopt;
  SourceRange range = part->range;
  return Node{std::move(*part), range};
}

// `(+ P P)` / `<sum>`: two points.
template <typename C>
std::optional<ir::Point> read_point_sum(C& c) {
  std::optional<ir::Point> sides[2];
  auto range = c.positional(Kind::point, 2, "2 points", [&](std::size_t i, C& item) { sides[i] = read_point(item); });
  if (!range || !sides[0] || !sides[1]) return std::nullopt;
  return ir::Point{ir::PtSum{std::move(*sides[0]), std::move(*sides[1])}, *range};
}

// The end of `pt` once its keys are read (`ball` is each syntax's own):
// `:player` alone, or `:x` with `:y`. Missing keys are blamed at `head`.
template <typename C>
std::optional<ir::Point> finish_pt(C& c, const bool (&seen)[3], Location conflict_at, Location head,
                                   std::string_view ball, std::optional<ir::DecimalValue>& x,
                                   std::optional<ir::DecimalValue>& y, std::optional<ir::PlayerRef>& player,
                                   SourceRange range) {
  const auto& keys = syntax::form(FormId::pt).keys;
  auto name = [] { return C::form_name("pt"); };  // only a message needs it
  if (seen[2]) {
    if (seen[0] || seen[1]) {
      c.report(diag::conflicting_keywords(conflict_at, name(), C::key_name(keys[2]),
                                          fmt::format("{}/{}", C::key_name(keys[0]), C::key_name(keys[1]))));
      return std::nullopt;
    }
    if (!player) return std::nullopt;
    return ir::Point{ir::PtPlayer{std::move(*player)}, range};
  }
  if (!seen[0] || !seen[1]) {
    if (seen[0] || seen[1]) {
      c.report(diag::missing_keyword(head, name(), C::key_name(keys[seen[0] ? 1 : 0])));
    } else {
      c.report(diag::missing_alternative(head, name(), fmt::format("{} {}", C::key_name(keys[0]), C::key_name(keys[1])),
                                         fmt::format("{}` or `{}", C::key_name(keys[2]), ball)));
    }
    return std::nullopt;
  }
  if (!x || !y) return std::nullopt;
  return ir::Point{ir::PtFixed{std::move(*x), std::move(*y)}, range};
}

template <typename C>
std::optional<ir::Point> read_point(C& c) {
  std::optional<ir::ParamRef> bare;
  if (c.bare_param(bare)) return holding<ir::Point>(std::move(bare));
  auto head = c.head(Kind::point);
  if (!head) return std::nullopt;
  const std::string_view h = *head;
  if (h == "param" || h == "ptVar") {
    auto ref = c.param_form(ir::ParamType::point);
    if (ref && h == "param") ref->written_type.reset();  // a bare name in the s-expression syntax
    return holding<ir::Point>(std::move(ref));
  }
  if (h == "+" || h == "sum") return read_point_sum(c);
  if (h == "ptRel") {
    typename C::Keywords args(c, FormId::pt_rel);
    if (!args.opened()) return std::nullopt;
    std::optional<ir::DecimalValue> x, y;
    std::optional<ir::Point> base;
    while (auto key = args.next()) {
      if (*key == 0) x = args.decimal();
      if (*key == 1) y = args.decimal();
      if (*key == 2) base = args.point();
    }
    bool complete = args.finish();
    if (!complete || !x || !y || !base) return std::nullopt;
    return ir::Point{ir::PtRel{std::move(*x), std::move(*y), std::move(*base)}, args.range()};
  }
  return c.pt();
}

template <typename C>
std::optional<ir::Region> read_region(C& c) {
  std::optional<ir::ParamRef> bare;
  if (c.bare_param(bare)) return holding<ir::Region>(std::move(bare));
  auto head = c.head(Kind::region);
  if (!head) return std::nullopt;
  const std::string_view h = *head;
  if (h == "param" || h == "regVar") {
    // A bare name where a region is expected is a region parameter.
    auto ref = c.param_form(ir::ParamType::region);
    if (ref && h == "param") ref->written_type.reset();
    return holding<ir::Region>(std::move(ref));
  }
  if (c.fits(Kind::point, h)) return holding<ir::Region>(read_point(c));
  if (h == "regNamed") {
    SourceRange name_range, range;
    auto name = read_single(c, FormId::reg_named, range, [&](auto& args) {
      name_range = args.value_range();
      return args.name_value("a region name");
    });
    if (!name) return std::nullopt;
    return ir::Region{ir::RegNamed{*name, name_range}, range};
  }
  if (h == "arc") {
    typename C::Keywords args(c, FormId::arc);
    if (!args.opened()) return std::nullopt;
    std::optional<ir::Point> center;
    std::optional<ir::DecimalValue> values[4];
    bool ok = true;
    while (auto key = args.next()) {
      if (*key == 0) {
        center = args.point();
        ok = ok && center.has_value();
      } else {
        values[*key - 1] = args.decimal();
        ok = ok && values[*key - 1].has_value();
      }
    }
    bool complete = args.finish();
    if (!complete || !ok || !center || !values[1]) return std::nullopt;
    return ir::Region{ir::Arc{std::move(*center), std::move(values[0]), std::move(*values[1]), std::move(values[2]),
                              std::move(values[3])},
                      args.range()};
  }
  // triang / rec: a list of a fixed count of points
  const std::size_t want = h == "triang" ? 3 : 2;
  typename C::Keywords args(c, FormId::triang);
  if (!args.opened()) return std::nullopt;
  std::vector<ir::Point> points;
  bool ok = true;
  while (args.next()) {
    std::size_t count = 0;
    auto append = append_read(points, read_point<C>);
    auto at = args.point_list(want, [&](C& item) {
      ++count;
      const bool read = append(item);
      ok = ok && read;
      return read;
    });
    if (!at) {
      ok = false;
    } else if (count != want) {
      c.report(diag::wrong_arity(*at, c.form_name(h), fmt::format("{} points", want), count));
      ok = false;
    }
  }
  bool complete = args.finish();
  if (!complete || !ok || points.size() != want) return std::nullopt;
  if (want == 3) {
    return ir::Region{ir::Triang{{std::move(points[0]), std::move(points[1]), std::move(points[2])}}, args.range()};
  }
  return ir::Region{ir::Rec{{std::move(points[0]), std::move(points[1])}}, args.range()};
}

}  // namespace setplay::forms
