// The model follows docs/runtime.md section by section; the comments in the
// generated text name the section and the setplay's line:col. A cycle is one
// atomic step of one process: every robot's turn in :players order, then the
// clock delivers what was said and ticks the timers, so a cycle is one
// deterministic sequence plus the explicit choices (world, loss): no
// interleaving to explore, and one stored state per cycle. Timers are ages
// that stop counting at the constant they are compared with, so the
// saturation changes no comparison: the abstraction is exact in time (with
// tick 1) and finite.
#include "setplay/backends/promela_writer.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>

#include <fmt/format.h>

#include "overload.hpp"
#include "short_text.hpp"

namespace setplay {

namespace {

constexpr std::size_t kNone = 255;
constexpr int kMaxTicks = 200;

enum class Truth { yes, no, maybe };

Truth truth(const ir::Condition& c);
Truth truth_all(const std::vector<ir::Condition>& operands, bool conjunction) {
  bool unknown = false;
  for (const ir::Condition& op : operands) {
    Truth t = truth(op);
    if (t == (conjunction ? Truth::no : Truth::yes)) return t;
    if (t == Truth::maybe) unknown = true;
  }
  if (unknown) return Truth::maybe;
  return conjunction ? Truth::yes : Truth::no;
}

// Only what is constant in every world is decided here; every other condition
// is the world's choice.
Truth truth(const ir::Condition& c) {
  return ir::visit(Overload{[](const ir::CondTrue&) { return Truth::yes; },
                            [](const ir::CondFalse&) { return Truth::no; },
                            [](const ir::CondAnd& a) { return truth_all(a.operands, true); },
                            [](const ir::CondOr& o) { return truth_all(o.operands, false); },
                            [](const ir::CondNot& n) {
                              Truth t = truth(*n.operand);
                              return t == Truth::maybe ? t : (t == Truth::yes ? Truth::no : Truth::yes);
                            },
                            [](const auto&) { return Truth::maybe; }},
                   c.value);
}

Truth truth(const std::optional<ir::Condition>& c) { return c ? truth(*c) : Truth::yes; }

// A time in ticks of `tick` time units, rounded up (0 stays 0: "never").
int ticks(const std::optional<ir::Number>& n, int tick) {
  if (!n || !(n->value > 0)) return 0;
  return static_cast<int>(std::min<double>(std::ceil(n->value / tick), kMaxTicks));
}

int handover_ticks(const PromelaOptions& o) { return (o.handover + o.tick - 1) / o.tick; }

// A tick of K time units is K engine cycles: a robot says K copies in it, so
// R copies take ceil(R / K) ticks (the model is the engine called once a tick).
int repeat_ticks(const PromelaOptions& o) { return (o.repeat + o.tick - 1) / o.tick; }

enum class Kind { next, finish, abort };

struct TransInfo {
  Kind kind = Kind::next;
  std::size_t target = kNone;
  Truth cond = Truth::yes;
  std::vector<std::size_t> directed;  // robots named by its do/dont
  SourceRange range;
  std::string text;
};

struct StepInfo {
  std::int64_t id = 0;
  std::size_t lead = kNone;
  int wait = 0, abort = 0;
  Truth entry = Truth::yes;
  std::vector<TransInfo> trans;
  int end_on_entry = 0;  // 0, or the phase an unconditional finish/abort gives (§6.2)
  SourceRange range;
  // The interval clock: which of the step's ages count in units of G.
  bool coarse_wait = false, coarse_prog = false;
};

struct Model {
  std::vector<std::string> robots, procs;
  std::vector<SourceRange> robot_ranges;
  std::vector<StepInfo> steps;
  Truth abort_cond = Truth::no;
  int cap = 0;
  PromelaTimeRules rules;
};

std::optional<std::size_t> resolve(const ir::Setplay& sp, const ir::PlayerRef& ref) {
  for (std::size_t i = 0; i < sp.players.items.size(); ++i) {
    const ir::PlayerRef& entry = sp.players.items[i];
    const auto* role = ir::get_if<ir::RoleRef>(&ref.value);
    const auto* entry_role = ir::get_if<ir::RoleRef>(&entry.value);
    if (role && entry_role && role->name == entry_role->name) return i;
    const auto* fixed = ir::get_if<ir::FixedPlayer>(&ref.value);
    const auto* entry_fixed = ir::get_if<ir::FixedPlayer>(&entry.value);
    if (fixed && entry_fixed && fixed->team == ir::Team::our && entry_fixed->number == fixed->number) return i;
  }
  return std::nullopt;
}

std::string identifier(std::string_view name) {
  std::string out;
  for (char c : name) out += (std::isalnum(static_cast<unsigned char>(c)) != 0) ? c : '_';
  return out;
}

std::string robot_name(const ir::PlayerRef& ref) {
  if (const auto* role = ir::get_if<ir::RoleRef>(&ref.value)) return role->name;
  const auto* fixed = ir::get_if<ir::FixedPlayer>(&ref.value);
  return fmt::format("player{}", fixed ? fixed->number : 0);
}

Model build(const ir::Setplay& sp, const PromelaOptions& options) {
  Model m;
  for (std::size_t i = 0; i < sp.players.items.size(); ++i) {
    m.robots.push_back(robot_name(sp.players.items[i]));
    m.procs.push_back(fmt::format("robot{}_{}", i, identifier(m.robots.back())));
    m.robot_ranges.push_back(sp.players.items[i].range);
  }
  std::map<std::int64_t, std::size_t> index;
  for (std::size_t i = 0; i < sp.steps.size(); ++i) index.emplace(sp.steps[i].id.value, i);
  int largest = repeat_ticks(options) + handover_ticks(options);
  for (const ir::Step& step : sp.steps) {
    StepInfo info;
    info.id = step.id.value;
    info.range = step.range;
    info.lead = resolve(sp, step.lead_player).value_or(kNone);
    info.wait = ticks(step.wait_time, options.tick);
    info.abort = ticks(step.abort_time, options.tick);
    info.entry = truth(step.condition);
    largest = std::max({largest, info.wait, info.abort});
    for (const ir::Transition& tr : step.transitions) {
      TransInfo t;
      t.range = tr.range;
      const std::optional<ir::DirectiveList>* directives = nullptr;
      ir::visit(Overload{[&](const ir::NextStep& n) {
                           t.kind = Kind::next;
                           auto it = index.find(n.step.value);
                           t.target = it == index.end() ? kNone : it->second;
                           t.cond = truth(n.condition);
                           t.text = fmt::format("nextStep {}", n.step.value);
                           directives = &n.directives;
                         },
                         [&](const ir::Finish& f) {
                           t.kind = Kind::finish;
                           t.cond = truth(f.condition);
                           t.text = "finish";
                           directives = &f.directives;
                         },
                         [&](const ir::Abort& a) {
                           t.kind = Kind::abort;
                           t.cond = truth(a.condition);
                           t.text = "abort";
                           directives = &a.directives;
                         }},
                tr.value);
      if (directives && *directives) {
        for (const ir::Directive& d : (*directives)->items) {
          for (const ir::PlayerRef& p : d.players.items) {
            if (auto r = resolve(sp, p); r && std::find(t.directed.begin(), t.directed.end(), *r) == t.directed.end()) {
              t.directed.push_back(*r);
            }
          }
        }
        std::sort(t.directed.begin(), t.directed.end());
      }
      if (info.end_on_entry == 0 && t.kind != Kind::next && t.cond == Truth::yes) {
        info.end_on_entry = t.kind == Kind::finish ? 2 : 3;
      }
      info.trans.push_back(std::move(t));
    }
    m.steps.push_back(std::move(info));
  }
  m.abort_cond = sp.abort_condition ? truth(*sp.abort_condition) : Truth::no;
  m.cap = largest + 2;
  m.rules = PromelaTimeRules{options.tick, repeat_ticks(options), m.cap};
  if (options.saturate_at > 0) {
    // only the abort timers: a step without one compares its age with CAP
    // for bounded_leaving, which must stay exact
    for (StepInfo& st : m.steps) st.coarse_prog = st.abort > options.saturate_at;
  } else if (options.interval > 1) {
    for (std::size_t s = 0; s < m.steps.size(); ++s) {
      StepInfo& st = m.steps[s];
      st.coarse_wait = st.wait > options.interval_above;
      st.coarse_prog = m.rules.age_cap(sp.steps[s]) > options.interval_above;
    }
  }
  return m;
}

class Writer {
 public:
  Writer(const ir::Setplay& sp, const PromelaOptions& options) : sp_(sp), options_(options), m_(build(sp, options)) {}

  std::string run() {
    header();
    globals();
    helpers();
    hear();
    for (std::size_t r = 0; r < m_.robots.size(); ++r) robot(r);
    properties();
    clock();
    team();
    ltl();
    return std::move(out_);
  }

 private:
  std::string at(SourceRange range) const {
    return options_.where ? options_.where(range) : fmt::format("@{}", range.begin);
  }
  std::string step_name(std::size_t s) const {
    return fmt::format("step {} ({})", m_.steps[s].id, at(m_.steps[s].range));
  }
  std::size_t n() const { return m_.robots.size(); }
  int granule() const { return options_.saturate_at > 0 ? 1 : std::max(1, options_.interval); }
  int saturate() const { return options_.saturate_at; }
  // `age >= thr` for an age of robot r: exact, or with the interval clock what
  // may hold (`must` false) or must hold (`must` true). A count c with the
  // shared phase ph stands for an exact age in [max(0, (c-1)G + ph + 1), cG + ph]
  // (docs/verification.md, "The interval clock").
  std::string age_ge(std::string_view age, std::size_t r, int thr, bool coarse, bool must) const {
    if (!coarse) return fmt::format("{}[{}] >= {}", age, r, thr);
    // the saturating clock: a count at its top may be at thr; it never must
    if (saturate() > 0) return must ? std::string("false") : fmt::format("{}[{}] >= {}", age, r, saturate());
    if (must) return fmt::format("({0}[{1}] > 0 && ({0}[{1}] - 1) * G + ph + 1 >= {2})", age, r, thr);
    return fmt::format("({}[{}] * G + ph >= {})", age, r, thr);
  }
  // Where a coarse count stops: from there on its lower bound is above thr.
  int coarse_cap(int thr) const { return (thr + granule() - 1) / granule() + 1; }
  std::size_t terminal() const { return m_.steps.size(); }
  void line(std::string_view text) {
    out_ += text;
    out_ += '\n';
  }

  void header() {
    line(fmt::format("/* The team running setplay `{}` ({}): a Promela model generated by setplaytool from the IR.",
                     sp_.name, at(sp_.range)));
    line("   Semantics: docs/runtime.md (the sections are named below). Abstraction and properties:");
    line("   docs/verification.md. Messages use step indices; the comments give ids and line:col. */");
    line("#ifndef LOSS");
    line("#define LOSS 0  /* 0 none, 1 drop, 2 drop or duplicate, 3 drop, duplicate or delay one cycle */");
    line("#endif");
    line(fmt::format("#define N {}        /* robots, one per :players entry */", n()));
    line(fmt::format("#define T {}        /* the terminal pseudo-step (§7.1), announced as id {} */", terminal(),
                     terminal_id()));
    line(fmt::format("#define R {}        /* ticks every message is said: its {} copies (§6.3) at {} a tick */",
                     repeat_ticks(options_), options_.repeat, options_.tick));
    line(fmt::format("#define H {}        /* hand-over window in ticks (§6.3): {} time units */", handover_ticks(options_),
                     options_.handover));
    line(fmt::format("/* One tick is {} time unit(s) of the league; times are rounded up to ticks. */", options_.tick));
    line(fmt::format("#define CAP {}      /* ages stop here: above every time compared with */", m_.cap));
    if (saturate() > 0) {
      line(fmt::format("/* The saturating clock: an abort timer of more than {0} ticks counts to {0} and then may fire in any", saturate()));
      line("   later tick, or never; see docs/verification.md */");
    }
    if (granule() > 1) {
      line(fmt::format("#define G {}        /* the interval clock: an age compared with more than {} ticks counts in units", granule(),
                       options_.interval_above));
      line("                     of G ticks against the shared phase ph; see docs/verification.md */");
    }
    line("#define NONE 255   /* no pending transition */");
    line("#define NEG 255    /* -1 in a message */");
    line("#define START 254  /* the start message S<id> ... */");
    line("#define IDLE 0");
    line("#define RUN 1");
    line("#define FIN 2");
    line("#define ABT 3");
    line("");
    line("/* Robots, in :players order:");
    for (std::size_t r = 0; r < n(); ++r) line(fmt::format("   {} {} ({})", r, m_.robots[r], at(m_.robot_ranges[r])));
    line("   Steps, by index:");
    for (std::size_t s = 0; s < m_.steps.size(); ++s) {
      const StepInfo& st = m_.steps[s];
      line(fmt::format("   {} = {}: lead {}, waitTime {}, abortTime {}{}", s, step_name(s),
                       st.lead == kNone ? "(none)" : m_.robots[st.lead], st.wait, st.abort,
                       st.end_on_entry == 2 ? ", finishes on entry" : st.end_on_entry == 3 ? ", aborts on entry" : ""));
      for (std::size_t t = 0; t < st.trans.size(); ++t) {
        line(fmt::format("     transition {}: {} ({})", t, st.trans[t].text, at(st.trans[t].range)));
      }
    }
    line("*/");
    line("");
  }

  std::int64_t terminal_id() const {
    std::int64_t largest = -1;
    for (const StepInfo& s : m_.steps) largest = std::max(largest, s.id);
    return largest + 1;
  }

  void globals() {
    line("/* §2: a robot's state, one entry per robot. Ages count ticks since t_entry and t_progress. */");
    line("byte phase[N]; byte step[N]; byte pend[N] = NONE;");
    line("byte entry_age[N]; byte prog_age[N];");
    if (granule() > 1) line("byte ph;  /* the interval clock's phase: the cycle modulo G */");
    line("/* the outbox: up to two messages with copies left; the hand-over repetition (§6.3) */");
    line("byte o0a[N]; byte o0b[N]; byte o0c[N]; byte o1a[N]; byte o1b[N]; byte o1c[N];");
    line("byte o2a[N]; byte o2b[N]; byte o2c[N]; byte o3a[N]; byte o3b[N]; byte o3c[N];");
    line("byte hoa[N]; byte hob[N]; byte holeft[N]; bool horest[N];  /* horest: skip the next chance (§6.3) */");
    line("/* what each robot says this cycle, delivered by the clock */");
    line("byte sa[N]; byte sb[N]; bool said[N];");
    line("/* directive safety: ticks a robot has kept directives its lead has left (0: not stale) */");
    line("byte stale[N];");
    line("bool quiet; bool started;");
    line("bool split; bool all_finished; bool waits_late; bool stale_kept;  /* the properties' flags */");
    line("bool uncoop;  /* the run has left the cooperative world of `liveness` */");
    line("bool moved; bool progressed;  /* some robot made progress (§2: t_progress) in this cycle, in the last one */");
    line("hidden short cycle;  /* for the trace only: not part of the state */");
    line(fmt::format("chan inbox[N] = [{}] of {{ byte, byte }};", 2 * n() + 2));
    line("#if LOSS == 3");
    line("byte la[N]; byte lb[N]; bool late[N]; byte na[N]; byte nb[N]; bool nlate[N];");
    line("#endif");
    line("");
  }

  // robots `r` must not be (or cannot be) in state (s, t) with that directive
  std::string directed_expr(const TransInfo& t, std::string_view me) const {
    std::string out;
    for (std::size_t r : t.directed) out += fmt::format("{}{} == {}", out.empty() ? "" : " || ", me, r);
    return out.empty() ? "false" : "(" + out + ")";
  }

  void helpers() {
    line("/* §6.3: the outbox is a FIFO (four slots here: the most the model's robots queue at once). */");
    line("inline shift(me) {  /* drop the empty head */");
    line("  o0a[me] = o1a[me]; o0b[me] = o1b[me]; o0c[me] = o1c[me]; o1a[me] = o2a[me]; o1b[me] = o2b[me]; o1c[me] = o2c[me];");
    line("  o2a[me] = o3a[me]; o2b[me] = o3b[me]; o2c[me] = o3c[me]; o3a[me] = 0; o3b[me] = 0; o3c[me] = 0");
    line("}");
    line("inline push(me, a, b) {");
    line("  if");
    line("  :: o0c[me] == 0 -> o0a[me] = a; o0b[me] = b; o0c[me] = R");
    line("  :: o0c[me] > 0 && o1c[me] == 0 -> o1a[me] = a; o1b[me] = b; o1c[me] = R");
    line("  :: o0c[me] > 0 && o1c[me] > 0 && o2c[me] == 0 -> o2a[me] = a; o2b[me] = b; o2c[me] = R");
    line("  :: o0c[me] > 0 && o1c[me] > 0 && o2c[me] > 0 -> o3a[me] = a; o3b[me] = b; o3c[me] = R");
    line("  fi");
    line("}");
    line("#define is_step(x) (x != START && x != NEG)");
    line("/* A newer step message: an older one said at least once is dropped, one not yet said keeps one copy.");
    line("   Only the head can have been said. Start and end messages stay. */");
    line("inline qstep(me, a, b) {");
    line("  if :: o1c[me] > 0 && is_step(o1a[me]) -> o1c[me] = 1 :: else -> skip fi;");
    line("  if :: o2c[me] > 0 && is_step(o2a[me]) -> o2c[me] = 1 :: else -> skip fi;");
    line("  if :: o3c[me] > 0 && is_step(o3a[me]) -> o3c[me] = 1 :: else -> skip fi;");
    line("  if");
    line("  :: o0c[me] > 0 && is_step(o0a[me]) && o0c[me] < R -> shift(me)");
    line("  :: o0c[me] > 0 && is_step(o0a[me]) && o0c[me] == R -> o0c[me] = 1");
    line("  :: else -> skip");
    line("  fi;");
    line("  push(me, a, b)");
    line("}");
    line("inline qend(me, a, b) { push(me, a, b) }");
    line("");
    line("/* Directive safety: when the lead of step s (or of the pending target) leaves the state (s, t),");
    line("   every other robot still in it with a directive of t is stale (§8). */");
    line("inline mark_stale(me) {");
    line("  if");
    for (std::size_t s = 0; s < m_.steps.size(); ++s) {
      const StepInfo& st = m_.steps[s];
      for (std::size_t t = 0; t < st.trans.size(); ++t) {
        const TransInfo& tr = st.trans[t];
        if (tr.kind != Kind::next || tr.directed.empty() || tr.target == kNone) continue;
        std::size_t lead_to = m_.steps[tr.target].lead;
        std::string deciders = fmt::format("me == {}", st.lead == kNone ? 254 : st.lead);
        if (lead_to != kNone && lead_to != st.lead) deciders += fmt::format(" || me == {}", lead_to);
        line(fmt::format("  :: step[me] == {} && pend[me] == {} && ({}) ->  /* {}: {} */", s, t, deciders,
                         step_name(s), tr.text));
        for (std::size_t r : tr.directed) {
          line(fmt::format("     if :: me != {0} && phase[{0}] == RUN && step[{0}] == {1} && pend[{0}] == {2} && stale[{0}] == 0 -> stale[{0}] = 1 :: else fi;",
                           r, s, t));
        }
        line("     skip");
      }
    }
    line("  :: else -> skip");
    line("  fi");
    line("}");
    line("");
    line("inline leave(me, outcome) {");
    line("  mark_stale(me);");
    line("  phase[me] = outcome; pend[me] = NONE; entry_age[me] = 0; prog_age[me] = 0; stale[me] = 0;");
    line("  holeft[me] = 0; hoa[me] = 0; hob[me] = 0; horest[me] = 0;");
    line("  printf(\"@p %d %d %d %d\\n\", cycle, me, outcome, step[me])");
    line("}");
    line("");
    line("/* §6.2: entering step n; an unconditional finish or abort ends the play at once. */");
    line("inline enter(me, n) {");
    line("  mark_stale(me);");
    line("  step[me] = n; pend[me] = NONE; entry_age[me] = 0; prog_age[me] = 0; stale[me] = 0; moved = 1;");
    line("  holeft[me] = 0; hoa[me] = 0; hob[me] = 0; horest[me] = 0;");
    line("  printf(\"@e %d %d %d\\n\", cycle, me, n);");
    line("  if");
    for (std::size_t s = 0; s < m_.steps.size(); ++s) {
      if (m_.steps[s].end_on_entry != 0) {
        line(fmt::format("  :: n == {} -> leave(me, {})  /* {} */", s, m_.steps[s].end_on_entry == 2 ? "FIN" : "ABT",
                         step_name(s)));
      }
    }
    line("  :: else -> skip");
    line("  fi");
    line("}");
    line("");
    line("/* A receiver learns `c n` (§7.3): the first transition of step c to n becomes pending. */");
    line("inline take(me, c, n) {");
    line("  if");
    for (std::size_t s = 0; s < m_.steps.size(); ++s) {
      const StepInfo& st = m_.steps[s];
      std::vector<std::size_t> seen;
      for (std::size_t t = 0; t < st.trans.size(); ++t) {
        const TransInfo& tr = st.trans[t];
        if (tr.kind != Kind::next || tr.target == kNone) continue;
        if (std::find(seen.begin(), seen.end(), tr.target) != seen.end()) continue;
        seen.push_back(tr.target);
        std::string lead_check = "skip";
        if (!tr.directed.empty() && st.lead != kNone) {
          // learnt from a late copy after its lead left: stale at once
          lead_check = fmt::format(
              "if :: {} && !(phase[{}] == RUN && step[{}] == {} && pend[{}] == {}) -> stale[me] = 1 :: else fi",
              directed_expr(tr, "me"), st.lead, st.lead, s, st.lead, t);
        }
        line(fmt::format("  :: c == {} && n == {} -> pend[me] = {}; prog_age[me] = 0; moved = 1; holeft[me] = 0; horest[me] = 0; {};  /* {} ({}) */", s,
                         tr.target, t, lead_check, tr.text, at(tr.range)));
        line(fmt::format("     printf(\"@e %d %d {} {}\\n\", cycle, me)", s, t));
      }
    }
    line("  :: else -> skip");
    line("  fi");
    line("}");
    line("");
  }

  std::string succ_expr(std::string_view s, std::string_view c) const {
    std::string out;
    for (std::size_t i = 0; i < m_.steps.size(); ++i) {
      std::vector<std::size_t> targets;
      for (const TransInfo& t : m_.steps[i].trans) {
        if (t.kind == Kind::next && t.target != kNone && std::find(targets.begin(), targets.end(), t.target) == targets.end()) {
          targets.push_back(t.target);
        }
      }
      if (targets.empty()) continue;
      std::string any;
      for (std::size_t t : targets) any += fmt::format("{}{} == {}", any.empty() ? "" : " || ", c, t);
      out += fmt::format("{}({} == {} && ({}))", out.empty() ? "" : " || ", s, i, any);
    }
    return out.empty() ? "false" : "(" + out + ")";
  }

  void hear() {
    line("/* §7.3: what a receiver does with each message. */");
    line("inline hear(me, a, b) {");
    line("  if");
    line("  :: a == START -> if");
    line("     :: phase[me] == IDLE -> phase[me] = RUN; step[me] = 0; pend[me] = NONE; entry_age[me] = 0; prog_age[me] = 0; moved = 1;");
    line("        printf(\"@p %d %d 1 0\\n\", cycle, me)");
    line("     :: else -> skip  /* a duplicate, or a second initiator: the first start wins */");
    line("     fi");
    line("  :: a == NEG -> if :: phase[me] == RUN && b == 1 -> leave(me, FIN) :: phase[me] == RUN && b != 1 -> leave(me, ABT) :: else -> skip fi");
    // The engine finishes on `T -1` in any step: a robot behind the lead
    // learns that the play is over (docs/runtime.md §7.3).
    line("  :: a == T && b == NEG -> if :: phase[me] == RUN -> leave(me, FIN) :: else -> skip fi");
    line("  :: a < T && b != NEG && a == step[me] -> if :: phase[me] == RUN && pend[me] == NONE -> take(me, a, b) :: else -> skip fi");
    line(fmt::format("  :: a < T && a != step[me] -> if"));
    line(fmt::format("     :: phase[me] == RUN && {} ->  /* I missed the stepChange */", succ_expr("step[me]", "a")));
    line("        enter(me, a); if :: phase[me] == RUN && b != NEG -> take(me, a, b) :: else -> skip fi");
    line("     :: else -> skip  /* behind my state, or no such transition */");
    line("     fi");
    line("  :: else -> skip");
    line("  fi");
    line("}");
    line("");
  }

  // The options of "the first transition in written order whose condition holds".
  void decide(std::size_t me, std::size_t s, std::string_view indent) {
    const StepInfo& st = m_.steps[s];
    line(fmt::format("{}if", indent));
    bool some_sure = false;
    bool first_viable_seen = false;
    for (std::size_t t = 0; t < st.trans.size() && !some_sure; ++t) {
      const TransInfo& tr = st.trans[t];
      if (tr.cond == Truth::no) continue;
      // A choice the cooperative world of `liveness` would not make sets `uncoop`.
      std::string uncoop = first_viable_seen ? "uncoop = 1; " : "";
      first_viable_seen = true;
      some_sure = tr.cond == Truth::yes;
      std::string action;
      switch (tr.kind) {
        case Kind::next:
          if (tr.target == kNone) continue;
          action = fmt::format("pend[{0}] = {1}; prog_age[{0}] = 0; moved = 1; qstep({0}, {2}, {3})", me, t, s, tr.target);
          if (m_.steps[tr.target].lead != me) {
            action += fmt::format("; hoa[{0}] = {1}; hob[{0}] = {2}; holeft[{0}] = H; horest[{0}] = 1", me, s, tr.target);
          }
          action += fmt::format("; printf(\"@e %d {} {} {}\\n\", cycle)", me, s, t);
          break;
        case Kind::finish: action = fmt::format("leave({0}, FIN); qstep({0}, T, NEG); qend({0}, NEG, 1)", me); break;
        case Kind::abort: action = fmt::format("leave({0}, ABT); qend({0}, NEG, NEG)", me); break;
      }
      // `@c` lines record the world's choices for `simulate --replay`.
      line(fmt::format("{}:: true -> printf(\"@c %d {} d {}\\n\", cycle); {}{}  /* {} ({}) */", indent, me, t, uncoop,
                       action, tr.text, at(tr.range)));
    }
    if (!some_sure) {
      line(fmt::format("{}:: true -> printf(\"@c %d {} d 255\\n\", cycle){}  /* no condition holds */", indent, me,
                       first_viable_seen ? "; uncoop = 1" : ""));
    }
    line(fmt::format("{}fi", indent));
  }

  void enter_own(std::size_t me, std::size_t s, std::size_t t, std::string_view indent) {
    const TransInfo& tr = m_.steps[s].trans[t];
    std::size_t n = tr.target;
    const StepInfo& next = m_.steps[n];
    std::string announce =
        next.end_on_entry == 0
            ? fmt::format("qstep({}, {}, NEG)", me, n)
            : fmt::format("qstep({0}, {1}, NEG); qend({0}, NEG, {2})", me, n, next.end_on_entry == 2 ? "1" : "NEG");
    std::string act = fmt::format("enter({}, {}); {}", me, n, announce);
    line(fmt::format("{}/* §6.1.5: I lead {}: I enter it when its condition holds */", indent, step_name(n)));
    line(fmt::format("{}if", indent));
    if (next.entry != Truth::no) line(fmt::format("{}:: true -> printf(\"@c %d {} n 1\\n\", cycle); {}", indent, me, act));
    if (next.entry != Truth::yes) {
      line(fmt::format("{}:: true -> printf(\"@c %d {} n 0\\n\", cycle){}", indent, me, next.entry == Truth::no ? "" : "; uncoop = 1"));
    }
    line(fmt::format("{}fi", indent));
  }

  void robot(std::size_t me) {
    line(fmt::format("/* {} ({}), robot {} */", m_.robots[me], at(m_.robot_ranges[me]), me));
    line(fmt::format("inline {}() {{", m_.procs[me]));
    line("     /* §1.1: every message heard since the last cycle, in order */");
    // d_step: what is deterministic runs as one transition of pan (the
    // world's and the channel's choices stay outside).
    // SPIN refuses a d_step it finds too long ("d_step sequence too long"),
    // and hear() inlines every step's take, enter and leave: a chain of 40
    // steps is over its limit (36 is not). A large setplay drains its channel
    // in an atomic sequence instead: the same runs, one pan transition per
    // statement.
    std::size_t transitions = 0;
    for (const StepInfo& st : m_.steps) transitions += st.trans.size();
    line(fmt::format("     {} {{ do :: inbox[{}]?a,b -> hear({}, a, b) :: empty(inbox[{}]) -> break od;",
                     transitions <= 32 ? "d_step" : "atomic", me, me, me));
    line("     a = 0; b = 0 };");
    line("     /* §6.1: at most one protocol event */");
    line("     if");
    if (!m_.steps.empty() && m_.steps[0].lead == me) {
      line(fmt::format("     :: phase[{0}] == IDLE && !started ->  /* §3: step 0's lead starts */", me));
      line(fmt::format("        started = 1; moved = 1; phase[{0}] = RUN; step[{0}] = 0; qend({0}, START, 0); printf(\"@p %d {0} 1 0\\n\", cycle)", me));
    }
    std::string timer, timer_must;
    bool timer_coarse = false;
    for (std::size_t s = 0; s < m_.steps.size(); ++s) {
      const StepInfo& st = m_.steps[s];
      if (st.abort > 0) {
        timer += fmt::format("{}(step[{}] == {} && {})", timer.empty() ? "" : " || ", me, s,
                             age_ge("prog_age", me, st.abort, st.coarse_prog, false));
        timer_must += fmt::format("{}(step[{}] == {} && {})", timer_must.empty() ? "" : " || ", me, s,
                                  age_ge("prog_age", me, st.abort, st.coarse_prog, true));
        timer_coarse = timer_coarse || st.coarse_prog;
      }
    }
    const bool starts = !m_.steps.empty() && m_.steps[0].lead == me;
    if (!timer.empty()) {
      line(fmt::format("     :: phase[{}] == RUN && ({}) ->  /* §6.1.2: abort timer */", me, timer));
      std::string led;
      for (std::size_t s = 0; s < m_.steps.size(); ++s) {
        if (m_.steps[s].lead == me) led += fmt::format("{}step[{}] == {}", led.empty() ? "" : " || ", me, s);
      }
      if (led.empty()) {
        line(fmt::format("        leave({}, ABT)", me));
      } else {
        line(fmt::format("        if :: {1} -> leave({0}, ABT); qend({0}, NEG, NEG) :: else -> leave({0}, ABT) fi", me, led));
      }
    }
    // The guards of an `if` are not tried in order: the steps go below an
    // `else`, so a running timer always wins. With the interval clock a timer
    // that may but need not have run out leaves both ways open.
    if (timer_coarse) {
      line(fmt::format("     :: {}!(phase[{}] == RUN && ({})) ->  /* the timer has not surely run out */",
                       starts ? fmt::format("!(phase[{}] == IDLE && !started) && ", me) : "", me, timer_must));
    } else {
      line("     :: else ->");
    }
    line("     if");
    for (std::size_t s = 0; s < m_.steps.size(); ++s) {
      const StepInfo& st = m_.steps[s];
      // the pending transitions of s whose target I lead
      std::vector<std::size_t> entries;
      for (std::size_t t = 0; t < st.trans.size(); ++t) {
        const TransInfo& tr = st.trans[t];
        if (tr.kind == Kind::next && tr.target != kNone && m_.steps[tr.target].lead == me) entries.push_back(t);
      }
      if (st.lead != me && entries.empty()) continue;
      line(fmt::format("     :: phase[{}] == RUN && step[{}] == {} ->  /* {} */", me, me, s, step_name(s)));
      std::string indent = "        ";
      if (st.lead == me && m_.abort_cond != Truth::no) {
        line(indent + "if");
        line(fmt::format("{}:: true -> printf(\"@c %d {} a 1\\n\", cycle); {}leave({}, ABT); qend({}, NEG, NEG)  /* §6.1.3: the abortCond holds */",
                         indent, me, m_.abort_cond == Truth::yes ? "" : "uncoop = 1; ", me, me));
        if (m_.abort_cond != Truth::yes) line(fmt::format("{}:: true -> printf(\"@c %d {} a 0\\n\", cycle);", indent, me));
        indent += "   ";
      }
      if (st.lead == me && m_.abort_cond == Truth::yes) {
        // nothing else happens in this step
      } else {
        line(indent + "if");
        if (st.lead == me && st.coarse_wait) {
          line(fmt::format("{}:: pend[{}] == NONE && {} ->  /* §6.1.4: waitTime may be over (the interval clock) */", indent,
                           me, age_ge("entry_age", me, st.wait, true, false)));
          line(fmt::format("{}   if", indent));
          line(fmt::format("{}   :: !{} -> skip  /* not surely over: not yet */", indent,
                           age_ge("entry_age", me, st.wait, true, true)));
          line(fmt::format("{}   :: true ->", indent));
          decide(me, s, indent + "      ");
          line(fmt::format("{}   fi", indent));
        } else if (st.lead == me) {
          line(fmt::format("{}:: pend[{}] == NONE && entry_age[{}] >= {} ->  /* §6.1.4: waitTime is over */", indent, me, me,
                           st.wait));
          decide(me, s, indent + "   ");
        }
        for (std::size_t t : entries) {
          line(fmt::format("{}:: pend[{}] == {} ->", indent, me, t));
          enter_own(me, s, t, indent + "   ");
        }
        line(indent + ":: else -> skip");
        line(indent + "fi");
      }
      if (st.lead == me && m_.abort_cond != Truth::no) {
        indent.resize(indent.size() - 3);
        line(indent + "fi");
      }
    }
    line("     :: else -> skip  /* §6.1.6: followers never evaluate conditions */");
    line("     fi");
    line("     fi;");
    line("     /* §1.3: say one message: the outbox first, then the hand-over repetition */");
    line("     d_step {");
    line("     if");
    line(fmt::format("     :: o0c[{0}] > 0 -> sa[{0}] = o0a[{0}]; sb[{0}] = o0b[{0}]; said[{0}] = 1; o0c[{0}]--;", me));
    line(fmt::format("        if :: o0c[{0}] == 0 -> shift({0}) :: else -> skip fi", me));
    // As the engine: the first tick the outbox is empty rests, then every other one says it.
    line(fmt::format("     :: o0c[{0}] == 0 && holeft[{0}] > 0 ->  /* every other tick */", me));
    line(fmt::format("        if :: !horest[{0}] -> sa[{0}] = hoa[{0}]; sb[{0}] = hob[{0}]; said[{0}] = 1 :: else -> skip fi;", me));
    line(fmt::format("        horest[{0}] = !horest[{0}]", me));
    line("     :: else -> skip");
    line("     fi }");
    line("}");
    line("");
  }

  void clock() {
    line("/* The clock: delivers what was said this cycle (with the channel's loss), then one tick. */");
    line("inline clock() {");
    for (std::size_t s = 0; s < n(); ++s) {
      line(fmt::format("     if :: said[{}] ->", s));
      for (std::size_t r = 0; r < n(); ++r) {
        if (r == s) continue;
        std::string send = fmt::format("inbox[{1}]!sa[{0}],sb[{0}]", s, r);
        std::string trace = fmt::format("printf(\"@m %d {} {} %d %d ", s, r);
        // A receiver that ignores the copy whatever its fate (§7.3: an ended
        // robot ignores everything, a running one every start, an idle one
        // everything but a start, unless a delayed copy could find it
        // running) gets it without a choice: the copy's other fates change
        // nothing but the trace and `uncoop`, which only makes liveness hold.
        // An idle receiver's phase cannot change before it hears this copy:
        // only step 0's lead says `START`, and its outbox says every copy of it
        // before any later message, so no other robot can be a speaker (it
        // must first hear such a message) while a `START` is still delivered.
        line(fmt::format("        if :: phase[{0}] == FIN || phase[{0}] == ABT || (phase[{0}] == RUN && sa[{1}] == START) || (LOSS < 3 && phase[{0}] == IDLE && sa[{1}] != START) ->", r, s));
        line(fmt::format("           {}; {}0\\n\", cycle, sa[{}], sb[{}])  /* ignored whatever its fate */", send, trace, s, s));
        line("        :: else ->");
        line("        if");
        line(fmt::format("        :: {}; {}0\\n\", cycle, sa[{}], sb[{}])", send, trace, s, s));
        line(fmt::format("        :: LOSS >= 1 -> uncoop = 1; {}1\\n\", cycle, sa[{}], sb[{}])  /* lost */", trace, s, s));
        line(fmt::format("        :: LOSS >= 2 -> uncoop = 1; {0}; {0}; {1}2\\n\", cycle, sa[{2}], sb[{2}])  /* duplicated */", send, trace, s));
        line("#if LOSS == 3");
        line(fmt::format("        :: !nlate[{1}] -> uncoop = 1; na[{1}] = sa[{0}]; nb[{1}] = sb[{0}]; nlate[{1}] = 1; {2}3\\n\", cycle, sa[{0}], sb[{0}])  /* delayed */",
                         s, r, trace));
        line("#endif");
        line("        fi");
        line("        fi;");
      }
      line(fmt::format("        said[{0}] = 0; sa[{0}] = 0; sb[{0}] = 0", s));
      line("     :: else -> skip");
      line("     fi;");
    }
    line("#if LOSS == 3");
    line("     /* a message delayed last cycle arrives after this cycle's */");
    for (std::size_t r = 0; r < n(); ++r) {
      line(fmt::format("     if :: late[{0}] -> inbox[{0}]!la[{0}],lb[{0}]; printf(\"@m %d 255 {0} %d %d 4\\n\", cycle, la[{0}], lb[{0}]) :: else -> skip fi;", r));
      line(fmt::format("     late[{0}] = nlate[{0}]; la[{0}] = na[{0}]; lb[{0}] = nb[{0}]; nlate[{0}] = 0; na[{0}] = 0; nb[{0}] = 0;", r));
    }
    line("#endif");
    line("     /* one tick */");
    line("     d_step {");
    if (granule() > 1) line("     ph = (ph + 1) % G;  /* a coarse count goes up when the phase comes back to 0 */");
    for (std::size_t r = 0; r < n(); ++r) {
      // An age stops at the one constant it is compared with in that step
      // (entry_age: the waitTime, only for the step's lead; prog_age: the
      // abortTime): fewer distinct states, the same comparisons.
      line(fmt::format("     if :: phase[{}] == RUN ->", r));
      line("        if");
      for (std::size_t s = 0; s < m_.steps.size(); ++s) {
        const StepInfo& st = m_.steps[s];
        int wait = st.lead == r ? st.wait : 0;
        int abort = m_.rules.age_cap(sp_.steps[s]);
        std::string body;
        if (wait > 0 && st.coarse_wait) {
          body += fmt::format("if :: ph == 0 && entry_age[{0}] < {1} -> entry_age[{0}]++ :: else -> skip fi; ", r,
                              coarse_cap(wait));
        } else if (wait > 0) {
          body += fmt::format("if :: entry_age[{0}] < {1} -> entry_age[{0}]++ :: else -> skip fi; ", r, wait);
        }
        if (st.coarse_prog && saturate() > 0) {
          body += fmt::format("if :: prog_age[{0}] < {1} -> prog_age[{0}]++ :: else -> skip fi", r, saturate());
        } else if (st.coarse_prog) {
          body += fmt::format("if :: ph == 0 && prog_age[{0}] < {1} -> prog_age[{0}]++ :: else -> skip fi", r, coarse_cap(abort));
        } else {
          body += fmt::format("if :: prog_age[{0}] < {1} -> prog_age[{0}]++ :: else -> skip fi", r, abort);
        }
        line(fmt::format("        :: step[{}] == {} -> {}", r, s, body));
      }
      line("        :: else -> skip");
      line("        fi");
      line("     :: else -> skip");
      line("     fi;");
      line(fmt::format("     if :: holeft[{0}] > 0 -> holeft[{0}]-- ; if :: holeft[{0}] == 0 -> hoa[{0}] = 0; hob[{0}] = 0; horest[{0}] = 0 :: else -> skip fi :: else -> skip fi;", r));
      line(fmt::format("     if :: stale[{0}] > 0 && stale[{0}] <= {1} -> stale[{0}]++ :: else -> skip fi;", r,
                       m_.rules.stale_window()));
    }
    std::string idle, silent;
    for (std::size_t r = 0; r < n(); ++r) {
      idle += fmt::format("{}phase[{}] != RUN", r == 0 ? "" : " && ", r);
      silent += fmt::format(" && o0c[{0}] == 0 && len(inbox[{0}]) == 0", r);
    }
    line("     /* the properties' flags (docs/verification.md) */");
    for (const std::string& p : properties_) line("     " + p + ";");
    line("     progressed = moved; moved = 0;");
    line("     printf(\"@t %d\\n\", cycle);  /* the end of a cycle, for the trail file */");
    line("     cycle++;");
    line("     /* nothing can happen any more: nobody in the setplay, nothing left to say or hear */");
    line(fmt::format("     quiet = ({}{}", idle.empty() ? "true" : idle, silent));
    line("#if LOSS == 3");
    std::string lates;
    for (std::size_t r = 0; r < n(); ++r) lates += fmt::format(" && !late[{}]", r);
    line(fmt::format("              {}", lates));
    line("#endif");
    line("             ) }");
    line("}");
    line("");
  }

  // The whole cycle is one atomic step of one process: pan stores one state
  // per cycle instead of one per robot's turn, and there is no interleaving
  // to explore (the robots' order inside a cycle is fixed, as in the engine's
  // calling pattern).
  void team() {
    line("/* One cycle: every robot's turn in :players order, then the clock. */");
    line("active proctype team() {");
    line("  byte a, b;");
    line("  do");
    std::string turns;
    for (std::size_t r = 0; r < n(); ++r) turns += m_.procs[r] + "(); ";
    line(fmt::format("  :: atomic {{ !quiet -> {}clock() }}", turns));
    line("  :: quiet -> break");
    line("  od");
    line("}");
    line("");
  }

  void properties() {
    std::string fin_any, abt_any, fin_all, late, stale;
    for (std::size_t r = 0; r < n(); ++r) {
      std::string sep = r == 0 ? "" : " || ";
      fin_any += fmt::format("{}phase[{}] == FIN", sep, r);
      abt_any += fmt::format("{}phase[{}] == ABT", sep, r);
      fin_all += fmt::format("{}phase[{}] == FIN", r == 0 ? "" : " && ", r);
      stale += fmt::format("{}stale[{}] > {}", sep, r, m_.rules.stale_window());
      // Every robot, the one who decides too: a lead the world never lets
      // decide, in a step without abortTime, is stuck as much as a follower.
      for (std::size_t s = 0; s < m_.steps.size(); ++s) {
        int bound = m_.rules.stuck_bound(sp_.steps[s]);
        std::string over = fmt::format("prog_age[{}] > {}", r, bound);
        if (m_.steps[s].coarse_prog) {
          // With an abortTime the exact age stops at it, so the exact flag is
          // false for ever (the timer fires at exactly abortTime); without
          // one the flag is raised whenever the exact age may be past CAP - 1.
          if (m_.steps[s].abort > 0) continue;
          over = age_ge("prog_age", r, bound + 1, true, false);
        }
        late += fmt::format("{}(phase[{}] == RUN && step[{}] == {} && {})", late.empty() ? "" : " || ", r, r, s, over);
      }
    }
    auto wrap = [](const std::string& e) { return e.empty() ? std::string("false") : "(" + e + ")"; };
    properties_ = {fmt::format("split = {} && {}", wrap(fin_any), wrap(abt_any)),
                   fmt::format("all_finished = {}", n() == 0 ? "false" : "(" + fin_all + ")"),
                   // a robot in a step past its abortTime since its last progress (past CAP - 1 without one)
                   fmt::format("waits_late = {}", wrap(late)),
                   // a robot that kept directives its lead has left for more than R copies and a tick
                   fmt::format("stale_kept = {}", wrap(stale))};
  }

  // The formulas read flags the clock sets: SPIN's LTL translator takes
  // formulas of a bounded length, and the flags change only at a tick.
  void ltl() {
    line("/* The properties (docs/verification.md); the clock sets the flags every tick. */");
    // Termination is split in two so that each failure has one name: a run
    // that goes on for ever with progress in infinitely many cycles (a
    // livelock) violates `termination`; one where progress stops while a
    // robot stays violates `bounded_leaving` (that robot waits past its bound).
    line("ltl termination { <> quiet || <> [] !progressed }");
    line("ltl bounded_leaving { [] !waits_late }");
    line("ltl no_split { [] !split }");
    line("ltl directive_safety { [] !stale_kept }");
    // In the cooperative world (a perfect channel, every condition a lead
    // evaluates holds, the abortCond does not) every participant finishes:
    // a run that leaves that world sets `uncoop`, which satisfies the formula.
    line("ltl liveness { <> (uncoop || all_finished) }");
  }

  const ir::Setplay& sp_;
  const PromelaOptions& options_;
  Model m_;
  std::string out_;
  std::vector<std::string> properties_;
};

}  // namespace

int PromelaTimeRules::ticks(const std::optional<ir::Number>& time) const { return setplay::ticks(time, tick); }

int PromelaTimeRules::stuck_bound(const ir::Step& step) const {
  const int abort = ticks(step.abort_time);
  return abort > 0 ? abort : cap - 1;
}

int PromelaTimeRules::age_cap(const ir::Step& step) const {
  const int abort = ticks(step.abort_time);
  return abort > 0 ? abort : cap;
}

PromelaTimeRules promela_time_rules(const ir::Setplay& setplay, const PromelaOptions& options) {
  return build(setplay, options).rules;
}

const std::vector<PromelaProperty>& promela_properties() {
  static const std::vector<PromelaProperty> properties{
      {"termination", false, "every participant eventually leaves the setplay"},
      {"bounded_leaving", false, "no robot waits for messages longer than its step's abortTime"},
      {"no_split", false, "no robot finishes while another aborts"},
      {"directive_safety", false, "no robot keeps a directive its lead has left beyond the repetition window"},
      {"liveness", true, "with a perfect channel and a cooperative world, every participant finishes"},
  };
  return properties;
}

PromelaLayout promela_layout(const ir::Setplay& setplay, const PromelaOptions& options) {
  PromelaLayout layout;
  Model m = build(setplay, options);
  layout.cap = m.cap;
  layout.repeat = repeat_ticks(options);
  layout.robots = m.robots;
  std::int64_t largest = -1;
  for (const StepInfo& s : m.steps) {
    layout.step_ids.push_back(s.id);
    layout.lead.push_back(s.lead == kNone ? std::nullopt : std::optional(s.lead));
    largest = std::max(largest, s.id);
  }
  layout.terminal_id = largest + 1;
  return layout;
}

std::optional<bool> promela_constant(const ir::Condition& condition) {
  Truth t = truth(condition);
  if (t == Truth::maybe) return std::nullopt;
  return t == Truth::yes;
}

std::string write_promela(const ir::Setplay& setplay, const PromelaOptions& options) {
  return Writer(setplay, options).run();
}

}  // namespace setplay

namespace setplay {

int promela_auto_tick(const ir::Setplay& setplay, int handover, int ticks) {
  double largest = handover;
  double shortest_abort = 0;
  for (const ir::Step& step : setplay.steps) {
    if (step.wait_time) largest = std::max(largest, step.wait_time->value);
    if (step.abort_time) {
      largest = std::max(largest, step.abort_time->value);
      if (step.abort_time->value > 0 && (shortest_abort == 0 || step.abort_time->value < shortest_abort)) {
        shortest_abort = step.abort_time->value;
      }
    }
  }
  if (!(largest > ticks) || ticks < 1) return 1;
  double k = std::ceil(largest / ticks);
  // Every abortTime at least two ticks: with one, the timer fires on the
  // first tick after progress, before a lead's first decision, which the
  // engine called every cycle makes long before (a false liveness alarm).
  if (shortest_abort > 0) k = std::min(k, std::max(1.0, std::floor(shortest_abort / 2)));
  return static_cast<int>(std::min<double>(k, 1000000));
}

}  // namespace setplay
