// The step machine of docs/runtime.md §6-§8.
#include "setplay/runtime/engine.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "evaluate.hpp"
#include "setplay/geometry/messages.hpp"

namespace setplay::runtime {

std::string_view name(Phase phase) {
  switch (phase) {
    case Phase::idle: return "idle";
    case Phase::running: return "running";
    case Phase::finished: return "finished";
    case Phase::aborted: return "aborted";
  }
  return "?";
}

std::string_view name(Received received) {
  switch (received) {
    case Received::accepted: return "accepted";
    case Received::duplicate: return "duplicate";
    case Received::other_setplay: return "other setplay";
    case Received::not_participant: return "not a participant";
    case Received::out_of_state: return "out of state";
    case Received::malformed: return "malformed";
  }
  return "?";
}

namespace {

bool is_true(const std::optional<ir::Condition>& c) {
  return !c || std::holds_alternative<ir::CondTrue>(c->value);
}

bool simulated(const geometry::LeagueProfile& league) { return league.time_unit == geometry::TimeUnit::cycle; }

constexpr double kNever = -std::numeric_limits<double>::infinity();
// Times are compared with this tolerance (in time units): 5.6 - 2.6 is 2.9999999999999996.
constexpr double kTimeTolerance = 1e-9;

}  // namespace

Engine::Engine(const ir::Setplay& setplay, const geometry::LeagueProfile& league, EngineConfig config)
    : setplay_(setplay), league_(league), config_(config), regions_(&named_regions(league)) {
  if (config_.repeat <= 0) config_.repeat = league.league == geometry::League::sim2d ? 2 : 3;
  if (config_.handover < 0) config_.handover = simulated(league) ? 10 : 1;
  if (config_.point_tolerance < 0) config_.point_tolerance = simulated(league) ? 1.0 : 0.25;
  id_ = setplay.id ? setplay.id->value : 0;
  entries_ = std::min(setplay.players.items.size(), kMaxPlayers);
  for (std::size_t i = 0; i < entries_; ++i) {
    const auto* fixed = std::get_if<ir::FixedPlayer>(&setplay.players.items[i].value);
    fixed_.push_back(fixed != nullptr ? static_cast<int>(fixed->number) : 0);
  }
  for (std::size_t i = 0; i < setplay.parameters.size() && i < kMaxParameters; ++i) {
    parameter_types_.push_back(setplay.parameters[i].type);
  }
  std::int64_t largest = -1;
  for (const ir::Step& step : setplay.steps) largest = std::max(largest, step.id.value);
  terminal_ = largest + 1;
  for (const ir::Step& step : setplay.steps) {
    StepInfo info{};
    info.step = &step;
    info.id = step.id.value;
    info.wait = step.wait_time ? step.wait_time->value : 0;
    info.abort = step.abort_time ? step.abort_time->value : 0;
    longest_abort_ = std::max(longest_abort_, info.abort);
    info.ends_on_entry = -1;
    info.first_transition = targets_.size();
    for (std::size_t t = 0; t < step.transitions.size(); ++t) {
      const auto& tr = step.transitions[t].value;
      if (const auto* f = std::get_if<ir::Finish>(&tr); f != nullptr && is_true(f->condition) && info.ends_on_entry < 0) {
        info.ends_on_entry = static_cast<int>(t);
      }
      if (const auto* a = std::get_if<ir::Abort>(&tr); a != nullptr && is_true(a->condition) && info.ends_on_entry < 0) {
        info.ends_on_entry = static_cast<int>(t);
      }
      targets_.push_back(-1);
    }
    info.lead_entry = -1;
    info.lead_fixed = 0;
    if (const auto* role = std::get_if<ir::RoleRef>(&step.lead_player.value)) {
      if (auto index = role_index(setplay, role->name)) info.lead_entry = static_cast<std::int16_t>(*index);
    } else {
      info.lead_fixed = static_cast<int>(std::get<ir::FixedPlayer>(step.lead_player.value).number);
    }
    steps_.push_back(info);
  }
  // Targets once every step is known.
  for (std::size_t s = 0; s < steps_.size(); ++s) {
    const ir::Step& step = *steps_[s].step;
    for (std::size_t t = 0; t < step.transitions.size(); ++t) {
      if (const auto* n = std::get_if<ir::NextStep>(&step.transitions[t].value)) {
        if (auto to = index_of(n->step.value)) targets_[steps_[s].first_transition + t] = static_cast<int>(*to);
      }
    }
  }
  start_step_ = index_of(0).value_or(0);
  signature_ = Signature{id_, parameter_types_, entries_};
}

Engine::~Engine() = default;
Engine::Engine(Engine&&) noexcept = default;

void Engine::reset() { state_ = EngineState{}; }

Evaluator Engine::evaluator(const WorldModel& world) const {
  return Evaluator(setplay_, Bindings{state_.jerseys.data(), state_.parameters.data(), state_.parameters_known}, *regions_,
                   world, config_.point_tolerance);
}

std::optional<std::size_t> Engine::index_of(std::int64_t id) const {
  for (std::size_t i = 0; i < steps_.size(); ++i) {
    if (steps_[i].id == id) return i;
  }
  return std::nullopt;
}

int Engine::lead_of(std::size_t step) const {
  const StepInfo& s = steps_[step];
  if (s.lead_entry >= 0) return state_.jerseys[static_cast<std::size_t>(s.lead_entry)];
  return s.lead_fixed;
}

int Engine::target_of(std::size_t step, std::size_t transition) const {
  return targets_[steps_[step].first_transition + transition];
}

bool Engine::is_successor(std::size_t from, std::size_t to) const { return first_transition_to(from, to) >= 0; }

int Engine::first_transition_to(std::size_t from, std::size_t to) const {
  for (std::size_t t = 0; t < steps_[from].step->transitions.size(); ++t) {
    if (target_of(from, t) == static_cast<int>(to)) return static_cast<int>(t);
  }
  return -1;
}

std::optional<std::int64_t> Engine::step_id() const {
  if (state_.step < 0) return std::nullopt;
  return steps_[static_cast<std::size_t>(state_.step)].id;
}

std::optional<std::int64_t> Engine::pending_step_id() const {
  if (state_.step < 0 || state_.pending < 0) return std::nullopt;
  const int to = target_of(static_cast<std::size_t>(state_.step), static_cast<std::size_t>(state_.pending));
  if (to < 0) return std::nullopt;
  return steps_[static_cast<std::size_t>(to)].id;
}

bool Engine::leads() const {
  return state_.phase == Phase::running && lead_of(static_cast<std::size_t>(state_.step)) == config_.jersey;
}

std::optional<int> Engine::lead_jersey() const {
  if (state_.step < 0) return std::nullopt;
  return lead_of(static_cast<std::size_t>(state_.step));
}

// ------------------------------------------------------------------ outbox

void Engine::queue(const MessageText& text, bool replaces_steps) {
  if (replaces_steps) {
    // A newer state makes queued step messages out of date (§6.3): one said
    // already is dropped, one never said keeps a single copy (every decision
    // is said at least once: it carries the transition's directives).
    std::uint8_t kept = 0;
    std::array<MessageText, kOutboxSize> texts{};
    std::array<std::uint8_t, kOutboxSize> copies{};
    const auto full = static_cast<std::uint8_t>(std::clamp(config_.repeat, 1, 255));
    for (std::uint8_t i = 0; i < state_.outbox_count; ++i) {
      const std::size_t at = (state_.outbox_head + i) % kOutboxSize;
      const std::string_view queued = state_.outbox[at].view();
      const bool step = !queued.empty() && queued.front() >= '0' && queued.front() <= '9';
      if (step && state_.copies[at] < full) continue;
      texts[kept] = state_.outbox[at];
      copies[kept] = step ? 1 : state_.copies[at];
      ++kept;
    }
    state_.outbox = texts;
    state_.copies = copies;
    state_.outbox_head = 0;
    state_.outbox_count = kept;
  }
  if (state_.outbox_count == kOutboxSize) return;  // full: cannot happen with kMaxParameters chunks
  const std::size_t at = (state_.outbox_head + state_.outbox_count) % kOutboxSize;
  state_.outbox[at] = text;
  state_.copies[at] = static_cast<std::uint8_t>(std::clamp(config_.repeat, 1, 255));
  ++state_.outbox_count;
}

void Engine::queue_step(std::int64_t current, std::int64_t next) {
  if (auto text = encode_text(step_message(current, next))) queue(*text, true);
}

void Engine::queue_end(bool finished) {
  if (auto text = encode_text(end_message(finished))) queue(*text, false);
}

void Engine::emit(double now) {
  state_.said = MessageText{};
  if (state_.outbox_count > 0) {
    const std::size_t at = state_.outbox_head;
    state_.said = state_.outbox[at];
    if (--state_.copies[at] == 0) {
      state_.outbox_head = static_cast<std::uint8_t>((state_.outbox_head + 1) % kOutboxSize);
      --state_.outbox_count;
    }
    return;
  }
  // The old lead repeats on every other cycle only, so that in 2D the new
  // lead finds the team's single channel free at least half the time.
  if (now < state_.handover_until) {
    if (!state_.handover_rest) state_.said = state_.handover_text;
    state_.handover_rest = !state_.handover_rest;
  }
}

// ------------------------------------------------------------------ update

void Engine::update(const WorldModel& world) {
  const double now = world.time();
  if (state_.phase == Phase::idle) {
    try_start(world, now);
  } else if (state_.phase == Phase::running) {
    run(world, now);
  }
  emit(now);
}

bool Engine::recruit(const WorldModel& world) {
  // Candidates in jersey order, so the tie-break (smallest jersey sequence) is
  // the smallest candidate sequence.
  std::array<int, kMaxCandidates> candidate{};
  std::array<geometry::Vec2, kMaxCandidates> at{};
  std::size_t candidates = 0;
  const int goalie = world.goalie();
  for (int j = 1; j <= kTeamSize && candidates < kMaxCandidates; ++j) {
    if (std::find(fixed_.begin(), fixed_.end(), j) != fixed_.end()) continue;
    if (j == goalie) continue;
    const auto p = world.position(PlayerId{ir::Team::our, j});
    if (!p) continue;
    candidate[candidates] = j;
    at[candidates] = *p;
    ++candidates;
  }
  std::array<std::size_t, kMaxPlayers> role_entry{};
  std::size_t roles = 0;
  for (std::size_t e = 0; e < entries_; ++e) {
    if (fixed_[e] == 0) role_entry[roles++] = e;
  }
  if (roles > candidates) return false;
  // Targets: each role's `at` in the start step, evaluated now.
  std::array<double, kMaxPlayers * kMaxCandidates> cost{};
  const Evaluator eval = evaluator(world);
  const ir::Step& start = *steps_[start_step_].step;
  for (std::size_t r = 0; r < roles; ++r) {
    std::optional<geometry::Vec2> target;
    for (const ir::Participation& p : start.participants) {
      const auto* role = std::get_if<ir::RoleRef>(&p.player.value);
      if (role == nullptr || !p.at) continue;
      if (role_index(setplay_, role->name) == role_entry[r]) {
        target = eval.centre(*p.at);
        break;
      }
    }
    for (std::size_t c = 0; c < candidates; ++c) cost[r * candidates + c] = target ? geometry::distance(at[c], *target) : 0;
  }
  std::array<std::uint8_t, kMaxPlayers> chosen{};
  if (!assign_min_total({cost.data(), roles * candidates}, roles, candidates, chosen, scratch_)) return false;
  for (std::size_t e = 0; e < entries_; ++e) state_.jerseys[e] = static_cast<std::uint8_t>(fixed_[e]);
  for (std::size_t r = 0; r < roles; ++r) state_.jerseys[role_entry[r]] = static_cast<std::uint8_t>(candidate[chosen[r]]);
  return true;
}

void Engine::try_start(const WorldModel& world, double now) {
  if (steps_.empty() || now < state_.aside_until) return;
  const StepInfo& start = steps_[start_step_];
  // A fixed lead that is not me cannot start: skip the work.
  if (start.lead_entry < 0 && start.lead_fixed != config_.jersey) return;
  if (!evaluator(world).holds(start.step->condition)) return;
  const EngineState before = state_;
  if (!recruit(world) || lead_of(start_step_) != config_.jersey) {
    state_ = before;
    return;
  }
  for (std::size_t i = 0; i < parameter_types_.size(); ++i) {
    const ir::ParamType type = parameter_types_[i];
    ParamValue v;
    v.type = type;
    if (auto given = world.parameter(i, type); given && given->type == type) {
      v = *given;
    } else {
      if (type == ir::ParamType::integer) v.integer = 1;
      if (type == ir::ParamType::point) v.point = world.ball();
      if (type == ir::ParamType::region) v.region = 0;  // `field`, the first canonical name
    }
    state_.parameters[i] = v;
    state_.parameters_known = static_cast<std::uint8_t>(state_.parameters_known | (1u << i));
  }
  // The start message: the text form when it fits the budget, else compact.
  const Message start_msg = start_message(id_, bindings(), {state_.parameters.data(), parameter_types_.size()});
  const auto text = encode_text(start_msg);
  const auto budget = league_.message_budget;
  const bool text_fits = text && (!budget || text->size <= *budget) && league_.message_spaces_allowed;
  const bool use_text = config_.form == MessageForm::text || (config_.form == MessageForm::automatic && text_fits);
  const auto compact = use_text && text ? std::nullopt : encode_compact_start(id_, bindings());
  if (!(use_text && text) && !compact) {  // nothing can carry this start: do not start
    state_ = before;
    return;
  }
  state_.phase = Phase::running;
  if (use_text && text) {
    queue(*text, false);
  } else {
    queue(*compact, false);
    for (std::size_t i = 0; i < parameter_types_.size(); ++i) {
      std::array<MessageText, 10> chunks{};
      const std::size_t n = encode_compact_parameter(i, state_.parameters[i], chunks);
      for (std::size_t c = 0; c < n; ++c) queue(chunks[c], false);
    }
  }
  state_.step = -1;
  enter(start_step_, now);
  if (state_.phase != Phase::running) queue_end(state_.phase == Phase::finished);
}

void Engine::enter(std::size_t step, double now) {
  state_.step = static_cast<std::int16_t>(step);
  state_.pending = -1;
  state_.t_entry = now;
  state_.t_progress = now;
  const int ends = steps_[step].ends_on_entry;
  if (ends >= 0) {
    const auto& tr = steps_[step].step->transitions[static_cast<std::size_t>(ends)].value;
    end(std::holds_alternative<ir::Finish>(tr), ends);
  }
}

void Engine::end(bool finished, int final_transition) {
  state_.phase = finished ? Phase::finished : Phase::aborted;
  state_.pending = static_cast<std::int16_t>(final_transition);
  state_.handover_until = kNever;  // a robot out of the play no longer announces a step change
}

void Engine::run(const WorldModel& world, double now) {
  const auto s = static_cast<std::size_t>(state_.step);
  const StepInfo& info = steps_[s];
  // 1. The abort timer: no progress for abortTime.
  if (info.abort > 0 && now - state_.t_progress >= info.abort - kTimeTolerance) {
    const bool lead = leads();
    end(false);
    if (lead) queue_end(false);
    return;
  }
  const bool lead = leads();
  const Evaluator eval = evaluator(world);
  // 2. abortCond, by the current lead.
  if (lead && setplay_.abort_condition && eval.holds(*setplay_.abort_condition)) {
    end(false);
    queue_end(false);
    return;
  }
  // 3. The lead chooses the first transition whose condition holds.
  if (lead && state_.pending < 0 && now - state_.t_entry >= info.wait - kTimeTolerance) {
    const auto& transitions = info.step->transitions;
    for (std::size_t t = 0; t < transitions.size(); ++t) {
      const auto& tr = transitions[t].value;
      const std::optional<ir::Condition>* condition = std::visit([](const auto& x) { return &x.condition; }, tr);
      if (!eval.holds(*condition)) continue;
      if (std::holds_alternative<ir::NextStep>(tr)) {
        const int to = target_of(s, t);
        if (to < 0) continue;  // a target that does not exist: lint rejects it
        state_.pending = static_cast<std::int16_t>(t);
        state_.t_progress = now;
        queue_step(info.id, steps_[static_cast<std::size_t>(to)].id);
        if (lead_of(static_cast<std::size_t>(to)) != config_.jersey) {
          state_.handover_text = state_.outbox[(state_.outbox_head + state_.outbox_count - 1) % kOutboxSize];
          state_.handover_until = now + config_.handover;
          state_.handover_rest = true;  // its own copies come first
        }
      } else if (std::holds_alternative<ir::Finish>(tr)) {
        end(true, static_cast<int>(t));
        queue_step(terminal_, -1);
        queue_end(true);
      } else {
        end(false, static_cast<int>(t));
        queue_end(false);
      }
      return;
    }
    return;
  }
  // 4. The lead of the pending step verifies its entry.
  if (state_.pending >= 0) {
    const int to = target_of(s, static_cast<std::size_t>(state_.pending));
    if (to >= 0 && lead_of(static_cast<std::size_t>(to)) == config_.jersey &&
        eval.holds(steps_[static_cast<std::size_t>(to)].step->condition)) {
      enter(static_cast<std::size_t>(to), now);
      queue_step(steps_[static_cast<std::size_t>(to)].id, -1);
      if (state_.phase != Phase::running) queue_end(state_.phase == Phase::finished);
    }
  }
}

// ------------------------------------------------------------------ receive

Received Engine::receive(std::string_view text, const WorldModel& world) {
  const double now = world.time();
  const auto message = decode_compact(text, signature_);
  if (!message) return is_start_of_other(text, id_) ? Received::other_setplay : Received::malformed;
  switch (message->kind) {
    case MessageKind::start: return receive_start(*message, now);
    case MessageKind::parameter: return receive_parameter(*message);
    case MessageKind::step: return receive_step(*message, now);
    case MessageKind::end:
      if (state_.phase != Phase::running) return Received::out_of_state;
      end(message->finished);
      state_.handover_until = kNever;
      return Received::accepted;
  }
  return Received::malformed;
}

Received Engine::receive_start(const Message& m, double now) {
  if (state_.phase != Phase::idle) return state_.phase == Phase::running ? Received::duplicate : Received::out_of_state;
  bool named = false;
  std::uint16_t seen = 0;
  for (std::size_t e = 0; e < entries_; ++e) {
    const int j = m.jerseys[e];
    if (j < 1 || j > kTeamSize || (seen & (1u << j)) != 0) return Received::malformed;
    if (fixed_[e] != 0 && fixed_[e] != j) return Received::malformed;
    seen = static_cast<std::uint16_t>(seen | (1u << j));
    named = named || j == config_.jersey;
  }
  if (!named) {
    // A play of this setplay runs without me: a second initiator would split
    // the team, so I stand aside for the longest abortTime (§3).
    state_.aside_until = now + longest_abort_;
    return Received::not_participant;
  }
  for (std::size_t e = 0; e < entries_; ++e) state_.jerseys[e] = m.jerseys[e];
  state_.parameters_known = 0;
  if (m.parameters_included) {
    for (std::size_t i = 0; i < parameter_types_.size(); ++i) {
      state_.parameters[i] = m.parameters[i];
      state_.parameters_known = static_cast<std::uint8_t>(state_.parameters_known | (1u << i));
    }
  }
  state_.phase = Phase::running;
  enter(start_step_, now);
  return Received::accepted;
}

Received Engine::receive_parameter(const Message& m) {
  const std::size_t i = m.parameter_index;
  if (state_.phase != Phase::running || i >= parameter_types_.size()) return Received::out_of_state;
  if ((state_.parameters_known >> i) & 1u) return Received::duplicate;
  if (static_cast<std::size_t>(m.chunks) * kCompactChunk > kMaxMessageLength) return Received::malformed;
  if (state_.chunk_total[i] != 0 && state_.chunk_total[i] != m.chunks) return Received::out_of_state;
  if (m.chunk + 1 < m.chunks && m.chunk_text.size != kCompactChunk) return Received::malformed;
  state_.chunk_total[i] = m.chunks;
  std::copy(m.chunk_text.chars.begin(), m.chunk_text.chars.begin() + m.chunk_text.size,
            state_.chunks[i].begin() + static_cast<std::ptrdiff_t>(m.chunk * kCompactChunk));
  if (m.chunk + 1 == m.chunks) state_.last_chunk_size[i] = m.chunk_text.size;
  state_.chunk_seen[i] = static_cast<std::uint16_t>(state_.chunk_seen[i] | (1u << m.chunk));
  if (state_.chunk_seen[i] != (1u << m.chunks) - 1) return Received::accepted;
  const std::size_t size = (m.chunks - 1u) * kCompactChunk + state_.last_chunk_size[i];
  auto value = parse_value(std::string_view(state_.chunks[i].data(), size), parameter_types_[i]);
  if (!value) {
    state_.chunk_seen[i] = 0;
    state_.chunk_total[i] = 0;
    return Received::malformed;
  }
  state_.parameters[i] = *value;
  state_.parameters_known = static_cast<std::uint8_t>(state_.parameters_known | (1u << i));
  return Received::accepted;
}

Received Engine::receive_step(const Message& m, double now) {
  if (state_.phase != Phase::running) return Received::out_of_state;
  const auto s = static_cast<std::size_t>(state_.step);
  if (m.next == -1 && m.current == terminal_) {
    end(true);
    state_.handover_until = kNever;
    return Received::accepted;
  }
  const auto c = index_of(m.current);
  if (!c) return Received::out_of_state;
  const int pending_target = state_.pending >= 0 ? target_of(s, static_cast<std::size_t>(state_.pending)) : -1;
  const bool forward = *c != s && (static_cast<int>(*c) == pending_target || is_successor(s, *c));
  std::optional<std::size_t> n;
  if (m.next >= 0) {
    n = index_of(m.next);
    if (!n || !is_successor(*c, *n)) return Received::out_of_state;
  }
  if (*c == s) {
    if (!n) return Received::duplicate;
    if (state_.pending < 0) {
      state_.pending = static_cast<std::int16_t>(first_transition_to(s, *n));
      state_.t_progress = now;
      state_.handover_until = kNever;
      return Received::accepted;
    }
    return pending_target == static_cast<int>(*n) ? Received::duplicate : Received::out_of_state;
  }
  if (!forward) return Received::out_of_state;
  enter(*c, now);
  state_.handover_until = kNever;
  if (n && state_.phase == Phase::running) state_.pending = static_cast<std::int16_t>(first_transition_to(*c, *n));
  return Received::accepted;
}

// ------------------------------------------------------------------ orders

Orders Engine::orders(const WorldModel& world, const Skills& skills) const {
  Orders out;
  if (state_.phase == Phase::idle || state_.step < 0) return out;
  const Evaluator eval = evaluator(world);
  const PlayerId me{ir::Team::our, config_.jersey};
  const ir::Step& step = *steps_[static_cast<std::size_t>(state_.step)].step;
  for (const ir::Participation& p : step.participants) {
    if (!p.at || state_.phase != Phase::running) continue;
    if (auto who = eval.player(p.player); who && *who == me) {
      out.hold = eval.centre(*p.at);
      break;
    }
  }
  if (state_.pending < 0) return out;
  const auto& tr = step.transitions[static_cast<std::size_t>(state_.pending)].value;
  // The pending transition's directives; after an end, those of the
  // transition that ended the play (a finish's `shoot`), for the robot that took it.
  const std::optional<ir::DirectiveList>* directives =
      std::visit([](const auto& x) { return &x.directives; }, tr);
  if (!*directives) return out;
  for (const ir::Directive& d : (*directives)->items) {
    if (!eval.names(d.players, me)) continue;
    for (const ir::Action& a : d.actions.items) {
      const ir::Action* current = &a;
      if (const auto* seq = std::get_if<ir::ActSeq>(&a.value)) {
        current = nullptr;
        for (const ir::Action& inner : seq->actions) {
          if (!skills.done(inner)) {
            current = &inner;
            break;
          }
        }
      }
      if (current != nullptr && out.count < kMaxOrders) out.actions[out.count++] = Order{current, d.negated};
    }
  }
  return out;
}

std::optional<geometry::Vec2> Engine::point(const ir::Point& p, const WorldModel& world) const {
  return evaluator(world).point(p);
}

std::optional<geometry::Vec2> Engine::centre(const ir::Region& r, const WorldModel& world) const {
  return evaluator(world).centre(r);
}

std::optional<PlayerId> Engine::player(const ir::PlayerRef& ref, const WorldModel& world) const {
  return evaluator(world).player(ref);
}

}  // namespace setplay::runtime
