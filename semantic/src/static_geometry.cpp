#include "setplay/semantic/static_geometry.hpp"

#include "setplay/geometry/regions.hpp"
#include "walk.hpp"

namespace setplay {

using sema::literal;
using sema::Overload;

std::optional<geometry::Vec2> static_point(const ir::Point& point) {
  return ir::visit(
      Overload{[](const ir::PtFixed& f) -> std::optional<geometry::Vec2> {
                 auto x = literal(f.x), y = literal(f.y);
                 if (!x || !y) return std::nullopt;
                 return geometry::Vec2{*x, *y};
               },
               [](const ir::PtRel& r) -> std::optional<geometry::Vec2> {
                 auto x = literal(r.x), y = literal(r.y);
                 auto base = static_point(*r.base);
                 if (!x || !y || !base) return std::nullopt;
                 return geometry::Vec2{base->x + *x, base->y + *y};
               },
               [](const ir::PtSum& s) -> std::optional<geometry::Vec2> {
                 auto a = static_point(*s.lhs), b = static_point(*s.rhs);
                 if (!a || !b) return std::nullopt;
                 return *a + *b;
               },
               [](const auto&) -> std::optional<geometry::Vec2> { return std::nullopt; }},
      point.value);
}

std::optional<geometry::Shape> static_shape(const ir::Region& region, const geometry::LeagueProfile& league) {
  return ir::visit(
      Overload{[](const ir::Point& p) -> std::optional<geometry::Shape> {
                 auto v = static_point(p);
                 if (!v) return std::nullopt;
                 return geometry::make_point(*v);
               },
               [&](const ir::RegNamed& n) -> std::optional<geometry::Shape> {
                 return geometry::named_region(n.name, league);
               },
               [](const ir::Arc& a) -> std::optional<geometry::Shape> {
                 auto c = static_point(a.center);
                 auto large = literal(a.radius_large);
                 if (!c || !large) return std::nullopt;
                 geometry::Arc arc{*c, 0, *large, 0, 360};
                 if (a.radius_small) {
                   auto v = literal(*a.radius_small);
                   if (!v) return std::nullopt;
                   arc.radius_small = *v;
                 }
                 if (a.angle_begin) {
                   auto v = literal(*a.angle_begin);
                   if (!v) return std::nullopt;
                   arc.angle_begin = *v;
                 }
                 if (a.angle_span) {
                   auto v = literal(*a.angle_span);
                   if (!v) return std::nullopt;
                   arc.angle_span = *v;
                 }
                 return geometry::make_arc(arc);
               },
               [](const ir::Triang& t) -> std::optional<geometry::Shape> {
                 auto a = static_point(t.points[0]), b = static_point(t.points[1]), c = static_point(t.points[2]);
                 if (!a || !b || !c) return std::nullopt;
                 return geometry::make_triangle(*a, *b, *c);
               },
               [](const ir::Rec& r) -> std::optional<geometry::Shape> {
                 auto a = static_point(r.points[0]), b = static_point(r.points[1]);
                 if (!a || !b) return std::nullopt;
                 return geometry::make_rectangle(*a, *b);
               },
               [](const ir::ParamRef&) -> std::optional<geometry::Shape> { return std::nullopt; }},
      region.value);
}

}  // namespace setplay
