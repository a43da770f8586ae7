// The lexer's hand-written scanners (frontend/sexpr/scan.hpp) against the X3
// rules that define names and numbers (frontend/common/lexical_grammar.hpp):
// at every position of edge cases and of generated strings, both must end the
// match at the same byte.
#include <cstdint>
#include <random>
#include <string>
#include <string_view>

#include <catch2/catch.hpp>

#include "../common/lexical_grammar.hpp"
#include "scan.hpp"

namespace {
namespace x3 = boost::spirit::x3;
namespace grammar = setplay::lexical::grammar;
namespace scan = setplay::sexpr::scan;

// Where `rule` stops matching at `pos`, or `pos` if it does not match.
template <typename Rule>
std::size_t x3_end(const Rule& rule, std::string_view text, std::size_t pos) {
  auto first = text.begin() + static_cast<std::ptrdiff_t>(pos);
  if (x3::parse(first, text.end(), rule)) return static_cast<std::size_t>(first - text.begin());
  return pos;
}

// Compares both scanners with both rules at every position of `text`.
void check_everywhere(std::string_view text) {
  for (std::size_t pos = 0; pos <= text.size(); ++pos) {
    INFO("text `" << std::string(text) << "` at " << pos);
    CHECK(scan::name_end(text, pos) == x3_end(grammar::name, text, pos));
    CHECK(scan::number_end(text, pos) == x3_end(grammar::number, text, pos));
  }
}
}  // namespace

TEST_CASE("the name and number scanners end where the X3 rules do: edge cases", "[lexer][scan]") {
  for (std::string_view s :
       {"", "a", "_", "-", "0", "a-b_c9", "_9-", "9a", "-a", "a.b", "a:b", "ab(", "x\xC3\xA9", "1", "-1", "+1", "+",
        "+-1", "--1", "1.", "1.5", "1..5", "1.5.6", ".5", "1e", "1e5", "1E+5", "1e-", "1e+", "1e-x", "1.e5",
        "1.5e", "1.5e-07", "-0.25E-2", "12ab", "5.e", "9.230000000000001e-07", "1e5e5", "00", "1 2", "1\n2",
        "\x80" "1", "a\0b"}) {
    check_everywhere(s);
  }
  // Embedded NUL bytes are part of the text, not its end.
  check_everywhere(std::string_view("1\0" "2", 3));
}

TEST_CASE("the name and number scanners end where the X3 rules do: generated strings", "[lexer][scan]") {
  // Strings over the bytes that matter to the rules, plus a few that end them.
  constexpr std::string_view kAlphabet = "aZ_-09.eE+-:( \n\x80\xFF";
  std::mt19937 random(20100601);
  std::uniform_int_distribution<std::size_t> pick(0, kAlphabet.size() - 1);
  std::uniform_int_distribution<std::size_t> length(0, 12);
  for (int i = 0; i < 3000; ++i) {
    std::string s;
    for (std::size_t n = length(random); n > 0; --n) s.push_back(kAlphabet[pick(random)]);
    check_everywhere(s);
  }
  // Every byte value, alone and before and after digits and letters.
  for (int c = 0; c < 256; ++c) {
    const char b = static_cast<char>(c);
    for (std::string s : {std::string(1, b), std::string("1") + b + "2", std::string("a") + b + "b",
                          std::string(1, b) + "1", std::string("1e") + b + "2"}) {
      check_everywhere(s);
    }
  }
}
