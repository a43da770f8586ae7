// The benchmarks' input: playbooks of a given size, grown setplay by setplay
// from the seeded IR generator of tests/support and written by the library's
// own writers, so that the benchmarks read what `setplaytool fmt` and
// `convert --to xml` write and need no copy of the language. The same seed
// gives the same bytes on every platform (the generator's own PRNG, integer
// arithmetic, the writers' shortest round-trip numbers).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace setplay::bench {

struct GeneratedPlaybook {
  std::string sexpr;  // the canonical s-expression text
  std::string xml;    // the same playbook in the XML syntax
  std::size_t setplays = 0;
};

// Appends setplays until the s-expression text reaches `target_bytes` (it
// overshoots by at most one setplay, a few KiB). At least one setplay is made.
// The playbook lints clean unless `warnings` asks for the round-trip tests'
// shapes (unreachable steps, directives for non-participants, unused
// declarations...), which `lint` warns of: a few thousand warnings a MiB.
GeneratedPlaybook generate_playbook(std::uint64_t seed, std::size_t target_bytes, bool warnings = false);

}  // namespace setplay::bench
