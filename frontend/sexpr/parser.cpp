#include "parser.hpp"

#include <cstdlib>

#include <algorithm>
#include <cctype>

#include <fmt/format.h>

#include "../common/number_value.hpp"
#include "setplay/diagnostics/suggest.hpp"

namespace setplay::sexpr {

namespace {
constexpr std::size_t kNone = static_cast<std::size_t>(-1);
constexpr std::size_t kMaxEnclosingNotes = 3;
}  // namespace

Parser::Parser(std::string_view text, FileId file, DiagnosticEngine& diagnostics, const ReadOptions& options)
    : lexer_(text, file, diagnostics), file_(file), diagnostics_(diagnostics), options_(options) {
  lexer_.next(tok_);
}

void Parser::advance_slow() {
  if (tok_.has_comments()) {
    ir::Comments& sink = sinks_.empty() ? orphan_comments_ : *sinks_.back();
    note_spelling(ir::SpellingNote::Kind::line_comment, lexer_.first_comment(tok_));
    lexer_.comments(tok_, sink);
    tok_.comments = {};
  }
  if (tok_.kind == TokenKind::eof) return;
  if (tok_.kind == TokenKind::free_text) last_free_text_ = tok_;
  if (peeked_) {
    tok_ = *peeked_;
    peeked_.reset();
  } else {
    lexer_.next(tok_);
  }
}

std::string_view Parser::peek_head() const {
  if (tok_.kind != TokenKind::lparen) return {};
  if (!peeked_) lexer_.next(peeked_.emplace());
  if (peeked_->kind == TokenKind::name || (peeked_->kind == TokenKind::op && peeked_->text == "+")) {
    return peeked_->text;
  }
  return {};
}

void Parser::note_spelling(ir::SpellingNote::Kind kind, SourceRange range, std::string_view form) {
  if (spelling_ != nullptr) spelling_->push_back({kind, range, std::string(form)});
}

std::string Parser::found() const {
  switch (tok_.kind) {
    case TokenKind::number: return fmt::format("the number `{}`", tok_.text);
    case TokenKind::name: return fmt::format("the name `{}`", tok_.text);
    case TokenKind::keyword: return fmt::format("the keyword `:{}`", tok_.text);
    case TokenKind::op: return fmt::format("`{}`", tok_.text);
    case TokenKind::lparen: {
      auto head = peek_head();
      if (head.empty()) return "`(`";
      Items kind = kind_of_head(head);
      if (kind == Items::none) return fmt::format("`({} ...)`", head);
      return fmt::format("the {} `({} ...)`", noun(kind), head);
    }
    default: return std::string(describe(tok_.kind));
  }
}

std::string Parser::quoted() const {
  if (tok_.kind == TokenKind::lparen) {
    auto head = peek_head();
    return head.empty() ? "`(`" : fmt::format("`({} ...)`", head);
  }
  if (tok_.kind == TokenKind::keyword) return fmt::format("`:{}`", tok_.text);
  if (tok_.kind == TokenKind::eof || tok_.kind == TokenKind::free_text) return std::string(describe(tok_.kind));
  return fmt::format("`{}`", tok_.text);
}

bool Parser::at_value_end() const {
  return tok_.kind == TokenKind::rparen || tok_.kind == TokenKind::keyword || tok_.kind == TokenKind::eof;
}

void Parser::skip_balanced(std::size_t depth) {
  // Iterative: a million nested `(` must not recurse.
  SourceRange outermost = tok_.range;
  do {
    if (tok_.kind == TokenKind::lparen) {
      ++depth;
    } else if (tok_.kind == TokenKind::rparen) {
      --depth;
    } else if (tok_.kind == TokenKind::eof) {
      if (skipped_open_ == 0) skipped_paren_ = outermost;
      skipped_open_ += depth;
      return;
    }
    advance();
  } while (depth > 0);
}

void Parser::skip_datum() {
  if (tok_.kind == TokenKind::lparen) {
    skip_balanced();
  } else if (tok_.kind != TokenKind::eof) {
    advance();
  }
}

std::optional<Parser::Form> Parser::open(Items items, std::span<const KeySpec> keys) {
  SourceRange paren = tok_.range;
  if (open_.size() >= options_.max_depth) {
    report(diag::nesting_too_deep(loc(paren), options_.max_depth));
    skip_balanced();
    return std::nullopt;
  }
  advance();
  bool head_ok = tok_.kind == TokenKind::name || (tok_.kind == TokenKind::op && tok_.text == "+");
  if (!head_ok) {
    report(diag::missing_head(loc(paren)));
    skip_balanced(1);  // the rest of this form, whose `(` is already consumed
    if (skipped_open_ > 0 && skipped_paren_.begin > paren.begin) skipped_paren_ = paren;
    return std::nullopt;
  }
  if (tok_.range.begin != paren.end) note_spelling(ir::SpellingNote::Kind::space_after_paren, paren);
  Form form{open_.size(), tok_.text, paren, tok_.range};
  // The blamed range of an unclosed form is its `(head`.
  open_.push_back({tok_.text, {paren.begin, tok_.range.end}, items, keys});
  advance();
  return form;
}

bool Parser::more(const Form& form) {
  if (close_to_ != kNone && close_to_ <= form.index) return false;
  if (stopped()) return false;
  return tok_.kind != TokenKind::rparen && tok_.kind != TokenKind::eof;
}

std::uint32_t Parser::close(const Form& form) {
  std::uint32_t end = tok_.prev_end;
  if (close_to_ != kNone && close_to_ <= form.index) {
    if (close_to_ == form.index) close_to_ = kNone;
  } else if (tok_.kind == TokenKind::rparen) {
    end = tok_.range.end;
    advance();
  } else if (tok_.kind == TokenKind::eof && !stopped()) {
    report_unclosed_at_eof();
  } else {
    // Stopped early (error cap): unwind quietly.
    while (more(form)) skip_datum();
    if (tok_.kind == TokenKind::rparen) advance();
  }
  open_.resize(form.index);
  return end;
}

std::uint32_t Parser::close_strict(const Form& form, std::string_view what) {
  while (more(form)) {
    if (recover_unclosed(form)) break;
    if (tok_.kind != TokenKind::error) {
      report(diag::unexpected_argument(loc(tok_.range), fmt::format("{} {}", what, quoted()), form.head));
    }
    skip_datum();
  }
  return close(form);
}

bool Parser::reopen_after_extra_paren(const Form& list, Items items, SourceRange closing) {
  // Past the error cap close() unwinds without consuming a `)`: reopening
  // then would read nothing and close again, for ever (found by fuzzing).
  if (stopped()) return false;
  if (kind() != TokenKind::lparen || open_.empty() || open_.size() != list.index) return false;
  const OpenForm& owner = open_.back();
  bool keyword_position = owner.items == Items::none && !owner.keys.empty();
  if (!keyword_position || !head_fits(items, peek_head()) || tok_.text.empty()) return false;
  if (closing.end == closing.begin || tok_.prev_end != closing.end) return false;
  std::string_view what = noun(items);
  auto d = diag::extra_close_paren(loc(closing), list.head, fmt::format("its last {}", what));
  d.note(loc(SourceRange{tok_.range.begin, peeked_->range.end}),
         fmt::format("this {} belongs in the `{}`", what, list.head));
  d.fix(loc(closing), "");
  report(std::move(d));
  open_.push_back({list.head, {list.paren.begin, list.head_range.end}, items, {}});
  return true;
}

bool Parser::report_runaway_free_text() {
  // A `:comment (` whose `)` is missing ends at some later `)` and takes in
  // the forms after it; the text then holds keywords or forms on later lines.
  if (!last_free_text_) return false;
  std::string_view text = last_free_text_->text;
  std::size_t first_break = text.find('\n');
  if (first_break == std::string_view::npos) return false;
  bool holds_forms = false;
  for (std::size_t i = first_break; i != std::string_view::npos && !holds_forms; i = text.find('\n', i + 1)) {
    std::size_t j = text.find_first_not_of(" \t\r", i + 1);
    holds_forms = j != std::string_view::npos && j + 1 < text.size() && (text[j] == ':' || text[j] == '(') &&
                  std::isalpha(static_cast<unsigned char>(text[j + 1])) != 0;
  }
  if (!holds_forms) return false;
  SourceRange open{last_free_text_->range.begin, last_free_text_->range.begin + 1};
  std::uint32_t line_end = last_free_text_->range.begin + 1 + static_cast<std::uint32_t>(first_break);
  while (line_end > open.end && (text[line_end - open.end - 1] == ' ' || text[line_end - open.end - 1] == '\r')) {
    --line_end;
  }
  auto d = diag::runaway_free_text(loc(open));
  d.note(loc(SourceRange{last_free_text_->range.end - 1, last_free_text_->range.end}),
         "the text only ends at this `)`, taking in the forms before it");
  d.fix(loc(SourceRange{line_end, line_end}), ")");
  report(std::move(d));
  return true;
}

void Parser::report_unclosed_at_eof() {
  if (eof_reported_ || (open_.empty() && skipped_open_ == 0)) return;
  if (lexer_.unterminated_text() || report_runaway_free_text()) {
    eof_reported_ = true;  // the runaway text explains the missing `)`s
    return;
  }
  const bool skipped_only = open_.empty();
  std::string_view head = skipped_only ? std::string_view("(") : open_.back().head;
  auto d = diag::unclosed_form(loc(skipped_only ? skipped_paren_ : open_.back().paren), head);
  d.note(loc(SourceRange{tok_.range.begin, tok_.range.begin}), "the file ends here");
  std::size_t shown = 0;
  for (std::size_t i = skipped_only ? 0 : open_.size() - 1; i-- > 0;) {
    if (shown++ == kMaxEnclosingNotes) {
      d.note(Location{}, fmt::format("{} more enclosing forms are not closed either", i + 1));
      break;
    }
    d.note(loc(open_[i].paren), fmt::format("enclosing `{}` form is not closed either", open_[i].head));
  }
  std::uint32_t at = tok_.prev_end;
  std::size_t missing = open_.size() + skipped_open_;
  constexpr std::size_t kMaxInsertShown = 16;
  if (missing <= kMaxInsertShown) {
    d.fix(loc(SourceRange{at, at}), std::string(missing, ')'));
  } else {
    d.note(Location{}, fmt::format("{} forms are open at the end of the file", missing));
  }
  report(std::move(d));
  eof_reported_ = true;
}

std::optional<std::size_t> Parser::enclosing_fit(std::size_t innermost, bool keyword, std::string_view word) const {
  for (std::size_t i = innermost; i-- > 0;) {
    const OpenForm& f = open_[i];
    bool fits = keyword ? std::any_of(f.keys.begin(), f.keys.end(), [&](const KeySpec& k) { return k.name == word; })
                        : head_fits(f.items, word);
    if (fits) return i;
  }
  return std::nullopt;
}

bool Parser::recover_unclosed(std::size_t innermost) {
  bool keyword = tok_.kind == TokenKind::keyword;
  if (!keyword && tok_.kind != TokenKind::lparen) return false;
  std::string_view word = keyword ? tok_.text : peek_head();
  if (word.empty()) return false;
  if (open_.empty() || innermost != open_.size() - 1) return false;
  auto fit = enclosing_fit(innermost, keyword, word);
  if (!fit) return false;

  // Forms (*fit, innermost] were meant to end before this token.
  std::size_t first_closed = *fit + 1;
  const OpenForm& left_open = open_[first_closed];
  std::size_t missing = open_.size() - first_closed;
  std::uint32_t at = tok_.prev_end;
  auto d = diag::unclosed_form(loc(left_open.paren), left_open.head);
  d.note(loc(keyword ? tok_.range : SourceRange{tok_.range.begin, tok_.range.begin + 1}),
         fmt::format("`{}{}` belongs to the enclosing `{}`, so `{}` must end before it",
                     keyword ? ":" : "(", word, open_[*fit].head, left_open.head));
  d.fix(loc(SourceRange{at, at}), std::string(missing, ')'));
  report(std::move(d));
  close_to_ = first_closed;
  return true;
}

void Parser::reject(std::string_view expected) {
  if (!open_.empty() && recover_unclosed(open_.size() - 1)) return;
  if (tok_.kind == TokenKind::rparen || tok_.kind == TokenKind::eof) {
    report(diag::wrong_value_kind(loc(tok_.range), expected, found()));
    return;  // the enclosing form's `)` is not ours to consume
  }
  if (tok_.kind != TokenKind::error) report(diag::wrong_value_kind(loc(tok_.range), expected, found()));
  skip_datum();
}

std::optional<std::string_view> Parser::expect_form(Items items) {
  std::string_view what = noun(items);
  // Only a message needs "an action": not made for every form read.
  auto article = [what] {
    bool vowel = what.front() == 'a' || what.front() == 'e' || what.front() == 'i' || what.front() == 'o' ||
                 what.front() == 'u';
    return std::string(vowel ? "an " : "a ") + std::string(what);
  };
  if (tok_.kind != TokenKind::lparen) {
    reject(article());
    return std::nullopt;
  }
  std::string_view head = peek_head();
  if (head.empty()) {
    open(items);  // reports the missing head and skips the form
    return std::nullopt;
  }
  if (head_fits(items, head)) return head;
  if (!open_.empty() && recover_unclosed(open_.size() - 1)) return std::nullopt;
  Items other = kind_of_head(head);
  SourceRange head_range = peeked_->range;
  if (other != Items::none && other != items) {
    report(diag::wrong_value_kind(loc(head_range), article(), found()));
  } else {
    auto d = diag::unknown_form(loc(head_range), what, head);
    if (auto near = nearest(head, heads(items))) {
      d.message += fmt::format("; did you mean `{}`?", *near);
      d.fix(loc(head_range), std::string(*near));
    }
    report(std::move(d));
  }
  skip_datum();
  return std::nullopt;
}

// ------------------------------------------------------------ keyword args

KeywordArgs::KeywordArgs(Parser& parser, const Parser::Form& form, std::span<const KeySpec> keys)
    : parser_(parser), form_(form), keys_(keys) {
  // A programming error (a form declared with too many keywords), caught in
  // every build type: seen_ is indexed by keyword.
  if (keys.size() > kMaxKeys) std::abort();
}

bool KeywordArgs::accepts(std::string_view key) const {
  return std::any_of(keys_.begin(), keys_.end(), [&](const KeySpec& k) { return k.name == key; });
}

bool Parser::reopen_for_keyword(const Form& form, SourceRange closing) {
  if (kind() != TokenKind::keyword || open_.size() != form.index || open_.empty()) return false;
  const OpenForm& owner = open_.back();
  // Only where a keyword cannot stand: in a list, or where the enclosing form
  // does not take it.
  bool owner_takes = std::any_of(owner.keys.begin(), owner.keys.end(),
                                 [&](const KeySpec& k) { return k.name == tok_.text; });
  if (owner_takes) return false;
  auto d = diag::extra_close_paren(loc(closing), form.head, fmt::format("its `:{}`", tok_.text));
  d.note(loc(tok_.range), fmt::format("`:{}` belongs to this `{}`", tok_.text, form.head));
  d.fix(loc(closing), "");
  report(std::move(d));
  open_.push_back({form.head, {form.paren.begin, form.head_range.end}, Items::none, {}});
  return true;
}

std::optional<std::size_t> KeywordArgs::next() {
  Parser& p = parser_;
  if (closed_) return std::nullopt;
  for (;;) {
    if (!p.more(form_)) {
      // Close here, so that a keyword of ours right after the `)` can be
      // recognised as following one `)` too many.
      bool at_paren = p.kind() == TokenKind::rparen;
      end_ = p.close(form_);
      if (at_paren && p.kind() == TokenKind::keyword && accepts(p.tok().text)) {
        auto it = std::find_if(keys_.begin(), keys_.end(), [&](const KeySpec& k) { return k.name == p.tok().text; });
        if (!seen(static_cast<std::size_t>(it - keys_.begin())) &&
            p.reopen_for_keyword(form_, SourceRange{end_ - 1, end_})) {
          p.open_.back().keys = keys_;
          continue;
        }
      }
      closed_ = true;
      return std::nullopt;
    }
    const Token& t = p.tok();
    if (t.kind == TokenKind::error) {
      p.advance();
      continue;
    }
    if (t.kind != TokenKind::keyword) {
      if (p.recover_unclosed(form_)) return std::nullopt;
      p.report(diag::expected_keyword(p.loc(t.range), form_.head, p.found()));
      p.skip_datum();
      continue;
    }
    auto it = std::find_if(keys_.begin(), keys_.end(), [&](const KeySpec& k) { return k.name == t.text; });
    if (it == keys_.end()) {
      if (p.recover_unclosed(form_)) return std::nullopt;
      // A key the form already gave is no candidate: suggesting it would
      // only turn the misspelling into a repeated key.
      std::vector<std::string_view> names;
      for (std::size_t i = 0; i < keys_.size(); ++i) {
        if (!seen(i)) names.push_back(keys_[i].name);
      }
      auto d = diag::unknown_keyword(p.loc(t.range), fmt::format(":{}", t.text), form_.head);
      auto near = nearest(t.text, names);
      if (near) {
        d.message += fmt::format("; did you mean `:{}`?", *near);
        d.fix(p.loc(t.range), fmt::format(":{}", *near));
      }
      p.report(std::move(d));
      // Recover as if the suggestion had been written, so that the form is
      // not also reported for lacking that keyword.
      it = near ? std::find_if(keys_.begin(), keys_.end(), [&](const KeySpec& k) { return k.name == *near; })
                : keys_.end();
      if (it == keys_.end() || seen(static_cast<std::size_t>(it - keys_.begin()))) {
        p.advance();
        if (!p.at_value_end()) p.skip_datum();
        continue;
      }
    }
    auto index = static_cast<std::size_t>(it - keys_.begin());
    if (seen(index)) {
      p.report(diag::repeated_keyword(p.loc(t.range), fmt::format(":{}", t.text), form_.head)
                   .note(p.loc(key_ranges_[index]), "first given here"));
      p.advance();
      if (!p.at_value_end()) p.skip_datum();
      continue;
    }
    seen_ |= 1U << index;
    key_ranges_[index] = t.range;
    if (index < last_index_ && !misorder_noted_) {
      p.note_spelling(ir::SpellingNote::Kind::key_out_of_order, t.range, form_.head);
      misorder_noted_ = true;
    }
    last_index_ = std::max(last_index_, index);
    SourceRange key = t.range;
    p.advance();
    if (p.at_value_end()) {
      p.report(diag::missing_value(p.loc(key), fmt::format(":{}", keys_[index].name)));
      continue;
    }
    return index;
  }
}

std::uint32_t KeywordArgs::finish() {
  // A caller that stops early (recovery) leaves the form to close here.
  std::uint32_t end = closed_ ? end_ : parser_.close(form_);
  closed_ = true;
  // A form cut short by the end of the file lacks keywords because of that.
  if (!parser_.stopped() && !parser_.truncated()) {
    for (std::size_t i = 0; i < keys_.size(); ++i) {
      if (keys_[i].required && !seen(i)) {
        parser_.report(diag::missing_keyword(parser_.loc(form_.head_range), form_.head,
                                             fmt::format(":{}", keys_[i].name)));
      }
    }
  }
  return end;
}

// ------------------------------------------------------------ scalars

// The token's value, or nothing once the refusal is reported.
template <typename IrValue, typename Checked>
std::optional<IrValue> Parser::take_number(Checked checked) {
  const SourceRange range = tok_.range;
  auto* refusal = std::get_if<Diagnostic>(&checked);
  if (refusal != nullptr) report(std::move(*refusal));
  advance();
  if (refusal != nullptr) return std::nullopt;
  return IrValue{std::get<0>(checked), range};
}

std::optional<ir::Number> Parser::number(What what, bool non_negative) {
  if (tok_.kind != TokenKind::number) {
    if (tok_.kind != TokenKind::error) report(diag::wrong_value_kind(loc(tok_.range), fmt::format("a number for {}", what.str()), found()));
    skip_datum();
    return std::nullopt;
  }
  return take_number<ir::Number>(lexical::number_value(tok_.text, loc(tok_.range), what, non_negative));
}

std::optional<ir::Integer> Parser::integer(What what, std::int64_t min, std::int64_t max) {
  if (tok_.kind != TokenKind::number) {
    if (tok_.kind != TokenKind::error) report(diag::wrong_value_kind(loc(tok_.range), fmt::format("an integer for {}", what.str()), found()));
    skip_datum();
    return std::nullopt;
  }
  return take_number<ir::Integer>(lexical::integer_value(tok_.text, loc(tok_.range), what, min, max));
}

std::optional<std::string> Parser::name_value(What what) {
  if (tok_.kind != TokenKind::name) {
    if (tok_.kind != TokenKind::error) report(diag::wrong_value_kind(loc(tok_.range), fmt::format("a name for {}", what.str()), found()));
    skip_datum();
    return std::nullopt;
  }
  std::string text(tok_.text);
  advance();
  return text;
}

// ------------------------------------------------------------ playbook

ir::Playbook Parser::playbook() {
  ir::Playbook book;
  book.file = file_;
  book.trailing_comments = each_setplay([&](ir::Setplay&& sp) { book.setplays.push_back(std::move(sp)); });
  return book;
}

ir::Comments Parser::each_setplay(const SetplayHandler& handle) {
  while (tok_.kind != TokenKind::eof && !stopped()) {
    if (tok_.kind == TokenKind::lparen && peek_head() == "setplay") {
      if (auto sp = setplay()) handle(std::move(*sp));
      continue;
    }
    if (tok_.kind == TokenKind::rparen) {
      report(diag::stray_close_paren(loc(tok_.range)));
      advance();
      continue;
    }
    if (tok_.kind == TokenKind::lparen && !peek_head().empty()) {
      auto d = diag::expected_setplay(loc(peeked_->range), found());
      constexpr std::string_view kTop[] = {"setplay"};
      if (auto near = nearest(peek_head(), kTop)) {
        d.message += "; did you mean `setplay`?";
        d.fix(loc(peeked_->range), "setplay");
      }
      report(std::move(d));
    } else if (tok_.kind != TokenKind::error && !(tok_.kind == TokenKind::lparen)) {
      report(diag::expected_setplay(loc(tok_.range), found()));
    }
    if (tok_.kind == TokenKind::lparen && peek_head().empty()) {
      open(Items::none);  // reports the missing head, skips the form
      continue;
    }
    skip_datum();
  }
  if (!stopped()) report_unclosed_at_eof();  // forms a skip left open
  advance();  // hands the comments before EOF to the orphan list
  return std::move(orphan_comments_);
}

}  // namespace setplay::sexpr
