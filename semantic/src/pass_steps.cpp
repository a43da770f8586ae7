// Step ids: unique, a step 0, every `nextStep` target exists.
#include <vector>

#include "context.hpp"
#include "walk.hpp"

namespace setplay::sema {

namespace {

class Steps : public Pass {
 public:
  Steps(const Context& cx, const ir::Setplay& sp, const StepIndex& index)
      : cx_(cx), sp_(sp), index_(index), targets_{cx.file, cx.options, unknown_targets_} {}

  void step(std::size_t i, const ir::Step& step) override {
    if (std::size_t first = index_.find(step.id.value); first != i) {
      cx_.report(diag::duplicate_step_id(cx_.at(step.id.range), step.id.value, sp_.name)
                     .note(cx_.at(sp_.steps[first].id.range), "first used here"));
    }
    for (const ir::Transition& t : step.transitions) {
      if (const auto* next = std::get_if<ir::NextStep>(&t.value); next && !index_.contains(next->step.value)) {
        targets_.report(diag::unknown_step_target(targets_.at(next->step.range), next->step.value, sp_.name));
      }
    }
  }

  // Duplicates first, then a missing step 0, then the unknown targets.
  void finish() override {
    if (sp_.steps.empty()) return;
    if (!index_.contains(0)) cx_.report(diag::missing_step_zero(cx_.at(sp_.name_range), sp_.name));
    for (Diagnostic& d : unknown_targets_) cx_.report(std::move(d));
  }

 private:
  const Context& cx_;
  const ir::Setplay& sp_;
  const StepIndex& index_;
  std::vector<Diagnostic> unknown_targets_;
  Context targets_;
};

}  // namespace

std::unique_ptr<Pass> steps_pass(const Context& cx, const ir::Setplay& sp, const StepIndex& index) {
  return std::make_unique<Steps>(cx, sp, index);
}

}  // namespace setplay::sema
