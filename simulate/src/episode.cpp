#include "setplay/simulate/episode.hpp"

#include <algorithm>
#include <memory>
#include <random>

#include "setplay/simulate/behaviour.hpp"

namespace setplay::simulate {

std::string_view name(EventKind kind) {
  switch (kind) {
    case EventKind::sent: return "sent";
    case EventKind::busy: return "busy";
    case EventKind::received: return "received";
    case EventKind::lost: return "lost";
    case EventKind::state: return "state";
  }
  return "?";
}

std::string_view name(Outcome outcome) {
  switch (outcome) {
    case Outcome::finished: return "finished";
    case Outcome::aborted: return "aborted";
    case Outcome::split: return "split";
    case Outcome::not_started: return "not_started";
    case Outcome::timeout: return "timeout";
  }
  return "?";
}

double horizon(const ir::Setplay& setplay, const Scenario& scenario) {
  if (scenario.max_time > 0) return scenario.max_time;
  const Kinematics& kin = kinematics(scenario.league);
  double total = 0;
  for (const ir::Step& s : setplay.steps) {
    total += (s.wait_time ? s.wait_time->value : 0) + (s.abort_time ? s.abort_time->value : 0);
  }
  if (total <= 0) total = 1000 * kin.tick;
  return total + 20 * kin.tick;
}

namespace {

struct InFlight {
  int due = 0;     // tick it is heard
  int to = 0;      // index of the receiving robot
  std::string text;
};

// Platform-independent uniform [0, 1).
double uniform(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

std::string describe(const runtime::Engine& e) {
  std::string out(runtime::name(e.phase()));
  if (e.phase() == runtime::Phase::running) {
    out = "step " + std::to_string(*e.step_id());
    if (auto p = e.pending_step_id()) out += " -> " + std::to_string(*p) + " chosen";
    if (e.leads()) out += " (lead)";
  }
  return out;
}

struct Snapshot {
  runtime::Phase phase;
  std::int16_t step, pending;
  bool operator==(const Snapshot&) const = default;
};

Snapshot snap(const runtime::Engine& e) { return {e.phase(), e.state().step, e.state().pending}; }

}  // namespace

Episode run_episode(const ir::Setplay& setplay, const Scenario& scenario, const ChannelOptions& channel, Record record) {
  World world(scenario.league, scenario.play_mode, scenario.ball, scenario.team, scenario.opponents, scenario.goalie);
  const geometry::LeagueProfile& league = world.profile();
  const Kinematics& kin = world.kin();
  world.set_start(static_cast<int>(scenario.start_time / kin.tick + 0.5), scenario.our_goals, scenario.opp_goals);
  const std::size_t n = scenario.team.size();
  // Parameter values in declaration order.
  std::vector<std::optional<runtime::ParamValue>> params(setplay.parameters.size());
  for (const auto& [pname, value] : scenario.parameters) {
    for (std::size_t i = 0; i < setplay.parameters.size(); ++i) {
      if (setplay.parameters[i].name == pname) params[i] = value;
    }
  }
  std::vector<std::unique_ptr<runtime::Engine>> engines;
  std::vector<RobotView> views;
  for (const Robot& r : scenario.team) {
    runtime::EngineConfig config;
    config.jersey = r.id.jersey;
    config.repeat = channel.repeat;
    engines.push_back(std::make_unique<runtime::Engine>(setplay, league, config));
    views.emplace_back(world, r.id.jersey);
    views.back().set_parameters(&params);
  }
  Episode ep;
  ep.robots.resize(n);
  for (std::size_t i = 0; i < n; ++i) ep.robots[i].jersey = scenario.team[i].id.jersey;
  std::mt19937_64 rng(channel.seed);
  std::vector<InFlight> in_flight;
  const int last_tick = static_cast<int>(horizon(setplay, scenario) / kin.tick + 0.5);  // ticks from the start
  bool started = false;
  std::vector<bool> recruited(n, false);
  const bool one_per_team = scenario.league == geometry::League::sim2d;

  const auto event = [&](std::size_t robot, EventKind kind, std::string message, std::string detail) {
    if (!record.events) return;
    ep.events.push_back(Event{world.tick(), world.time(), scenario.team[robot].id.jersey, kind, std::move(message),
                              std::move(detail)});
  };
  const auto note = [&](std::size_t i, const Snapshot& before, bool own) {
    const runtime::Engine& e = *engines[i];
    if (snap(e) == before) return;
    if (own && e.phase() == runtime::Phase::running) ep.robots[i].last_decision = world.time();
    if (before.phase == runtime::Phase::running && e.phase() != runtime::Phase::running) {
      ep.robots[i].left_at = world.time();
      const auto s = before.step;
      const ir::Step& step = setplay.steps[static_cast<std::size_t>(s)];
      ep.robots[i].abort_time = step.abort_time ? step.abort_time->value : 0;
    }
    if (before.phase == runtime::Phase::idle && e.phase() != runtime::Phase::idle) {
      started = true;
      for (std::size_t k = 0; k < n; ++k) {
        const auto b = e.bindings();
        recruited[k] = recruited[k] || std::find(b.begin(), b.end(), scenario.team[k].id.jersey) != b.end();
      }
    }
    event(i, EventKind::state, "", describe(e));
  };

  int tick = 0;
  for (; tick <= last_tick; ++tick) {
    // 1. Deliver what is due, in sending order.
    std::vector<InFlight> due;
    for (auto it = in_flight.begin(); it != in_flight.end();) {
      if (it->due <= tick) {
        due.push_back(std::move(*it));
        it = in_flight.erase(it);
      } else {
        ++it;
      }
    }
    for (const InFlight& m : due) {
      runtime::Engine& e = *engines[static_cast<std::size_t>(m.to)];
      const Snapshot before = snap(e);
      const runtime::Received r = e.receive(m.text, views[static_cast<std::size_t>(m.to)]);
      if (r != runtime::Received::malformed && r != runtime::Received::other_setplay) {
        ep.robots[static_cast<std::size_t>(m.to)].last_received = world.time();
      }
      // A robot that stays out of the play hears everything: only what it takes part in is traced.
      if (before.phase != runtime::Phase::idle || r == runtime::Received::accepted) {
        event(static_cast<std::size_t>(m.to), EventKind::received, m.text, std::string(runtime::name(r)));
      }
      note(static_cast<std::size_t>(m.to), before, false);
    }
    // 2. Every engine updates and may say one message.
    std::vector<std::size_t> senders;
    for (std::size_t i = 0; i < n; ++i) {
      const Snapshot before = snap(*engines[i]);
      engines[i]->update(views[i]);
      note(i, before, true);
      if (!engines[i]->outgoing().empty()) senders.push_back(i);
    }
    // 3. The channel.
    std::vector<std::size_t> carried = senders;
    if (one_per_team && senders.size() > 1) {
      const std::size_t pick = static_cast<std::size_t>(rng() % senders.size());
      carried = {senders[pick]};
      for (const std::size_t s : senders) {
        if (s != senders[pick]) event(s, EventKind::busy, std::string(engines[s]->outgoing()), "the team's channel is taken");
      }
    }
    for (const std::size_t s : carried) {
      const std::string text(engines[s]->outgoing());
      ep.sent.push_back(text);
      event(s, EventKind::sent, text, "");
      for (std::size_t to = 0; to < n; ++to) {
        if (to == s) continue;
        if (channel.loss > 0 && uniform(rng) < channel.loss) {
          event(to, EventKind::lost, text, "");
          continue;
        }
        in_flight.push_back(InFlight{tick + 1 + channel.delay, static_cast<int>(to), text});
      }
    }
    // 4. Robots act on their orders, 5. the world moves.
    for (std::size_t i = 0; i < n; ++i) {
      SimSkills skills(world, *engines[i], views[i]);
      act(world, *engines[i], views[i], engines[i]->orders(views[i], skills));
    }
    if (record.frames) {
      Frame f;
      f.tick = world.tick();
      f.time = world.time();
      f.ball = world.ball().at;
      f.play_mode = world.play_mode();
      for (std::size_t i = 0; i < n; ++i) {
        const runtime::Engine& e = *engines[i];
        FrameRobot fr;
        fr.at = world.our()[i].at;
        fr.phase = e.phase();
        if (e.running()) fr.step = *e.step_id();
        fr.lead = e.leads();
        f.our.push_back(fr);
      }
      for (const Robot& o : world.opp()) f.opponents.push_back(o.at);
      ep.frames.push_back(std::move(f));
    }
    // Done: the play started, nobody runs, nothing is said or in flight.
    const bool anyone_running = std::any_of(engines.begin(), engines.end(), [](const auto& e) { return e->running(); });
    if (started && !anyone_running && senders.empty() && in_flight.empty()) break;
    world.step();
  }
  ep.ticks = std::min(tick, last_tick) + 1;
  ep.start_time = scenario.start_time;
  ep.end_time = world.time();
  // Outcomes.
  std::size_t finished = 0, aborted = 0, running = 0, absent = 0, total = 0;
  for (std::size_t i = 0; i < n; ++i) {
    RobotResult& r = ep.robots[i];
    const runtime::Engine& e = *engines[i];
    r.recruited = recruited[i];
    r.phase = e.phase();
    if (e.state().step >= 0) r.step = setplay.steps[static_cast<std::size_t>(e.state().step)].id.value;
    r.last_progress = e.phase() == runtime::Phase::idle ? -1 : e.state().t_progress;
    const auto bound = e.bindings();
    for (std::size_t k = 0; k < bound.size(); ++k) {
      if (bound[k] != r.jersey) continue;
      const auto& entry = setplay.players.items[k].value;
      const auto* role = std::get_if<ir::RoleRef>(&entry);
      r.role = role ? role->name : "#" + std::to_string(r.jersey);
    }
    if (!r.recruited) continue;
    ++total;
    switch (e.phase()) {
      case runtime::Phase::finished: ++finished; break;
      case runtime::Phase::aborted: ++aborted; break;
      case runtime::Phase::running: ++running; break;
      case runtime::Phase::idle: ++absent; break;
    }
  }
  if (!started) ep.outcome = Outcome::not_started;
  else if (running > 0) ep.outcome = Outcome::timeout;
  else if (finished == total) ep.outcome = Outcome::finished;
  else if (finished == 0) ep.outcome = Outcome::aborted;
  else ep.outcome = Outcome::split;
  return ep;
}

}  // namespace setplay::simulate
