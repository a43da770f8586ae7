// Recursive descent over tokens, building the IR directly. The machinery of
// the syntax lives here (token stream, open-form stack, keyword arguments,
// recovery); the constructs are read by forms/read_*.hpp through the form
// cursor (cursor.hpp), entered from read_forms.cpp and read_geometry.cpp.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "../forms/comment_sink.hpp"
#include "forms.hpp"
#include "lexer.hpp"
#include "../common/what.hpp"
#include "setplay/frontend/read.hpp"

namespace setplay::sexpr {

using lexical::What;

// A keyword's row in the language table (its XML spelling is not read here).
using KeySpec = syntax::Key;
using syntax::FormId;
// A form's keys in the s-expression syntax (setplay/syntax/forms.def).
constexpr std::span<const KeySpec> keys_of(FormId id) { return syntax::keys(id, syntax::Syntax::sexpr); }

class Parser {
 public:
  Parser(std::string_view text, FileId file, DiagnosticEngine& diagnostics, const ReadOptions& options);

  ir::Playbook playbook();
  // Hands each setplay to `handle` as soon as it is read and keeps none;
  // returns the comments after the last form.
  ir::Comments each_setplay(const SetplayHandler& handle);

  // --- forms: each reads one construct at the current token ---
  std::optional<ir::Setplay> setplay();
  std::optional<ir::Participation> participation();
  std::optional<ir::Action> action();
  std::optional<ir::Condition> condition();
  std::optional<ir::PlayerRef> player_ref(bool in_players_list = false);
  std::optional<ir::PlayerList> player_list(What key, bool in_players_list = false);
  std::optional<ir::Point> point();
  std::optional<ir::Region> region();
  std::optional<ir::Object> object();
  std::optional<ir::DecimalValue> decimal(What what);
  std::optional<ir::IntegerValue> integer_value(What what);
  std::optional<ir::Number> number(What what, bool non_negative);
  std::optional<ir::Integer> integer(What what, std::int64_t min, std::int64_t max);
  template <typename IrValue, typename Checked>
  std::optional<IrValue> take_number(Checked checked);
  std::optional<std::string> name_value(What what);

  // --- an open form `(head ...` on the stack ---
  struct Form {
    std::size_t index = 0;
    std::string_view head;
    SourceRange paren;       // the `(`
    SourceRange head_range;  // the head word
    SourceRange range(std::uint32_t end) const { return {paren.begin, end}; }
  };

  // At `(`: consumes it and the head word and pushes the form. On a missing
  // head or too deep a nesting, reports, skips the form and returns nothing.
  std::optional<Form> open(Items items, std::span<const KeySpec> keys = {});
  // True while another element of `form` follows (not `)`, not end of file,
  // not closed by recovery).
  bool more(const Form& form);
  // Consumes the `)` of `form` (or accepts that recovery or EOF closed it) and
  // returns the end of the form's range.
  std::uint32_t close(const Form& form);
  // Reports every remaining element of `form` as unexpected, then closes it.
  std::uint32_t close_strict(const Form& form, std::string_view what = "argument");
  // Skips the current token, or the whole form if it is `(`.
  void skip_datum();
  // The head word after the current `(`, without consuming anything (it fills
  // the one-token look-ahead, hence const over mutable members).
  std::string_view peek_head() const;

  // A `(` or keyword that does not belong where it stands but fits an
  // enclosing form means `)`s are missing: report, close up to there.
  bool recover_unclosed(const Form& form) { return recover_unclosed(form.index); }
  bool recover_unclosed(std::size_t innermost);

  // Called right after `list` was closed: if an item that fits `items` follows
  // in a keyword position, the `)` was one too many. Reports it and reopens
  // `list`, so that its remaining items are read into it.
  bool reopen_after_extra_paren(const Form& list, Items items, SourceRange closing);

  // For a list where one element is accepted without `(list ...)`:
  // calls `item` once per element; returns false if the list could not be read.
  template <typename F>
  bool list_of(Items items, What key, bool allow_empty, bool& bare_single, SourceRange& range, F item);

  // --- tokens and diagnostics ---
  const Token& tok() const { return tok_; }
  TokenKind kind() const { return tok_.kind; }
  // Moves to the next token. Inline for the common case (no comments to
  // hand on, no look-ahead, not at the end or after free text): a call less
  // for every token.
  void advance() {
    if (tok_.has_comments() || peeked_ || tok_.kind == TokenKind::eof || tok_.kind == TokenKind::free_text) {
      advance_slow();
    } else {
      lexer_.next(tok_);
    }
  }
  Location loc(SourceRange range) const { return {file_, range, Precision::column}; }
  // Once the end of the file has been reported as cutting forms short,
  // anything else the reader finds is a consequence and is not reported.
  void report(Diagnostic d) {
    if (!eof_reported_) diagnostics_.report(std::move(d));
  }
  std::string found() const;   // "the name `x`", "the action `(shoot ...)`"
  std::string quoted() const;  // "`x`", "`(shoot ...)`"
  bool at_value_end() const;  // `)`, a keyword or the end of the file
  bool stopped() const { return diagnostics_.limit_reached(); }
  bool truncated() const { return eof_reported_; }
  std::size_t error_count() const { return diagnostics_.error_count(); }
  ir::Comments take_comments() {
    ir::Comments taken;
    if (tok_.has_comments()) {
      note_spelling(ir::SpellingNote::Kind::line_comment, lexer_.first_comment(tok_));
      lexer_.comments(tok_, taken);
      tok_.comments = {};
    }
    return taken;
  }
  // Reports that the current token is not `expected` (unless it reveals a
  // missing `)`) and skips it.
  void reject(std::string_view expected);
  // Checks that the current token opens a form of `items`; otherwise rejects
  // it. Returns the head.
  std::optional<std::string_view> expect_form(Items items);
  void note_spelling(ir::SpellingNote::Kind kind, SourceRange range, std::string_view form = {});

  using CommentSink = forms::CommentSink<Parser>;
  void push_sink(ir::Comments& comments) { sinks_.push_back(&comments); }
  void pop_sink() { sinks_.pop_back(); }

 private:
  friend class KeywordArgs;
  struct OpenForm {
    std::string_view head;
    SourceRange paren;
    Items items;
    std::span<const KeySpec> keys;
  };

  void advance_slow();
  void report_unclosed_at_eof();
  bool report_runaway_free_text();
  // Skips a balanced form from the current `(`; `depth` forms are already open.
  void skip_balanced(std::size_t depth = 0);
  friend class KeywordArgs;
  // The form was closed by `)` but a keyword it takes follows: that `)` was
  // one too many. Reports it and reopens the form.
  bool reopen_for_keyword(const Form& form, SourceRange closing);
  std::optional<std::size_t> enclosing_fit(std::size_t innermost, bool keyword, std::string_view word) const;

  mutable Lexer lexer_;  // peek_head() reads ahead
  FileId file_;
  DiagnosticEngine& diagnostics_;
  ReadOptions options_;
  Token tok_;
  mutable std::optional<Token> peeked_;
  std::vector<OpenForm> open_;
  std::size_t close_to_ = static_cast<std::size_t>(-1);  // forms at this index and above are closed
  bool eof_reported_ = false;
  std::size_t skipped_open_ = 0;    // forms a skip left open at the end of the file
  SourceRange skipped_paren_;       // the outermost of them
  std::optional<Token> last_free_text_;
  std::vector<ir::Comments*> sinks_;
  std::vector<ir::SpellingNote>* spelling_ = nullptr;  // of the setplay being read
  ir::Comments orphan_comments_;  // comments outside any setplay
  friend class SpellingScope;

 public:
  // Routes spelling notes to the setplay being read.
  class SpellingScope {
   public:
    SpellingScope(Parser& parser, std::vector<ir::SpellingNote>& notes) : parser_(parser) {
      parser_.spelling_ = &notes;
    }
    ~SpellingScope() { parser_.spelling_ = nullptr; }
    SpellingScope(const SpellingScope&) = delete;
    SpellingScope& operator=(const SpellingScope&) = delete;

   private:
    Parser& parser_;
  };
};

// Reads the keyword arguments of one form, in any order, reporting unknown,
// repeated and missing keywords.
class KeywordArgs {
 public:
  KeywordArgs(Parser& parser, const Parser::Form& form, std::span<const KeySpec> keys);
  // The index (in `keys`) of the next keyword, positioned at its value;
  // nothing at the end of the form.
  std::optional<std::size_t> next();
  // Reports missing required keywords and closes the form; returns its end.
  std::uint32_t finish();
  bool seen(std::size_t index) const { return (seen_ >> index & 1U) != 0; }
  bool accepts(std::string_view key) const;
  SourceRange key_range(std::size_t index) const { return seen(index) ? key_ranges_[index] : SourceRange{}; }

 private:
  Parser& parser_;
  const Parser::Form& form_;
  std::span<const KeySpec> keys_;
  // Fixed room instead of a vector: one allocation less for every form read.
  // A bit a key for "given", so that a form starts with one word to clear;
  // key_ranges_[i] holds only once bit i is set.
  static constexpr std::size_t kMaxKeys = 16;
  std::uint32_t seen_ = 0;
  std::array<SourceRange, kMaxKeys> key_ranges_;
  std::size_t last_index_ = 0;
  bool misorder_noted_ = false;
  bool closed_ = false;
  std::uint32_t end_ = 0;
};

template <typename F>
bool Parser::list_of(Items items, What key, bool allow_empty, bool& bare_single, SourceRange& range,
                     F item) {
  if (kind() == TokenKind::lparen && peek_head() == "list") {
    auto form = open(items);
    if (!form) return false;
    std::size_t count = 0;
    do {
      while (more(*form)) {
        item();  // an element that fails reports its own error and is skipped
        ++count;
      }
      range = form->range(close(*form));
    } while (reopen_after_extra_paren(*form, items, {range.end - 1, range.end}));
    if (count == 0 && !allow_empty) {
      report(diag::empty_list(loc(range), key.str()));
      return false;
    }
    return true;
  }
  bare_single = true;
  range.begin = tok_.range.begin;
  if (spelling_ != nullptr) note_spelling(ir::SpellingNote::Kind::list_omitted, tok_.range, key.str());
  bool ok = item();
  range.end = tok_.prev_end;
  return ok;
}

}  // namespace setplay::sexpr
