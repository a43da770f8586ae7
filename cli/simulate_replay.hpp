// simulate --replay TRAIL: a counterexample of `verify` (a trail file,
// docs/verification.md "Trail files") replayed through the real engine
// (setplay::runtime), one Engine per robot, in a world that makes the trail's
// choices and a channel that loses, duplicates and delays exactly the
// trail's copies. The robots' states are compared with the model's after
// every cycle, and the property is evaluated on the engine's run: the engine
// must break the same property at the same cycle. A disagreement is a bug in
// the model or in the engine.
#pragma once

#include <string>

#include "common.hpp"

namespace setplay::cli {

// Exit codes: 0 the engine fails the same way, 1 it does not (or the trail
// does not fit the setplay), 2 an unreadable trail or playbook.
int run_replay(const CommonOptions& common, std::string setplay_name, const std::string& trail_path);

}  // namespace setplay::cli
