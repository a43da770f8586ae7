// The lexer's scanners for names and numbers: loops over a byte-class table.
// They implement the rules of lexical_grammar.hpp, whose X3 parsers remain
// the one definition (is_setplay_name and is_setplay_number run them, and
// tests/unit/test_scan.cpp checks these scanners against them on edge cases
// and generated input). X3's iterator and attribute machinery cost the lexer
// about 7 M instructions a MiB (docs/performance.md, issue 18).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace setplay::sexpr::scan {

enum ByteClass : std::uint8_t {
  kNameStart = 1,  // a-z A-Z _
  kNameRest = 2,   // a-z A-Z 0-9 _ -
  kDigit = 4,      // 0-9
  kWordChar = 8,   // a name byte or `.`: what glues to a number (`4.5.6`, `12ab`)
  kNotBlank = 16,  // what the lexer's space skipping handles besides ' ': \n \t \r ; NUL, non-ASCII
};

inline constexpr std::array<std::uint8_t, 256> kClasses = [] {
  std::array<std::uint8_t, 256> t{};
  for (int c = 0; c < 256; ++c) {
    const bool alpha = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z');
    const bool digit = c >= '0' && c <= '9';
    std::uint8_t k = 0;
    if (alpha || c == '_') k |= kNameStart;
    if (alpha || digit || c == '_' || c == '-') k |= kNameRest;
    if (digit) k |= kDigit;
    if (alpha || digit || c == '_' || c == '-' || c == '.') k |= kWordChar;
    if (c == '\n' || c == '\t' || c == '\r' || c == ';' || c == 0 || c >= 0x80) k |= kNotBlank;
    t[static_cast<std::size_t>(c)] = k;
  }
  return t;
}();

constexpr bool is(char c, ByteClass k) { return (kClasses[static_cast<unsigned char>(c)] & k) != 0; }

// The end of the name at `pos` (lexical::grammar::name), or `pos` if none starts there.
constexpr std::size_t name_end(std::string_view text, std::size_t pos) {
  const std::size_t n = text.size();
  if (pos >= n || !is(text[pos], kNameStart)) return pos;
  std::size_t i = pos + 1;
  while (i < n && is(text[i], kNameRest)) ++i;
  return i;
}

// The end of the digits from `i` on.
constexpr std::size_t digits_end(std::string_view text, std::size_t i) {
  while (i < text.size() && is(text[i], kDigit)) ++i;
  return i;
}

// The end of the number at `pos` (lexical::grammar::number), or `pos` if none
// starts there. A fraction or exponent without digits is not part of it, as
// X3's optional parsers backtrack: `5.` ends before the `.`, `2e` before the `e`.
constexpr std::size_t number_end(std::string_view text, std::size_t pos) {
  const std::size_t n = text.size();
  std::size_t i = pos;
  if (i < n && (text[i] == '+' || text[i] == '-')) ++i;
  std::size_t end = digits_end(text, i);
  if (end == i) return pos;
  if (end + 1 < n && text[end] == '.' && is(text[end + 1], kDigit)) end = digits_end(text, end + 1);
  if (end < n && (text[end] == 'e' || text[end] == 'E')) {
    std::size_t e = end + 1;
    if (e < n && (text[e] == '+' || text[e] == '-')) ++e;
    if (std::size_t d = digits_end(text, e); d > e) end = d;
  }
  return end;
}

}  // namespace setplay::sexpr::scan
