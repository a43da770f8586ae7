// Forms without arguments (`shoot`, `true`): the language table's row and the
// IR alternative say all there is, so the binary codec and the generator build
// them from the row's place alone and need no code of their own.
#pragma once

#include <cstddef>
#include <type_traits>
#include <variant>

namespace setplay::syntax {

// Sets `v` to its alternative `index`, default-constructed, when that is an
// empty struct; false (and `v` untouched) otherwise.
template <typename Variant, std::size_t I = 0>
bool emplace_empty(Variant& v, std::size_t index) {
  if constexpr (I == std::variant_size_v<Variant>) {
    return false;
  } else {
    if constexpr (std::is_empty_v<std::variant_alternative_t<I, Variant>>) {
      if (I == index) {
        v.template emplace<I>();
        return true;
      }
    }
    return emplace_empty<Variant, I + 1>(v, index);
  }
}

}  // namespace setplay::syntax
