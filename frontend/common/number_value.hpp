// The value of a number token, checked alike by the s-expression and XML
// readers (docs/language.md §1): a 64-bit double without negative zero, or
// an integer written without fraction or exponent, within a range. A refusal
// comes back as the diagnostic to report, so that each reader reports it its
// own way.
#pragma once

#include <cstdint>
#include <string_view>
#include <variant>

#include "setplay/diagnostics/diagnostic.hpp"
#include "what.hpp"

namespace setplay::lexical {

// `text` matched the number rule (is_setplay_number); `at` is where it stands.
std::variant<double, Diagnostic> number_value(std::string_view text, const Location& at, const What& what,
                                              bool non_negative);
std::variant<std::int64_t, Diagnostic> integer_value(std::string_view text, const Location& at, const What& what,
                                                     std::int64_t min, std::int64_t max);

}  // namespace setplay::lexical
