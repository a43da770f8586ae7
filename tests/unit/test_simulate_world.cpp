// The preview world's estimates and continuous skills (docs/runtime.md §12).
#include <catch2/catch.hpp>

#include "setplay/simulate/world.hpp"

using namespace setplay;
using simulate::Robot;
using simulate::Vec2;

namespace {

simulate::World world_with(Vec2 ball, std::vector<Vec2> opponents) {
  std::vector<Robot> our = {Robot{{ir::Team::our, 9}, ball, simulate::OpponentRule::stay}};
  std::vector<Robot> opp;
  for (std::size_t i = 0; i < opponents.size(); ++i) {
    opp.push_back(Robot{{ir::Team::opp, static_cast<int>(i + 1)}, opponents[i], simulate::OpponentRule::stay});
  }
  return simulate::World(geometry::League::sim2d, ir::PlayMode::play_on, ball, our, opp, 1);
}

}  // namespace

TEST_CASE("a shot aims at the centre, else at the open corner", "[simulate][world]") {
  const runtime::PlayerId nine{ir::Team::our, 9};
  // Nobody in the way: the centre of their goal.
  auto open = world_with({40, 0}, {});
  REQUIRE(open.can_shoot(nine));
  CHECK(open.shot_target()->y == 0);
  // A keeper on the centre line: inside a post (0.35 of the 14.02 m goal off the centre).
  auto keeper = world_with({40, 0}, {{51.5, 0}});
  REQUIRE(keeper.can_shoot(nine));
  CHECK(std::abs(keeper.shot_target()->y) == Approx(0.35 * geometry::profile(geometry::League::sim2d).goal_width));
  // A wall in front of the ball blocks every target; out of range, no shot either.
  CHECK_FALSE(world_with({40, 0}, {{42, -1.5}, {42, 0}, {42, 1.5}}).can_shoot(nine));
  CHECK_FALSE(world_with({10, 0}, {}).can_shoot(nine));
  // Only the ball's owner can shoot.
  CHECK_FALSE(world_with({40, 0}, {}).can_shoot(runtime::PlayerId{ir::Team::our, 7}));
}
