// What `setplaytool dump` shows of a decode: every field the decoder reads,
// with its bytes, its nesting and what it means. The decoder reports each
// field here; without a sink (read_binary) the trace does nothing.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "setplay/frontend/read_binary.hpp"

namespace setplay::binary {

class Trace {
 public:
  explicit Trace(std::vector<BinaryField>* sink) : sink_(sink) {}

  // The field [begin, end) read as `what` (its article dropped).
  void field(std::size_t begin, std::size_t end, std::string_view what, std::string value);
  // The index of the last field, for extend() and describe().
  std::size_t last() const;
  // A field read further without a field of its own (the second byte of a
  // two-byte number, the eight of a double) ends where reading stopped, so
  // that `dump` shows every byte once.
  void extend(std::size_t index, std::size_t end);
  // Adds what the field means, e.g. the form a tag stands for.
  void describe(std::size_t index, std::string_view text);
  // Fields between enter() and leave() are nested under the last heading.
  void enter() { ++depth_; }
  void leave() { --depth_; }

 private:
  std::vector<BinaryField>* sink_;
  unsigned depth_ = 0;
};

// "a step id" is shown as "step id", in `dump` and in messages.
std::string label(std::string_view what);
// A string as `dump` and the messages quote it: control bytes as \xNN.
std::string quoted(std::string_view s);

// The form a decoded node is, by its IR variant alternative.
std::string_view point_name(std::size_t alternative);
std::string_view region_name(std::size_t alternative);
std::string_view action_name(std::size_t alternative);
std::string_view condition_name(std::size_t alternative);

}  // namespace setplay::binary
