// The geometry of IR points and regions that do not depend on the game state
// or on parameters: literal points, named regions, arcs, triangles,
// rectangles. Used by the league checks (the field drawings evaluate
// geometry on their own, in backends/src/field_scene.cpp).
#pragma once

#include <optional>

#include "setplay/geometry/league.hpp"
#include "setplay/geometry/shape.hpp"
#include "setplay/ir/ir.hpp"

namespace setplay {

// Nothing for `(pt ball)`, `(pt :player R)` and parameters (or anything built on them).
std::optional<geometry::Vec2> static_point(const ir::Point& point);
std::optional<geometry::Shape> static_shape(const ir::Region& region, const geometry::LeagueProfile& league);

}  // namespace setplay
