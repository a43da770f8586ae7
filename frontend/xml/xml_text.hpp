// Character-level helpers of the XML reader: UTF-8, XML's character rules,
// the lexical rules of Setplay values, and decoding `;` comments from XML
// comments (the inverse of backends/src/xml_escape.cpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "../common/lexical.hpp"
#include "setplay/diagnostics/utf8.hpp"

namespace setplay::xml {

using Utf8 = Utf8Char;  // one decoder for every reader: setplay/diagnostics/utf8.hpp

// XML 1.0's Char production.
bool is_xml_char(std::uint32_t code);
// Inline: the prescan tests every blank between markup with it.
inline bool is_xml_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
std::string_view trim_xml_space(std::string_view s);

// For messages: without surrounding white space, at most 40 characters.
std::string shorten(std::string_view text);

// docs/language.md §1: one definition for every reader of whole strings.
using lexical::is_setplay_name;
using lexical::is_setplay_number;
// Starts like a number (a digit, or a sign and a digit): worth "malformed number".
bool looks_numeric(std::string_view s);

// A `;` comment body back from an XML comment's text: one space before `-->`
// dropped, `\\` `\-` `\xHH` decoded, split into lines (a CR ending a line
// dropped, as the s-expression reader does).
std::vector<std::string> decode_comment(std::string_view xml_comment);

}  // namespace setplay::xml
