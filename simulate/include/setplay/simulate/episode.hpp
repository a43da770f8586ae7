// One episode: a world, one engine per robot sharing nothing, and a channel
// that loses (probability P), delays (K ticks) and in 2D carries at most one
// message per team per tick.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "setplay/runtime/engine.hpp"
#include "setplay/simulate/scenario.hpp"

namespace setplay::simulate {

struct ChannelOptions {
  double loss = 0;     // each delivery to each robot is lost with this probability
  int delay = 0;       // extra ticks before a message is heard (0: heard the next tick)
  int repeat = 0;      // the engines' repetition (0: league default)
  std::uint64_t seed = 1;
};

enum class EventKind : std::uint8_t { sent, busy, received, lost, state };
std::string_view name(EventKind kind);

struct Event {
  int tick = 0;
  double time = 0;
  int robot = 0;  // jersey
  EventKind kind = EventKind::state;
  std::string message;  // the message text (sent, busy, received, lost)
  std::string detail;   // what the receiver did, or the new state
};

enum class Outcome : std::uint8_t { finished, aborted, split, not_started, timeout };
std::string_view name(Outcome outcome);

struct RobotResult {
  int jersey = 0;
  bool recruited = false;  // named in the start message
  std::string role;        // the :players entry it was bound to (a role's name, or "#N"), when it joined
  runtime::Phase phase = runtime::Phase::idle;
  std::optional<std::int64_t> step;
  double left_at = -1;        // when it stopped running
  double last_received = -1;  // the last message of this setplay it heard
  double last_progress = -1;  // its engine's last progress (t_progress)
  double last_decision = -1;  // the last state change it made itself (in update)
  double abort_time = 0;      // abortTime of the step it was in when it left
};

struct FrameRobot {
  Vec2 at;
  std::int64_t step = -1;  // -1: not in the play
  bool lead = false;
  runtime::Phase phase = runtime::Phase::idle;
};

struct Frame {
  int tick = 0;
  double time = 0;
  Vec2 ball;
  std::vector<FrameRobot> our;  // in scenario order
  std::vector<Vec2> opponents;
  ir::PlayMode play_mode = ir::PlayMode::play_on;
};

struct Episode {
  Outcome outcome = Outcome::not_started;
  int ticks = 0;
  double start_time = 0;  // the clock at the start (scenario `start_time`)
  double end_time = 0;
  std::vector<std::string> sent;  // what the channel carried, in order
  std::vector<Event> events;      // when recorded
  std::vector<RobotResult> robots;
  std::vector<Frame> frames;      // when recorded
};

struct Record {
  bool events = false;
  bool frames = false;
};

Episode run_episode(const ir::Setplay& setplay, const Scenario& scenario, const ChannelOptions& channel, Record record);

// The horizon: the scenario's max_time, or the sum of every step's waitTime
// and abortTime plus 20 ticks.
double horizon(const ir::Setplay& setplay, const Scenario& scenario);

}  // namespace setplay::simulate
