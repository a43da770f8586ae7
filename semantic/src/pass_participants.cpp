// Who takes part in each step and what they are told to do: the lead player
// takes part, directives address participants, every participant has a
// position or a directive somewhere, and step 0's condition needs no binding.
#include <map>
#include <string>
#include <vector>

#include "context.hpp"
#include "walk.hpp"

namespace setplay::sema {

namespace {

// Step 0's condition decides whether the setplay is feasible, before roles
// are given players and parameters values.
class Step0Condition : public Walker {
 public:
  Step0Condition(const Context& cx, const ir::Setplay& sp) : cx_(cx) {
    for (const ir::Step& s : sp.steps) {
      if (s.id.value == 0) {
        first_ = &s;  // a duplicate step 0 is reported, not judged
        break;
      }
    }
  }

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
  const ir::Step* first_ = nullptr;
};

}  // namespace

void check_participants(const Context& cx, const ir::Setplay& sp) {
  Step0Condition(cx, sp).walk(sp);

  const StepIndex index(sp);
  const PlayerSet declared(sp.players.items);
  std::vector<PlayerSet> participants;  // per step, in `sp.steps` order
  participants.reserve(sp.steps.size());
  for (const ir::Step& step : sp.steps) {
    participants.emplace_back(step.participants, [](const ir::Participation& p) -> const ir::PlayerRef& { return p.player; });
  }

  // Per role: where it first takes part, and whether it is ever positioned or directed.
  struct Activity {
    SourceRange first_part;
    bool busy = false;  // positioned, directed or leading somewhere
    bool seen = false;  // takes part somewhere
  };
  std::map<std::string, Activity> roles;

  for (std::size_t i = 0; i < sp.steps.size(); ++i) {
    const ir::Step& step = sp.steps[i];
    const PlayerSet& here = participants[i];
    if (const auto* r = std::get_if<ir::RoleRef>(&step.lead_player.value)) roles[r->name].busy = true;
    if (!here.contains(step.lead_player) && !is_wildcard(step.lead_player) &&
        !undeclared_role(declared, step.lead_player)) {
      cx.report(diag::lead_not_participant(cx.at(step.lead_player.range), describe(step.lead_player), step.id.value));
    }
    for (const auto& p : step.participants) {
      if (const auto* r = std::get_if<ir::RoleRef>(&p.player.value); r && !undeclared_role(declared, p.player)) {
        Activity& a = roles[r->name];
        if (!a.seen) a = Activity{r->range, a.busy, true};
        a.busy = a.busy || p.at.has_value();
      }
    }
    for (const ir::Transition& t : step.transitions) {
      const PlayerSet* target = nullptr;  // the participants of a `nextStep`'s target
      if (const auto* n = std::get_if<ir::NextStep>(&t.value)) {
        std::size_t at = index.find(n->step.value);
        target = at == StepIndex::npos ? nullptr : &participants[at];
      }
      const auto& directives = ir::visit([](const auto& x) -> const auto& { return x.directives; }, t.value);
      if (!directives) continue;
      for (const ir::Directive& d : directives->items) {
        for (const ir::PlayerRef& who : d.players.items) {
          if (const auto* r = std::get_if<ir::RoleRef>(&who.value)) roles[r->name].busy = true;
          if (is_wildcard(who) || undeclared_role(declared, who) || here.contains(who) ||
              (target != nullptr && target->contains(who))) {
            continue;
          }
          cx.report(diag::directive_for_non_participant(cx.at(who.range), describe(who), step.id.value,
                                                        target != nullptr ? " or its target" : ""));
        }
      }
    }
  }
  for (const auto& [name, activity] : roles) {
    if (activity.seen && !activity.busy) cx.report(diag::idle_participant(cx.at(activity.first_part), name));
  }
}

}  // namespace setplay::sema
