// One robot of a team, #10, with the installed engine: in Fig. 10's corner
// (ck_our, the ball at the flag, the receiver and the shooter near their
// step-0 spots) its first update starts the play and says the paper's
// start message.
#include <iostream>

#include "setplay/frontend/read.hpp"
#include "setplay/runtime/engine.hpp"

namespace rt = setplay::runtime;

struct Corner : rt::WorldModel {
  double time() const override { return 0; }
  setplay::ir::PlayMode play_mode() const override { return setplay::ir::PlayMode::ck_our; }
  setplay::geometry::Vec2 ball() const override { return {52.5, 34}; }
  std::optional<rt::PlayerId> ball_owner() const override { return std::nullopt; }
  int me() const override { return 10; }
  std::optional<setplay::geometry::Vec2> position(rt::PlayerId p) const override {
    if (p.team != setplay::ir::Team::our) return std::nullopt;
    switch (p.jersey) {
      case 7: return setplay::geometry::Vec2{38, 24};
      case 10: return setplay::geometry::Vec2{52, 33.5};
      case 11: return setplay::geometry::Vec2{35, 4};
      default: return std::nullopt;
    }
  }
  bool can_pass_player(rt::PlayerId, rt::PlayerId) const override { return false; }
  bool can_pass_point(rt::PlayerId, setplay::geometry::Vec2) const override { return false; }
  bool can_shoot(rt::PlayerId) const override { return false; }
  bool near_offside_line(rt::PlayerId) const override { return false; }
};

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  setplay::SourceManager sources;
  setplay::DiagnosticEngine diagnostics;
  auto playbook = setplay::read_file(argv[1], sources, diagnostics);
  if (!playbook || diagnostics.has_errors() || playbook->setplays.empty()) return 1;
  rt::EngineConfig config;
  config.jersey = 10;
  rt::Engine engine(playbook->setplays.front(), setplay::geometry::profile(setplay::geometry::League::sim2d), config);
  engine.update(Corner{});
  std::cout << rt::name(engine.phase()) << ": " << engine.outgoing() << '\n';
  return 0;
}
