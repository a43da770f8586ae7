// Benchmarks of the execution engine (docs/performance.md, "Runtime"):
//  - Engine::update per robot per cycle for an 11-role setplay: median and
//    worst of single calls, once the play runs;
//  - heap allocations per cycle in update/receive (a counting operator new);
//  - simulate episodes of Fig. 10 per second (run_episode, as `--runs`).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <new>
#include <sstream>
#include <string>
#include <vector>

#include "setplay/frontend/read.hpp"
#include "setplay/simulate/behaviour.hpp"
#include "setplay/simulate/episode.hpp"

// Counts allocations while armed (the unit tests' allocator, every form replaced).
#include "../tests/runtime/counting_allocator.hpp"
using setplay::test::g_allocations;
using setplay::test::g_counting;

using namespace setplay;

namespace {

// Eleven roles; the lead evaluates abortCond, three pass estimates and a
// ten-player ppos (which needs 11 of 10, so never holds: the play stays in
// step 0) every cycle.
std::string eleven_roles() {
  std::string players, at;
  for (int r = 0; r < 11; ++r) {
    players += " (playerRole :roleName r" + std::to_string(r) + ")";
    at += " (at r" + std::to_string(r) + " (pt :x " + std::to_string(-40 + 8 * r) + " :y " + std::to_string(r % 2 ? 10 : -10) + "))";
  }
  return "(setplay :name eleven :id 9 :players (list" + players + ")\n"
         " :abortCond (bowner :players (player :team opp :number 0))\n"
         " :steps (seq (step :id 0 :abortTime 2000000 :participants (list" + at + ")\n"
         "  :condition (and (playm play_on) (bowner :players (player :team our :number 0))) :leadPlayer r0\n"
         "  :transitions (list (nextStep :id 1 :condition (and (canPassPl :from r0 :to (list r1 r2 r3))\n"
         "      (ppos :players (list r1 r2 r3 r4 r5 r6 r7 r8 r9 r10) :min 11 :region (regNamed :name field)))\n"
         "     :directives (do :players r0 :actions (bto :players r1)))))\n"
         "  (step :id 1 :abortTime 50 :participants (list r0 r1) :leadPlayer r1 :transitions (list (finish)))))\n";
}

ir::Setplay load(const std::string& text) {
  SourceManager sources;
  DiagnosticEngine diagnostics;
  ir::Playbook book = read_buffer(text, "bench.setplay", sources, diagnostics);
  if (book.setplays.empty()) std::abort();
  return std::move(book.setplays.front());
}

struct Team {
  ir::Setplay setplay;
  simulate::World world;
  std::vector<std::unique_ptr<runtime::Engine>> engines;
  std::vector<simulate::RobotView> views;

  explicit Team(ir::Setplay sp)
      : setplay(std::move(sp)), world(geometry::League::sim2d, ir::PlayMode::play_on, {-40, -10}, robots(), {}, 12) {
    for (int j = 1; j <= 11; ++j) {
      engines.push_back(std::make_unique<runtime::Engine>(setplay, world.profile(), runtime::EngineConfig{j}));
      views.emplace_back(world, j);
    }
    // Start: the lead recruits and announces, the others hear it.
    for (std::size_t i = 0; i < engines.size(); ++i) engines[i]->update(views[i]);
    std::string start;
    for (const auto& e : engines) {
      if (!e->outgoing().empty()) start = std::string(e->outgoing());
    }
    for (std::size_t i = 0; i < engines.size(); ++i) engines[i]->receive(start, views[i]);
  }
  static std::vector<simulate::Robot> robots() {
    std::vector<simulate::Robot> out;
    for (int j = 1; j <= 11; ++j) out.push_back({{ir::Team::our, j}, {-40.0 + 8 * (j - 1), (j - 1) % 2 ? 10.0 : -10.0}});
    return out;
  }
  runtime::Engine& lead() {
    for (auto& e : engines) {
      if (e->leads()) return *e;
    }
    std::abort();
  }
};

// Median and worst of single update() calls of the lead (the busiest robot).
void BM_EngineUpdate11Roles(benchmark::State& state) {
  Team team(load(eleven_roles()));
  runtime::Engine& lead = team.lead();
  simulate::RobotView& view = team.views[static_cast<std::size_t>(lead.jersey() - 1)];
  std::vector<double> ns;
  ns.reserve(1 << 20);
  long allocations = 0, calls = 0;
  for (auto _ : state) {
    g_allocations = 0;
    g_counting = true;
    const auto t0 = std::chrono::steady_clock::now();
    lead.update(view);
    const auto t1 = std::chrono::steady_clock::now();
    g_counting = false;
    allocations += g_allocations;
    ++calls;
    if (ns.size() < ns.capacity()) ns.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count());
  }
  if (!lead.running()) state.SkipWithError("the play ended");
  std::sort(ns.begin(), ns.end());
  state.counters["median_ns"] = ns.empty() ? 0 : ns[ns.size() / 2];
  state.counters["worst_ns"] = ns.empty() ? 0 : ns.back();
  state.counters["allocs_per_cycle"] = calls == 0 ? 0 : static_cast<double>(allocations) / static_cast<double>(calls);
}
BENCHMARK(BM_EngineUpdate11Roles);

// A follower's update (no condition to evaluate) and receive of a duplicate.
void BM_EngineFollowerCycle11Roles(benchmark::State& state) {
  Team team(load(eleven_roles()));
  runtime::Engine* follower = nullptr;
  for (auto& e : team.engines) {
    if (e->running() && !e->leads()) follower = e.get();
  }
  simulate::RobotView& view = team.views[static_cast<std::size_t>(follower->jersey() - 1)];
  long allocations = 0, calls = 0;
  for (auto _ : state) {
    g_allocations = 0;
    g_counting = true;
    follower->receive("S9 1 2 3 4 5 6 7 8 9 10 11", view);
    follower->update(view);
    g_counting = false;
    allocations += g_allocations;
    ++calls;
  }
  state.counters["allocs_per_cycle"] = calls == 0 ? 0 : static_cast<double>(allocations) / static_cast<double>(calls);
}
BENCHMARK(BM_EngineFollowerCycle11Roles);

// `simulate --runs` of Fig. 10: episodes per second, one core.
void BM_SimulateFig10(benchmark::State& state) {
  std::ifstream in(std::string(SETPLAY_SOURCE_DIR) + "/examples/fig10-simpleCorner.setplay");
  std::stringstream text;
  text << in.rdbuf();
  const ir::Setplay sp = load(text.str());
  std::ifstream sin(std::string(SETPLAY_SOURCE_DIR) + "/examples/scenarios/fig10-simpleCorner.toml");
  std::stringstream stext;
  stext << sin.rdbuf();
  std::string error;
  const auto scenario = simulate::read_scenario(stext.str(), "fig10.toml", error);
  if (!scenario) std::abort();
  std::uint64_t seed = 1;
  for (auto _ : state) {
    simulate::ChannelOptions channel;
    channel.seed = seed++;
    channel.loss = static_cast<double>(state.range(0)) / 100;
    benchmark::DoNotOptimize(simulate::run_episode(sp, *scenario, channel, {}));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SimulateFig10)->Arg(0)->Arg(10);

}  // namespace

BENCHMARK_MAIN();
