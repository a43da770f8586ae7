// The step graph: reachability from step 0, paths to `finish`, cycles with no
// way out, transitions shadowed by an unconditional one, empty transition
// lists, and timing. Everything is linear in steps plus transitions.
#include <algorithm>
#include <cstdint>
#include <memory>
#include <string>
#include <span>
#include <vector>

#include <fmt/format.h>

#include "context.hpp"
#include "step_graph_core.hpp"
#include "setplay/ir/number_format.hpp"
#include "walk.hpp"

namespace setplay::sema {

namespace {

const std::optional<ir::Condition>& condition_of(const ir::Transition& t) {
  return ir::visit([](const auto& x) -> const std::optional<ir::Condition>& { return x.condition; }, t.value);
}

bool unconditional(const ir::Transition& t) {
  const auto& c = condition_of(t);
  return !c || std::holds_alternative<ir::CondTrue>(c->value);
}

std::string_view kind_name(const ir::Transition& t) {
  return ir::visit(Overload{[](const ir::NextStep&) { return "nextStep"; }, [](const ir::Finish&) { return "finish"; },
                             [](const ir::Abort&) { return "abort"; }},
                    t.value);
}

// Strongly connected components (Tarjan, iterative so that 100,000 steps in a
// chain cannot overflow the stack). Returns the component of every step.
std::vector<std::size_t> components(const Graph& g, std::size_t& count) {
  const std::size_t n = g.next.size(), unset = static_cast<std::size_t>(-1);
  std::vector<std::size_t> index(n, unset), low(n), comp(n, unset), stack;
  std::vector<bool> on_stack(n);
  std::vector<std::pair<std::size_t, std::size_t>> frames;  // (step, next edge to look at)
  std::size_t counter = 0;
  count = 0;
  for (std::size_t root = 0; root < n; ++root) {
    if (index[root] != unset) continue;
    frames.push_back({root, 0});
    while (!frames.empty()) {
      auto& [v, edge] = frames.back();
      if (edge == 0 && index[v] == unset) {
        index[v] = low[v] = counter++;
        stack.push_back(v);
        on_stack[v] = true;
      }
      if (edge < g.next.of(v).size()) {
        std::size_t w = g.next.of(v)[edge++];
        if (index[w] == unset) {
          frames.push_back({w, 0});
        } else if (on_stack[w]) {
          low[v] = std::min(low[v], index[w]);
        }
        continue;
      }
      if (low[v] == index[v]) {
        std::size_t w;
        do {
          w = stack.back();
          stack.pop_back();
          on_stack[w] = false;
          comp[w] = count;
        } while (w != v);
        ++count;
      }
      std::size_t done = v;
      frames.pop_back();
      if (!frames.empty()) low[frames.back().first] = std::min(low[frames.back().first], low[done]);
    }
  }
  return comp;
}

// Reports cycles with no way out; returns which steps are in one.
std::vector<bool> check_cycles(const Context& cx, const ir::Setplay& sp, const Graph& g, const std::vector<bool>& reached) {
  std::vector<bool> trapped(g.next.size());
  std::size_t count = 0;
  auto comp = components(g, count);
  // Steps grouped by component, in one flat array (counting sort).
  std::vector<std::size_t> first(count + 1, 0), order(comp.size());
  for (std::size_t c : comp) ++first[c + 1];
  for (std::size_t c = 0; c < count; ++c) first[c + 1] += first[c];
  std::vector<std::size_t> fill(first.begin(), first.end() - 1);
  for (std::size_t s = 0; s < comp.size(); ++s) order[fill[comp[s]]++] = s;
  for (std::size_t c = 0; c < count; ++c) {
    std::span<const std::size_t> group(order.data() + first[c], first[c + 1] - first[c]);
    auto loops = [&](std::size_t s) {
      auto out = g.next.of(s);
      return std::find(out.begin(), out.end(), s) != out.end();
    };
    bool cycle = group.size() > 1 || loops(group[0]);
    if (!cycle || !reached[group[0]]) continue;
    bool way_out = false;
    for (std::size_t s : group) {
      way_out = way_out || g.ends[s] ||
                std::any_of(g.next.of(s).begin(), g.next.of(s).end(), [&](std::size_t n) { return comp[n] != comp[s]; });
    }
    if (way_out) continue;
    std::vector<std::int64_t> ids;
    for (std::size_t s : group) ids.push_back(sp.steps[s].id.value);
    std::sort(ids.begin(), ids.end());
    const ir::Step& earliest = sp.steps[*std::min_element(group.begin(), group.end())];
    cx.report(diag::inescapable_cycle(cx.at(earliest.id.range), fmt::format("{}", fmt::join(ids, ", "))));
    for (std::size_t s : group) trapped[s] = true;
  }
  return trapped;
}

void check_transition_lists(const Context& cx, const ir::Step& step) {
  if (step.transitions.empty()) {
    cx.report(diag::empty_transitions(cx.at(step.id.range), step.id.value));
    return;
  }
  for (std::size_t i = 0; i + 1 < step.transitions.size(); ++i) {
    if (unconditional(step.transitions[i])) {
      cx.report(diag::unreachable_transition(cx.at(step.transitions[i + 1].range), kind_name(step.transitions[i]))
                    .note(cx.at(step.transitions[i].range), "taken whenever it is tried"));
      break;
    }
  }
}

void check_timing(const Context& cx, const ir::Step& step) {
  if (!step.wait_time || !step.abort_time || step.abort_time->value == 0) return;
  if (step.wait_time->value >= step.abort_time->value) {
    cx.report(diag::wait_not_before_abort(cx.at(step.wait_time->range), ir::format_number(step.wait_time->value),
                                          ir::format_number(step.abort_time->value)));
  }
}

// Each step's own transitions and timing as it comes; the graph is built on
// the way (what graph_is_sound and build do, in the same traversal) and judged
// after the last step.
class GraphPass : public Pass {
 public:
  GraphPass(const Context& cx, const ir::Setplay& sp, const StepIndex& index)
      : cx_(cx), sp_(sp), index_(index), start_(index.find(0)),
        g_{{std::vector<std::uint32_t>(sp.steps.size() + 1, 0), {}}, std::vector<bool>(sp.steps.size()),
           std::vector<bool>(sp.steps.size())},
        no_transitions_(sp.steps.size()) {}

  void step(std::size_t i, const ir::Step& step) override {
    check_transition_lists(cx_, step);
    check_timing(cx_, step);
    no_transitions_[i] = step.transitions.empty();
    if (!sound_) return;
    if (index_.find(step.id.value) != i) sound_ = false;
    for (const ir::Transition& t : step.transitions) {
      if (const auto* next = std::get_if<ir::NextStep>(&t.value)) {
        const std::size_t target = index_.find(next->step.value);
        if (target == StepIndex::npos) {
          sound_ = false;
          return;
        }
        g_.next.targets.push_back(static_cast<std::uint32_t>(target));
      } else {
        g_.ends[i] = true;
        if (std::holds_alternative<ir::Finish>(t.value)) g_.finishes[i] = true;
      }
    }
    g_.next.start[i + 1] = static_cast<std::uint32_t>(g_.next.targets.size());
  }

  void finish() override {
    if (start_ == StepIndex::npos) return;  // reported by the steps pass
    // A duplicate id or a missing target (reported by the steps pass) breaks
    // the graph: judging reachability without it would only repeat that error.
    if (!sound_) return;
    auto reached = reachable_from(g_, start_);
    auto finishing = can_finish(g_);
    // Steps in a cycle with no way out, and steps with no transitions, are
    // reported as such; "no path to finish" would only repeat it. When step 0
    // cannot finish, no step can: that is said once.
    auto trapped = check_cycles(cx_, sp_, g_, reached);
    const bool all_stuck = !finishing[start_];
    for (std::size_t i = 0; i < sp_.steps.size(); ++i) {
      if (!reached[i]) {
        cx_.report(diag::unreachable_step(cx_.at(sp_.steps[i].id.range), sp_.steps[i].id.value));
      } else if (!finishing[i] && (!all_stuck || i == start_) && !trapped[i] && !no_transitions_[i]) {
        cx_.report(diag::no_path_to_finish(cx_.at(sp_.steps[i].id.range), sp_.steps[i].id.value));
      }
    }
  }

 private:
  const Context& cx_;
  const ir::Setplay& sp_;
  const StepIndex& index_;
  const std::size_t start_;
  Graph g_;
  std::vector<bool> no_transitions_;
  bool sound_ = true;
};

}  // namespace

std::unique_ptr<Pass> graph_pass(const Context& cx, const ir::Setplay& sp, const StepIndex& index) {
  return std::make_unique<GraphPass>(cx, sp, index);
}

}  // namespace setplay::sema
