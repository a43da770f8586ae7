// Conditions that can never hold: `(false)`, `(not (true))`, an `and` with
// such an operand or with two different play modes, an `or` of such ones.
// `:abortCond` is left alone: a setplay that never aborts is fine.
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>

#include <fmt/format.h>

#include "context.hpp"
#include "walk.hpp"

namespace setplay::sema {

namespace {

// `(time OP V)`, `our_goals`, `opp_goals` with V < 0 (legal: the original
// library reads any integer): the value it always has, or nothing.
template <typename T>
constexpr bool kNeverNegative =
    std::is_same_v<T, ir::CondTime> || std::is_same_v<T, ir::CondOurGoals> || std::is_same_v<T, ir::CondOppGoals>;

template <typename T>
std::optional<bool> constant_comparison(const T& c) {
  if constexpr (kNeverNegative<T>) {
    if (c.value.value >= 0) return std::nullopt;
    return c.op == ir::CompareOp::gt || c.op == ir::CompareOp::ge || c.op == ir::CompareOp::ne;
  } else {
    (void)c;
    return std::nullopt;
  }
}

std::string_view subject(const ir::Condition& c) {
  if (std::holds_alternative<ir::CondTime>(c.value)) return "time";
  return std::holds_alternative<ir::CondOurGoals>(c.value) ? "our_goals" : "opp_goals";
}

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
               [&](const auto& x) -> std::optional<std::string> {
                 if (constant_comparison(x) == false) {
                   return fmt::format("`{}` is never negative", subject(c));
                 }
                 return std::nullopt;
               }},
      c.value);
}

// Comparisons that always hold: reported wherever they stand (in `:abortCond`
// one aborts the setplay at once).
class AlwaysTrueComparisons : public Walker {
 public:
  explicit AlwaysTrueComparisons(const Context& cx) : cx_(cx) {}

 private:
  void on_condition(const ir::Condition& c) override {
    ir::visit(
        [&](const auto& x) {
          if constexpr (kNeverNegative<std::decay_t<decltype(x)>>) {
            if (constant_comparison(x) == true) {
              cx_.report(diag::comparison_always_holds(cx_.at(c.range), subject(c), x.value.value));
            }
          }
        },
        c.value);
  }
  const Context& cx_;
};

void check(const Context& cx, const std::optional<ir::Condition>& c) {
  if (!c) return;
  if (auto why = never(*c)) cx.report(diag::condition_never_holds(cx.at(c->range), *why));
}


// The comparisons that always hold (the walk), then the conditions that never do.
class Conditions : public Pass {
 public:
  Conditions(const Context& cx, const ir::Setplay& sp) : cx_(cx), comparisons_(cx), never_{cx.file, cx.options, later_} {
    comparisons_.walk_setplay(sp);
  }
  void step(std::size_t, const ir::Step& step) override {
    comparisons_.walk_step(step);
    check(never_, step.condition);
    for (const ir::Transition& t : step.transitions) {
      ir::visit([&](const auto& x) { check(never_, x.condition); }, t.value);
    }
  }
  void finish() override {
    for (Diagnostic& d : later_) cx_.report(std::move(d));
  }

 private:
  const Context& cx_;
  AlwaysTrueComparisons comparisons_;
  std::vector<Diagnostic> later_;
  Context never_;
};
}  // namespace

std::unique_ptr<Pass> conditions_pass(const Context& cx, const ir::Setplay& sp) {
  return std::make_unique<Conditions>(cx, sp);
}

}  // namespace setplay::sema
