// The language table's binary tag column (forms.def, SETPLAY_BINARY_TAG):
// which tags of its kind's tag space a row is encoded with. The binary writer
// and reader take a row's tag from here, and encode and decode the forms
// without arguments from the row alone (empty_forms.hpp).
//
// Only the binary codec includes this header: the tags are the constants of
// setplay/embedded/format.hpp, the wire format's one definition.
#pragma once

#include <cstdint>
#include <optional>

#include "setplay/embedded/format.hpp"
#include "setplay/syntax/forms.hpp"

namespace setplay::syntax {

struct BinaryTag {
  FormId id;
  unsigned first;
  unsigned count;
};

inline constexpr BinaryTag kBinaryTags[] = {
#define SETPLAY_BINARY_TAG(id, first, count) {FormId::id, first, count},
#include "setplay/syntax/forms.def"
#undef SETPLAY_BINARY_TAG
};

// The first tag of a row; every row of the binary's tagged kinds has one.
constexpr unsigned binary_tag(FormId id) {
  for (const BinaryTag& t : kBinaryTags) {
    if (t.id == id) return t.first;
  }
  return 0;
}

// The row of `kind` whose tags hold `tag`.
constexpr std::optional<FormId> form_of_tag(Kind kind, unsigned tag) {
  for (const BinaryTag& t : kBinaryTags) {
    if (form(t.id).kind == kind && tag >= t.first && tag < t.first + t.count) return t.id;
  }
  return std::nullopt;
}

namespace detail {
// Every action, condition and transition row has tags, once, and no two rows
// of a kind share one.
constexpr bool binary_tags_complete() {
  for (const Form& f : kForms) {
    if (f.kind != Kind::action && f.kind != Kind::condition && f.kind != Kind::transition) continue;
    std::size_t rows = 0;
    for (const BinaryTag& t : kBinaryTags) rows += t.id == f.id ? 1 : 0;
    if (rows != 1) return false;
  }
  for (const BinaryTag& a : kBinaryTags) {
    for (const BinaryTag& b : kBinaryTags) {
      if (a.id == b.id || form(a.id).kind != form(b.id).kind) continue;
      if (a.first < b.first + b.count && b.first < a.first + a.count) return false;
      if (a.count == 0) return false;
    }
  }
  return true;
}
static_assert(binary_tags_complete(), "forms.def: a SETPLAY_BINARY_TAG row is missing, repeated or overlaps another");
}  // namespace detail

}  // namespace setplay::syntax
