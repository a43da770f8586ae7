// What the model's structure decides without a search (docs/verification.md,
// "Proofs from the structure", "Listeners"): each case is the smallest
// setplay on either side of the rule.
#include <string>

#include <catch2/catch.hpp>

#include "setplay/backends/promela_structure.hpp"
#include "setplay/frontend/read.hpp"

using namespace setplay;

namespace {

// Two roles; step 0 (lead a) goes to step 1 (lead b), which finishes or goes
// where `tail` says. `abort0` and `abort1` are the steps' time parts.
std::string play(const std::string& abort0, const std::string& tail, const std::string& extra_player = "",
                 const std::string& abort1 = ":abortTime 20") {
  return "(setplay :name s :id 1 :players (list (playerRole :roleName a) (playerRole :roleName b)" + extra_player +
         ") :steps (seq (step :id 0 " + abort0 +
         " :participants (list (at a (pt :x 0 :y 0)) (at b (pt :x 0 :y 0))) :leadPlayer a"
         " :transitions (nextStep :id 1 :directives (do :players b :actions (intercept))))"
         " (step :id 1 " + abort1 + " :participants (list (at b (pt :x 0 :y 0))) :leadPlayer b"
         " :transitions (list " + tail + "))))";
}

ir::Setplay read(const std::string& text) {
  SourceManager sources;
  DiagnosticEngine diagnostics;
  ir::Playbook book = read_buffer(text, "s.setplay", sources, diagnostics);
  REQUIRE_FALSE(diagnostics.has_errors());
  REQUIRE(book.setplays.size() == 1);
  return std::move(book.setplays.front());
}

bool proved(const std::string& text, const char* property) {
  return promela_structural_proof(read(text), PromelaOptions{}, property).has_value();
}

}  // namespace

TEST_CASE("termination is proved from the structure only without a cycle of steps", "[promela]") {
  CHECK(proved(play(":abortTime 30", "(finish :condition (canShoot :players b))"), "termination"));
  // a conditional way back is a cycle all the same: a follower may learn it
  CHECK_FALSE(proved(play(":abortTime 30", "(nextStep :id 0 :condition (canShoot :players b)) (finish)"), "termination"));
  CHECK_FALSE(proved(play(":abortTime 30", "(nextStep :id 1 :condition (canShoot :players b)) (finish)"), "termination"));
}

TEST_CASE("bounded_leaving is proved from the structure only when every step a robot waits in has an abortTime",
          "[promela]") {
  CHECK(proved(play(":abortTime 30", "(finish :condition (canShoot :players b))"), "bounded_leaving"));
  // step 0 without an abortTime: a robot can wait there for ever
  CHECK_FALSE(proved(play(":waitTime 5", "(finish :condition (canShoot :players b))"), "bounded_leaving"));
  CHECK_FALSE(proved(play(":abortTime 30", "(finish :condition (canShoot :players b))", "", ""), "bounded_leaving"));
  // a step without one that finishes on entry is never waited in
  CHECK(proved(play(":abortTime 30", "(finish)", "", ""), "bounded_leaving"));
  // no other property is the structure's
  CHECK_FALSE(proved(play(":abortTime 30", "(finish)"), "no_split"));
  CHECK_FALSE(proved(play(":abortTime 30", "(finish)"), "directive_safety"));
}

TEST_CASE("a listener leads no step and no directive names it", "[promela]") {
  std::size_t removed = 0;
  const ir::Setplay without =
      promela_without_listeners(read(play(":abortTime 30", "(finish)", " (playerRole :roleName c)")), removed);
  CHECK(removed == 1);
  REQUIRE(without.players.items.size() == 2);
  promela_without_listeners(read(play(":abortTime 30", "(finish)")), removed);
  CHECK(removed == 0);
}
