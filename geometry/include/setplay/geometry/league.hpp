// League profiles: the field, its markings, how far beyond the lines a point
// still makes sense, the message budget of docs/language.md §10 and the time unit
// of waitTime/abortTime. Every number and where it comes from is listed in
// docs/leagues.md; `LeagueProfile::source` names the source in one line.
//
// Coordinates (docs/language.md §7): metres, origin at the centre spot, +x towards
// their goal, y < 0 is our left (the left seen from our goal looking at
// theirs). Our goal line is x = -length/2, their goal line x = +length/2.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string_view>

#include "setplay/geometry/shape.hpp"

namespace setplay::geometry {

enum class League : unsigned char { sim2d, sim3d, msl, ssl, spl };

inline constexpr std::size_t kLeagueCount = 5;

// "2d", "3d", "msl", "ssl", "spl" (exactly these spellings).
std::optional<League> parse_league(std::string_view text);
// The spelling parse_league accepts: "2d", "3d", ...
std::string_view key(League league);
// All leagues, in enum order.
std::span<const League> all_leagues();

enum class TimeUnit : unsigned char {
  cycle,   // a simulation cycle of the league's simulator
  second,  // the team's clock, counted in seconds (our choice for real robots)
};

struct LeagueProfile {
  League league;
  std::string_view key;   // "2d"
  std::string_view name;  // "RoboCup Soccer Simulation 2D"

  // The field, measured on the lines (goal line to goal line, touch line to
  // touch line), in metres.
  double field_length;
  double field_width;
  double penalty_box_depth;  // from the goal line into the field
  double penalty_box_width;  // across the field, centred on the goal
  double goal_width;         // between the posts
  double centre_circle_radius;
  // The other markings, for the field drawings; 0 where the league's field
  // has no such marking.
  double goal_area_depth;        // from the goal line into the field
  double goal_area_width;        // across the field, centred on the goal
  double penalty_spot_distance;  // from the goal line, on the long axis
  double penalty_arc_radius;     // around the penalty spot, the part outside the penalty box
  double corner_arc_radius;

  // How far beyond the lines a point still lies on the playing surface (the
  // run-off area robots or simulated players can reach). A point farther out
  // than this is "outside the field" for the linter.
  double outside_margin;

  // Start-message budget: at most this many characters (simulators) or bytes
  // (SPL) in one message; nullopt when the league sets no per-message limit.
  std::optional<std::size_t> message_budget;
  // Whether a message may contain a space (the full start form `S0 10 7 11`
  // separates its arguments with spaces; the 3D simulator forbids them).
  bool message_spaces_allowed;
  // Free text: per-game limits and other message rules.
  std::string_view message_notes;

  TimeUnit time_unit;
  double seconds_per_time_unit;    // 0.1 for 2D cycles, 0.02 for 3D cycles, 1 for seconds
  std::string_view time_unit_text; // "simulation cycle (100 ms)"

  // Where the numbers come from (docs/leagues.md has the detail).
  std::string_view source;
};

const LeagueProfile& profile(League league);

// The field inside the lines.
Rect field_rect(const LeagueProfile& p);
// The field plus the outside margin on every side.
Rect surface_rect(const LeagueProfile& p);
// On or inside the lines.
bool inside_field(const LeagueProfile& p, Vec2 point);
// Farther out than the outside margin: no player can be there.
bool outside_field(const LeagueProfile& p, Vec2 point);

// The centres of the goals.
Vec2 our_goal(const LeagueProfile& p);
Vec2 their_goal(const LeagueProfile& p);

}  // namespace setplay::geometry
