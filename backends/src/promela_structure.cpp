// Proofs from the model's structure (docs/verification.md, "Proofs from the
// structure"). Each decision reads the IR the way promela_writer does: a
// `nextStep` to an existing step is an edge whatever its condition (a
// follower may learn it), an unconditional finish or abort ends the play on
// entry (§6.2), an abortTime counts when it is at least one tick.
#include "setplay/backends/promela_structure.hpp"

#include <map>
#include <vector>

#include <fmt/format.h>

namespace setplay {

namespace {

bool ends_on_entry(const ir::Step& step) {
  for (const ir::Transition& tr : step.transitions) {
    const std::optional<ir::Condition>* condition = nullptr;
    if (const auto* f = std::get_if<ir::Finish>(&tr.value)) condition = &f->condition;
    if (const auto* a = std::get_if<ir::Abort>(&tr.value)) condition = &a->condition;
    if (condition == nullptr) continue;
    if (!*condition || promela_constant(**condition) == std::optional<bool>(true)) return true;
  }
  return false;
}

// The successor graph on step indices, as the model's `take` and `enter` see it.
std::vector<std::vector<std::size_t>> successors(const ir::Setplay& sp) {
  std::map<std::int64_t, std::size_t> index;
  for (std::size_t i = 0; i < sp.steps.size(); ++i) index.emplace(sp.steps[i].id.value, i);
  std::vector<std::vector<std::size_t>> out(sp.steps.size());
  for (std::size_t i = 0; i < sp.steps.size(); ++i) {
    for (const ir::Transition& tr : sp.steps[i].transitions) {
      if (const auto* n = std::get_if<ir::NextStep>(&tr.value)) {
        if (auto it = index.find(n->step.value); it != index.end()) out[i].push_back(it->second);
      }
    }
  }
  return out;
}

// The id of a step on a cycle of the graph (a self-loop included), if any.
std::optional<std::int64_t> step_on_cycle(const ir::Setplay& sp) {
  const auto next = successors(sp);
  enum Mark { unseen, open, done };
  std::vector<Mark> mark(next.size(), unseen);
  // iterative depth-first search: a chain of thousands of steps must not
  // exhaust the stack
  for (std::size_t root = 0; root < next.size(); ++root) {
    if (mark[root] != unseen) continue;
    std::vector<std::pair<std::size_t, std::size_t>> stack{{root, 0}};
    mark[root] = open;
    while (!stack.empty()) {
      auto& [s, k] = stack.back();
      if (k == next[s].size()) {
        mark[s] = done;
        stack.pop_back();
        continue;
      }
      const std::size_t t = next[s][k++];
      if (mark[t] == open) return sp.steps[t].id.value;
      if (mark[t] == unseen) {
        mark[t] = open;
        stack.emplace_back(t, 0);
      }
    }
  }
  return std::nullopt;
}

// Whether the writer's `resolve` may bind reference `ref` to :players entry
// `entry`: the same role, or our player of the same number (the entry's team
// is not compared there, so not here either).
bool may_bind(const ir::PlayerRef& entry, const ir::PlayerRef& ref) {
  const auto* re = std::get_if<ir::RoleRef>(&entry.value);
  const auto* rr = std::get_if<ir::RoleRef>(&ref.value);
  if (re && rr) return re->name == rr->name;
  const auto* fe = std::get_if<ir::FixedPlayer>(&entry.value);
  const auto* fr = std::get_if<ir::FixedPlayer>(&ref.value);
  return fe && fr && fr->team == ir::Team::our && fe->number == fr->number;
}

const std::optional<ir::DirectiveList>& directives_of(const ir::Transition& tr) {
  return std::visit([](const auto& t) -> const std::optional<ir::DirectiveList>& { return t.directives; }, tr.value);
}

bool speaks_or_is_directed(const ir::Setplay& sp, const ir::PlayerRef& player) {
  for (const ir::Step& step : sp.steps) {
    if (may_bind(player, step.lead_player)) return true;
    for (const ir::Transition& tr : step.transitions) {
      if (!directives_of(tr)) continue;
      for (const ir::Directive& d : directives_of(tr)->items) {
        for (const ir::PlayerRef& p : d.players.items) {
          if (may_bind(player, p)) return true;
        }
      }
    }
  }
  return false;
}

}  // namespace

ir::Setplay promela_without_listeners(const ir::Setplay& setplay, std::size_t& removed) {
  ir::Setplay out = setplay;
  out.players.items.clear();
  for (const ir::PlayerRef& p : setplay.players.items) {
    if (speaks_or_is_directed(setplay, p)) out.players.items.push_back(p);
  }
  removed = setplay.players.items.size() - out.players.items.size();
  return out;
}

std::optional<std::string> promela_structural_proof(const ir::Setplay& setplay, const PromelaOptions& options,
                                                    std::string_view property) {
  if (property == "termination") {
    if (step_on_cycle(setplay)) return std::nullopt;
    return fmt::format(
        "proved from the structure, without a search: the step graph has no cycle, so a robot makes at most {} "
        "protocol events and no run makes progress for ever (docs/verification.md, \"Proofs from the structure\")",
        2 * setplay.steps.size() + 1);
  }
  if (property == "bounded_leaving") {
    const PromelaTimeRules rules = promela_time_rules(setplay, options);
    for (std::size_t s = 0; s < setplay.steps.size(); ++s) {
      const ir::Step& step = setplay.steps[s];
      // a robot is never running in a step (other than step 0, which joining
      // enters without §6.2) that ends the play on entry
      if (rules.ticks(step.abort_time) == 0 && !(s != 0 && ends_on_entry(step))) return std::nullopt;
    }
    return "proved from the structure, without a search: every step a robot can wait in has an abortTime, and the "
           "abort timer fires when the time since the last progress reaches it (docs/verification.md, \"Proofs from "
           "the structure\")";
  }
  return std::nullopt;
}

}  // namespace setplay
