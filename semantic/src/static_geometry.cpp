#include "setplay/semantic/static_geometry.hpp"

#include <utility>

#include "setplay/geometry/regions.hpp"
#include "walk.hpp"

namespace setplay {

using sema::literal;
using sema::Overload;

std::optional<EvaluatedPoint> evaluate_point(const ir::Point& point, const GeometryEnvironment& env) {
  using Result = std::optional<EvaluatedPoint>;
  return ir::visit(Overload{[](const ir::PtFixed& f) -> Result {
                              auto x = literal(f.x), y = literal(f.y);
                              if (!x || !y) return std::nullopt;
                              return EvaluatedPoint{{*x, *y}, false};
                            },
                            [&](const ir::PtBall&) -> Result {
                              if (!env.ball) return std::nullopt;
                              return EvaluatedPoint{*env.ball, true};
                            },
                            [&](const ir::PtPlayer& pl) -> Result {
                              auto at = env.player ? env.player(pl.player) : std::nullopt;
                              if (!at) return std::nullopt;
                              return EvaluatedPoint{*at, true};
                            },
                            [&](const ir::PtRel& r) -> Result {
                              auto x = literal(r.x), y = literal(r.y);
                              auto base = evaluate_point(*r.base, env);
                              if (!x || !y || !base) return std::nullopt;
                              return EvaluatedPoint{base->at + geometry::Vec2{*x, *y}, base->estimated};
                            },
                            [&](const ir::PtSum& s) -> Result {
                              auto a = evaluate_point(*s.lhs, env), b = evaluate_point(*s.rhs, env);
                              if (!a || !b) return std::nullopt;
                              return EvaluatedPoint{a->at + b->at, a->estimated || b->estimated};
                            },
                            [](const ir::ParamRef&) -> Result { return std::nullopt; }},
                   point.value);
}

std::optional<EvaluatedShape> evaluate_shape(const ir::Region& region, const GeometryEnvironment& env,
                                             const geometry::LeagueProfile& league) {
  using Result = std::optional<EvaluatedShape>;
  return ir::visit(
      Overload{[&](const ir::Point& p) -> Result {
                 auto v = evaluate_point(p, env);
                 if (!v) return std::nullopt;
                 return EvaluatedShape{geometry::make_point(v->at), v->estimated};
               },
               [&](const ir::RegNamed& n) -> Result {
                 auto shape = geometry::named_region(n.name, league);
                 if (!shape) return std::nullopt;
                 return EvaluatedShape{*shape, false};
               },
               [&](const ir::Arc& a) -> Result {
                 auto c = evaluate_point(a.center, env);
                 auto large = literal(a.radius_large);
                 if (!c || !large) return std::nullopt;
                 geometry::Arc arc{c->at, 0, *large, 0, 360};
                 for (auto [value, slot] : {std::pair{&a.radius_small, &arc.radius_small},
                                            std::pair{&a.angle_begin, &arc.angle_begin},
                                            std::pair{&a.angle_span, &arc.angle_span}}) {
                   if (!*value) continue;
                   auto v = literal(**value);
                   if (!v) return std::nullopt;
                   *slot = *v;
                 }
                 return EvaluatedShape{geometry::make_arc(arc), c->estimated};
               },
               [&](const ir::Triang& t) -> Result {
                 auto a = evaluate_point(t.points[0], env), b = evaluate_point(t.points[1], env),
                      c = evaluate_point(t.points[2], env);
                 if (!a || !b || !c) return std::nullopt;
                 return EvaluatedShape{geometry::make_triangle(a->at, b->at, c->at),
                                       a->estimated || b->estimated || c->estimated};
               },
               [&](const ir::Rec& rc) -> Result {
                 auto a = evaluate_point(rc.points[0], env), b = evaluate_point(rc.points[1], env);
                 if (!a || !b) return std::nullopt;
                 return EvaluatedShape{geometry::make_rectangle(a->at, b->at), a->estimated || b->estimated};
               },
               [](const ir::ParamRef&) -> Result { return std::nullopt; }},
      region.value);
}

std::optional<geometry::Vec2> static_point(const ir::Point& point) {
  auto p = evaluate_point(point, {});
  if (!p) return std::nullopt;
  return p->at;
}

std::optional<geometry::Shape> static_shape(const ir::Region& region, const geometry::LeagueProfile& league) {
  auto s = evaluate_shape(region, {}, league);
  if (!s) return std::nullopt;
  return std::move(s->shape);
}

}  // namespace setplay
