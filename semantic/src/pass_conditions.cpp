// Conditions that can never hold: `(false)`, `(not (true))`, an `and` with
// such an operand or with two different play modes, an `or` of such ones.
// `:abortCond` is left alone: a setplay that never aborts is fine.
#include <optional>
#include <string>

#include <fmt/format.h>

#include "context.hpp"
#include "walk.hpp"

namespace setplay::sema {

namespace {

// Why `c` never holds, or nothing if it may.
std::optional<std::string> never(const ir::Condition& c) {
  return ir::visit(
      Overload{[](const ir::CondFalse&) -> std::optional<std::string> { return "`(false)` is never true"; },
               [](const ir::CondNot& x) -> std::optional<std::string> {
                 if (std::holds_alternative<ir::CondTrue>(x.operand->value)) return "`(not (true))` is never true";
                 return std::nullopt;
               },
               [](const ir::CondAnd& x) -> std::optional<std::string> {
                 const ir::CondPlayMode* mode = nullptr;
                 for (const auto& o : x.operands) {
                   if (auto why = never(o)) return why;
                   if (const auto* m = std::get_if<ir::CondPlayMode>(&o.value)) {
                     if (mode != nullptr && mode->mode != m->mode) {
                       return fmt::format("the play mode cannot be both `{}` and `{}`", ir::name(mode->mode),
                                          ir::name(m->mode));
                     }
                     mode = m;
                   }
                 }
                 return std::nullopt;
               },
               [](const ir::CondOr& x) -> std::optional<std::string> {
                 for (const auto& o : x.operands) {
                   if (!never(o)) return std::nullopt;
                 }
                 return "none of the `or` operands can hold";
               },
               [](const auto&) -> std::optional<std::string> { return std::nullopt; }},
      c.value);
}

void check(const Context& cx, const std::optional<ir::Condition>& c) {
  if (!c) return;
  if (auto why = never(*c)) cx.report(diag::condition_never_holds(cx.at(c->range), *why));
}

}  // namespace

void check_conditions(const Context& cx, const ir::Setplay& sp) {
  for (const ir::Step& step : sp.steps) {
    check(cx, step.condition);
    for (const ir::Transition& t : step.transitions) {
      ir::visit([&](const auto& x) { check(cx, x.condition); }, t.value);
    }
  }
}

}  // namespace setplay::sema
