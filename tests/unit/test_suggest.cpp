#include <array>
#include <span>
#include <string>
#include <vector>
#include <string_view>

#include <catch2/catch.hpp>

#include "setplay/diagnostics/suggest.hpp"

using setplay::edit_distance;
using setplay::nearest;

TEST_CASE("edit distance counts insertions, deletions, substitutions, transpositions", "[suggest]") {
  CHECK(edit_distance("", "") == 0);
  CHECK(edit_distance("abc", "abc") == 0);
  CHECK(edit_distance("abc", "ab") == 1);
  CHECK(edit_distance("abc", "axc") == 1);
  CHECK(edit_distance("abc", "acb") == 1);
  CHECK(edit_distance("kitten", "sitting") == 3);
}

TEST_CASE("nearest prefers case-insensitive matches and rejects far words", "[suggest]") {
  constexpr std::array<std::string_view, 3> keys = {"leadPlayer", "waitTime", "abortTime"};
  CHECK(nearest("leadplayer", keys) == "leadPlayer");
  CHECK(nearest("waitTim", keys) == "waitTime");
  CHECK(nearest("abortTimes", keys) == "abortTime");
  CHECK_FALSE(nearest("participants", keys).has_value());
  CHECK_FALSE(nearest("x", keys).has_value());
}

TEST_CASE("nearest is bounded: many candidates give nothing, a long word only a case-insensitive match",
          "[suggest]") {
  std::vector<std::string> owned;
  for (std::size_t i = 0; i <= setplay::kMaxSuggestionCandidates; ++i) owned.push_back("role" + std::to_string(i));
  std::vector<std::string_view> many(owned.begin(), owned.end());
  std::span<const std::string_view> at_bound(many.data(), setplay::kMaxSuggestionCandidates);
  CHECK(nearest("rolx7", at_bound).has_value());
  CHECK(nearest("ROLE7", at_bound) == "role7");
  CHECK_FALSE(nearest("rolx7", many).has_value());  // one candidate over the bound
  CHECK_FALSE(nearest("ROLE7", many).has_value());

  const std::string long_word(setplay::kMaxSuggestedLength + 1, 'a');
  std::string one_off = long_word;
  one_off.back() = 'b';
  std::string upper(long_word.size(), 'A');
  const std::array<std::string_view, 2> keys = {one_off, upper};
  CHECK(nearest(long_word, keys) == std::string_view(upper));  // case-insensitive still found
  const std::array<std::string_view, 1> only_near = {one_off};
  CHECK_FALSE(nearest(long_word, only_near).has_value());  // no distance search past the length bound
  const std::string shorter(setplay::kMaxSuggestedLength, 'a');
  std::string shorter_off = shorter;
  shorter_off.back() = 'b';
  const std::array<std::string_view, 1> near_short = {shorter_off};
  CHECK(nearest(shorter, near_short) == std::string_view(shorter_off));
}
