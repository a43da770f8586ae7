// Which form heads may appear where: the reader's catalogue, used for parsing,
// for "did you mean", and for recovering from a missing `)`. The catalogue is
// the language table's (setplay/syntax/forms.def) in s-expression spelling.
#pragma once

#include <span>
#include <string_view>

#include "setplay/syntax/forms.hpp"

namespace setplay::sexpr {

// What a form holds positionally (besides keyword arguments).
using Items = syntax::Kind;

inline std::span<const std::string_view> heads(Items items) { return syntax::heads(items, syntax::Syntax::sexpr); }
inline bool head_fits(Items items, std::string_view head) {
  return syntax::head_fits(items, syntax::Syntax::sexpr, head);
}
using syntax::noun;  // "condition", "action", ...

// The catalogue entry a head belongs to in any context, for "expected a
// condition, found the action `(shoot)`".
inline Items kind_of_head(std::string_view head) { return syntax::kind_of_head(head, syntax::Syntax::sexpr); }

}  // namespace setplay::sexpr
