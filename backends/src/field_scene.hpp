// What one step's field drawing shows, in field coordinates: where each
// participant stands, the regions the step uses, and the arrows of its
// directives. Dynamic points (`(pt ball)`, `(pt :player R)`) are resolved
// from the positions of the step that leads here (the first predecessor met
// walking nextSteps from step 0), as that step's transition leaves them: a
// player sent somewhere by a `pos` or a dribble stands there, an interceptor
// where the ball was kicked, and the receiver of a pass owns the ball. What
// cannot be resolved becomes a note; what lies off the field is clipped.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "setplay/geometry/league.hpp"
#include "setplay/geometry/shape.hpp"
#include "setplay/ir/ir.hpp"

namespace setplay::field {

struct PlacedPlayer {
  PlacedPlayer(std::string name_, geometry::Vec2 at_, bool estimated_, bool lead_)
      : name(std::move(name_)), at(at_), estimated(estimated_), lead(lead_) {}
  std::string name;
  geometry::Vec2 at;
  bool estimated = false;  // from a dynamic point or carried over from the previous step
  bool lead = false;
  // Where the step before left the player, when a directive moved it since
  // (the target of a `pos`, a dribble, the interception of a kick).
  std::optional<geometry::Vec2> came_from;
  SourceRange range;  // what placed it: its `(at ...)` region or the directive that moved it
};

enum class RegionUse : unsigned char { position, action, condition };

struct DrawnRegion {
  geometry::Shape shape;
  std::string label;
  RegionUse use = RegionUse::action;
  bool estimated = false;
  SourceRange range;
};

enum class ArrowKind : unsigned char { pass, kick, dribble, move, shoot };

struct Arrow {
  geometry::Vec2 from, to;
  ArrowKind kind = ArrowKind::pass;
  std::string label;  // where the transition leads: "to 2", "finish"
  bool estimated = false;
  SourceRange range;  // the action
};

// An opponent a condition places: `(ppos :players (player :team opp ...)
// :min N ... :region R)` puts N of them in R.
struct PlacedOpponent {
  std::string name;  // "opp #9", "any opp"
  geometry::Vec2 at;
  SourceRange range;
};

// An element left out because it lies beyond the league's field and its
// outside margin (the surface lint's SP1201/SP1203 speak of).
struct Clipped {
  std::string what;  // "`taker` at (52, 34)", "region `rec((60,0) (70,5))`"
  SourceRange range;
};

struct Scene {
  const ir::Step* step = nullptr;
  std::optional<std::int64_t> previous;  // id of the step positions came from
  std::vector<PlacedPlayer> players;
  std::vector<DrawnRegion> regions;
  std::vector<Arrow> arrows;
  std::vector<PlacedOpponent> opponents;
  std::vector<std::string> opponents_listed;  // named without a place: "opp #9, marked by back"
  std::optional<geometry::Vec2> ball;  // always an estimate
  std::vector<std::string> notes;      // what could not be drawn, and why
  std::vector<Clipped> clipped;        // what lies off the surface, left out of the lists above
};

// One scene per step, in `setplay.steps` order.
std::vector<Scene> build_scenes(const ir::Setplay& setplay, const geometry::LeagueProfile& league);

}  // namespace setplay::field
