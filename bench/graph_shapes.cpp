// setplay-graph-shapes chain|jumps|playbook STEPS: writes, on standard output,
// a playbook whose state diagram has one of the shapes that made `dot` slow
// (issue 19; bench/bench_dot.py times `graph --render svg` on them):
//   chain     one setplay, STEPS steps 0 -> 1 -> ... -> finish, each with an
//             abortTime, two placed participants and one transition;
//   jumps     the chain, plus a forward jump i -> i+7 from every 7th step;
//   playbook  STEPS/5 setplays (at least one) from the seeded IR generator of
//             tests/support (1 to 9 steps each, about 5 on average), e.g. 200
//             setplays for 1,000 steps.
// The same arguments give the same bytes. The total step count goes to stderr.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include <fmt/format.h>

#include "ir_generator.hpp"
#include "setplay/backends/sexpr_writer.hpp"

namespace {

constexpr std::size_t kJumpEvery = 7;
constexpr std::size_t kStepsPerSetplay = 5;  // the generator's average with max_steps = 9

std::string chain(std::size_t steps, bool jumps) {
  std::string out =
      "(setplay :name chain :id 1\n  :players (list (playerRole :roleName a) (playerRole :roleName b))\n  :steps (seq\n";
  for (std::size_t i = 0; i < steps; ++i) {
    std::string transitions =
        i + 1 < steps
            ? fmt::format("(nextStep :id {} :condition (bowner :players b) :directives (do :players a :actions (bto :players b)))", i + 1)
            : std::string("(finish :condition (canShoot :players b) :directives (do :players b :actions (shoot)))");
    if (jumps && i % kJumpEvery == 0 && i + kJumpEvery < steps) {
      transitions += fmt::format(
          "\n        (nextStep :id {} :condition (bowner :players a) :directives (do :players a :actions (dribble :region (pt :x 10 :y 0))))",
          i + kJumpEvery);
    }
    const int x = static_cast<int>(i % 50) - 25;
    out += fmt::format(
        "    (step :id {} :abortTime 20 :participants (list (at a (pt :x {} :y 1)) (at b (pt :x {} :y 5)))\n"
        "      :leadPlayer a :transitions (list {}))\n",
        i, x, x + 5, transitions);
  }
  return out + "))\n";
}

// The generator draws how many setplays a playbook has (0 to max_setplays):
// the first seed giving at least `count` is kept, cut to `count`.
setplay::ir::Playbook generated(std::size_t count) {
  setplay::testing::GeneratorOptions options;
  options.max_setplays = 2 * count;
  options.max_steps = 9;
  options.awkward_text = false;  // the layout is measured here, not escaping
  for (std::uint64_t seed = 1;; ++seed) {
    setplay::ir::Playbook book = setplay::testing::generate_playbook(seed, options);
    if (book.setplays.size() < count) continue;
    book.setplays.resize(count);
    return book;
  }
}

int usage() {
  std::fputs("usage: setplay-graph-shapes chain|jumps|playbook STEPS\n", stderr);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) return usage();
  const std::string_view shape = argv[1];
  char* end = nullptr;
  const unsigned long long steps = std::strtoull(argv[2], &end, 10);
  if (*end != '\0' || steps == 0) return usage();
  std::string text;
  std::size_t total = steps;
  if (shape == "chain" || shape == "jumps") {
    text = chain(steps, shape == "jumps");
  } else if (shape == "playbook") {
    const setplay::ir::Playbook book = generated(std::max<std::size_t>(1, steps / kStepsPerSetplay));
    total = 0;
    for (const auto& sp : book.setplays) total += sp.steps.size();
    text = setplay::write_sexpr(book);
  } else {
    return usage();
  }
  std::fwrite(text.data(), 1, text.size(), stdout);
  std::fprintf(stderr, "%zu steps\n", total);
  return std::fflush(stdout) == 0 ? 0 : 1;
}
