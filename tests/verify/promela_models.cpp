// setplay_promela_models DIR FIRST_SEED COUNT: writes the Promela model of
// every setplay of COUNT generated playbooks (the round-trip generator's) as
// DIR/gen-SEED-I.pml, for verify_test.py to hand to `spin -a`. Each model is
// written twice from the same IR and must come out byte for byte the same.
// Every third seed is also written with the interval clock (gen-SEED-I-interval.pml)
// and with the saturating clock (gen-SEED-I-saturate.pml), the verify
// abstractions, at settings that make every age coarse.
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "ir_generator.hpp"
#include "setplay/backends/promela_writer.hpp"

int main(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "usage: setplay_promela_models DIR FIRST_SEED COUNT\n";
    return 2;
  }
  const std::string dir = argv[1];
  const std::uint64_t first = std::strtoull(argv[2], nullptr, 10);
  const std::uint64_t count = std::strtoull(argv[3], nullptr, 10);
  for (std::uint64_t seed = first; seed < first + count; ++seed) {
    const auto playbook = setplay::testing::generate_playbook(seed);
    for (std::size_t i = 0; i < playbook.setplays.size(); ++i) {
      const std::string model = setplay::write_promela(playbook.setplays[i]);
      if (setplay::write_promela(playbook.setplays[i]) != model) {
        std::cerr << "seed " << seed << ": the model is not deterministic\n";
        return 1;
      }
      std::vector<std::pair<std::string, std::string>> files{{"", model}};
      if (seed % 3 == 0) {
        setplay::PromelaOptions interval;
        interval.interval = 3;
        interval.interval_above = 0;
        files.emplace_back("-interval", setplay::write_promela(playbook.setplays[i], interval));
        setplay::PromelaOptions saturate;
        saturate.saturate_at = 1;
        files.emplace_back("-saturate", setplay::write_promela(playbook.setplays[i], saturate));
      }
      for (const auto& [suffix, text] : files) {
        std::ofstream out(fmt::format("{}/gen-{}-{}{}.pml", dir, seed, i, suffix), std::ios::binary);
        out << text;
        if (!out) {
          std::cerr << "setplay_promela_models: cannot write to " << dir << '\n';
          return 1;
        }
      }
    }
  }
  return 0;
}
