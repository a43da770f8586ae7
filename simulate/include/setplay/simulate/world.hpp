// The kinematic world of `simulate` (a preview, not physics): point robots at
// a league-specific top speed, a ball kicked at a speed along a straight
// line, ownership within a control distance, canPass/canShoot from the
// opponents' distance to the ball's path. Deterministic.
#pragma once

#include <cmath>
#include <optional>
#include <vector>

#include "setplay/geometry/league.hpp"
#include "setplay/ir/ir.hpp"
#include "setplay/runtime/world.hpp"

namespace setplay::simulate {

using geometry::Vec2;
using runtime::PlayerId;

// Kinematics per league, in metres and seconds (docs/runtime.md §12).
struct Kinematics {
  double tick;             // time units per simulated tick (1 cycle, or 0.1 s)
  double seconds_per_tick;
  double player_speed;     // m/s
  double ball_slow, ball_normal, ball_fast;  // m/s
  double control;          // m: the ball owner is the nearest player within this
  double pass_margin;      // m: an opponent this near the ball's path blocks a pass or shot
  double max_pass;         // m
  double shoot_range;      // m, to the centre of their goal
  double offside_near;     // m: "near the offside line"
  double arrive;           // m: a robot is "at" a point within this
};
const Kinematics& kinematics(geometry::League league);

enum class OpponentRule : unsigned char { stay, chase };

struct Robot {
  PlayerId id;
  Vec2 at;
  OpponentRule rule = OpponentRule::stay;  // opponents only
};

struct Ball {
  Vec2 at;
  bool in_flight = false;
  Vec2 target;
  double speed = 0;  // m per tick
  std::optional<PlayerId> kicker;
};

class World {
 public:
  World(geometry::League league, ir::PlayMode mode, Vec2 ball, std::vector<Robot> our, std::vector<Robot> opp, int goalie);

  const geometry::LeagueProfile& profile() const { return *profile_; }
  const Kinematics& kin() const { return *kin_; }
  // Ticks of 0.1 s count as tick / 10, so times print exactly (4.6, not 4.6000000000000005).
  double time() const { return kin_->tick >= 1 ? tick_ * kin_->tick : tick_ / std::round(1 / kin_->tick); }
  int tick() const { return tick_; }
  ir::PlayMode play_mode() const { return mode_; }
  const Ball& ball() const { return ball_; }
  std::optional<PlayerId> owner() const { return owner_; }
  int goalie() const { return goalie_; }
  int our_goals() const { return our_goals_; }
  int opp_goals() const { return opp_goals_; }
  // The clock and score at the start (a scenario late in the game).
  void set_start(int tick, int our_goals, int opp_goals) {
    tick_ = tick;
    our_goals_ = our_goals;
    opp_goals_ = opp_goals;
  }
  const std::vector<Robot>& our() const { return our_; }
  const std::vector<Robot>& opp() const { return opp_; }
  std::optional<Vec2> position(PlayerId who) const;

  bool can_pass_point(PlayerId from, Vec2 to) const;
  bool can_pass_player(PlayerId from, PlayerId to) const;
  bool can_shoot(PlayerId who) const;
  // Where a shot from the ball goes: the goal's centre, else inside a post, whichever
  // path is clear; nullopt out of range or with every path blocked.
  std::optional<Vec2> shot_target() const;
  bool near_offside_line(PlayerId who) const;
  double offside_x() const;
  Vec2 their_goal() const;

  // Intentions for this tick, applied by step().
  void move_towards(int jersey, Vec2 target, double speed_factor = 1.0);
  void kick(int jersey, Vec2 target, ir::KickType type);
  void dribble(int jersey, Vec2 target);
  void step();  // ball flight, ownership, play mode, opponents; time advances

 private:
  Robot* ours(int jersey);
  bool path_clear(Vec2 from, Vec2 to) const;
  void update_owner();

  const geometry::LeagueProfile* profile_;
  const Kinematics* kin_;
  ir::PlayMode mode_;
  Ball ball_;
  std::optional<PlayerId> owner_;
  std::vector<Robot> our_, opp_;
  int goalie_ = 1;
  int our_goals_ = 0;
  int opp_goals_ = 0;
  int tick_ = 0;
};

// One robot's view of the world: perfect information, as the engine's WorldModel.
class RobotView : public runtime::WorldModel {
 public:
  RobotView(const World& world, int me) : world_(world), me_(me) {}
  double time() const override { return world_.time(); }
  ir::PlayMode play_mode() const override { return world_.play_mode(); }
  Vec2 ball() const override { return world_.ball().at; }
  std::optional<PlayerId> ball_owner() const override { return world_.owner(); }
  int me() const override { return me_; }
  int goalie() const override { return world_.goalie(); }
  std::optional<Vec2> position(PlayerId who) const override { return world_.position(who); }
  int our_goals() const override { return world_.our_goals(); }
  int opp_goals() const override { return world_.opp_goals(); }
  bool can_pass_player(PlayerId from, PlayerId to) const override { return world_.can_pass_player(from, to); }
  bool can_pass_point(PlayerId from, Vec2 to) const override { return world_.can_pass_point(from, to); }
  bool can_shoot(PlayerId who) const override { return world_.can_shoot(who); }
  bool near_offside_line(PlayerId who) const override { return world_.near_offside_line(who); }
  std::optional<runtime::ParamValue> parameter(std::size_t index, ir::ParamType type) const override;
  void set_parameters(const std::vector<std::optional<runtime::ParamValue>>* values) { parameters_ = values; }

 private:
  const World& world_;
  int me_;
  const std::vector<std::optional<runtime::ParamValue>>* parameters_ = nullptr;
};

}  // namespace setplay::simulate
