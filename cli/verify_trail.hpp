// A counterexample as a file that `simulate --replay` reads back: the trail
// format "setplaytool-trail" version 1 (docs/verification.md, "Trail files").
// Per cycle it carries what the model's world chose for every robot (the
// abortCond, the transition a lead took, a next step's entry condition),
// every message said with its fate per receiver (heard, lost, duplicated,
// delayed), and the model's events (joins, enters, takes, finishes, aborts),
// so the engine can be run through exactly the same world and channel.
#pragma once

#include <string>
#include <vector>

#include "json.hpp"
#include "setplay/backends/promela_writer.hpp"

namespace setplay::cli {

inline constexpr int kTrailVersion = 1;

struct TrailMeta {
  std::string playbook, setplay, property, loss;
  bool cooperative = false;
  int tick = 1, repeat = 2, handover = 10;
};

// From the printf lines (`@m`, `@e`, `@p`, `@c`) of `spin -t`.
Json trail_document(const std::string& spin_output, const TrailMeta& meta, const PromelaLayout& layout);

// A file name for the trail of `property` in `setplay`: letters, digits, `-`, `_` and `.` only.
std::string trail_file_name(const std::string& setplay, const std::string& property);

}  // namespace setplay::cli
