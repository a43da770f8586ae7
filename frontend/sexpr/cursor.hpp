// The form cursor (forms/cursor.hpp) over the token stream: a form is read
// at the parser's current token, with the parser's recovery; a form-level
// error points at the head word.
#pragma once

#include <optional>
#include <string>

#include "parser.hpp"

namespace setplay::sexpr {

class Cursor {
 public:
  explicit Cursor(Parser& parser) : p_(parser) {}
  Parser& parser() const { return p_; }

  Parser::CommentSink attach(ir::Comments& comments) {
    comments = p_.take_comments();
    return Parser::CommentSink(p_, comments);
  }
  std::optional<std::string_view> head(Items items) { return p_.expect_form(items); }
  std::optional<SourceRange> no_arguments() {
    auto form = p_.open(Items::none);
    if (!form) return std::nullopt;
    head_range_ = form->head_range;
    return form->range(p_.close_strict(*form));
  }
  template <typename F>
  std::optional<SourceRange> items(Items items, F item) {
    auto form = p_.open(items);
    if (!form) return std::nullopt;
    head_range_ = form->head_range;
    while (p_.more(*form)) {
      Cursor sub(p_);
      item(sub);
    }
    return form->range(p_.close(*form));
  }
  template <typename F>
  std::optional<SourceRange> positional(Items items, std::size_t n, std::string_view expected, F item) {
    auto form = p_.open(items);
    if (!form) return std::nullopt;
    std::size_t count = 0;
    for (; count < n && p_.more(*form); ++count) {
      Cursor sub(p_);
      item(count, sub);
    }
    const std::size_t errors = p_.error_count();
    SourceRange range = form->range(p_.close_strict(*form, items == Items::none ? "argument" : noun(items)));
    if (count < n) p_.report(diag::wrong_arity(p_.loc(form->head_range), form->head, expected, count));
    if (count < n || p_.error_count() != errors) return std::nullopt;  // too few, or more
    return range;
  }
  Location head_loc() const { return p_.loc(head_range_); }
  static std::string form_name(std::string_view head) { return std::string(head); }
  static std::string key_name(const KeySpec& key) { return fmt::format(":{}", key.name); }
  static std::string word_fix(std::string_view word) { return std::string(word); }
  // A player written without a form: a role name, or a number of our team.
  bool bare_player(std::optional<ir::PlayerRef>& out);
  // `(playerRole ...)` is never a bare name, in `:players` or not.
  static bool role_form_is_bare(bool /*declaring*/) { return false; }
  // A bare name where a point or region stands: a parameter.
  bool bare_param(std::optional<ir::ParamRef>& out);
  std::optional<ir::ParamRef> param_form(ir::ParamType type);
  static bool fits(Items items, std::string_view head) { return head_fits(items, head); }
  std::optional<ir::Point> pt();
  void report(Diagnostic d) { p_.report(std::move(d)); }
  std::size_t error_count() const { return p_.error_count(); }
  // Routes the spelling notes of a setplay (for the canonical writer's
  // round trip) to it while it is read.
  Parser::SpellingScope spelling_scope(std::vector<ir::SpellingNote>& notes) {
    return Parser::SpellingScope(p_, notes);
  }
  std::optional<ir::Action> action() { return p_.action(); }
  std::optional<ir::Participation> participation() { return p_.participation(); }

  // Positional arguments: a play mode; an operator and an integer.
  std::optional<ir::CondPlayMode> play_mode(SourceRange& range);
  std::optional<ir::Comparison> comparison(std::string_view head, SourceRange& range);

  class Keywords;

 private:
  Parser& p_;
  SourceRange head_range_;
};

class Cursor::Keywords {
 public:
  Keywords(Cursor& c, FormId id) : p_(c.p_), keys_(keys_of(id)), form_(p_.open(Items::none, keys_)) {
    if (form_) {
      c.head_range_ = form_->head_range;
      args_.emplace(p_, *form_, keys_);
    }
  }
  Keywords(const Keywords&) = delete;  // args_ refers to form_
  Keywords& operator=(const Keywords&) = delete;

  bool opened() const { return form_.has_value(); }
  std::optional<std::size_t> next() {
    auto key = args_->next();
    if (key) key_ = *key;
    return key;
  }
  bool finish() {
    range_ = form_->range(args_->finish());
    for (std::size_t i = 0; i < keys_.size(); ++i) {
      if (keys_[i].required && !args_->seen(i)) return false;
    }
    return true;
  }
  SourceRange range() const { return range_; }
  bool seen(std::size_t index) const { return args_->seen(index); }
  Location key_loc(std::size_t index) const { return p_.loc(args_->key_range(index)); }

  // The value of the current key.
  std::optional<ir::Region> region() { return p_.region(); }
  std::optional<ir::PlayerList> player_list(bool declaring = false) {
    return p_.player_list(What(keys_[key_].name, What::Style::plain_key), declaring);
  }
  std::optional<ir::IntegerValue> integer_value() { return p_.integer_value(key_what()); }
  std::optional<ir::DecimalValue> decimal() { return p_.decimal(key_what()); }
  std::optional<ir::Object> object() { return p_.object(); }
  std::optional<ir::Point> point() { return p_.point(); }
  std::optional<ir::Condition> condition() { return p_.condition(); }
  std::optional<ir::PlayerRef> player() { return p_.player_ref(); }
  std::optional<ir::Number> number(bool non_negative) { return p_.number(key_what(), non_negative); }
  std::optional<ir::Integer> integer(std::string_view what, std::int64_t min, std::int64_t max) {
    return p_.integer(what, min, max);
  }
  // A list of `items` (or a lone item): calls item(Cursor&) for each.
  template <typename F>
  bool list(Items items, bool allow_empty, bool& bare_single, SourceRange& range, F item) {
    return p_.list_of(items, What(keys_[key_].name, What::Style::plain_key), allow_empty, bare_single, range, [&] {
      Cursor sub(p_);
      return item(sub);
    });
  }
  std::optional<std::string> name_value(std::string_view what) { return p_.name_value(what); }
  SourceRange value_range() const { return p_.tok().range; }
  // `(list P...)` of `want` points: calls item(Cursor&) for each; where the
  // list stands, or nothing when there is no list (reported).
  template <typename F>
  std::optional<Location> point_list(std::size_t want, F item) {
    if (p_.kind() != TokenKind::lparen || p_.peek_head() != "list") {
      p_.reject(fmt::format("a `(list ...)` of {} points", want));
      return std::nullopt;
    }
    auto list = p_.open(Items::point);
    if (!list) return std::nullopt;
    while (p_.more(*list)) {
      Cursor sub(p_);
      item(sub);
    }
    p_.close(*list);
    return p_.loc(list->paren);
  }
  std::optional<ir::Integer> player_number();
  std::optional<std::string> name_value() { return p_.name_value(key_what()); }
  // A bare word of a closed set (a team, a ball-move type): its value; a
  // word or number outside the set is reported as `unknown`, anything else
  // as not `expected`.
  template <typename Parse, typename Unknown>
  auto word(Parse parse, Unknown unknown, std::string_view expected) -> decltype(parse(std::string_view{})) {
    if (p_.kind() == TokenKind::name) {
      if (auto value = parse(p_.tok().text)) {
        p_.advance();
        return value;
      }
    }
    if (p_.kind() == TokenKind::name || p_.kind() == TokenKind::number) {
      p_.report(unknown(p_.loc(p_.tok().range), p_.tok().text));
      p_.advance();
    } else {
      p_.reject(expected);
    }
    return std::nullopt;
  }

  // `:version`: a name or a number token.
  std::optional<std::string> version();
  // `:comment`: a parenthesised free text.
  std::optional<ir::FreeText> free_text();
  // `:steps`: a `(seq STEP...)`; calls item(Cursor&) for each step.
  template <typename F>
  void steps(F item);

  // The current key in a message: "`:id`".
  std::string what() const { return key_what().str(); }
  What key_what() const { return What(keys_[key_].name, What::Style::key); }

 private:

  Parser& p_;
  std::span<const KeySpec> keys_;
  std::optional<Parser::Form> form_;
  std::optional<KeywordArgs> args_;
  std::size_t key_ = 0;
  SourceRange range_;
};

template <typename F>
void Cursor::Keywords::steps(F item) {
  if (p_.kind() != TokenKind::lparen || p_.peek_head() != "seq") {
    p_.reject("a `(seq STEP...)` of steps");
    return;
  }
  auto seq = p_.open(Items::step);
  if (!seq) return;
  std::size_t count = 0;
  SourceRange range;
  do {
    while (p_.more(*seq)) {
      Cursor sub(p_);
      item(sub);
      ++count;
    }
    range = seq->range(p_.close(*seq));
  } while (p_.reopen_after_extra_paren(*seq, Items::step, {range.end - 1, range.end}));
  if (count == 0) p_.report(diag::empty_list(p_.loc(range), ":steps"));
}

}  // namespace setplay::sexpr
