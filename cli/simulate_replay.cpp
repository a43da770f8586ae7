#include "simulate_replay.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include <fmt/format.h>

#include "drawing.hpp"
#include "json.hpp"
#include "setplay/backends/promela_writer.hpp"
#include "setplay/runtime/engine.hpp"
#include "verify_trail.hpp"

namespace setplay::cli {

namespace {

// Every condition the model leaves to the world becomes a `canPassReg` to a
// point whose x names it; the replay world answers from the trail.
enum Slot : int { kAbortCond = 1, kTransition = 2, kEntry = 3 };
constexpr double kSlotScale = 100000;

ir::Condition slot_condition(int kind, std::size_t step, std::size_t transition) {
  ir::PlayerRef me;
  me.value = ir::FixedPlayer{ir::Team::our, 1, false, {}};
  ir::CondCanPassRegion pass;
  pass.from.items.push_back(me);
  ir::PtFixed at;
  at.x.value = ir::Number{kind * kSlotScale + static_cast<double>(step) * 100 + static_cast<double>(transition), {}};
  at.y.value = ir::Number{0, {}};
  pass.to.value = ir::Point{at, {}};
  ir::Condition c;
  c.value = ir::Box<ir::CondCanPassRegion>(std::move(pass));
  return c;
}

void replace(std::optional<ir::Condition>& c, int kind, std::size_t step, std::size_t transition) {
  if (c && !promela_constant(*c)) c = slot_condition(kind, step, transition);
}

// The setplay with its world-dependent conditions replaced by slots.
ir::Setplay with_slots(const ir::Setplay& original) {
  ir::Setplay sp = original;
  replace(sp.abort_condition, kAbortCond, 0, 0);
  for (std::size_t s = 0; s < sp.steps.size(); ++s) {
    replace(sp.steps[s].condition, kEntry, s, 0);
    for (std::size_t t = 0; t < sp.steps[s].transitions.size(); ++t) {
      std::visit([&](auto& tr) { replace(tr.condition, kTransition, s, t); }, sp.steps[s].transitions[t].value);
    }
  }
  return sp;
}

struct Choice {
  std::optional<bool> abort_cond, entry;
  std::optional<long> transition;  // -1: no condition holds
};

struct Copy {
  long from = -1, to = 0;
  std::string text, fate;
};

struct Cycle {
  std::map<long, Choice> choices;  // per robot
  std::vector<Copy> copies;
  Json events = Json::array();
};

struct Trail {
  std::string setplay, property, loss;
  bool cooperative = false;
  int tick = 1, repeat = 2, handover = 10, cap = 0;
  std::vector<std::string> robots;
  long last = 0;
  std::optional<long> loop_start;
  std::map<long, Cycle> cycles;
};

std::optional<Trail> read_trail(const std::string& path, std::string& error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = "cannot read `" + path + "`";
    return std::nullopt;
  }
  Json doc = Json::parse(in, nullptr, false);
  if (doc.is_discarded() || !doc.is_object() || doc.value("format", "") != "setplaytool-trail") {
    error = "`" + path + "` is not a trail file of `verify --trail-dir`";
    return std::nullopt;
  }
  if (doc.value("version", 0) != kTrailVersion) {
    error = fmt::format("`{}`: trail version {} (this tool reads version {})", path, doc.value("version", 0), kTrailVersion);
    return std::nullopt;
  }
  try {
    Trail t;
    t.setplay = doc.at("setplay").get<std::string>();
    t.property = doc.at("property").get<std::string>();
    t.loss = doc.at("loss").get<std::string>();
    t.cooperative = doc.at("cooperative").get<bool>();
    t.tick = doc.at("tick").get<int>();
    t.repeat = doc.at("repeat").get<int>();
    t.handover = doc.at("handover").get<int>();
    t.cap = doc.at("cap").get<int>();
    t.robots = doc.at("robots").get<std::vector<std::string>>();
    t.last = doc.at("last_cycle").get<long>();
    if (!doc.at("loop_start").is_null()) t.loop_start = doc.at("loop_start").get<long>();
    for (const Json& c : doc.at("cycles")) {
      Cycle& cycle = t.cycles[c.at("cycle").get<long>()];
      for (const Json& ch : c.at("choices")) {
        Choice& choice = cycle.choices[ch.at("robot").get<long>()];
        if (ch.contains("abort_cond")) choice.abort_cond = ch["abort_cond"].get<bool>();
        if (ch.contains("entry")) choice.entry = ch["entry"].get<bool>();
        if (ch.contains("transition")) choice.transition = ch["transition"].is_null() ? -1 : ch["transition"].get<long>();
      }
      for (const Json& m : c.at("messages")) {
        cycle.copies.push_back(Copy{m.value("from", -1L), m.at("to").get<long>(), m.at("text").get<std::string>(),
                                    m.at("fate").get<std::string>()});
      }
      cycle.events = c.at("events");
    }
    if (t.tick < 1 || t.repeat < 1 || t.robots.empty() || t.robots.size() > runtime::kMaxPlayers || t.last < 0 ||
        t.last > 100000) {
      error = "`" + path + "`: a value out of range";
      return std::nullopt;
    }
    return t;
  } catch (const Json::exception& e) {
    error = "`" + path + "`: " + e.what();
    return std::nullopt;
  }
}

// The world one robot sees in one cycle: the trail's choices, the time of
// the cycle (tick × cycle), every participant at the same spot (so
// recruitment binds the roles to jerseys in :players order).
class ReplayWorld final : public runtime::WorldModel {
 public:
  ReplayWorld(double time, int me, const std::vector<int>& jerseys, const Choice* choice, bool idle)
      : time_(time), me_(me), jerseys_(jerseys), choice_(choice), idle_(idle) {}
  double time() const override { return time_; }
  ir::PlayMode play_mode() const override { return ir::PlayMode::play_on; }
  geometry::Vec2 ball() const override { return {0, 0}; }
  std::optional<runtime::PlayerId> ball_owner() const override { return std::nullopt; }
  int me() const override { return me_; }
  std::optional<geometry::Vec2> position(runtime::PlayerId p) const override {
    if (p.team == ir::Team::our && std::find(jerseys_.begin(), jerseys_.end(), p.jersey) != jerseys_.end()) {
      return geometry::Vec2{0, 0};
    }
    return std::nullopt;
  }
  bool can_pass_player(runtime::PlayerId, runtime::PlayerId) const override { return false; }
  bool can_shoot(runtime::PlayerId) const override { return false; }
  bool near_offside_line(runtime::PlayerId) const override { return false; }
  bool can_pass_point(runtime::PlayerId, geometry::Vec2 to) const override {
    const long slot = std::lround(to.x);
    const long kind = slot / static_cast<long>(kSlotScale);
    if (kind == kAbortCond) return choice_ && choice_->abort_cond.value_or(false);
    if (kind == kTransition) return choice_ && choice_->transition && *choice_->transition == slot % 100;
    if (kind == kEntry) return idle_ || (choice_ && choice_->entry.value_or(false));  // idle: step 0 is feasible (§3)
    return false;
  }

 private:
  double time_;
  int me_;
  const std::vector<int>& jerseys_;
  const Choice* choice_;
  bool idle_;
};

// A robot's state as the model has it: what the comparison looks at.
struct RobotState {
  int phase = 0;  // 0 idle, 1 running, 2 finished, 3 aborted
  long step = -1, pend = -1;
  friend bool operator==(const RobotState& a, const RobotState& b) {
    if (a.phase != b.phase) return false;
    return a.phase != 1 || (a.step == b.step && a.pend == b.pend);
  }
};

class Replay {
 public:
  Replay(const ir::Setplay& original, const Trail& trail)
      : trail_(trail), sp_(with_slots(original)), n_(trail.robots.size()) {
    std::vector<bool> used(runtime::kTeamSize + 1, false);
    used[1] = true;  // the goalie is never recruited
    for (const ir::PlayerRef& p : sp_.players.items) {
      if (const auto* f = std::get_if<ir::FixedPlayer>(&p.value)) used[static_cast<std::size_t>(f->number)] = true;
    }
    int next = 2;
    for (const ir::PlayerRef& p : sp_.players.items) {
      if (const auto* f = std::get_if<ir::FixedPlayer>(&p.value)) {
        jerseys_.push_back(static_cast<int>(f->number));
        continue;
      }
      while (next <= runtime::kTeamSize && used[static_cast<std::size_t>(next)]) ++next;
      jerseys_.push_back(next++);
    }
    const geometry::LeagueProfile& league = geometry::profile(geometry::League::sim2d);
    for (std::size_t r = 0; r < n_; ++r) {
      runtime::EngineConfig config;
      config.jersey = jerseys_[r];
      config.repeat = trail.repeat;
      config.handover = trail.handover;
      config.form = runtime::MessageForm::text;
      engines_.emplace_back(sp_, league, config);
    }
    model_.resize(n_);
    stale_.assign(n_, 0);
    directed_ = directed_robots();
    inbox_.resize(n_);
    late_.resize(n_);
  }

  // Runs the trail (and, for a lasso, `laps` more rounds of its loop).
  // Returns the first disagreement, or nothing.
  std::optional<std::string> run(int laps, std::ostream& out) {
    // A cycle is one step of the model, so a lasso closes at the end of a
    // cycle: the loop is the cycles loop_start..last, and the state after
    // `last` is the state before loop_start.
    const long end = trail_.last;
    std::vector<long> order;
    for (long c = 0; c <= end; ++c) order.push_back(c);
    if (trail_.loop_start && *trail_.loop_start <= end) {
      for (int l = 0; l < laps; ++l) {
        for (long c = *trail_.loop_start; c <= end; ++c) order.push_back(c);
      }
    }
    for (std::size_t i = 0; i < order.size(); ++i) {
      const long c = order[i];
      const bool lap = i > static_cast<std::size_t>(end);
      if (auto d = cycle(static_cast<long>(i), trail_.cycles.count(c) ? trail_.cycles.at(c) : kEmpty, lap, out)) return d;
    }
    return std::nullopt;
  }

  // The engine's verdict on the trail's property.
  std::string verdict(bool& agrees) const {
    const std::string& p = trail_.property;
    if (p == "termination" || p == "liveness") {
      bool running = false, all_finished = true;
      for (const runtime::Engine& e : engines_) {
        running = running || e.running() || !e.outgoing().empty();
        all_finished = all_finished && e.phase() == runtime::Phase::finished;
      }
      agrees = p == "termination" ? running : !all_finished;
      if (p == "termination") {
        return agrees ? "a robot is still in the setplay after the trail and its repeated loop: the play does not end"
                      : "every robot left the setplay";
      }
      return agrees ? "not every robot finishes" : "every robot finished";
    }
    agrees = first_flag_ && first_flag_->first == trail_.last;
    if (!first_flag_) return "the engine never breaks it";
    return fmt::format("the engine breaks it at cycle {} ({}); the model's trail ends at cycle {}", first_flag_->first,
                       first_flag_->second, trail_.last);
  }

 private:
  inline static const Cycle kEmpty{};

  static int phase_of(runtime::Phase p) {
    switch (p) {
      case runtime::Phase::idle: return 0;
      case runtime::Phase::running: return 1;
      case runtime::Phase::finished: return 2;
      case runtime::Phase::aborted: return 3;
    }
    return 0;
  }

  RobotState engine_state(std::size_t r) const {
    const runtime::EngineState& s = engines_[r].state();
    return RobotState{phase_of(s.phase), s.step, s.pending};
  }

  std::string describe(const RobotState& s) const {
    static const char* const names[] = {"idle", "running", "finished", "aborted"};
    std::string out = names[s.phase];
    if (s.phase == 1 && s.step >= 0 && static_cast<std::size_t>(s.step) < sp_.steps.size()) {
      out += fmt::format(" in step {}", sp_.steps[static_cast<std::size_t>(s.step)].id.value);
      if (s.pend >= 0) out += fmt::format(", transition {} pending", s.pend);
    }
    return out;
  }

  std::optional<std::size_t> step_index(std::int64_t id) const {
    for (std::size_t s = 0; s < sp_.steps.size(); ++s) {
      if (sp_.steps[s].id.value == id) return s;
    }
    return std::nullopt;
  }

  std::optional<std::size_t> entry_of(const ir::PlayerRef& ref) const {
    for (std::size_t i = 0; i < sp_.players.items.size(); ++i) {
      const ir::PlayerRef& e = sp_.players.items[i];
      const auto* a = std::get_if<ir::RoleRef>(&ref.value);
      const auto* b = std::get_if<ir::RoleRef>(&e.value);
      if (a && b && a->name == b->name) return i;
      const auto* fa = std::get_if<ir::FixedPlayer>(&ref.value);
      const auto* fb = std::get_if<ir::FixedPlayer>(&e.value);
      if (fa && fb && fa->team == ir::Team::our && fa->number == fb->number) return i;
    }
    return std::nullopt;
  }

  std::optional<std::size_t> lead_of(std::size_t step) const { return entry_of(sp_.steps[step].lead_player); }

  // Per (step, transition): the robots its do/dont name (directive safety).
  std::map<std::pair<long, long>, std::vector<std::size_t>> directed_robots() const {
    std::map<std::pair<long, long>, std::vector<std::size_t>> out;
    for (std::size_t s = 0; s < sp_.steps.size(); ++s) {
      for (std::size_t t = 0; t < sp_.steps[s].transitions.size(); ++t) {
        const auto* next = std::get_if<ir::NextStep>(&sp_.steps[s].transitions[t].value);
        if (!next || !next->directives) continue;
        std::vector<std::size_t>& robots = out[{static_cast<long>(s), static_cast<long>(t)}];
        for (const ir::Directive& d : next->directives->items) {
          for (const ir::PlayerRef& p : d.players.items) {
            if (auto r = entry_of(p); r && std::find(robots.begin(), robots.end(), *r) == robots.end()) robots.push_back(*r);
          }
        }
      }
    }
    return out;
  }

  std::optional<std::size_t> target(long s, long t) const {
    if (s < 0 || t < 0) return std::nullopt;
    const auto* next = std::get_if<ir::NextStep>(&sp_.steps[static_cast<std::size_t>(s)].transitions[static_cast<std::size_t>(t)].value);
    if (!next) return std::nullopt;
    return step_index(next->step.value);
  }

  // The model's directive safety bookkeeping, on the engine's states: robot
  // `me` went from `before` to `after`.
  void moved(std::size_t me, const RobotState& before, const RobotState& after) {
    if (before == after) return;
    if (before.phase == 1 && before.pend >= 0) {
      auto tgt = target(before.step, before.pend);
      bool decider = lead_of(static_cast<std::size_t>(before.step)) == me || (tgt && lead_of(*tgt) == me);
      auto it = directed_.find({before.step, before.pend});
      if (decider && it != directed_.end()) {
        for (std::size_t r : it->second) {
          RobotState other = engine_state(r);
          if (r != me && other.phase == 1 && other.step == before.step && other.pend == before.pend && stale_[r] == 0) {
            stale_[r] = 1;
          }
        }
      }
    }
    if (before.phase == 1 && (after.phase != 1 || after.step != before.step)) stale_[me] = 0;
    const bool learnt = after.phase == 1 && after.pend >= 0 &&
                        (before.phase != 1 || before.step != after.step || before.pend < 0);
    if (learnt) {
      // learnt from a late copy after its lead left: stale at once
      auto it = directed_.find({after.step, after.pend});
      auto lead = lead_of(static_cast<std::size_t>(after.step));
      if (it != directed_.end() && lead && *lead != me &&
          std::find(it->second.begin(), it->second.end(), me) != it->second.end()) {
        RobotState l = engine_state(*lead);
        if (!(l.phase == 1 && l.step == after.step && l.pend == after.pend)) stale_[me] = 1;
      }
    }
  }

  void apply_model_events(const Json& events) {
    for (const Json& e : events) {
      const auto r = e.at("robot").get<std::size_t>();
      if (r >= n_) continue;
      const std::string what = e.at("event").get<std::string>();
      RobotState& m = model_[r];
      if (what == "joins") m = RobotState{1, 0, -1};
      if (what == "finishes") m.phase = 2;
      if (what == "aborts") m.phase = 3;
      if (what == "enters") {
        m.step = static_cast<long>(step_index(e.at("step").get<std::int64_t>()).value_or(sp_.steps.size()));
        m.pend = -1;
      }
      if (what == "takes") m.pend = e.at("transition").get<long>();
    }
  }

  std::optional<std::string> cycle(long c, const Cycle& trail, bool lap, std::ostream& out) {
    const double now = static_cast<double>(c) * trail_.tick;
    std::vector<std::string> said(n_);
    for (std::size_t r = 0; r < n_; ++r) {
      auto found = trail.choices.find(static_cast<long>(r));
      const Choice* choice = found == trail.choices.end() ? nullptr : &found->second;
      runtime::Engine& e = engines_[r];
      const RobotState at_start = engine_state(r);
      ReplayWorld world(now, jerseys_[r], jerseys_, choice, e.phase() == runtime::Phase::idle);
      for (const std::string& text : inbox_[r]) {
        RobotState before = engine_state(r);
        e.receive(text, world);
        moved(r, before, engine_state(r));
      }
      inbox_[r].clear();
      RobotState before = engine_state(r);
      e.update(world);
      RobotState after = engine_state(r);
      moved(r, before, after);
      said[r] = std::string(e.outgoing());
      if (!(at_start == after)) out << fmt::format("  {:>5}  {:<12} {}\n", c, trail_.robots[r], describe(after));
    }
    // The channel: each copy as the trail says.
    std::vector<std::vector<std::string>> next(n_);
    for (std::size_t s = 0; s < n_; ++s) {
      std::string model_text;
      for (const Copy& copy : trail.copies) {
        if (copy.from == static_cast<long>(s)) model_text = copy.text;
      }
      const bool start = !said[s].empty() && (said[s][0] == 'S' || said[s][0] == 'P');
      const std::string engine_text = start ? "S (start)" : said[s];
      if (engine_text != model_text && n_ > 1) {
        return fmt::format("cycle {}: {} says \"{}\" in the engine, \"{}\" in the model", c, trail_.robots[s], engine_text,
                           model_text);
      }
      if (said[s].empty()) continue;
      std::string fates;
      for (const Copy& copy : trail.copies) {
        if (copy.from != static_cast<long>(s) || copy.to < 0 || static_cast<std::size_t>(copy.to) >= n_) continue;
        auto to = static_cast<std::size_t>(copy.to);
        if (copy.fate == "heard" || copy.fate == "duplicated") next[to].push_back(said[s]);
        if (copy.fate == "duplicated") next[to].push_back(said[s]);
        if (copy.fate == "delayed") late_next_[to] = said[s];
        fates += fmt::format("{}{} {}", fates.empty() ? "" : ", ", trail_.robots[to], copy.fate);
      }
      out << fmt::format("  {:>5}  {:<12} says \"{}\"  -> {}\n", c, trail_.robots[s], said[s], fates);
    }
    for (std::size_t r = 0; r < n_; ++r) {
      if (late_[r]) next[r].push_back(*late_[r]);
      late_[r] = late_next_.count(r) ? std::optional(late_next_[r]) : std::nullopt;
    }
    late_next_.clear();
    inbox_ = std::move(next);
    // The model's state after this cycle, from its events (a lap repeats them).
    if (!lap) {
      apply_model_events(trail.events);
      for (std::size_t r = 0; r < n_; ++r) {
        if (!(model_[r] == engine_state(r))) {
          return fmt::format("cycle {}: {} is {} in the engine, {} in the model", c, trail_.robots[r],
                             describe(engine_state(r)), describe(model_[r]));
        }
      }
    }
    tick(c);
    return std::nullopt;
  }

  // The clock: the properties' flags, as the model computes them.
  void tick(long c) {
    if (first_flag_) return;
    const std::string& p = trail_.property;
    for (std::size_t r = 0; r < n_; ++r) {
      if (stale_[r] > 0 && stale_[r] <= rules_.stale_window()) ++stale_[r];
    }
    bool fin = false, abt = false;
    for (std::size_t r = 0; r < n_; ++r) {
      fin = fin || engines_[r].phase() == runtime::Phase::finished;
      abt = abt || engines_[r].phase() == runtime::Phase::aborted;
    }
    if (p == "no_split" && fin && abt) first_flag_ = {c, "one robot finished, another aborted"};
    for (std::size_t r = 0; r < n_ && !first_flag_; ++r) {
      if (p == "directive_safety" && stale_[r] > rules_.stale_window()) {
        first_flag_ = {c, trail_.robots[r] + " keeps a directive its lead has left"};
      }
      if (p == "bounded_leaving" && late(r, c)) first_flag_ = {c, trail_.robots[r] + " waits past its bound"};
    }
  }

  bool late(std::size_t r, long c) const {
    const runtime::EngineState& s = engines_[r].state();
    if (s.phase != runtime::Phase::running) return false;
    const auto step = static_cast<std::size_t>(s.step);
    // the model's own rules (backends/promela_writer), on the engine's clock
    const ir::Step& st = sp_.steps[step];
    const long age = std::min<long>(c + 1 - std::lround(s.t_progress / trail_.tick), rules_.age_cap(st));
    const int bound = rules_.stuck_bound(st);
    return age > bound;
  }

  const Trail& trail_;
  PromelaTimeRules rules_{trail_.tick, trail_.repeat, trail_.cap};
  ir::Setplay sp_;
  std::size_t n_;
  std::vector<int> jerseys_;
  std::vector<runtime::Engine> engines_;
  std::vector<RobotState> model_;
  std::vector<int> stale_;
  std::map<std::pair<long, long>, std::vector<std::size_t>> directed_;
  std::vector<std::vector<std::string>> inbox_;
  std::vector<std::optional<std::string>> late_;
  std::map<std::size_t, std::string> late_next_;
  std::optional<std::pair<long, std::string>> first_flag_;
};

}  // namespace

int run_replay(const CommonOptions& common, std::string setplay_name, const std::string& trail_path) {
  std::string error;
  std::optional<Trail> trail = read_trail(trail_path, error);
  if (!trail) {
    std::cerr << "setplaytool simulate: error: " << error << '\n';
    return kUsageOrIo;
  }
  if (setplay_name.empty()) setplay_name = trail->setplay;
  DrawingInput input;
  if (int code = load_for_drawing("simulate", common, setplay_name, input); code >= 0) return code;
  const ir::Setplay& setplay = input.playbook.setplays.front();
  const PromelaLayout layout = promela_layout(setplay);
  if (layout.robots != trail->robots) {
    std::cerr << "setplaytool simulate: error: the trail's robots are not the :players of `" << setplay.name << "`\n";
    return kInputErrors;
  }
  std::cout << fmt::format("replay of {} ({}, {}, loss {}, 1 tick = {} time unit{}, {} copies) in the engine\n",
                           trail_path, trail->setplay, trail->property, trail->loss, trail->tick,
                           trail->tick == 1 ? "" : "s", trail->repeat);
  std::cout << fmt::format("  {:>5}  {:<12} {}\n", "cycle", "robot", "event");
  Replay replay(setplay, *trail);
  if (auto disagreement = replay.run(2, std::cout)) {
    std::cout << "DISAGREEMENT (a bug in the model or in the engine): " << *disagreement << '\n';
    return kInputErrors;
  }
  bool agrees = false;
  const std::string verdict = replay.verdict(agrees);
  std::cout << fmt::format("{}: {} {}: {}\n", trail->property, agrees ? "the engine agrees:" : "DISAGREEMENT:",
                           agrees ? "violated" : "not violated as the model says", verdict);
  return agrees ? kOk : kInputErrors;
}

}  // namespace setplay::cli
