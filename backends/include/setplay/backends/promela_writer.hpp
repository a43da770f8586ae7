// A Promela model of a team running one setplay (`convert --to promela`,
// `verify`). One proctype per :players entry runs the step machine of
// docs/runtime.md; the world is a nondeterministic choice at every condition a
// robot evaluates; time is a saturating tick counter per timer; messages go
// through one channel per robot with the loss of the LOSS macro. The
// abstraction and the properties are docs/verification.md. The text depends
// only on the IR and the options (byte-for-byte deterministic).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "setplay/diagnostics/source.hpp"
#include "setplay/ir/ir.hpp"

namespace setplay {

struct PromelaOptions {
  int repeat = 2;     // R: copies of every message (docs/runtime.md §6.3, 2D default)
  int handover = 10;  // H: time units the old lead keeps repeating a hand-over
  // Time units per tick (docs/verification.md, "Time"): 1 is exact; more
  // shrinks the state space and coarsens time. waitTime, abortTime and H are
  // rounded up to ticks; a message still takes one tick, a copy one tick.
  int tick = 1;
  // The interval clock (docs/verification.md, "The interval clock"): an age
  // whose largest compared constant in its step is above `interval_above`
  // ticks counts in units of `interval` ticks (G) against a shared phase
  // 0..G-1, and every comparison with it may go either way while the exact
  // age is not determined by the count and the phase. An over-approximation
  // of the exact model: a proof holds for it, a violation must be replayed.
  // 1: off (every age exact).
  int interval = 1;
  int interval_above = 40;
  // The saturating clock (docs/verification.md): when > 0, an age of a step
  // with an abortTime, compared with more than `saturate_at` ticks, counts
  // exactly up to saturate_at and then only says "at least saturate_at": a
  // timer past it may fire in any later tick, or never. Coarser than the
  // interval clock (which it overrides), and also sound. 0: off.
  int saturate_at = 0;
  // "line:col" of a range, for the comments; empty: byte offsets.
  std::function<std::string(SourceRange)> where;
};

// The model's numbering, which the trail renderer needs to name things.
struct PromelaLayout {
  std::vector<std::string> robots;        // one per :players entry, in order
  std::vector<std::int64_t> step_ids;     // index -> :id
  std::vector<std::optional<std::size_t>> lead;  // index -> robot
  std::int64_t terminal_id = 0;           // T = 1 + the largest id (§7.1)
  int cap = 0;                            // CAP: where the ages stop (with the options given)
  int repeat = 0;                         // R of the model: ticks a message is said
};

// The model's time rules, stated once: the writer emits them, and
// `simulate --replay` applies the same ones to the engine's run.
struct PromelaTimeRules {
  int tick = 1;    // time units a tick
  int repeat = 1;  // R: ticks a message is said
  int cap = 0;     // CAP: where an age of a step without abortTime stops
  // A time in ticks, rounded up (the engine's `now - t >= T` with now a
  // multiple of the tick); 0 for none or not positive.
  int ticks(const std::optional<ir::Number>& time) const;
  // directive_safety: ticks a robot may keep a directive its lead has left
  // (the R copies of the message that tells it, and one tick on the way).
  int stale_window() const { return repeat + 1; }
  // bounded_leaving: ticks without progress after which a robot in `step` is
  // stuck: its abortTime, or CAP - 1 in a step without one.
  int stuck_bound(const ir::Step& step) const;
  // Where an age in `step` stops counting: its abortTime, or CAP.
  int age_cap(const ir::Step& step) const;
};
PromelaTimeRules promela_time_rules(const ir::Setplay& setplay, const PromelaOptions& options);

// The properties the model states as `ltl` formulas, in report order.
struct PromelaProperty {
  const char* name;     // the ltl formula's name
  bool cooperative;     // checked on the COOP=1, LOSS=0 build
  const char* summary;
};
const std::vector<PromelaProperty>& promela_properties();

PromelaLayout promela_layout(const ir::Setplay& setplay, const PromelaOptions& options = {});
// The tick that brings the largest time of the setplay (waitTime, abortTime,
// the hand-over window) down to at most `ticks` ticks, but no coarser than
// half the shortest abortTime.
int promela_auto_tick(const ir::Setplay& setplay, int handover, int ticks);
// What the model decides about a condition: true or false in every world, or
// nullopt when it is the world's choice (`simulate --replay` makes the same cut).
std::optional<bool> promela_constant(const ir::Condition& condition);
std::string write_promela(const ir::Setplay& setplay, const PromelaOptions& options = {});

}  // namespace setplay
