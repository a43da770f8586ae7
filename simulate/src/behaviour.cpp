#include "setplay/simulate/behaviour.hpp"

#include "setplay/ir/visit.hpp"

namespace setplay::simulate {

namespace {

bool owns(const World& world, int jersey) {
  const auto o = world.owner();
  return o && o->team == ir::Team::our && o->jersey == jersey;
}

std::optional<Vec2> first_player_at(const World& world, const runtime::Engine& engine, const RobotView& view,
                                    const ir::PlayerList& list) {
  for (const ir::PlayerRef& ref : list.items) {
    if (auto who = engine.player(ref, view)) {
      if (auto at = world.position(*who)) return at;
    }
  }
  return std::nullopt;
}

bool near(const World& world, int jersey, std::optional<Vec2> target) {
  const auto at = world.position(PlayerId{ir::Team::our, jersey});
  return target && at && geometry::distance(*at, *target) <= world.kin().arrive;
}

}  // namespace

bool SimSkills::done(const ir::Action& action) const {
  const int me = engine_.jersey();
  return ir::visit(ir::Overload{
                       [&](const ir::ActPos& a) { return near(world_, me, engine_.centre(a.region, view_)); },
                       [&](const ir::ActBto&) { return !owns(world_, me); },
                       [&](const ir::ActShoot&) { return !owns(world_, me); },
                       [&](const ir::ActClear&) { return !owns(world_, me); },
                       [&](const ir::ActDribble& a) { return near(world_, me, engine_.centre(a.region, view_)); },
                       [&](const ir::ActIntercept&) { return owns(world_, me); },
                       [&](const ir::ActReceiveBall&) { return owns(world_, me); },
                       [&](const ir::ActTackle&) { return owns(world_, me); },
                       [&](const ir::ActAttentionTo&) { return true; },
                       [&](const ir::ActMoveToOffsideLine& a) {
                         const auto* n = std::get_if<ir::Number>(&a.y.value);
                         return near(world_, me, Vec2{world_.offside_x() - 0.5, n != nullptr ? n->value : 0});
                       },
                       [&](const auto&) { return false; },
                   },
                   action.value);
}

void act(World& world, const runtime::Engine& engine, const RobotView& view, const runtime::Orders& orders) {
  const int me = engine.jersey();
  const bool mine = owns(world, me);
  const Vec2 ball = world.ball().at;
  // The first `do` action that moves or kicks; `dont` forbids nothing a
  // preview robot would do on its own.
  for (const runtime::Order& order : orders.list()) {
    if (order.negated) continue;
    bool acted = true;
    ir::visit(ir::Overload{
                  [&](const ir::ActPos& a) {
                    if (auto c = engine.centre(a.region, view)) world.move_towards(me, *c);
                  },
                  [&](const ir::ActBto& a) {
                    const auto type = a.type.value_or(ir::KickType::normal);
                    std::optional<Vec2> target;
                    if (const auto* players = std::get_if<ir::PlayerList>(&a.target)) {
                      target = first_player_at(world, engine, view, *players);
                    } else {
                      target = engine.centre(std::get<ir::Region>(a.target), view);
                    }
                    if (mine && target) world.kick(me, *target, type);
                    else acted = false;
                  },
                  [&](const ir::ActShoot&) {
                    if (mine) world.kick(me, world.shot_target().value_or(world.their_goal()) + Vec2{1, 0}, ir::KickType::fast);
                    else acted = false;
                  },
                  [&](const ir::ActClear&) {
                    if (mine) world.kick(me, world.their_goal(), ir::KickType::fast);
                    else acted = false;
                  },
                  [&](const ir::ActDribble& a) {
                    const auto c = engine.centre(a.region, view);
                    if (mine && c) world.dribble(me, *c);
                    else world.move_towards(me, ball);
                  },
                  [&](const ir::ActIntercept&) {
                    world.move_towards(me, world.ball().in_flight ? world.ball().target : ball);
                  },
                  [&](const ir::ActReceiveBall&) {
                    if (!world.ball().in_flight && !world.owner()) world.move_towards(me, ball);
                  },
                  [&](const ir::ActTackle& a) {
                    if (auto at = first_player_at(world, engine, view, a.players)) world.move_towards(me, *at);
                  },
                  [&](const ir::ActMark& a) {
                    if (auto at = first_player_at(world, engine, view, a.players)) {
                      world.move_towards(me, *at + Vec2{-1.5, 0});
                    }
                  },
                  [&](const ir::ActMoveToOffsideLine& a) {
                    const auto* n = std::get_if<ir::Number>(&a.y.value);
                    world.move_towards(me, Vec2{world.offside_x() - 0.5, n != nullptr ? n->value : 0});
                  },
                  // Mark the pass line: stand on the line from the ball to the
                  // marked player (or region), a third of the way from it.
                  [&](const ir::ActMarkLine& a) {
                    std::optional<Vec2> to;
                    if (const auto* players = std::get_if<ir::PlayerList>(&a.target)) {
                      to = first_player_at(world, engine, view, *players);
                    } else {
                      to = engine.centre(std::get<ir::Region>(a.target), view);
                    }
                    if (to) world.move_towards(me, *to + (1.0 / 3) * (ball - *to));
                    else acted = false;
                  },
                  // Hold the offside line: the x of the region's centre, level with the ball.
                  [&](const ir::ActOline& a) {
                    if (auto c = engine.centre(a.region, view)) world.move_towards(me, Vec2{c->x, ball.y});
                    else acted = false;
                  },
                  // Guard the goal: on the line from our goal's centre to the ball, 2 m out.
                  [&](const ir::ActMarkGoal&) {
                    const Vec2 goal{-world.profile().field_length / 2, 0};
                    const double d = geometry::distance(goal, ball);
                    world.move_towards(me, d < 2 ? goal : goal + (2 / d) * (ball - goal));
                  },
                  [&](const auto&) { acted = false; },
              },
              order.action->value);
    if (acted) return;
  }
  if (orders.hold) world.move_towards(me, *orders.hold);
}

}  // namespace setplay::simulate
