// A seeded generator of valid playbooks as IR, for round-trip tests, fuzz
// seeds and benchmarks. Every construct of the IR appears (every variant
// alternative, every optional field present and absent, every enum value),
// in the spelling the canonical writers produce, so that reading a generated
// playbook's canonical text gives back exactly the generated IR (apart from
// source ranges and spelling notes). The playbooks are also meaningful:
// roles and parameters are declared before use with the right types, step
// ids are unique and every `nextStep` target exists, named regions are known.
//
// The same seed gives the same playbook on every platform (own PRNG, integer
// arithmetic only).
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <set>
#include <string>

#include "setplay/ir/ir.hpp"

namespace setplay::testing {

struct GeneratorOptions {
  // Small by default, so that tens of thousands make a fast test.
  std::size_t max_setplays = 2;
  std::size_t max_steps = 2;
  std::size_t max_depth = 2;  // nesting of conditions, actions and points
  bool comments = true;
  // `;` comments and `:comment` text with characters that need care in
  // either syntax: `--`, backslashes, `<`, `&`, CR, control bytes, non-ASCII.
  bool awkward_text = true;
  // Playbooks that `lint` passes without a warning: every step reachable and
  // on a path to `finish`, every transition but the last conditional, roles
  // and parameters used, directives for participants, step 0's condition
  // free of roles and parameters, no condition that can never hold. Off for
  // the round-trip and fuzz tests, whose playbooks keep every shape the
  // warnings are about (and are byte for byte what they were before this
  // option); on for the benchmarks, so that `lint`'s time is reading and
  // checking, not rendering warnings.
  bool lint_clean = false;
};

ir::Playbook generate_playbook(std::uint64_t seed, const GeneratorOptions& options = {});

// Setplay `index` of an endless playbook (the benchmarks grow one to a size):
// its name ends in `index`, so that the setplays of one seed never clash.
ir::Setplay generate_setplay(std::uint64_t seed, std::size_t index, const GeneratorOptions& options = {});

// Which alternative of which IR variant, which optional field and which enum
// value a playbook uses: "Condition=CondAnd", "Arc.radius_small", "Team=opp".
// Coverage tests compare it with all_constructs().
std::set<std::string> constructs_used(const ir::Playbook& playbook);
std::set<std::string> all_constructs();

}  // namespace setplay::testing
