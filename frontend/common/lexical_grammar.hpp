// The lexical rules of Setplay values (docs/language.md §1) as Spirit X3
// parsers: the s-expression lexer runs them at its position, and
// is_setplay_name / is_setplay_number run them over a whole string. Private to
// the frontend (no public header includes Boost).
#pragma once

#include <boost/spirit/home/x3.hpp>

namespace setplay::lexical::grammar {

namespace x3 = boost::spirit::x3;

// A letter or `_`, then letters, digits, `_` or `-` (ASCII). Written as two
// character sets, each one bitset test per byte: the alternative of
// `ascii::alpha` and a literal cost the lexer 100 instructions a name.
const auto name = x3::raw[x3::ascii::char_("a-zA-Z_") >> *x3::ascii::char_("a-zA-Z0-9_-")];
// Optional sign, digits, optional fraction, optional exponent.
const auto number = x3::raw[-x3::ascii::char_("+-") >> +x3::ascii::digit >>
                            -(x3::lit('.') >> +x3::ascii::digit) >>
                            -(x3::ascii::char_("eE") >> -x3::ascii::char_("+-") >> +x3::ascii::digit)];

}  // namespace setplay::lexical::grammar
