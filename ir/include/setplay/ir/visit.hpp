// std::visit for IR variants, with boxed alternatives unwrapped: the large or
// recursive alternatives are held in a Box (so that a node is as small as its
// common alternatives, not its largest), yet a visitor is written for `Arc`,
// not `Box<Arc>`. Plain std::visit would hand a `const auto&` catch-all the
// Box and silently skip the typed overload; this keeps the overloads honest.
#pragma once

#include <type_traits>
#include <utility>
#include <variant>

#include "setplay/ir/box.hpp"

namespace setplay::ir {

template <typename T>
struct is_box : std::false_type {};
template <typename T>
struct is_box<Box<T>> : std::true_type {};

// The value itself, or what a Box holds.
template <typename V>
decltype(auto) unbox(V&& value) {
  if constexpr (is_box<std::remove_cvref_t<V>>::value) {
    return *value;
  } else {
    return std::forward<V>(value);
  }
}

template <typename F, typename Variant>
decltype(auto) visit(F&& f, Variant&& variant) {
  return std::visit([&](auto&& alternative) -> decltype(auto) {
    return std::forward<F>(f)(unbox(std::forward<decltype(alternative)>(alternative)));
  }, std::forward<Variant>(variant));
}

// Lambdas as one visitor: `ir::visit(Overload{[](const A&) {...}, [](const B&) {...}}, v)`.
template <class... F>
struct Overload : F... {
  using F::operator()...;
};
template <class... F>
Overload(F...) -> Overload<F...>;

// std::get_if for an alternative that may be boxed: `get_if<Arc>(&region.value)`.
template <typename T, typename... Ts>
const T* get_if(const std::variant<Ts...>* variant) {
  if constexpr ((std::is_same_v<Ts, Box<T>> || ...)) {
    const auto* boxed = std::get_if<Box<T>>(variant);
    return boxed != nullptr ? &**boxed : nullptr;
  } else {
    return std::get_if<T>(variant);
  }
}

}  // namespace setplay::ir
