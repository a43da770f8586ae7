// The XML reader: walks the tinyxml2 tree and builds the same IR, with the
// same diagnostic kinds, as the s-expression reader does for the same
// mistake. The machinery of the syntax lives here (locations, keyword
// tables, comment routing, values); the constructs are read by
// forms/read_*.hpp through the form cursor (cursor.hpp), entered from
// read_forms.cpp and read_geometry.cpp. tinyxml2 stays private to this folder.
#pragma once

#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include <fmt/format.h>
#include <tinyxml2.h>

#include "../common/what.hpp"
#include "../forms/comment_sink.hpp"
#include "document.hpp"
#include "prescan.hpp"
#include "xml_text.hpp"
#include "setplay/frontend/read.hpp"
#include "setplay/syntax/forms.hpp"
#include "setplay/syntax/xml.hpp"

namespace setplay::xml {

using tinyxml2::XMLAttribute;
using tinyxml2::XMLElement;
using tinyxml2::XMLNode;

using syntax::kNamespace;
using syntax::kFormatVersion;

// A keyword's row in the language table: how it is written (KeyAs), whether
// it is required.
using KeyAs = syntax::As;
using XKey = syntax::Key;
using syntax::FormId;
// A form's keys in the XML syntax (setplay/syntax/forms.def).
constexpr std::span<const XKey> keys_of(FormId id) { return syntax::xml_keys(id); }

// The kinds of form a position accepts, for "expected a condition, found ...".
using Kind = syntax::Kind;

// What a form is anywhere, for "expected an action, found the condition `<playm>`".
std::optional<Kind> kind_of(std::string_view name);

struct Pieces;

class Reader {
 public:
  Reader(const SourceFile& source, FileId file, DiagnosticEngine& diagnostics);

  // Learns where each element's tag is, for columns; without it, lines.
  void index(tinyxml2::XMLDocument& doc, PrescanResult& scan);
  // Hands each setplay to `handle` as it is read from the DOM; returns the
  // comments after the last one.
  ir::Comments each_setplay(const tinyxml2::XMLDocument& doc, const SetplayHandler& handle);
  // The same from the document's pieces, one child of the root parsed at a
  // time (document.cpp).
  ir::Comments each_setplay(Pieces& pieces, const SetplayHandler& handle);
  // tinyxml2 counts lines from the start of the piece it parsed, which
  // starts at `offset` of the source.
  void set_piece_start(std::uint32_t offset) {
    piece_start_ = offset;
    line_base_ = offset == 0 ? 0 : -1;
  }

  // --- forms: each reads one construct from its element ---
  std::optional<ir::Setplay> setplay(const XMLElement* e);
  std::optional<ir::Participation> participation(const XMLElement* e);
  std::optional<ir::PlayerRef> player_ref(const XMLElement* e, bool declaring = false);
  std::optional<ir::Object> object(const XMLElement* e);
  // `<pt>`, spelled apart from `(pt ...)` (the other points are read by
  // forms/read_geometry.hpp).
  std::optional<ir::Point> pt(const XMLElement* e);
  // `<comment>free text</comment>`: all its text, verbatim.
  std::optional<ir::FreeText> free_text(const XMLElement* holder);

  // --- keyword elements: `<key>` holding one form, or a list ---
  // Calls `value` with the one form inside `holder`; reports none or more.
  template <typename F>
  bool one(const XMLElement* holder, F value);
  // The one form inside `holder`, read by `read(reader, element)`.
  template <typename Read>
  auto one_form(const XMLElement* holder, Read read) -> std::invoke_result_t<Read, Reader&, const XMLElement*>;
  // Calls `item` for every element inside `holder`; false when the list is
  // empty and may not be, or an item failed.
  template <typename F>
  bool list(const XMLElement* holder, bool allow_empty, F item);
  std::optional<ir::PlayerList> player_list(const XMLElement* holder, bool declaring = false);

  // Forms with positional children only (`and`, `seq`, `at`, `sum`) take no
  // attributes: each is reported.
  void no_attributes(const XMLElement* e);
  // Forms without arguments (`<shoot/>`, `<true/>`, `<ball/>`): reports any.
  bool no_arguments(const XMLElement* e);

  // --- values in attributes ---
  std::optional<std::string> name_value(const XMLElement* e, const XMLAttribute* a, const lexical::What& what);
  std::optional<ir::Number> number(const XMLElement* e, const XMLAttribute* a, const lexical::What& what, bool non_negative);
  std::optional<ir::Integer> integer(const XMLElement* e, const XMLAttribute* a, const lexical::What& what,
                                     std::int64_t min, std::int64_t max);
  // A decimal or integer keyword: the attribute (number or bare name) or the
  // element holding `<decimal name=.../>` / `<integer name=.../>`.
  std::optional<ir::DecimalValue> decimal(const XMLElement* e, const XMLAttribute* a, const XMLElement* holder,
                                          const lexical::What& what);
  std::optional<ir::IntegerValue> integer_value(const XMLElement* e, const XMLAttribute* a, const XMLElement* holder,
                                                const lexical::What& what);
  std::optional<ir::ParamRef> param_form(const XMLElement* e, ir::ParamType type);

  // --- positions ---
  Location loc(const XMLElement* e) const;          // the `<name` of the start tag
  Location loc_tag_name(const XMLElement* e) const; // the name alone, for replacing it
  // Renames `e` in its start tag and, unless it is `<name .../>`, in its end tag.
  void fix_tag_name(Diagnostic& d, const XMLElement* e, std::string_view name) const;
  Location loc_name(const XMLElement* e, const XMLAttribute* a) const;
  Location loc_value(const XMLElement* e, const XMLAttribute* a) const;
  Location loc_line(int line) const;
  SourceRange range(const XMLElement* e) const { return loc(e).range; }

  // --- diagnostics ---
  void report(Diagnostic d) { diagnostics_.report(std::move(d)); }
  std::size_t error_count() const { return diagnostics_.error_count(); }
  bool stopped() const { return diagnostics_.limit_reached(); }
  // "the condition `<playm>`", "the element `<foo>`"
  std::string found(const XMLElement* e) const;
  std::string what(const XMLElement* e) const;  // "condition `<playm>`"
  // Reports `e` as not a form of `kind` (unknown, with a suggestion, or of
  // another kind).
  void reject(const XMLElement* e, Kind kind);
  bool fits(Kind kind, std::string_view name) const;

  // --- comments ---
  // Comments met and not yet given to a node.
  ir::Comments take_comments() { return std::move(pending_); }
  // Gives pending comments to the innermost commentable node being built.
  void flush_comments();
  void collect(const tinyxml2::XMLComment* c);
  using CommentSink = forms::CommentSink<Reader>;
  void push_sink(ir::Comments& comments) { sinks_.push_back(&comments); }
  void pop_sink() {
    flush_comments();
    sinks_.pop_back();
  }

 private:
  friend class XmlArgs;
  friend class Children;
  const TagSpan* tag(const XMLElement* e) const;
  bool root(const XMLElement* e);
  void root_child(const XMLElement* child, const SetplayHandler& handle);

  const SourceFile& source_;
  FileId file_;
  DiagnosticEngine& diagnostics_;
  ir::Comments pending_;
  std::vector<ir::Comments*> sinks_;
  ir::Comments trailing_;
  std::uint32_t piece_start_ = 0;
  mutable int line_base_ = 0;  // newlines before piece_start_; -1 until asked for
};

// The child elements of one element, one at a time: comments before each are
// collected (so that the node read from it can take them), text is reported.
class Children {
 public:
  Children(Reader& reader, const XMLElement* parent)
      : reader_(reader), parent_(parent), node_(parent->FirstChild()) {}
  const XMLElement* next();

 private:
  Reader& reader_;
  const XMLElement* parent_;
  const XMLNode* node_;
  bool text_reported_ = false;
};

// The keyword arguments of one form, in document order (attributes, then
// child elements), reporting unknown, repeated and missing keywords as the
// s-expression reader does. Comments before a keyword element go to the
// innermost commentable node.
class XmlArgs {
 public:
  XmlArgs(Reader& reader, const XMLElement* form, std::span<const XKey> keys);
  // The next keyword given; nothing at the end.
  std::optional<std::size_t> next();
  const XMLAttribute* attribute() const { return attribute_; }
  const XMLElement* element() const { return element_; }
  // Reports missing required keywords; true when none is missing.
  bool finish();
  bool seen(std::size_t index) const { return seen_[index]; }
  Location key_location(std::size_t index) const;

 private:
  bool known_attribute(const XMLAttribute* a, std::size_t& index);
  bool known_element(const XMLElement* e, std::size_t& index);
  bool mark_seen(std::size_t index, Location at, bool as_element);

  Reader& reader_;
  const XMLElement* form_;
  std::span<const XKey> keys_;
  std::vector<bool> seen_;
  std::vector<Location> where_;
  const XMLAttribute* next_attribute_;
  Children elements_;
  const XMLAttribute* attribute_ = nullptr;
  const XMLElement* element_ = nullptr;
};

template <typename F>
bool Reader::one(const XMLElement* holder, F value) {
  Children children(*this, holder);
  const XMLElement* first = children.next();
  if (first == nullptr) {
    flush_comments();
    report(diag::missing_value(loc(holder), fmt::format("<{}>", holder->Name())));
    return false;
  }
  bool ok = value(first);
  for (const XMLElement* extra = children.next(); extra != nullptr; extra = children.next()) {
    flush_comments();
    report(diag::unexpected_argument(loc(extra), what(extra), fmt::format("<{}>", holder->Name())));
    ok = false;
  }
  flush_comments();
  return ok;
}

template <typename Read>
auto Reader::one_form(const XMLElement* holder, Read read) -> std::invoke_result_t<Read, Reader&, const XMLElement*> {
  std::invoke_result_t<Read, Reader&, const XMLElement*> out;
  one(holder, [&](const XMLElement* v) {
    out = std::invoke(read, *this, v);
    return out.has_value();
  });
  return out;
}

template <typename F>
bool Reader::list(const XMLElement* holder, bool allow_empty, F item) {
  bool ok = true;
  std::size_t count = 0;
  Children children(*this, holder);
  for (const XMLElement* child = children.next(); child != nullptr; child = children.next()) {
    ok = item(child) && ok;
    ++count;
  }
  flush_comments();
  if (count == 0 && !allow_empty) {
    report(diag::empty_list(loc(holder), fmt::format("<{}>", holder->Name())));
    return false;
  }
  return ok;
}

}  // namespace setplay::xml
