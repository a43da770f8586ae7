// The engine (docs/runtime.md): the paper's traces, recruitment, timers,
// hostile messages, and no allocation once the play has started.
#include <catch2/catch.hpp>

#include "../runtime/support.hpp"
#include "setplay/runtime/engine.hpp"
#include "setplay/runtime/recruit.hpp"
#include "setplay/simulate/behaviour.hpp"

// The counting allocator of the whole test binary; it counts only while armed.
#include "../runtime/counting_allocator.hpp"
using setplay::test::g_allocations;
using setplay::test::g_counting;

using namespace setplay;

namespace {

// The messages the channel carried, each run of repeats once.
std::vector<std::string> distinct(const std::vector<std::string>& sent) {
  std::vector<std::string> out;
  for (const std::string& s : sent) {
    if (out.empty() || out.back() != s) out.push_back(s);
  }
  return out;
}

bool in_order(const std::vector<std::string>& sent, std::initializer_list<std::string_view> wanted) {
  std::size_t at = 0;
  for (const std::string_view w : wanted) {
    while (at < sent.size() && sent[at] != w) ++at;
    if (at == sent.size()) return false;
    ++at;
  }
  return true;
}

}  // namespace

TEST_CASE("Fig. 10 in 2D: S0 10 7 11, then 1 2, then 3 -1, and it finishes", "[runtime][paper]") {
  const ir::Setplay sp = test::load_setplay("fig10-simpleCorner.setplay");
  const simulate::Scenario sc = test::load_scenario("fig10-simpleCorner");
  const simulate::Episode ep = simulate::run_episode(sp, sc, {}, {});
  CHECK(ep.outcome == simulate::Outcome::finished);
  CHECK(in_order(ep.sent, {"S0 10 7 11", "1 2", "3 -1"}));
  // The whole protocol: 0 1 is cornerP's choice (it carries the pass's
  // directives), 1 -1 and 2 -1 the new leads' step changes, -1 1 the end.
  CHECK(distinct(ep.sent) == std::vector<std::string>{"S0 10 7 11", "0 1", "1 -1", "1 2", "2 -1", "3 -1", "-1 1"});
  for (const simulate::RobotResult& r : ep.robots) {
    CHECK(r.recruited == (r.jersey == 10 || r.jersey == 7 || r.jersey == 11));
    if (r.recruited) CHECK(r.phase == runtime::Phase::finished);
  }
}

TEST_CASE("Fig. 11 in MSL: S1 6 5 3 (the paper's S0: the example has `:id 1`), 0 1, 1 2, 2 3, 3 -1, and it finishes", "[runtime][paper]") {
  const ir::Setplay sp = test::load_setplay("fig11-playOnCambadaLeft.setplay");
  const simulate::Scenario sc = test::load_scenario("fig11-playOnCambadaLeft");
  const simulate::Episode ep = simulate::run_episode(sp, sc, {}, {});
  CHECK(ep.outcome == simulate::Outcome::finished);
  CHECK(distinct(ep.sent) ==
        std::vector<std::string>{"S1 6 5 3", "0 1", "1 -1", "1 2", "2 -1", "2 3", "3 -1", "-1 1"});
  // MSL practice: every message written 3 times.
  CHECK(std::count(ep.sent.begin(), ep.sent.end(), "S1 6 5 3") == 3);
}

TEST_CASE("recruitment minimises the total distance, ties to the smaller jersey", "[runtime][recruit]") {
  std::array<double, runtime::kRecruitScratch> scratch{};
  std::array<std::uint8_t, 11> chosen{};
  // Greedy would give role 0 candidate 0 (cost 1) and role 1 candidate 1 (cost 10): 11.
  // The optimum is 2 + 2 = 4.
  const double cost[] = {1, 2,  //
                         2, 10};
  REQUIRE(runtime::assign_min_total(cost, 2, 2, chosen, scratch));
  CHECK(chosen[0] == 1);
  CHECK(chosen[1] == 0);
  // All equal: the smallest sequence.
  const double flat[] = {3, 3, 3, 3, 3, 3};
  REQUIRE(runtime::assign_min_total(flat, 2, 3, chosen, scratch));
  CHECK(chosen[0] == 0);
  CHECK(chosen[1] == 1);
  // Fewer candidates than roles.
  CHECK_FALSE(runtime::assign_min_total(flat, 3, 2, chosen, scratch));
}

TEST_CASE("recruitment excludes the goalie and keeps fixed players", "[runtime][recruit]") {
  const ir::Setplay sp = test::load_setplay("fig10-simpleCorner.setplay");
  simulate::Scenario sc = test::load_scenario("fig10-simpleCorner");
  // The goalie stands at the corner: still not recruited; 10 is next nearest.
  for (auto& r : sc.team) {
    if (r.id.jersey == 1) r.at = {52.4, 33.9};
  }
  simulate::Episode ep = simulate::run_episode(sp, sc, {}, {});
  REQUIRE_FALSE(ep.sent.empty());
  CHECK(ep.sent.front() == "S0 10 7 11");
  // Fig. 11: the fixed player 6 is always 6, wherever it stands.
  const ir::Setplay sp11 = test::load_setplay("fig11-playOnCambadaLeft.setplay");
  simulate::Scenario sc11 = test::load_scenario("fig11-playOnCambadaLeft");
  for (auto& r : sc11.team) {
    if (r.id.jersey == 6) r.at = {8.5, 4.0};
  }
  ep = simulate::run_episode(sp11, sc11, {}, {});
  REQUIRE_FALSE(ep.sent.empty());
  CHECK(ep.sent.front() == "S1 6 5 3");
}

namespace {

// A fixed world for driving one engine by hand.
struct Fig10Robot {
  ir::Setplay setplay = test::load_setplay("fig10-simpleCorner.setplay");
  simulate::Scenario scenario = test::load_scenario("fig10-simpleCorner");
  simulate::World world{scenario.league, scenario.play_mode, scenario.ball, scenario.team, scenario.opponents, 1};
  simulate::RobotView view{world, 7};
  runtime::Engine engine{setplay, geometry::profile(geometry::League::sim2d), runtime::EngineConfig{7}};
};

}  // namespace

TEST_CASE("a follower leaves abortTime after its last progress", "[runtime][timers]") {
  Fig10Robot r;
  REQUIRE(r.engine.receive("S0 10 7 11", r.view) == runtime::Received::accepted);
  REQUIRE(r.engine.running());
  for (int t = 0; t < 69; ++t) {
    r.world.step();
    r.engine.update(r.view);
  }
  CHECK(r.engine.running());  // cycle 69 < abortTime 70
  r.world.step();
  r.engine.update(r.view);
  CHECK(r.engine.phase() == runtime::Phase::aborted);
  CHECK(r.engine.outgoing().empty());  // not the lead: says nothing
}

TEST_CASE("duplicates and stale messages do not reset the abort timer", "[runtime][timers][hostile]") {
  Fig10Robot r;
  REQUIRE(r.engine.receive("S0 10 7 11", r.view) == runtime::Received::accepted);
  for (int t = 0; t < 70; ++t) {
    r.world.step();
    CHECK(r.engine.receive("S0 10 7 11", r.view) == runtime::Received::duplicate);
    CHECK(r.engine.receive("2 -1", r.view) == runtime::Received::out_of_state);  // not a successor of step 0
    r.engine.update(r.view);
  }
  CHECK(r.engine.phase() == runtime::Phase::aborted);
}

TEST_CASE("crafted messages never move an engine except by the documented rules", "[runtime][hostile]") {
  Fig10Robot r;
  for (const char* bad : {"S1 10 7 11", "S0 10 7", "S0 10 10 11", "S0 10 7 12", "0 1", "-1 -1", "P000zzzzz"}) {
    INFO(bad);
    CHECK(r.engine.receive(bad, r.view) != runtime::Received::accepted);
    CHECK(r.engine.phase() == runtime::Phase::idle);
  }
  CHECK(r.engine.receive("S0 10 8 11", r.view) == runtime::Received::not_participant);
  REQUIRE(r.engine.receive("S0 10 7 11", r.view) == runtime::Received::accepted);
  for (const char* bad : {"5 -1", "0 5", "0 2", "1 0", "7 8", "S0 2 3 4", "S00a7b", "A000x", "0 1 2", "01", "0  1",
                          "-0 1", "+0 1", "0 +1", "0 -3"}) {
    INFO(bad);
    CHECK(r.engine.receive(bad, r.view) != runtime::Received::accepted);
    CHECK(r.engine.running());
    CHECK(*r.engine.step_id() == 0);
    CHECK_FALSE(r.engine.pending_step_id());
  }
  // The documented rules: a choice, then a step change.
  CHECK(r.engine.receive("0 1", r.view) == runtime::Received::accepted);
  CHECK(*r.engine.pending_step_id() == 1);
  CHECK(r.engine.receive("0 1", r.view) == runtime::Received::duplicate);
  CHECK(r.engine.receive("1 -1", r.view) == runtime::Received::accepted);
  CHECK(*r.engine.step_id() == 1);
  CHECK(r.engine.receive("0 1", r.view) == runtime::Received::out_of_state);  // stale: behind
  CHECK(*r.engine.step_id() == 1);
  // The end message ends it: documented (§7.3), and why a team passes only its own players' messages.
  CHECK(r.engine.receive("-1 -1", r.view) == runtime::Received::accepted);
  CHECK(r.engine.phase() == runtime::Phase::aborted);
}

TEST_CASE("random bytes never crash an engine", "[runtime][hostile]") {
  Fig10Robot r;
  REQUIRE(r.engine.receive("S0 10 7 11", r.view) == runtime::Received::accepted);
  std::mt19937_64 rng(3);
  const std::string alphabet = "0123456789 -SPAabz\x01\xff";
  for (int i = 0; i < 20000; ++i) {
    std::string text;
    const std::size_t size = rng() % 12;
    for (std::size_t k = 0; k < size; ++k) text += alphabet[rng() % alphabet.size()];
    const runtime::Received got = r.engine.receive(text, r.view);
    if (got == runtime::Received::accepted) INFO(text);
    r.engine.update(r.view);
    if (!r.engine.running()) r.engine.reset(), r.engine.receive("S0 10 7 11", r.view);
  }
  SUCCEED();
}

TEST_CASE("no allocation in update or receive once the play has started", "[runtime][alloc]") {
  for (const auto& [file, stem] : {std::pair{"fig10-simpleCorner.setplay", "fig10-simpleCorner"},
                                   std::pair{"fig11-playOnCambadaLeft.setplay", "fig11-playOnCambadaLeft"}}) {
    INFO(file);
    const ir::Setplay sp = test::load_setplay(file);
    const simulate::Scenario sc = test::load_scenario(stem);
    simulate::World world(sc.league, sc.play_mode, sc.ball, sc.team, sc.opponents, sc.goalie);
    std::vector<std::unique_ptr<runtime::Engine>> engines;
    std::vector<simulate::RobotView> views;
    for (const auto& robot : sc.team) {
      engines.push_back(std::make_unique<runtime::Engine>(sp, world.profile(), runtime::EngineConfig{robot.id.jersey}));
      views.emplace_back(world, robot.id.jersey);
    }
    std::vector<std::pair<std::size_t, std::string>> heard, next;
    bool started = false;
    long counted_cycles = 0;
    for (int tick = 0; tick < 2000; ++tick) {
      const bool armed = started;
      g_allocations = 0;
      g_counting = armed;
      for (const auto& [to, text] : heard) engines[to]->receive(text, views[to]);
      for (std::size_t i = 0; i < engines.size(); ++i) engines[i]->update(views[i]);
      g_counting = false;
      if (armed) {
        CHECK(g_allocations == 0);
        ++counted_cycles;
      }
      next.clear();
      for (std::size_t i = 0; i < engines.size(); ++i) {
        if (engines[i]->outgoing().empty()) continue;
        for (std::size_t to = 0; to < engines.size(); ++to) {
          if (to != i) next.emplace_back(to, std::string(engines[i]->outgoing()));
        }
      }
      heard.swap(next);
      started = started || std::any_of(engines.begin(), engines.end(), [](const auto& e) { return e->running(); });
      for (std::size_t i = 0; i < engines.size(); ++i) {
        simulate::SimSkills skills(world, *engines[i], views[i]);
        simulate::act(world, *engines[i], views[i], engines[i]->orders(views[i], skills));
      }
      world.step();
      if (started && heard.empty() &&
          std::none_of(engines.begin(), engines.end(), [](const auto& e) { return e->running(); })) {
        break;
      }
    }
    CHECK(counted_cycles > 10);
    CHECK(std::any_of(engines.begin(), engines.end(), [](const auto& e) { return e->phase() == runtime::Phase::finished; }));
  }
}

TEST_CASE("the engine state has a fixed size", "[runtime][alloc]") {
  // docs/runtime.md §2 quotes this number.
  WARN("sizeof(EngineState) = " << sizeof(runtime::EngineState) << ", sizeof(Engine) = " << sizeof(runtime::Engine));
  CHECK(sizeof(runtime::EngineState) < 8192);
}
