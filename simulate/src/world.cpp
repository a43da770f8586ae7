#include "setplay/simulate/world.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace setplay::simulate {

namespace {

// m/s and metres per league; `tick` in the league's time unit. The speeds are
// round figures of each league's rules or simulator (docs/runtime.md §12).
const Kinematics kSim2d{1, 0.1, 10.0, 15, 22, 27, 1.0, 2.0, 35, 25, 2.0, 0.5};
const Kinematics kSim3d{1, 0.02, 0.8, 3, 5, 7, 0.3, 1.0, 10, 8, 1.0, 0.1};
const Kinematics kMsl{0.1, 0.1, 3.0, 4, 6, 8, 0.5, 1.0, 14, 13, 1.0, 0.2};
const Kinematics kSsl{0.1, 0.1, 3.0, 3, 5, 6, 0.15, 0.5, 8, 6, 0.5, 0.1};
const Kinematics kSpl{0.1, 0.1, 0.3, 1.5, 2.5, 3.5, 0.25, 0.6, 5, 4, 0.5, 0.1};

bool our_set_piece(ir::PlayMode m) {
  using M = ir::PlayMode;
  switch (m) {
    case M::ko_our: case M::ko_our_after: case M::ki_our: case M::ki_our_after: case M::fk_our:
    case M::fk_our_after: case M::ifk_our: case M::ifk_our_after: case M::ck_our: case M::ck_our_after:
    case M::gk_our: case M::gk_our_after: case M::bko:
      return true;
    default: return false;
  }
}

double segment_distance(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double len2 = geometry::dot(ab, ab);
  const double t = len2 <= 0 ? 0 : std::clamp(geometry::dot(p - a, ab) / len2, 0.0, 1.0);
  return geometry::distance(p, a + t * ab);
}

Vec2 step_towards(Vec2 from, Vec2 to, double max_step) {
  const double d = geometry::distance(from, to);
  if (d <= max_step || d <= 0) return to;
  return from + (max_step / d) * (to - from);
}

}  // namespace

const Kinematics& kinematics(geometry::League league) {
  switch (league) {
    case geometry::League::sim2d: return kSim2d;
    case geometry::League::sim3d: return kSim3d;
    case geometry::League::msl: return kMsl;
    case geometry::League::ssl: return kSsl;
    case geometry::League::spl: return kSpl;
  }
  return kSim2d;
}

World::World(geometry::League league, ir::PlayMode mode, Vec2 ball, std::vector<Robot> our, std::vector<Robot> opp,
             int goalie)
    : profile_(&geometry::profile(league)), kin_(&kinematics(league)), mode_(mode), our_(std::move(our)),
      opp_(std::move(opp)), goalie_(goalie) {
  ball_.at = ball;
  update_owner();
}

std::optional<Vec2> World::position(PlayerId who) const {
  const auto& team = who.team == ir::Team::opp ? opp_ : our_;
  for (const Robot& r : team) {
    if (r.id.jersey == who.jersey) return r.at;
  }
  return std::nullopt;
}

Robot* World::ours(int jersey) {
  for (Robot& r : our_) {
    if (r.id.jersey == jersey) return &r;
  }
  return nullptr;
}

Vec2 World::their_goal() const { return {profile_->field_length / 2, 0}; }

bool World::path_clear(Vec2 from, Vec2 to) const {
  for (const Robot& o : opp_) {
    if (segment_distance(o.at, from, to) < kin_->pass_margin) return false;
  }
  return true;
}

bool World::can_pass_point(PlayerId from, Vec2 to) const {
  if (!owner_ || !(*owner_ == from) || from.team != ir::Team::our) return false;
  return geometry::distance(ball_.at, to) <= kin_->max_pass && path_clear(ball_.at, to);
}

bool World::can_pass_player(PlayerId from, PlayerId to) const {
  const auto at = position(to);
  return at && to.team == from.team && can_pass_point(from, *at);
}

std::optional<Vec2> World::shot_target() const {
  if (geometry::distance(ball_.at, their_goal()) > kin_->shoot_range) return std::nullopt;
  // The centre of the goal, else inside either post: a goalkeeper on the
  // centre line does not block a shot at the open corner.
  const double inside = 0.35 * profile_->goal_width;
  for (const Vec2 target : {their_goal(), their_goal() + Vec2{0, -inside}, their_goal() + Vec2{0, inside}}) {
    if (path_clear(ball_.at, target)) return target;
  }
  return std::nullopt;
}

bool World::can_shoot(PlayerId who) const {
  if (!owner_ || !(*owner_ == who) || who.team != ir::Team::our) return false;
  return shot_target().has_value();
}

double World::offside_x() const {
  // The second-last opponent (their goal line when there are fewer than two).
  double last = -std::numeric_limits<double>::infinity(), second = last;
  for (const Robot& o : opp_) {
    if (o.at.x > last) {
      second = last;
      last = o.at.x;
    } else if (o.at.x > second) {
      second = o.at.x;
    }
  }
  const double second_last = opp_.size() >= 2 ? second : profile_->field_length / 2;
  return std::max({second_last, ball_.at.x, 0.0});
}

bool World::near_offside_line(PlayerId who) const {
  const auto at = position(who);
  return at && std::abs(at->x - offside_x()) <= kin_->offside_near;
}

void World::move_towards(int jersey, Vec2 target, double speed_factor) {
  Robot* r = ours(jersey);
  if (r == nullptr) return;
  r->at = step_towards(r->at, target, kin_->player_speed * kin_->seconds_per_tick * speed_factor);
  if (owner_ && owner_->team == ir::Team::our && owner_->jersey == jersey) ball_.at = r->at;
}

void World::dribble(int jersey, Vec2 target) { move_towards(jersey, target, 0.7); }

void World::kick(int jersey, Vec2 target, ir::KickType type) {
  if (!owner_ || owner_->team != ir::Team::our || owner_->jersey != jersey) return;
  const double speed = type == ir::KickType::fast ? kin_->ball_fast : type == ir::KickType::slow ? kin_->ball_slow : kin_->ball_normal;
  ball_.in_flight = true;
  ball_.target = target;
  ball_.speed = speed * kin_->seconds_per_tick;
  ball_.kicker = *owner_;
  owner_.reset();
  if (our_set_piece(mode_)) mode_ = ir::PlayMode::play_on;
}

void World::update_owner() {
  if (mode_ == ir::PlayMode::ag_our || mode_ == ir::PlayMode::ag_opp) return;  // the ball is dead
  double best = std::numeric_limits<double>::infinity();
  std::optional<PlayerId> who;
  const auto consider = [&](const Robot& r) {
    if (ball_.in_flight && ball_.kicker && *ball_.kicker == r.id) return;
    const double d = geometry::distance(r.at, ball_.at);
    if (d <= kin_->control && d < best) {
      best = d;
      who = r.id;
    }
  };
  for (const Robot& r : our_) consider(r);
  for (const Robot& r : opp_) consider(r);
  if (who) {
    owner_ = who;
    ball_.in_flight = false;
    ball_.kicker.reset();
    ball_.at = *position(*who);
  } else if (!ball_.in_flight) {
    owner_.reset();
  }
}

void World::step() {
  for (Robot& o : opp_) {
    if (o.rule == OpponentRule::chase) o.at = step_towards(o.at, ball_.at, kin_->player_speed * kin_->seconds_per_tick * 0.8);
  }
  const bool dead = mode_ == ir::PlayMode::ag_our || mode_ == ir::PlayMode::ag_opp;
  if (ball_.in_flight && !dead) {
    ball_.at = step_towards(ball_.at, ball_.target, ball_.speed);
    if (ball_.at == ball_.target) ball_.in_flight = false;
  }
  if (owner_) {
    if (auto at = position(*owner_)) ball_.at = *at;
  }
  if (!dead) {
    const double half_length = profile_->field_length / 2, half_width = profile_->field_width / 2;
    if (ball_.at.x >= half_length && std::abs(ball_.at.y) <= profile_->goal_width / 2) {
      ++our_goals_;
      mode_ = ir::PlayMode::ag_our;
      ball_.in_flight = false;
      owner_.reset();
    } else if (std::abs(ball_.at.y) > half_width || std::abs(ball_.at.x) > half_length) {
      mode_ = std::abs(ball_.at.y) > half_width ? ir::PlayMode::ki_opp
                                                : ball_.at.x > 0 ? ir::PlayMode::gk_opp : ir::PlayMode::ck_opp;
      ball_.in_flight = false;
      owner_.reset();
    } else {
      update_owner();
    }
  }
  ++tick_;
}

std::optional<runtime::ParamValue> RobotView::parameter(std::size_t index, ir::ParamType type) const {
  (void)type;
  if (parameters_ == nullptr || index >= parameters_->size()) return std::nullopt;
  return (*parameters_)[index];
}

}  // namespace setplay::simulate
