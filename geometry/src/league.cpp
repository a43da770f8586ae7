// The numbers of every league. docs/leagues.md gives each one its source; keep
// the two in step.
#include "setplay/geometry/league.hpp"

#include <array>

namespace setplay::geometry {

namespace {

constexpr std::array<League, kLeagueCount> kLeagues = {League::sim2d, League::sim3d, League::msl, League::ssl,
                                                       League::spl};

const std::array<LeagueProfile, kLeagueCount> kProfiles = {{
    {
        .league = League::sim2d,
        .key = "2d",
        .name = "RoboCup Soccer Simulation 2D",
        .field_length = 105.0,
        .field_width = 68.0,
        .penalty_box_depth = 16.5,
        .penalty_box_width = 40.32,
        .goal_width = 14.02,
        .centre_circle_radius = 9.15,
        .goal_area_depth = 5.5,  // GOAL_AREA_*, PENALTY_SPOT_DIST, PENALTY_CIRCLE_R, CORNER_ARC_R
        .goal_area_width = 18.32,
        .penalty_spot_distance = 11.0,
        .penalty_arc_radius = 9.15,
        .corner_arc_radius = 1.0,
        .outside_margin = 5.0,  // PITCH_MARGIN
        .message_budget = 10,   // say_msg_size
        .message_spaces_allowed = true,
        .message_notes = "one say message per player per cycle; a player hears one teammate message per cycle "
                         "(hear_max/hear_inc/hear_decay = 1)",
        .time_unit = TimeUnit::cycle,
        .seconds_per_time_unit = 0.1,  // simulator_step = 100 ms
        .time_unit_text = "simulation cycle (100 ms)",
        .source = "rcssserver server parameter defaults (src/serverparam.cpp: PITCH_LENGTH, PITCH_WIDTH, "
                  "PITCH_MARGIN, PENALTY_AREA_*, GOAL_WIDTH, CENTER_CIRCLE_R, SAY_MSG_SIZE, "
                  "SIMULATOR_STEP_INTERVAL_MSEC)",
    },
    {
        .league = League::sim3d,
        .key = "3d",
        .name = "RoboCup Soccer Simulation 3D",
        .field_length = 30.0,
        .field_width = 20.0,
        .penalty_box_depth = 1.8,
        .penalty_box_width = 3.9,
        .goal_width = 2.1,
        .centre_circle_radius = 2.0,  // FreeKickDistance
        .goal_area_depth = 0.0,  // the 3D field has none of these
        .goal_area_width = 0.0,
        .penalty_spot_distance = 0.0,
        .penalty_arc_radius = 0.0,
        .corner_arc_radius = 0.0,
        .outside_margin = 1.0,        // our choice: not a server parameter
        .message_budget = 20,
        .message_spaces_allowed = false,
        .message_notes = "say: at most 20 characters from ASCII 0x20-0x7E except space, '(' and ')'",
        .time_unit = TimeUnit::cycle,
        .seconds_per_time_unit = 0.02,
        .time_unit_text = "simulation cycle (20 ms)",
        .source = "rcssserver3d naosoccersim.rb soccer variables (FieldLength, FieldWidth, PenaltyLength, "
                  "PenaltyWidth, GoalWidth, FreeKickDistance); SimSpark say effector restrictions",
    },
    {
        .league = League::msl,
        .key = "msl",
        .name = "RoboCup Middle Size League",
        .field_length = 22.0,
        .field_width = 14.0,
        .penalty_box_depth = 2.25,
        .penalty_box_width = 6.5,
        .goal_width = 2.0,
        .centre_circle_radius = 2.0,
        .goal_area_depth = 0.75,  // not confirmed: see docs/leagues.md
        .goal_area_width = 3.5,
        .penalty_spot_distance = 3.0,
        .penalty_arc_radius = 0.0,
        .corner_arc_radius = 0.75,
        .outside_margin = 1.5,
        .message_budget = std::nullopt,
        .message_spaces_allowed = true,
        .message_notes = "no per-message limit in the rules: robots share state over the team's wireless "
                         "network (CAMBADA: its real-time database)",
        .time_unit = TimeUnit::second,
        .seconds_per_time_unit = 1.0,
        .time_unit_text = "second of the team's clock (our choice)",
        .source = "MSL rules field figure (not confirmed from a readable copy: see docs/leagues.md); "
                  "outside margin: MSL field requirements 2016 (green zone of at least 1.5 m)",
    },
    {
        .league = League::ssl,
        .key = "ssl",
        .name = "RoboCup Small Size League (division A)",
        .field_length = 12.0,
        .field_width = 9.0,
        .penalty_box_depth = 1.8,  // the defense area
        .penalty_box_width = 3.6,
        .goal_width = 1.8,
        .centre_circle_radius = 0.5,
        .goal_area_depth = 0.0,  // the penalty mark only: not confirmed, see docs/leagues.md
        .goal_area_width = 0.0,
        .penalty_spot_distance = 8.0,
        .penalty_arc_radius = 0.0,
        .corner_arc_radius = 0.0,
        .outside_margin = 0.3,  // the field margins inside the boundary wall
        .message_budget = std::nullopt,
        .message_spaces_allowed = true,
        .message_notes = "one central computer per team commands every robot: no robot-to-robot message limit",
        .time_unit = TimeUnit::second,
        .seconds_per_time_unit = 1.0,
        .time_unit_text = "second of the team's clock (our choice)",
        .source = "SSL rules, playing environment (division A; defense area as the penalty box)",
    },
    {
        .league = League::spl,
        .key = "spl",
        .name = "RoboCup Standard Platform League",
        .field_length = 9.0,
        .field_width = 6.0,
        .penalty_box_depth = 1.65,
        .penalty_box_width = 4.0,
        .goal_width = 1.5,
        .centre_circle_radius = 0.75,
        .goal_area_depth = 0.6,  // goal area, penalty mark; no arcs
        .goal_area_width = 2.2,
        .penalty_spot_distance = 1.3,
        .penalty_arc_radius = 0.0,
        .corner_arc_radius = 0.0,
        .outside_margin = 0.7,  // the border strip
        .message_budget = 128,  // bytes
        .message_spaces_allowed = true,
        .message_notes = "team messages of at most 128 bytes; 1200 messages per team per game "
                         "(60 more per extra minute)",
        .time_unit = TimeUnit::second,
        .seconds_per_time_unit = 1.0,
        .time_unit_text = "second of the team's clock (our choice)",
        .source = "SPL rules 2023 field dimensions; SPL GameController 3 (TEAM_MESSAGE_MAX_SIZE, "
                  "messagesPerTeam)",
    },
}};

}  // namespace

std::optional<League> parse_league(std::string_view text) {
  for (const LeagueProfile& p : kProfiles) {
    if (p.key == text) return p.league;
  }
  return std::nullopt;
}

std::string_view key(League league) { return profile(league).key; }

std::span<const League> all_leagues() { return kLeagues; }

const LeagueProfile& profile(League league) { return kProfiles.at(static_cast<std::size_t>(league)); }

Rect field_rect(const LeagueProfile& p) {
  const double hl = p.field_length / 2;
  const double hw = p.field_width / 2;
  return Rect{{-hl, -hw}, {hl, hw}};
}

Rect surface_rect(const LeagueProfile& p) { return expanded(field_rect(p), p.outside_margin); }

bool inside_field(const LeagueProfile& p, Vec2 point) { return contains(field_rect(p), point); }

bool outside_field(const LeagueProfile& p, Vec2 point) { return !contains(surface_rect(p), point); }

Vec2 our_goal(const LeagueProfile& p) { return {-p.field_length / 2, 0}; }

Vec2 their_goal(const LeagueProfile& p) { return {p.field_length / 2, 0}; }

}  // namespace setplay::geometry
