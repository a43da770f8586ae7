// The language table (forms.def) as data: the catalogue of heads each
// position accepts, in both syntaxes, and each form's keyword arguments.
// The readers, the binary reader's names and the coverage tests take the
// language from here.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

namespace setplay::syntax {

// Where a form may stand: one catalogue of heads each (`none`: a form read
// positionally, with no catalogue).
enum class Kind : std::uint8_t {
  none,
  setplay,
  step,
  participation,
  transition,
  directive,
  action,
  condition,
  player,
  parameter,
  point,
  region,
  object,
};

enum class Syntax : std::uint8_t { sexpr, xml };

// How a keyword is written in XML: an attribute (a word or a number), an
// element holding a form, or either (numbers and bare parameter names as an
// attribute, the inline parameter form as an element).
enum class As : std::uint8_t { attribute, element, either };

struct Key {
  std::string_view name;
  As as = As::element;
  bool required = false;
  bool xml_only = false;  // a positional item in the s-expression syntax
};

enum class FormId : std::uint16_t {
#define SETPLAY_FORM(id, ...) id,
#include "setplay/syntax/forms.def"
#undef SETPLAY_FORM
};

struct Form {
  FormId id;
  Kind kind;
  std::string_view head;  // s-expression
  std::string_view xml;   // XML element
  std::span<const Key> keys;

  constexpr std::string_view spelling(Syntax s) const { return s == Syntax::sexpr ? head : xml; }
};

namespace detail {
enum class Need : std::uint8_t { optional, required };
template <typename... K>
constexpr std::array<Key, sizeof...(K)> keys(K... k) {
  return {k...};
}
#define KEY(name, need, as) ::setplay::syntax::Key{name, As::as, Need::need == Need::required, false}
#define XML_KEY(name, need, as) ::setplay::syntax::Key{name, As::as, Need::need == Need::required, true}
#define SETPLAY_FORM(id, kind, head, xml, type, ...) inline constexpr auto id##_keys = keys(__VA_ARGS__);
#include "setplay/syntax/forms.def"
#undef SETPLAY_FORM
#undef KEY
#undef XML_KEY
}  // namespace detail

inline constexpr Form kForms[] = {
#define SETPLAY_FORM(id, kind, head, xml, ...) \
  {FormId::id, Kind::kind, head, xml, std::span<const Key>(detail::id##_keys)},
#include "setplay/syntax/forms.def"
#undef SETPLAY_FORM
};
inline constexpr std::size_t kFormCount = std::size(kForms);

constexpr const Form& form(FormId id) { return kForms[static_cast<std::size_t>(id)]; }

// A form's keys in one syntax: the XML-only keys come last and are cut off
// for the s-expression syntax.
constexpr std::span<const Key> keys(FormId id, Syntax s = Syntax::sexpr) {
  std::span<const Key> all = form(id).keys;
  if (s == Syntax::xml) return all;
  std::size_t n = 0;
  while (n < all.size() && !all[n].xml_only) ++n;
  return all.first(n);
}
constexpr std::span<const Key> xml_keys(FormId id) { return keys(id, Syntax::xml); }

// A row's place among the rows of its kind: for the actions, conditions and
// transitions, its IR variant alternative.
constexpr std::size_t place_in_kind(FormId id) {
  std::size_t place = 0;
  for (const Form& f : kForms) {
    if (f.id == id) return place;
    if (f.kind == form(id).kind) ++place;
  }
  return place;
}

// The index of the key `name` among a row's keys (XML keys included).
constexpr std::optional<std::size_t> key_index(FormId id, std::string_view name) {
  std::span<const Key> all = form(id).keys;
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (all[i].name == name) return i;
  }
  return std::nullopt;
}

// Where the canonical writer puts a row's key among the others (lower
// first): the row's own key order unless forms.def's SETPLAY_WRITE_ORDER
// gives another.
// A name that is no key of the row goes last.
std::size_t write_rank(FormId id, std::string_view name);

// The rows a catalogue holds besides its own: a region may be a point; a
// participant, or an attention object, may be a player reference.
constexpr bool in_catalogue(Kind catalogue, Kind row) {
  if (catalogue == row) return catalogue != Kind::none;
  return (catalogue == Kind::region && row == Kind::point) ||
         ((catalogue == Kind::participation || catalogue == Kind::object) && row == Kind::player);
}

namespace detail {
// A region lists its point forms first; the other catalogues their own rows
// first, then the player rows.
constexpr bool included_first(Kind catalogue) { return catalogue == Kind::region; }
template <Kind K, Syntax S>
constexpr auto make_heads() {
  constexpr std::size_t n = [] {
    std::size_t count = 0;
    for (const Form& f : kForms) count += in_catalogue(K, f.kind) && !f.spelling(S).empty() ? 1 : 0;
    return count;
  }();
  std::array<std::string_view, n> out{};
  std::size_t i = 0;
  for (bool first_pass : {true, false}) {
    for (const Form& f : kForms) {
      if (!in_catalogue(K, f.kind) || f.spelling(S).empty()) continue;
      if (((f.kind == K) != included_first(K)) == first_pass) out[i++] = f.spelling(S);
    }
  }
  return out;
}
template <Kind K, Syntax S>
inline constexpr auto kHeads = make_heads<K, S>();
}  // namespace detail

// The heads a position of `kind` accepts, in the table's order.
std::span<const std::string_view> heads(Kind kind, Syntax s);
bool head_fits(Kind kind, Syntax s, std::string_view head);
// "condition", "action", "participant", ...
std::string_view noun(Kind kind);
// The catalogue a head belongs to anywhere, for "expected a condition, found
// the action `(shoot)`"; Kind::none when it is no form.
Kind kind_of_head(std::string_view head, Syntax s);
// The row of `head` among the forms of `kind` (not of included kinds).
std::optional<FormId> find(Kind kind, Syntax s, std::string_view head);

// The heads of the forms of one kind in row order: for the actions,
// conditions and transitions, index i is variant alternative i.
template <Kind K>
constexpr auto own_heads() {
  constexpr std::size_t n = [] {
    std::size_t count = 0;
    for (const Form& f : kForms) count += f.kind == K ? 1 : 0;
    return count;
  }();
  std::array<std::string_view, n> out{};
  std::size_t i = 0;
  for (const Form& f : kForms) {
    if (f.kind == K) out[i++] = f.head;
  }
  return out;
}

// The rows of one kind in row order (see own_heads).
template <Kind K>
constexpr auto own_ids() {
  constexpr std::size_t n = own_heads<K>().size();
  std::array<FormId, n> out{};
  std::size_t i = 0;
  for (const Form& f : kForms) {
    if (f.kind == K) out[i++] = f.id;
  }
  return out;
}

}  // namespace setplay::syntax
