// Splits the source into tokens on demand. Lexical errors (bad bytes, quoted
// strings, malformed numbers) are reported here, once, and come out as `error`
// tokens so that the parser can skip them silently.
#pragma once

#include <string_view>

#include "setplay/diagnostics/engine.hpp"
#include "setplay/ir/ir.hpp"
#include "token.hpp"

namespace setplay::sexpr {

class Lexer {
 public:
  Lexer(std::string_view text, FileId file, DiagnosticEngine& diagnostics);

  Token next();
  // The same into `token`, all of whose fields it sets: no copy of a token
  // per token for the parser.
  void next(Token& token);
  // The comments before `token`, one string per `;` line (trailing CRs
  // dropped), appended to `out`; where the first of them is.
  void comments(const Token& token, ir::Comments& out) const;
  SourceRange first_comment(const Token& token) const;
  // True once a `:comment` text ran to the end of the file (already reported).
  bool unterminated_text() const { return unterminated_text_; }

 private:
  // Extends `comments` over the `;` comments it skips.
  void skip_space_and_comments(SourceRange& comments);
  std::size_t comment_end(std::size_t semicolon) const;
  // The token at pos_, after the blanks: its kind, range and text.
  void scan_token(Token& t);
  void make(Token& t, TokenKind kind, std::size_t begin, std::size_t end) const;
  void lex_free_text(Token& t, std::size_t open);
  // Checks bytes that may hold any UTF-8 text (comments, free text).
  void check_text_bytes(std::size_t begin, std::size_t end);
  void report_bad_byte(std::size_t at);
  Location at(std::size_t begin, std::size_t end) const;

  std::string_view text_;
  FileId file_;
  DiagnosticEngine& diagnostics_;
  std::size_t pos_ = 0;
  std::size_t line_begin_ = 0;     // offset where the current line starts
  bool token_on_line_ = false;     // a token already started on the current line
  std::uint32_t prev_end_ = 0;
  bool after_comment_key_ = false; // the previous token was `:comment`
  bool after_version_key_ = false; // the previous token was `:version`
  bool unterminated_text_ = false;
};

}  // namespace setplay::sexpr
