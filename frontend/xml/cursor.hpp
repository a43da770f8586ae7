// The form cursor (forms/cursor.hpp) over the DOM: a form is one element,
// its keywords are attributes and child elements, its items child elements;
// a form-level error points at the start tag.
#pragma once

#include <optional>
#include <string>

#include "../common/value_limits.hpp"
#include "../forms/read_conditions.hpp"
#include "../forms/read_geometry.hpp"
#include "../forms/read_players.hpp"
#include "reader.hpp"

namespace setplay::xml {

class Cursor {
 public:
  Cursor(Reader& reader, const XMLElement* e) : r_(reader), e_(e) {}

  Reader::CommentSink attach(ir::Comments& comments) {
    comments = r_.take_comments();
    return Reader::CommentSink(r_, comments);
  }
  std::optional<std::string_view> head(Kind kind) {
    std::string_view h = e_->Name();
    if (!r_.fits(kind, h)) {
      r_.reject(e_, kind);
      return std::nullopt;
    }
    return h;
  }
  std::optional<SourceRange> no_arguments() {
    if (!r_.no_arguments(e_)) return std::nullopt;
    return r_.range(e_);
  }
  template <typename F>
  std::optional<SourceRange> items(Kind, F item) {
    r_.no_attributes(e_);
    Children children(r_, e_);
    for (const XMLElement* child = children.next(); child != nullptr; child = children.next()) {
      Cursor sub(r_, child);
      item(sub);
    }
    return r_.range(e_);
  }
  template <typename F>
  std::optional<SourceRange> positional(Kind, std::size_t n, std::string_view expected, F item) {
    r_.no_attributes(e_);
    std::size_t count = 0;
    bool more = false;
    Children children(r_, e_);
    for (const XMLElement* child = children.next(); child != nullptr; child = children.next()) {
      if (count == n) {
        r_.flush_comments();
        r_.report(diag::unexpected_argument(r_.loc(child), r_.what(child), form_name(e_->Name())));
        more = true;
        continue;
      }
      Cursor sub(r_, child);
      item(count++, sub);
    }
    r_.flush_comments();
    if (count < n) r_.report(diag::wrong_arity(r_.loc(e_), form_name(e_->Name()), expected, count));
    if (count < n || more) return std::nullopt;
    return r_.range(e_);
  }
  Location head_loc() const { return r_.loc(e_); }
  static std::string form_name(std::string_view head) { return fmt::format("<{}>", head); }
  static std::string key_name(const XKey& key) {
    return key.as == KeyAs::element ? fmt::format("<{}>", key.name) : std::string(key.name);
  }
  // A suggestion replaces attribute text, where `<` must be a character
  // reference (and `>` is written as one, as the XML writer does).
  static std::string word_fix(std::string_view word);
  void report(Diagnostic d) { r_.report(std::move(d)); }
  std::size_t error_count() const { return r_.error_count(); }
  // Spelling notes are the s-expression writer's; XML keeps none.
  struct NoSpelling {};
  static NoSpelling spelling_scope(std::vector<ir::SpellingNote>&) { return {}; }
  std::optional<ir::Action> action();  // read_forms.cpp
  std::optional<ir::Participation> participation() { return r_.participation(e_); }
  // XML has no bare players; the comments before the element go to the
  // enclosing node, a player reference being no commentable node.
  bool bare_player(std::optional<ir::PlayerRef>&) {
    r_.flush_comments();
    return false;
  }
  // Inside a setplay's `<players>` a `<playerRole>` declares the role, as
  // `(playerRole ...)` does; elsewhere it stands for the bare role name.
  static bool role_form_is_bare(bool declaring) { return !declaring; }
  // XML has no bare parameter names: `<param name=.../>` is a form.
  bool bare_param(std::optional<ir::ParamRef>&) {
    r_.flush_comments();
    return false;
  }
  std::optional<ir::ParamRef> param_form(ir::ParamType type) { return r_.param_form(e_, type); }
  bool fits(Kind kind, std::string_view head) const { return r_.fits(kind, head); }
  std::optional<ir::Point> pt() { return r_.pt(e_); }

  // Attributes: `mode`; `op` and `value`.
  std::optional<ir::CondPlayMode> play_mode(SourceRange& range);
  std::optional<ir::Comparison> comparison(std::string_view head, SourceRange& range);

  class Keywords;

 private:
  Reader& r_;
  const XMLElement* e_;
};

class Cursor::Keywords {
 public:
  Keywords(Cursor& c, FormId id) : r_(c.r_), e_(c.e_), keys_(keys_of(id)), args_(r_, e_, keys_) {}
  Keywords(const Keywords&) = delete;
  Keywords& operator=(const Keywords&) = delete;

  static bool opened() { return true; }
  std::optional<std::size_t> next() {
    auto key = args_.next();
    if (key) key_ = *key;
    return key;
  }
  bool finish() { return args_.finish(); }
  SourceRange range() const { return r_.range(e_); }
  bool seen(std::size_t index) const { return args_.seen(index); }
  Location key_loc(std::size_t index) const { return args_.key_location(index); }

  // The value of the current key.
  std::optional<ir::Region> region() { return one(&forms::read_region<Cursor>); }
  std::optional<ir::PlayerList> player_list(bool declaring = false) {
    return r_.player_list(args_.element(), declaring);
  }
  std::optional<ir::IntegerValue> integer_value() {
    return r_.integer_value(e_, args_.attribute(), args_.element(), key_what());
  }
  std::optional<ir::DecimalValue> decimal() { return r_.decimal(e_, args_.attribute(), args_.element(), key_what()); }
  std::optional<ir::Object> object() { return r_.one_form(args_.element(), &Reader::object); }
  std::optional<ir::Point> point() { return one(&forms::read_point<Cursor>); }
  std::optional<ir::Condition> condition() { return one(&forms::read_condition<Cursor>); }
  std::optional<ir::PlayerRef> player() { return one([](Cursor& c) { return forms::read_player_ref(c, false); }); }
  std::optional<ir::Number> number(bool non_negative) {
    return r_.number(e_, args_.attribute(), key_what(), non_negative);
  }
  std::optional<ir::Integer> integer(std::string_view what, std::int64_t min, std::int64_t max) {
    return r_.integer(e_, args_.attribute(), what, min, max);
  }
  // The key's element holding a list of `items`: calls item(Cursor&) for each.
  template <typename F>
  bool list(Kind, bool allow_empty, bool& /*bare_single*/, SourceRange& range, F item) {
    range = r_.range(args_.element());
    return each(allow_empty, item);
  }
  std::optional<std::string> name_value(std::string_view what) { return r_.name_value(e_, args_.attribute(), what); }
  SourceRange value_range() const { return r_.loc_value(e_, args_.attribute()).range; }
  // The key's element holding `want` points: calls item(Cursor&) for each;
  // where the element stands.
  template <typename F>
  std::optional<Location> point_list(std::size_t /*want*/, F item) {
    each(true, item);
    return r_.loc(args_.element());
  }
  std::optional<ir::Integer> player_number() {
    return r_.integer(e_, args_.attribute(), "a player number", 0, limits::kMaxJersey);
  }
  std::optional<std::string> name_value() { return r_.name_value(e_, args_.attribute(), key_what()); }
  // A word of a closed set (a team, a ball-move type) in an attribute: its
  // value, or nothing after reporting `unknown`.
  template <typename Parse, typename Unknown>
  auto word(Parse parse, Unknown unknown, std::string_view /*expected*/) -> decltype(parse(std::string_view{})) {
    std::string_view text = trim_xml_space(args_.attribute()->Value());
    auto value = parse(text);
    if (!value) r_.report(unknown(r_.loc_value(e_, args_.attribute()), text));
    return value;
  }

  // `version`: a name or a number.
  std::optional<std::string> version();
  std::optional<ir::FreeText> free_text() { return r_.free_text(args_.element()); }
  // `<steps>`: calls item(Cursor&) for each step.
  template <typename F>
  void steps(F item) {
    each(false, item);
  }

  // The current key in a message: "`id`"; key_what() spells it out only
  // when a message is made.
  std::string what() const { return key_what().str(); }
  lexical::What key_what() const { return {keys_[key_].name, lexical::What::Style::code}; }

 private:
  // The one form in the key's element, read by a construct reader (forms::read_point...).
  template <typename Read>
  std::invoke_result_t<Read, Cursor&> one(Read read) {
    return r_.one_form(args_.element(), [read](Reader& r, const XMLElement* e) {
      Cursor c(r, e);
      return read(c);
    });
  }
  // The key's element as a list: item(Cursor&) for each element inside.
  template <typename F>
  bool each(bool allow_empty, F& item) {
    return r_.list(args_.element(), allow_empty, [&](const XMLElement* e) {
      Cursor sub(r_, e);
      return item(sub);
    });
  }

  Reader& r_;
  const XMLElement* e_;
  std::span<const XKey> keys_;
  XmlArgs args_;
  std::size_t key_ = 0;
};

}  // namespace setplay::xml
