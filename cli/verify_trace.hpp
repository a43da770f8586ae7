// A SPIN trail as a message trace in `simulate`'s terms: per cycle, who said
// what and who lost it, who entered which step and who left the play, with
// the setplay's line:col. Read from the printf lines the model writes
// (`@m`, `@e`, `@p`) when `spin -t` replays the trail.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "setplay/backends/promela_writer.hpp"

namespace setplay::cli {

struct TraceEvent {
  long cycle = 0;
  std::string robot;
  std::string what;     // `says "0 1"`, `enters step 1`, `finishes`
  std::string detail;   // receivers and losses, or the source location
  bool loop_start = false;  // the cycle of a lasso starts here
};

// One printf line of the model (`@m`, `@e`, `@p`, `@c`, `@t`) in `spin -t`'s
// output: the one parse that the trace and the trail file both read.
struct SpinLine {
  std::string tag;                  // "@m", ...
  std::vector<std::string> fields;  // after the tag, as written
  std::vector<long> values;         // the fields as numbers (-1: not a number)
  bool loop_start = false;          // the first line after pan's START OF CYCLE mark
};
std::vector<SpinLine> parse_spin_lines(const std::string& spin_output);

// `where(step index, transition index or -1)`: the source location to quote.
std::vector<TraceEvent> parse_trail(const std::string& spin_output, const PromelaLayout& layout,
                                    const std::function<std::string(long, long)>& where);

std::string format_trace(const std::vector<TraceEvent>& events);

// The message (a, b) of the model in the engine's text form (§7.1).
std::string message_text(long a, long b, const PromelaLayout& layout);

}  // namespace setplay::cli
