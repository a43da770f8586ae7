// The ranges of Setplay values (docs/language-decisions.md) every reader enforces:
// the s-expression and XML readers while they read, the binary decoder on the
// decoded values, so that a decoded playbook's text reads back (found by
// fuzzing: `decode` wrote `(pt :x nan ...)` and negative waiting times).
#pragma once

#include <cstdint>
#include <limits>
#include <string_view>

namespace setplay::limits {

// Jersey numbers; 0 means any player of the team.
inline constexpr std::int64_t kMaxJersey = 11;
// Setplay and step ids.
inline constexpr std::int64_t kMaxId = std::numeric_limits<std::int32_t>::max();
// `ppos :min`/`:max`: how many players.
inline constexpr std::int64_t kMaxPlayerCount = 11;
// The values of time, our_goals, opp_goals and goal_diff.
inline constexpr std::int64_t kMaxCount = std::numeric_limits<std::int32_t>::max();
// The smallest value a comparison may be written with. The original library
// reads any `int` there, so `(time > -1)` is legal for every subject
// (docs/language-decisions.md); the semantic pass warns where a negative
// value makes the comparison constant (SP1114, SP1117).
constexpr std::int64_t comparison_minimum(std::string_view /*head*/) {
  return std::numeric_limits<std::int32_t>::min();
}

}  // namespace setplay::limits
