// `ir::visit(Overload{[](const A&) {...}, [](const B&) {...}}, v)`.
#pragma once

namespace setplay {

template <class... F>
struct Overload : F... {
  using F::operator()...;
};
template <class... F>
Overload(F...) -> Overload<F...>;

}  // namespace setplay
