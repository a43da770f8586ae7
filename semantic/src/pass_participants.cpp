// Who takes part in each step and what they are told to do: the lead player
// takes part, directives address participants, every participant has a
// position or a directive somewhere, and step 0's condition needs no binding.
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "context.hpp"
#include "walk.hpp"

namespace setplay::sema {

namespace {

// Step 0's condition decides whether the setplay is feasible, before roles
// are given players and parameters values. Only that step is walked.
class Step0Condition : public Walker {
 public:
  Step0Condition(const Context& cx, const ir::Step& first) : cx_(cx), first_(&first) {}

 private:
  bool here() const { return in_step_condition_ && step_ != nullptr && step_ == first_; }
  void on_player(const ir::PlayerRef& p, PlayerUse) override {
    if (!here()) return;
    if (const auto* r = std::get_if<ir::RoleRef>(&p.value)) {
      cx_.report(diag::step0_condition_binds(cx_.at(r->range), "role", r->name));
    }
  }
  void on_param(const ir::ParamRef& ref, ir::ParamType) override {
    if (here()) cx_.report(diag::step0_condition_binds(cx_.at(ref.range), "parameter", ref.name));
  }
  const Context& cx_;
  const ir::Step* first_;
};

// Per role: where it first takes part, and whether it is ever positioned or directed.
struct Activity {
  SourceRange first_part;
  bool busy = false;  // positioned, directed or leading somewhere
  bool seen = false;  // takes part somewhere
};

// A directive addressing a player who is not a participant of its own step
// is fine if the player takes part in the `nextStep`'s target. A target
// after the current step is not read yet: that question waits for finish(),
// and the diagnostics after it with it, so that they keep their order.
struct Pending {
  std::optional<Diagnostic> ready;
  const ir::PlayerRef* who = nullptr;  // else: `who` unless the target has it
  std::int64_t step_id = 0;
  std::size_t target = 0;
};

class Participants : public Pass {
 public:
  Participants(const Context& cx, const ir::Setplay& sp, const StepIndex& index)
      : cx_(cx), index_(index), declared_(sp.players.items) {
    // A duplicate step 0 is reported, not judged: the first one is.
    if (std::size_t first = index.find(0); first != StepIndex::npos) {
      Step0Condition(cx, sp.steps[first]).walk_step(sp.steps[first]);
    }
    participants_.reserve(sp.steps.size());
  }

  void step(std::size_t i, const ir::Step& step) override {
    participants_.emplace_back(step.participants, [](const ir::Participation& p) -> const ir::PlayerRef& { return p.player; });
    const PlayerSet& here = participants_[i];
    if (const auto* r = std::get_if<ir::RoleRef>(&step.lead_player.value)) roles_[r->name].busy = true;
    if (!here.contains(step.lead_player) && !is_wildcard(step.lead_player) &&
        !undeclared_role(declared_, step.lead_player)) {
      report(diag::lead_not_participant(cx_.at(step.lead_player.range), describe(step.lead_player), step.id.value));
    }
    for (const auto& p : step.participants) {
      if (const auto* r = std::get_if<ir::RoleRef>(&p.player.value); r && !undeclared_role(declared_, p.player)) {
        Activity& a = roles_[r->name];
        if (!a.seen) a = Activity{r->range, a.busy, true};
        a.busy = a.busy || p.at.has_value();
      }
    }
    for (const ir::Transition& t : step.transitions) {
      std::size_t target = StepIndex::npos;  // the `nextStep`'s target, whose participants count too
      if (const auto* n = std::get_if<ir::NextStep>(&t.value)) target = index_.find(n->step.value);
      const auto& directives = ir::visit([](const auto& x) -> const auto& { return x.directives; }, t.value);
      if (!directives) continue;
      for (const ir::Directive& d : directives->items) {
        for (const ir::PlayerRef& who : d.players.items) {
          if (const auto* r = std::get_if<ir::RoleRef>(&who.value)) roles_[r->name].busy = true;
          if (is_wildcard(who) || undeclared_role(declared_, who) || here.contains(who)) continue;
          if (target != StepIndex::npos && target > i) {
            pending_.push_back({std::nullopt, &who, step.id.value, target});
          } else if (target == StepIndex::npos || !participants_[target].contains(who)) {
            report(non_participant(who, step.id.value, target != StepIndex::npos));
          }
        }
      }
    }
  }

  void finish() override {
    for (Pending& p : pending_) {
      if (p.ready) {
        cx_.report(std::move(*p.ready));
      } else if (!participants_[p.target].contains(*p.who)) {
        cx_.report(non_participant(*p.who, p.step_id, true));
      }
    }
    for (const auto& [name, activity] : roles_) {
      if (activity.seen && !activity.busy) cx_.report(diag::idle_participant(cx_.at(activity.first_part), name));
    }
  }

 private:
  // In order: at once, or behind a question that waits for its target.
  void report(Diagnostic d) {
    if (pending_.empty()) {
      cx_.report(std::move(d));
    } else {
      pending_.push_back({std::move(d)});
    }
  }
  Diagnostic non_participant(const ir::PlayerRef& who, std::int64_t step_id, bool has_target) const {
    return diag::directive_for_non_participant(cx_.at(who.range), describe(who), step_id,
                                               has_target ? " or its target" : "");
  }

  const Context& cx_;
  const StepIndex& index_;
  const PlayerSet declared_;
  std::vector<PlayerSet> participants_;  // per step so far, in `sp.steps` order
  std::map<std::string, Activity> roles_;
  std::vector<Pending> pending_;
};

}  // namespace

std::unique_ptr<Pass> participants_pass(const Context& cx, const ir::Setplay& sp, const StepIndex& index) {
  return std::make_unique<Participants>(cx, sp, index);
}

}  // namespace setplay::sema
