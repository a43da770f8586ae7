// The geometry of IR points and regions: one evaluator for the league checks
// and the field drawings. With an environment (where the ball and the players
// stand, as the drawings estimate them) `(pt ball)` and `(pt :player R)`
// evaluate too, and the result says it is an estimate; without one only
// literal points, named regions, arcs, triangles and rectangles do.
// Parameters never evaluate.
#pragma once

#include <functional>
#include <optional>

#include "setplay/geometry/league.hpp"
#include "setplay/geometry/shape.hpp"
#include "setplay/ir/ir.hpp"

namespace setplay {

struct GeometryEnvironment {
  std::optional<geometry::Vec2> ball;
  // Where a player stands, if known.
  std::function<std::optional<geometry::Vec2>(const ir::PlayerRef&)> player;
};

struct EvaluatedPoint {
  geometry::Vec2 at;
  bool estimated = false;  // built on the ball or a player
};
struct EvaluatedShape {
  geometry::Shape shape;
  bool estimated = false;
};

std::optional<EvaluatedPoint> evaluate_point(const ir::Point& point, const GeometryEnvironment& env);
std::optional<EvaluatedShape> evaluate_shape(const ir::Region& region, const GeometryEnvironment& env,
                                             const geometry::LeagueProfile& league);

// The empty-environment case: nothing for `(pt ball)`, `(pt :player R)` and
// parameters (or anything built on them).
std::optional<geometry::Vec2> static_point(const ir::Point& point);
std::optional<geometry::Shape> static_shape(const ir::Region& region, const geometry::LeagueProfile& league);

}  // namespace setplay
