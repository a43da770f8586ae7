// `simulate -o OUT.html`: the animated replay of one episode, a single page
// with no outside resources: the league's field as `render` draws it, our
// robots (step, lead ring), the opponents and the ball per cycle, the
// messages of every cycle, and play / pause / step / scrub controls.
#pragma once

#include <string>

#include "simulate_report.hpp"

namespace setplay::cli {

// `episode` must have been run with frames and events recorded.
std::string replay_html(const SimulateRun& run, const simulate::Episode& episode, std::string_view title);

}  // namespace setplay::cli
