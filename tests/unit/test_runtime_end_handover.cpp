// A robot that leaves the play stops repeating its hand-over (docs/runtime.md
// §6.3): found by `simulate --replay` against the Promela model, where
// leaving closes the window. Before, an old lead whose abortCond held right
// after a hand-over went on saying the step change of a play it had left.
#include <catch2/catch.hpp>

#include "setplay/frontend/read.hpp"
#include "setplay/runtime/engine.hpp"

using namespace setplay;

namespace {

constexpr const char* kHandover = R"((setplay :name handoverThenAbort :id 5
  :players (list (playerRole :roleName a) (playerRole :roleName b))
  :abortCond (playm fk_opp)
  :steps (seq
    (step :id 0 :abortTime 50 :participants (list (at a (pt :x 0 :y 0)) (at b (pt :x 0 :y 0)))
      :leadPlayer a :transitions (nextStep :id 1))
    (step :id 1 :abortTime 50 :participants (list (at a (pt :x 0 :y 0)) (at b (pt :x 0 :y 0)))
      :leadPlayer b :transitions (finish))))
)";

class World final : public runtime::WorldModel {
 public:
  double now = 0;
  ir::PlayMode mode = ir::PlayMode::play_on;
  double time() const override { return now; }
  ir::PlayMode play_mode() const override { return mode; }
  geometry::Vec2 ball() const override { return {0, 0}; }
  std::optional<runtime::PlayerId> ball_owner() const override { return std::nullopt; }
  int me() const override { return 2; }
  std::optional<geometry::Vec2> position(runtime::PlayerId p) const override {
    if (p.team == ir::Team::our && (p.jersey == 2 || p.jersey == 3)) return geometry::Vec2{0, 0};
    return std::nullopt;
  }
  bool can_pass_player(runtime::PlayerId, runtime::PlayerId) const override { return true; }
  bool can_pass_point(runtime::PlayerId, geometry::Vec2) const override { return true; }
  bool can_shoot(runtime::PlayerId) const override { return true; }
  bool near_offside_line(runtime::PlayerId) const override { return false; }
};

}  // namespace

TEST_CASE("an old lead that aborts closes its hand-over window", "[runtime][handover]") {
  SourceManager sources;
  DiagnosticEngine diagnostics;
  const ir::Playbook book = read_buffer(kHandover, "handover.setplay", sources, diagnostics);
  REQUIRE(book.setplays.size() == 1);
  const ir::Setplay& sp = book.setplays.front();
  runtime::EngineConfig config;
  config.jersey = 2;
  config.repeat = 2;
  config.handover = 10;
  runtime::Engine a(sp, geometry::profile(geometry::League::sim2d), config);
  World world;
  std::vector<std::string> said;
  for (int t = 0; t < 20; ++t) {
    world.now = t;
    if (t == 3) world.mode = ir::PlayMode::fk_opp;  // the abortCond holds: a aborts
    a.update(world);
    said.emplace_back(a.outgoing());
  }
  REQUIRE(a.phase() == runtime::Phase::aborted);
  // the start twice, the decision twice (its second copy after the abort:
  // the FIFO), the end twice
  CHECK(said[2] == "0 1");
  CHECK(said[3] == "0 1");
  CHECK(said[4] == "-1 -1");
  CHECK(said[5] == "-1 -1");
  for (int t = 6; t < 20; ++t) {
    INFO("cycle " << t);
    CHECK(said[static_cast<std::size_t>(t)].empty());  // no `0 1` after leaving
  }
}
