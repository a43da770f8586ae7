// Tokens of the s-expression syntax (docs/language.md §1).
#pragma once

#include <cstdint>
#include <string_view>

#include "setplay/diagnostics/source.hpp"

namespace setplay::sexpr {

enum class TokenKind : std::uint8_t {
  lparen,
  rparen,
  keyword,    // `:name`; text() excludes the colon
  name,
  number,
  op,         // `<` `<=` `==` `!=` `>=` `>` `+`
  free_text,  // the parenthesised text after `:comment`; text() excludes the outer parens
  error,      // bad bytes already reported by the lexer
  eof,
};

struct Token {
  TokenKind kind = TokenKind::eof;
  SourceRange range;
  std::string_view text;     // view into the source buffer
  std::uint32_t prev_end = 0;  // end of the previous token: where a missing `)` goes
  bool line_start = false;   // first token on its line
  std::uint32_t column = 1;  // 1-based byte column
  // The `;` comments just before this token: from the first `;` to the end
  // of the last comment, empty if none. The text is split into comments only
  // when they are taken (Lexer::comments), so that a token owns no vector
  // and is copied as plain bytes.
  SourceRange comments;
  bool has_comments() const { return comments.end != comments.begin; }
};

std::string_view describe(TokenKind kind);  // "`(`", "a keyword", "a number", ...

}  // namespace setplay::sexpr
