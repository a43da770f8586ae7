#include "number_value.hpp"

#include <charconv>
#include <string>

#include <fmt/format.h>

namespace setplay::lexical {

namespace {
// A message quotes at most 40 bytes of a number.
std::string shown(std::string_view text) {
  return text.size() > 40 ? fmt::format("{}...", text.substr(0, 40)) : std::string(text);
}

template <typename T>
bool convert(std::string_view text, T& out) {
  if (text.front() == '+') text.remove_prefix(1);  // from_chars takes no `+`
  auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
  (void)ptr;
  return ec == std::errc();
}
}  // namespace

std::variant<double, Diagnostic> number_value(std::string_view text, const Location& at, const What& what,
                                              bool non_negative) {
  double value = 0;
  if (!convert(text, value)) {
    return diag::number_out_of_range(at, what.str(), "representable as a 64-bit floating-point number", shown(text));
  }
  if (non_negative && value < 0) return diag::number_out_of_range(at, what.str(), "non-negative", text);
  return value == 0 ? 0.0 : value;  // no negative zero in the IR
}

std::variant<std::int64_t, Diagnostic> integer_value(std::string_view text, const Location& at, const What& what,
                                                     std::int64_t min, std::int64_t max) {
  if (text.find_first_of(".eE") != std::string_view::npos) return diag::expected_integer(at, what.str(), text);
  std::int64_t value = 0;
  if (!convert(text, value) || value < min || value > max) {
    return diag::number_out_of_range(at, what.str(), fmt::format("in {}..{}", min, max), shown(text));
  }
  return value;
}

}  // namespace setplay::lexical
