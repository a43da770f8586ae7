// The lexical rules of Setplay values (docs/language.md §1), for readers that get
// whole strings rather than a character stream: the XML reader (attribute and
// element text) and the binary decoder (its string table). The rules are the
// s-expression lexer's X3 parsers (lexical_grammar.hpp), run over the whole string.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace setplay::lexical {

// A letter or `_`, then letters, digits, `_` or `-`.
bool is_setplay_name(std::string_view s);
// Optional sign, digits, optional fraction, optional exponent.
bool is_setplay_number(std::string_view s);
// A `:version` value: printable ASCII without blanks, `(`, `)` or `;`, not
// starting with `:`. The original library takes any non-blank token there
// (`2.1-beta`, docs/language-decisions.md).
constexpr bool is_version_char(char c) { return c > ' ' && c < 127 && c != '(' && c != ')' && c != ';'; }
bool is_version_token(std::string_view s);
// Free text is written between `(` and `)`, so its parentheses must balance:
// what is wrong with them ("a `)` closes nothing"), or nothing.
std::optional<std::string> paren_imbalance(std::string_view text);

}  // namespace setplay::lexical
