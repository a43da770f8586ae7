// "Did you mean" support shared by every reader and pass.
#pragma once

#include <optional>
#include <span>
#include <string_view>

namespace setplay {

// Optimal-string-alignment distance (Levenshtein plus adjacent transposition).
std::size_t edit_distance(std::string_view a, std::string_view b);

// The candidate nearest to `word`, if it is near enough to be a plausible typo:
// a case-insensitive match always qualifies, otherwise the distance must be at
// most a third of the word's length (at least 1).
//
// Among more than kMaxSuggestionCandidates candidates there is no suggestion,
// and a word longer than kMaxSuggestedLength gets only a case-insensitive
// match, so that one call costs at most about 256 * 64 * 64 steps: a playbook declaring 20,000 roles
// and using 20,000 undeclared ones took 52 s in lint before. Keywords, heads
// and named regions are far fewer; a human-written setplay has a few roles.
inline constexpr std::size_t kMaxSuggestedLength = 64;
inline constexpr std::size_t kMaxSuggestionCandidates = 256;
std::optional<std::string_view> nearest(std::string_view word,
                                        std::span<const std::string_view> candidates);

}  // namespace setplay
