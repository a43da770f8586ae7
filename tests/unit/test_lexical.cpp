// The whole-string checks of names and numbers (XML values, the binary string
// table) run the lexer's own X3 rules: the same words are names everywhere.
#include <catch2/catch.hpp>

#include "../common/lexical.hpp"

using setplay::lexical::is_setplay_name;
using setplay::lexical::is_setplay_number;

TEST_CASE("a name is a letter or _, then letters, digits, _ or -", "[lexical]") {
  for (const char* s : {"a", "_", "_x", "Role-2_b", "z9"}) {
    INFO(s);
    CHECK(is_setplay_name(s));
  }
  for (const char* s : {"", "1a", "-a", "a.b", "a b", "a:", "é"}) {
    INFO(s);
    CHECK_FALSE(is_setplay_name(s));
  }
}

TEST_CASE("a number is a sign, digits, a fraction and an exponent", "[lexical]") {
  for (const char* s : {"0", "-2", "+3.25", "1e5", "-2.5E-3", "007"}) {
    INFO(s);
    CHECK(is_setplay_number(s));
  }
  for (const char* s : {"", "+", "1.", ".5", "1e", "1e+", "1.5.2", "0x10", "1 "}) {
    INFO(s);
    CHECK_FALSE(is_setplay_number(s));
  }
}
