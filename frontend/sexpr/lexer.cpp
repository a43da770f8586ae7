// The lexical rules are Spirit X3's (../common/lexical_grammar.hpp): operators
// are lexed by running X3 at the current position, names and numbers by the
// scanners of scan.hpp, which test_scan.cpp checks against the X3 rules.
// Everything above tokens is hand-written recursive descent
// (parser.cpp), which gives better recovery and "did you mean" than X3's
// expectation failures; see docs/architecture.md.
#include "lexer.hpp"

#include "setplay/diagnostics/utf8.hpp"

#include <boost/spirit/home/x3.hpp>
#include <fmt/format.h>

#include "../common/lexical.hpp"
#include "scan.hpp"

namespace setplay::sexpr {

namespace x3 = boost::spirit::x3;

namespace grammar {
// Names and numbers are scanned by scan.hpp, checked against
// lexical_grammar.hpp's X3 rules by tests/unit/test_scan.cpp. Comparison operators are lexed as a maximal run, so that `=<` is one
// (unknown) operator rather than two stray characters.
const auto op = x3::raw[+x3::ascii::char_("<>=!") | x3::lit('+')];
}  // namespace grammar

namespace {
// Returns the end of what `parser` matches at `pos`, or `pos` when it does not match.
template <typename Parser>
std::size_t match(const Parser& parser, std::string_view text, std::size_t pos) {
  auto first = text.begin() + static_cast<std::ptrdiff_t>(pos);
  if (x3::parse(first, text.end(), parser)) return static_cast<std::size_t>(first - text.begin());
  return pos;
}

bool is_name_char(char c) { return scan::is(c, scan::kWordChar); }

bool is_digit(char c) { return scan::is(c, scan::kDigit); }

// What skip_space_and_comments consumes or reports besides ' '.
bool needs_skip(char c) { return scan::is(c, scan::kNotBlank); }

// Length of a valid UTF-8 sequence at s[i], 0 if invalid.
std::size_t utf8_sequence(std::string_view s, std::size_t i) { return decode_utf8(s, i).length; }

std::string printable(std::string_view text) {
  if (text.size() == 1 && (static_cast<unsigned char>(text[0]) < 0x20 || text[0] == 0x7F)) {
    return fmt::format("\\x{:02X}", static_cast<unsigned char>(text[0]));
  }
  return std::string(text);
}
}  // namespace

std::string_view describe(TokenKind kind) {
  switch (kind) {
    case TokenKind::lparen: return "`(`";
    case TokenKind::rparen: return "`)`";
    case TokenKind::keyword: return "a keyword";
    case TokenKind::name: return "a name";
    case TokenKind::number: return "a number";
    case TokenKind::op: return "an operator";
    case TokenKind::free_text: return "free text";
    case TokenKind::error: return "invalid input";
    case TokenKind::eof: return "the end of the file";
  }
  return "a token";
}

// A UTF-8 byte order mark (which Windows editors write) is skipped; the
// other encodings' marks are refused before the lexer runs (read.cpp).
Lexer::Lexer(std::string_view text, FileId file, DiagnosticEngine& diagnostics)
    : text_(text), file_(file), diagnostics_(diagnostics), pos_(text.starts_with("\xEF\xBB\xBF") ? 3 : 0) {}

Location Lexer::at(std::size_t begin, std::size_t end) const {
  return Location{file_, {static_cast<std::uint32_t>(begin), static_cast<std::uint32_t>(end)}, Precision::column};
}

void Lexer::report_bad_byte(std::size_t i) {
  auto c = static_cast<unsigned char>(text_[i]);
  if (c == 0) {
    diagnostics_.report(diag::nul_byte(at(i, i + 1)));
  } else {
    diagnostics_.report(diag::invalid_utf8(at(i, i + 1), c));
  }
}

void Lexer::check_text_bytes(std::size_t begin, std::size_t end) {
  bool in_bad_run = false;  // one report per run of bad bytes
  for (std::size_t i = begin; i < end;) {
    auto c = static_cast<unsigned char>(text_[i]);
    std::size_t n = c == 0 ? 0 : utf8_sequence(text_.substr(0, end), i);
    if (n == 0) {
      if (!in_bad_run) report_bad_byte(i);
      in_bad_run = true;
      ++i;
    } else {
      in_bad_run = false;
      i += n;
    }
  }
}

void Lexer::skip_space_and_comments(SourceRange& comments) {
  // On locals, with runs of blanks first: a third of a pretty-printed file
  // is indentation.
  const char* const data = text_.data();
  const std::size_t size = text_.size();
  std::size_t pos = pos_;
  bool in_bad_run = false;
  while (pos < size) {
    const char c = data[pos];
    if (c == ' ') {
      do ++pos;
      while (pos < size && data[pos] == ' ');
    } else if (c == '\n') {
      ++pos;
      line_begin_ = pos;
      token_on_line_ = false;
    } else if (c == '\t' || c == '\r') {
      ++pos;
    } else if (c == ';') {
      std::size_t end = comment_end(pos);
      check_text_bytes(pos, end);
      if (comments.end == comments.begin) comments.begin = static_cast<std::uint32_t>(pos);
      comments.end = static_cast<std::uint32_t>(end);
      pos = end;
    } else if (c == '\0' || (static_cast<unsigned char>(c) >= 0x80 && utf8_sequence(text_, pos) == 0)) {
      // Bad bytes between tokens are reported and skipped like space.
      if (!in_bad_run) report_bad_byte(pos);
      in_bad_run = true;
      ++pos;
      continue;
    } else {
      break;
    }
    in_bad_run = false;
  }
  pos_ = pos;
}

std::size_t Lexer::comment_end(std::size_t semicolon) const {
  std::size_t end = text_.find('\n', semicolon);
  return end == std::string_view::npos ? text_.size() : end;
}

void Lexer::comments(const Token& token, ir::Comments& out) const {
  // Between the comments there is only space and bad bytes (reported when
  // lexed), and no `;` is part of a multi-byte sequence: each `;` starts one.
  for (std::size_t i = token.comments.begin; i < token.comments.end; ++i) {
    if (text_[i] != ';') continue;
    std::size_t end = comment_end(i);
    std::string_view body = text_.substr(i + 1, end - i - 1);
    // Every trailing CR goes, not just the one of a CRLF: the writer ends the
    // line with `\n`, so a CR it kept would be dropped on the next read and
    // `fmt` would not be idempotent (found by fuzzing).
    while (!body.empty() && body.back() == '\r') body.remove_suffix(1);
    out.emplace_back(body);
    i = end;
  }
}

SourceRange Lexer::first_comment(const Token& token) const {
  if (!token.has_comments()) return {};
  return {token.comments.begin, static_cast<std::uint32_t>(comment_end(token.comments.begin))};
}

void Lexer::make(Token& t, TokenKind kind, std::size_t begin, std::size_t end) const {
  t.kind = kind;
  t.range = {static_cast<std::uint32_t>(begin), static_cast<std::uint32_t>(end)};
  t.text = std::string_view(text_.data() + begin, end - begin);
}

void Lexer::lex_free_text(Token& t, std::size_t open) {
  std::size_t depth = 0;
  for (std::size_t i = open; i < text_.size(); ++i) {
    if (text_[i] == '(') {
      ++depth;
    } else if (text_[i] == ')' && --depth == 0) {
      check_text_bytes(open + 1, i);
      // Keep line bookkeeping right for the tokens after a multi-line text.
      if (auto nl = text_.rfind('\n', i); nl != std::string_view::npos && nl > open) line_begin_ = nl + 1;
      pos_ = i + 1;
      make(t, TokenKind::free_text, open, pos_);
      t.text = text_.substr(open + 1, i - open - 1);
      return;
    }
  }
  diagnostics_.report(diag::unterminated_free_text(at(open, open + 1)));
  unterminated_text_ = true;
  pos_ = text_.size();
  make(t, TokenKind::error, open, text_.size());
}

// Inlined into next(): one call a token, not two.
[[gnu::always_inline]] inline void Lexer::scan_token(Token& t) {
  const std::size_t begin = pos_;
  if (pos_ >= text_.size()) return make(t, TokenKind::eof, pos_, pos_);
  char c = text_[pos_];
  // `:version 2.1-beta`: the original library takes any non-blank token there.
  if (after_version_key_ && c != ':' && lexical::is_version_char(c)) {
    while (pos_ < text_.size() && lexical::is_version_char(text_[pos_])) ++pos_;
    return make(t, TokenKind::name, begin, pos_);
  }
  if (c == '(') {
    if (after_comment_key_) return lex_free_text(t, pos_);
    ++pos_;
    return make(t, TokenKind::lparen, begin, pos_);
  }
  if (c == ')') {
    ++pos_;
    return make(t, TokenKind::rparen, begin, pos_);
  }
  if (c == ':') {
    std::size_t end = scan::name_end(text_, pos_ + 1);
    if (end > pos_ + 1) {
      pos_ = end;
      make(t, TokenKind::keyword, begin, end);
      t.text = std::string_view(text_.data() + begin + 1, end - begin - 1);
      return;
    }
  }
  if (is_digit(c) || ((c == '-' || c == '+') && pos_ + 1 < text_.size() && is_digit(text_[pos_ + 1]))) {
    std::size_t end = scan::number_end(text_, pos_);
    // A number glued to name characters (`4.5.6`, `12ab`, `5.`) is one malformed token.
    std::size_t junk = end;
    while (junk < text_.size() && is_name_char(text_[junk])) ++junk;
    pos_ = junk;
    if (junk != end) {
      diagnostics_.report(diag::malformed_number(at(begin, junk), text_.substr(begin, junk - begin)));
      return make(t, TokenKind::error, begin, junk);
    }
    return make(t, TokenKind::number, begin, end);
  }
  if (std::size_t end = scan::name_end(text_, pos_); end > pos_) {
    // A bad byte or a non-ASCII letter inside a word (`kic\0ker`, `réceiver`)
    // makes the whole word one error token, reported once.
    std::size_t word_end = end;
    std::size_t bad = std::string_view::npos;
    while (word_end < text_.size()) {
      auto byte = static_cast<unsigned char>(text_[word_end]);
      if (is_name_char(static_cast<char>(byte)) && byte != '.') {
        ++word_end;
      } else if (byte == 0 || byte >= 0x80) {
        if (bad == std::string_view::npos) bad = word_end;
        word_end += std::max<std::size_t>(1, byte == 0 ? 1 : utf8_sequence(text_, word_end));
      } else {
        break;
      }
    }
    if (bad != std::string_view::npos) {
      pos_ = word_end;
      std::size_t n = utf8_sequence(text_, bad);
      if (text_[bad] == '\0' || n == 0) {
        report_bad_byte(bad);
      } else {
        diagnostics_.report(diag::unexpected_character(at(bad, bad + n), text_.substr(bad, n)));
      }
      return make(t, TokenKind::error, begin, word_end);
    }
    pos_ = end;
    return make(t, TokenKind::name, begin, end);
  }
  if (std::size_t end = match(grammar::op, text_, pos_); end > pos_) {
    pos_ = end;
    return make(t, TokenKind::op, begin, end);
  }
  if (c == '"') {
    std::size_t end = text_.find_first_of("\"\n", pos_ + 1);
    end = (end == std::string_view::npos || text_[end] == '\n') ? std::min(end, text_.size()) : end + 1;
    pos_ = end;
    diagnostics_.report(diag::quoted_string(at(begin, end)));
    return make(t, TokenKind::error, begin, end);
  }
  // Anything else: one character (a whole UTF-8 sequence if valid).
  std::size_t n = std::max<std::size_t>(1, utf8_sequence(text_, pos_));
  pos_ += n;
  diagnostics_.report(diag::unexpected_character(at(begin, pos_), printable(text_.substr(begin, n))));
  return make(t, TokenKind::error, begin, pos_);
}

Token Lexer::next() {
  Token t;
  next(t);
  return t;
}

void Lexer::next(Token& t) {
  // Every field of `t` is set here: the parser lexes into its current token.
  SourceRange comments{};
  {
    // One blank between tokens is the common case: no call for it.
    const char* const data = text_.data();
    const std::size_t size = text_.size();
    std::size_t pos = pos_;
    while (pos < size && data[pos] == ' ') ++pos;
    pos_ = pos;
    if (pos < size && needs_skip(data[pos])) skip_space_and_comments(comments);
  }
  const std::size_t line_begin = line_begin_;
  const bool first_on_line = !token_on_line_;
  scan_token(t);
  if (t.kind == TokenKind::keyword) {
    after_comment_key_ = t.text == "comment";
    after_version_key_ = t.text == "version";
  } else {
    after_comment_key_ = false;
    after_version_key_ = false;
  }
  t.comments = comments;
  t.prev_end = prev_end_;
  t.line_start = first_on_line;
  t.column = static_cast<std::uint32_t>(t.range.begin - line_begin + 1);
  token_on_line_ = true;
  if (t.kind != TokenKind::eof) prev_end_ = t.range.end;
}

}  // namespace setplay::sexpr
