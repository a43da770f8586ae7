#include "lexical.hpp"

#include "lexical_grammar.hpp"

#include <fmt/format.h>

namespace setplay::lexical {

namespace {
// The whole of `s` is one `rule`.
template <typename Rule>
bool whole(const Rule& rule, std::string_view s) {
  auto first = s.begin();
  namespace x3 = boost::spirit::x3;
  return x3::parse(first, s.end(), rule >> x3::eoi);
}
}  // namespace

bool is_setplay_name(std::string_view s) { return whole(grammar::name, s); }

bool is_setplay_number(std::string_view s) { return whole(grammar::number, s); }

bool is_version_token(std::string_view s) {
  if (s.empty() || s.front() == ':') return false;
  for (char c : s) {
    if (!is_version_char(c)) return false;
  }
  return true;
}

std::optional<std::string> paren_imbalance(std::string_view text) {
  std::size_t depth = 0;
  for (char c : text) {
    if (c == '(') ++depth;
    if (c == ')' && depth-- == 0) return std::string("a `)` closes nothing");
  }
  if (depth > 0) return fmt::format("{} `(` never closed", depth);
  return std::nullopt;
}

}  // namespace setplay::lexical
