// setplaytool verify PLAYBOOK: the team's Promela model checked by SPIN, one
// pan run per property (docs/verification.md). Each property is proved,
// violated (with the trail as a message trace) or not finished within the
// bounds; nothing is called proved that pan did not search to the end.
#include <algorithm>
#include <filesystem>
#include <functional>
#include <fstream>
#include <iostream>
#include <limits>

#include <fmt/format.h>

#include "setplay/backends/promela_structure.hpp"

#include "json.hpp"
#include "verbs.hpp"
#include "verify_model.hpp"
#include "verify_spin.hpp"
#include "atomic_write.hpp"
#include "verify_trace.hpp"
#include "verify_trail.hpp"

namespace setplay::cli {

namespace {

// An option left at its default (a value no user can mean).
constexpr int kUnset = std::numeric_limits<int>::min();

struct VerifyOptions {
  std::string setplay, loss = "drop", format = "text";
  long depth = 1000000;
  double time_limit = 60;
  long memory_mb = 1024;
  int repeat = 2, handover = 10;
  std::string tick = "auto";
  std::string interval = "auto";  // the interval clock's G (docs/verification.md), or off
  int interval_above = kUnset;    // ages compared with more ticks than this are coarse (kUnset: 40)
  int saturate = 0;               // the saturating clock's top (0: off)
  std::string trail_dir;  // where each violation's trail file goes (empty: none)
  // on: what the model's structure decides is proved without pan, and the
  // exact reductions and searches of docs/verification.md run; off: every
  // property is pan's search of the chosen clock's model alone (to cross-check)
  std::string structure = "on";
};

// Under loss the exact model (tick 1) is searched in the time limit when the
// largest time is at most this many time units (Fig. 10's 70: about a million
// states); a perfect channel keeps even the longest times small.
constexpr int kExactLargest = 80;
// The interval clock: ages compared with more than kIntervalAbove ticks count
// in units of G, G chosen so that the largest time is about kIntervalUnits units.
constexpr int kIntervalAbove = 40;
constexpr int kIntervalUnits = 10;

bool exact_fits(const ir::Setplay& setplay, int loss, int handover) {
  return loss == 0 || promela_auto_tick(setplay, handover, kExactLargest) == 1;
}

// A word option's number (`--tick 3`, `--interval 5`): the value when the
// whole text is one from 1 to `max`, else 0.
int whole_number_in(const std::string& text, int max) {
  try {
    std::size_t used = 0;
    const int n = std::stoi(text, &used);
    return used == text.size() && n >= 1 && n <= max ? n : 0;
  } catch (const std::exception&) {
    return 0;
  }
}

// `--interval auto`: the exact clock whenever it fits, else the interval
// clock (an over-approximation: its proofs hold, its violations are replayed
// in the engine before they are reported, docs/verification.md).
int auto_interval(const ir::Setplay& setplay, int loss, int handover) {
  if (exact_fits(setplay, loss, handover)) return 1;
  return promela_auto_tick(setplay, handover, kIntervalUnits);
}

int loss_level(const std::string& loss) {
  if (loss == "none") return 0;
  if (loss == "drop") return 1;
  if (loss == "drop-dup") return 2;
  if (loss == "reorder") return 3;
  return -1;
}

// `coarse`: pan found no violation in a model with a tick of K > 1 time
// units. That model is the engine called once every K time units, which is
// not an over-approximation of the engine called every cycle, so it is never
// reported as proved (docs/verification.md, "Time").
// `unconfirmed`: the interval clock's pan found a violation whose trail the
// engine does not replay (a run of the abstraction only): neither proved nor
// violated.
enum class Status { proved, coarse, violated, unconfirmed, unfinished, failed };

struct Outcome {
  const PromelaProperty* property = nullptr;
  Status status = Status::failed;
  PanReport pan;
  std::string reason;  // unfinished or failed: why
  std::vector<TraceEvent> trail;
  bool warning = false;  // a violation that is the paper's trade-off
  std::string spin_output;  // `spin -t` of a violation, for the trail file
  // an over-approximation's pan keeps searching after an error: every
  // violation it found, in order (the first one the engine replays is kept)
  std::vector<std::string> spin_outputs;
  long trails = 0;  // how many trails pan wrote (`spin -t K` reads the K-th, when the replay needs it)
  int loss = 0;     // the model's LOSS, for `spin -t`
  std::string trail_file;   // where its trail was written
  bool by_structure = false;  // proved from the model's structure, without pan
};

struct SetplayResult {
  std::string file, setplay, location;
  int tick = 1;
  int interval = 1;  // G of the interval clock, 1: exact
  int saturate = 0;  // E of the saturating clock, 0: off (it replaces the interval clock)
  std::vector<Outcome> outcomes;
};

// One pan binary per model variant; properties are pan runs on it.
struct Variant {
  std::string dir;
  std::string error;
};

Variant build_variant(const std::string& root, const std::string& name, const std::string& model, int loss,
                      const VerifyOptions& o) {
  Variant v;
  v.dir = root + "/" + name;
  std::filesystem::create_directory(v.dir);
  std::ofstream(v.dir + "/model.pml") << model;
  std::vector<std::string> spin{"spin", fmt::format("-DLOSS={}", loss), "-a", "model.pml"};
  ProcessResult generated = run_process(spin, v.dir, o.time_limit);
  if (generated.exit_code != 0 || !std::filesystem::exists(v.dir + "/pan.c")) {
    v.error = "spin -a refused the model:\n" + generated.output;
    return v;
  }
  // clang compiles pan.c about twice as fast as gcc (pan.m is tens of
  // thousands of lines). -O0: -O1 makes pan about twice as fast, but it
  // compiles cornerNearPost's lossy pan.c in 46.4 s against 4.2 s (clang, at
  // a load of 13 on the 2 cores), and since the searches that needed the
  // speed (termination and bounded_leaving over the whole space) are proved
  // from the structure, every search left in the examples takes under a
  // second of pan.
  const char* compiler = find_program("clang") ? "clang" : "cc";
  std::vector<std::string> cc{compiler, "-O0", "-w", fmt::format("-DMEMLIM={}", o.memory_mb), "-DVECTORSZ=4096",
                              "-o", "pan", "pan.c"};
  ProcessResult compiled = run_process(cc, v.dir, 4 * o.time_limit);
  if (compiled.exit_code != 0) v.error = "cc could not compile pan.c:\n" + compiled.output;
  return v;
}

// How many violations an over-approximation's pan collects (each with its
// trail) before it stops: a run of the abstraction only is often found
// first, and one of the others may replay.
constexpr int kAbstractErrors = 8;

Outcome check(const Variant& v, const PromelaProperty& p, int loss, int tick, const VerifyOptions& o,
              const PromelaLayout& layout, const std::function<std::string(long, long)>& where, bool abstract) {
  Outcome out;
  out.property = &p;
  if (!v.error.empty()) {
    out.reason = v.error;
    return out;
  }
  std::vector<std::string> pan{v.dir + "/pan", "-a", "-n", "-w18", "-N", p.name, fmt::format("-m{}", o.depth)};
  if (abstract) {
    pan.push_back("-e");
    pan.push_back(fmt::format("-c{}", kAbstractErrors));
  }
  ProcessResult run = run_pan(pan, v.dir, o.time_limit);
  out.pan = parse_pan(run.output);
  // An over-approximation's pan stopped by the limit while collecting
  // violations keeps the trails it wrote: they are still to be replayed.
  long found = 0;
  if (abstract) {
    while (found < kAbstractErrors && std::filesystem::exists(fmt::format("{}/model.pml{}.trail", v.dir, found + 1))) ++found;
  }
  if ((run.timed_out || out.pan.memory_limited) && found > 0) {
    out.pan.errors = found;
    out.pan.finished = true;
    out.pan.memory_limited = false;
  } else if (run.timed_out) {
    out.status = Status::unfinished;
    out.reason = fmt::format("time limit of {} s", o.time_limit);
    return out;
  }
  if (out.pan.memory_limited) {
    out.status = Status::unfinished;
    out.reason = fmt::format("memory limit of {} MB", o.memory_mb);
    return out;
  }
  if (!out.pan.finished) {
    out.reason = "pan did not report:\n" + run.output;
    return out;
  }
  if (out.pan.errors > 0) {
    out.status = Status::violated;
    out.warning = std::string_view(p.name) == "no_split";
    std::error_code ignored;
    if (abstract) {
      // -e writes model.pml1.trail, model.pml2.trail, ...; only the first
      // is read here, the others when the replay of the ones before fails
      // (they stay until the next pan run in this directory removes them)
      out.trails = std::min<long>(std::max(out.pan.errors, found), kAbstractErrors);
      out.loss = loss;
      if (out.trails > 0) {
        ProcessResult replay = run_process({"spin", "-t1", "-T", fmt::format("-DLOSS={}", loss), "model.pml"}, v.dir,
                                           o.time_limit);
        out.spin_outputs.push_back(std::move(replay.output));
      }
      if (out.spin_outputs.empty()) out.spin_outputs.emplace_back();
      out.spin_output = out.spin_outputs.front();
    } else {
      ProcessResult replay = run_process({"spin", "-t", "-T", fmt::format("-DLOSS={}", loss), "model.pml"}, v.dir,
                                         o.time_limit);
      out.spin_output = std::move(replay.output);
      std::filesystem::remove(v.dir + "/model.pml.trail", ignored);
    }
    out.trail = parse_trail(out.spin_output, layout, where);
    return out;
  }
  if (out.pan.depth_limited) {
    out.status = Status::unfinished;
    out.reason = fmt::format("search depth {} (--depth)", o.depth);
    return out;
  }
  out.status = tick == 1 ? Status::proved : Status::coarse;
  if (out.status == Status::coarse) {
    out.reason = fmt::format("no violation with 1 tick = {} time units; not a proof for the engine called every cycle (--tick 1)", tick);
  }
  return out;
}

// Replays a violation of the interval clock's model in the engine
// (`simulate --replay`, run as a child of this very program); "" when the
// engine fails the same way, else why it is not confirmed.
std::string confirm(const Variant& v, Outcome& out, const TrailMeta& meta, const PromelaLayout& layout,
                    const std::string& setplay, const VerifyOptions& o,
                    const std::function<std::string(long, long)>& where) {
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error || meta.playbook.empty() || meta.playbook == "-") {
    return "found by an over-approximation; not replayed in the engine (no playbook file to replay it on)";
  }
  const std::string path = v.dir + "/" + trail_file_name(setplay, out.property->name);
  std::string first_why;
  for (long k = 1; k <= std::max<long>(1, out.trails); ++k) {
    if (static_cast<std::size_t>(k) > out.spin_outputs.size()) {
      ProcessResult trail = run_process({"spin", fmt::format("-t{}", k), "-T", fmt::format("-DLOSS={}", out.loss), "model.pml"},
                                        v.dir, o.time_limit);
      out.spin_outputs.push_back(std::move(trail.output));
    }
    const std::string spin_output = out.spin_outputs[static_cast<std::size_t>(k - 1)];
    if (write_file_atomically(path, to_text(trail_document(spin_output, meta, layout))).has_value()) {
      return "found by an over-approximation; its trail could not be written for the replay";
    }
    ProcessResult replay = run_process({self.string(), "simulate", std::filesystem::absolute(meta.playbook).string(),
                                        "--setplay", setplay, "--replay", path},
                                       v.dir, o.time_limit);
    if (replay.exit_code == 0) {
      out.spin_output = spin_output;
      out.trail = parse_trail(spin_output, layout, where);
      return {};
    }
    if (first_why.empty()) {
      // the replay's last line says where the engine and the model part
      std::string why = replay.output;
      while (!why.empty() && why.back() == '\n') why.pop_back();
      first_why = why.substr(why.rfind('\n') == std::string::npos ? 0 : why.rfind('\n') + 1);
    }
  }
  return fmt::format("found by an over-approximation, but the engine replays none of its {} trail{} (runs of the "
                     "abstraction only); the first: {}",
                     out.spin_outputs.size(), out.spin_outputs.size() == 1 ? "" : "s", first_why);
}

const char* status_name(const Outcome& o) {
  switch (o.status) {
    case Status::proved: return "proved";
    case Status::coarse: return "holds at tick K";
    case Status::violated: return o.warning ? "violated (warning)" : "violated";
    case Status::unconfirmed: return "not confirmed";
    case Status::unfinished: return "not finished";
    case Status::failed: return "failed";
  }
  return "?";
}

std::string figures(const PanReport& pan) {
  return fmt::format("{:.0f} states, {:.2f} s, {:.0f} MB", pan.states, pan.seconds, pan.memory_mb);
}

void print_text(const std::vector<SetplayResult>& results, const VerifyOptions& o) {
  for (const SetplayResult& r : results) {
    std::cout << fmt::format("{}:{}: setplay `{}`, loss {}, {} copies, hand-over {} time units, 1 tick = {} time unit{}{}\n",
                             r.file, r.location, r.setplay, o.loss, o.repeat, o.handover, r.tick, r.tick == 1 ? "" : "s",
                             r.tick != 1      ? " (times rounded up: --tick 1 for exact time)"
                             : r.saturate > 0 ? fmt::format(" (the saturating clock, E = {}: sound; violations replayed in the engine)", r.saturate)
                             : r.interval > 1 ? fmt::format(" (the interval clock, G = {}: sound; violations replayed in the engine)", r.interval)
                                              : std::string(" (exact)"));
    for (const Outcome& out : r.outcomes) {
      std::cout << fmt::format("  {:<17} {:<19} {}\n", out.property->name, status_name(out),
                               out.status == Status::failed ? std::string()
                               : out.by_structure              ? std::string("no search")
                                                               : figures(out.pan));
      if (!out.reason.empty()) std::cout << "    " << out.reason << '\n';
      if (!out.trail_file.empty()) std::cout << "    trail: " << out.trail_file << " (simulate --replay)\n";
      if (out.status == Status::violated) {
        std::cout << "    " << out.property->summary << ": a run where it fails"
                  << (out.warning ? " (the paper's trade-off: a robot that misses the end aborts by its own timer)" : "")
                  << ":\n";
        std::cout << format_trace(out.trail);
      }
    }
  }
}

void print_json(const std::vector<SetplayResult>& results, const VerifyOptions& o) {
  Json setplays = Json::array();
  for (const SetplayResult& r : results) {
    Json properties = Json::array();
    for (const Outcome& out : r.outcomes) {
      Json property = {{"name", out.property->name},
                       {"status", out.status == Status::proved       ? "proved"
                                  : out.status == Status::coarse     ? "holds_at_tick"
                                  : out.status == Status::violated   ? "violated"
                                  : out.status == Status::unconfirmed ? "not_confirmed"
                                  : out.status == Status::unfinished ? "not_finished"
                                                                     : "failed"},
                       {"severity", out.status == Status::proved                            ? "none"
                                    : out.warning || out.status == Status::coarse ? "warning"
                                                                                  : "error"},
                       {"states", static_cast<std::int64_t>(out.pan.states)},
                       {"milliseconds", static_cast<std::int64_t>(out.pan.seconds * 1000 + 0.5)},
                       {"memory_mb", static_cast<std::int64_t>(out.pan.memory_mb + 0.5)},
                       {"depth", static_cast<std::int64_t>(out.pan.depth)},
                       {"method", out.by_structure ? "structure" : "search"}};
      if (!out.reason.empty()) property["reason"] = out.reason;
      if (!out.trail_file.empty()) property["trail_file"] = out.trail_file;
      Json trail = Json::array();
      for (const TraceEvent& e : out.trail) {
        trail.push_back({{"cycle", static_cast<std::int64_t>(e.cycle)},
                         {"robot", e.robot},
                         {"event", e.what},
                         {"detail", e.detail},
                         {"loop_start", e.loop_start}});
      }
      property["trail"] = std::move(trail);
      properties.push_back(std::move(property));
    }
    setplays.push_back({{"file", r.file},
                        {"location", r.location},
                        {"setplay", r.setplay},
                        {"tick", r.tick},
                        {"interval", r.interval},
                        {"saturate", r.saturate},
                        {"properties", std::move(properties)}});
  }
  Json document = {{"version", 1},
                   {"loss", o.loss},
                   {"repeat", o.repeat},
                   {"handover", o.handover},
                   {"setplays", std::move(setplays)}};
  std::cout << to_text(document);
}

void print_sarif(const std::vector<SetplayResult>& results) {
  Json rules = Json::array();
  for (const PromelaProperty& p : promela_properties()) {
    rules.push_back({{"id", p.name}, {"shortDescription", {{"text", p.summary}}}});
  }
  Json findings = Json::array();
  for (const SetplayResult& r : results) {
    for (const Outcome& out : r.outcomes) {
      if (out.status == Status::proved) continue;
      std::string message = fmt::format("setplay `{}`: {} {}", r.setplay, out.property->name, status_name(out));
      if (!out.reason.empty()) message += ": " + out.reason;
      if (!out.trail.empty()) message += "\n" + format_trace(out.trail);
      auto colon = r.location.find(':');
      Json region = {{"startLine", static_cast<std::int64_t>(std::stol(r.location.substr(0, colon)))},
                     {"startColumn", static_cast<std::int64_t>(std::stol(r.location.substr(colon + 1)))}};
      Json location = {{"physicalLocation", {{"artifactLocation", {{"uri", r.file}}}, {"region", std::move(region)}}}};
      findings.push_back({{"ruleId", out.property->name},
                          {"level", out.warning || out.status == Status::coarse ? "warning" : "error"},
                          {"message", {{"text", message}}},
                          {"locations", Json::array({std::move(location)})}});
    }
  }
  Json driver = {{"name", "setplaytool verify"}, {"version", SETPLAY_VERSION}, {"rules", std::move(rules)}};
  Json run = {{"tool", {{"driver", std::move(driver)}}}, {"results", std::move(findings)}};
  Json document = {{"$schema", "https://json.schemastore.org/sarif-2.1.0.json"},
                   {"version", "2.1.0"},
                   {"runs", Json::array({std::move(run)})}};
  std::cout << to_text(document);
}

}  // namespace

int run_verify(int argc, char** argv) {
  CommonOptions common;
  VerifyOptions o;
  po::options_description options("verify options");
  po::positional_options_description positional;
  options.add_options()
      ("setplay", po::value(&o.setplay)->value_name("NAME"), "verify only this setplay (default: every one)")
      ("loss", po::value(&o.loss)->value_name("none|drop|drop-dup|reorder"),
       "what the channel may do to a message (default drop): nothing; lose it; lose or duplicate it; also delay it one cycle")
      ("depth", po::value(&o.depth)->value_name("N"), "pan's search depth bound (default 1000000)")
      ("format", po::value(&o.format)->value_name("text|json|sarif"), "report format (default text, on stdout)")
      ("repeat", po::value(&o.repeat)->value_name("R"), "copies of every message (default 2, docs/runtime.md §6.3)")
      ("handover", po::value(&o.handover)->value_name("H"),
       "time units (cycles in 2D, seconds elsewhere) an old lead keeps repeating a hand-over (default 10, docs/runtime.md §6.3)")
      ("tick", po::value(&o.tick)->value_name("K|auto"),
       "time units per model tick: 1 is exact and the only one that proves; more is coarser and faster, and says \"holds at tick K\" at best (default auto: always 1)")
      ("interval", po::value(&o.interval)->value_name("G|off|auto"),
       "the interval clock: ages compared with more than 40 ticks count in units of G ticks; sound (its proofs hold), and each violation it finds is replayed in the engine, else reported \"not confirmed\" (default auto: off when the exact search fits, see docs/verification.md)")
      ("interval-above", po::value(&o.interval_above)->value_name("N"),
       "with the interval clock, only ages compared with more than N ticks are coarse (default 40)")
      ("saturate", po::value(&o.saturate)->value_name("E"),
       "the saturating clock: abort timers count to E ticks, then may fire at any later tick or never (sound; violations replayed)")
      ("time-limit", po::value(&o.time_limit)->value_name("S"), "seconds per pan run before it counts as not finished (default 60)")
      ("memory", po::value(&o.memory_mb)->value_name("MB"), "pan's memory bound (default 1024)")
      ("structure", po::value(&o.structure)->value_name("on|off"),
       "on (default): a property the model's structure decides (termination of a setplay without a cycle of steps, bounded_leaving when every step has an abortTime) is proved without pan, directive_safety is searched without the robots that only listen, and an over-approximation's undecided property is searched with a perfect channel and the exact clock; off: pan searches every property in the model of the chosen clock alone")
      ("trail-dir", po::value(&o.trail_dir)->value_name("DIR"),
       "write each violation's trail (SETPLAY.PROPERTY.trail.json) here, for `simulate --replay`");
  add_common_options(options, positional, common);
  if (int code = parse_verb_options("verify", "verify [options] PLAYBOOK...", argc, argv, options, positional);
      code >= 0) {
    return code;
  }
  const int loss = loss_level(o.loss);
  if (loss < 0) {
    std::cerr << "setplaytool verify: error: --loss must be none, drop, drop-dup or reorder\n";
    return kUsageOrIo;
  }
  if (o.format != "text" && o.format != "json" && o.format != "sarif") {
    std::cerr << "setplaytool verify: error: --format must be text, json or sarif\n";
    return kUsageOrIo;
  }
  if (o.structure != "on" && o.structure != "off") {
    std::cerr << "setplaytool verify: error: --structure must be on or off\n";
    return kUsageOrIo;
  }
  if ((o.interval_above != kUnset && o.interval_above < 0) || o.saturate < 0) {
    std::cerr << "setplaytool verify: error: --interval-above and --saturate must not be negative\n";
    return kUsageOrIo;
  }
  if (o.depth < 1 || o.repeat < 1 || o.repeat > 20 || o.handover < 0 || o.handover > 100 || !(o.time_limit > 0) ||
      o.memory_mb < 16) {
    std::cerr << "setplaytool verify: error: --depth, --time-limit must be positive, --repeat 1..20, --handover 0..100, --memory at least 16\n";
    return kUsageOrIo;
  }
  int fixed_interval = 0;  // 0: auto
  if (o.interval == "off") {
    fixed_interval = 1;
  } else if (o.interval != "auto") {
    fixed_interval = whole_number_in(o.interval, 1000);
    if (fixed_interval == 0) {
      std::cerr << "setplaytool verify: error: --interval must be auto, off or a whole number from 1 to 1000\n";
      return kUsageOrIo;
    }
  }
  int fixed_tick = 0;
  if (o.tick != "auto") {
    fixed_tick = whole_number_in(o.tick, 10000);
    if (fixed_tick == 0) {
      std::cerr << "setplaytool verify: error: --tick must be auto or a whole number from 1 to 10000\n";
      return kUsageOrIo;
    }
  }
  // Said before any work, so a missing tool is never mistaken for bad input.
  for (const char* tool : {"spin", "cc"}) {
    if (!find_program(tool) && !(std::string_view(tool) == "cc" && find_program("clang"))) {
      std::cerr << "setplaytool verify: error: `" << tool << "` is not installed (Debian packages spin and gcc; "
                << "scripts/install-deps.sh installs them); `convert --to promela` writes the model without it\n";
      return kUsageOrIo;
    }
  }
  ModelInput input;
  if (int code = load_for_model("verify", common, o.setplay, input); code >= 0) return code;
  TempDir temp;
  if (!temp.ok()) {
    std::cerr << "setplaytool verify: error: cannot create a temporary directory\n";
    return kUsageOrIo;
  }
  if (!o.trail_dir.empty()) {
    std::error_code error;
    std::filesystem::create_directories(o.trail_dir, error);
    if (error) {
      std::cerr << "setplaytool verify: error: cannot create `" << o.trail_dir << "`: " << error.message() << '\n';
      return kUsageOrIo;
    }
  }
  std::vector<SetplayResult> results;
  bool failed = false, violated = false;
  for (std::size_t i = 0; i < input.setplays.size(); ++i) {
    const ModelInput::Entry& entry = input.setplays[i];
    PromelaOptions popts;
    popts.repeat = o.repeat;
    popts.handover = o.handover;
    popts.tick = fixed_tick > 0 ? fixed_tick : 1;
    popts.interval = fixed_interval > 0 ? fixed_interval : auto_interval(entry.setplay, loss, o.handover);
    popts.interval_above = o.interval_above != kUnset ? o.interval_above : kIntervalAbove;
    popts.saturate_at = o.saturate;
    const std::string model = model_text(input, entry, popts);
    const PromelaLayout layout = promela_layout(entry.setplay, popts);
    auto where = [&](long s, long t) -> std::string {
      if (s < 0 || static_cast<std::size_t>(s) >= entry.setplay.steps.size()) return {};
      const ir::Step& step = entry.setplay.steps[static_cast<std::size_t>(s)];
      if (t >= 0 && static_cast<std::size_t>(t) < step.transitions.size()) {
        return "(" + line_col(input.sources, entry.file, step.transitions[static_cast<std::size_t>(t)].range) + ")";
      }
      return "(" + line_col(input.sources, entry.file, step.range) + ")";
    };
    SetplayResult result;
    result.file = input.sources.file(entry.file).path();
    result.setplay = entry.setplay.name;
    result.tick = popts.tick;
    // The model's clock as written: a saturating clock uses no interval (granule 1).
    result.saturate = popts.saturate_at;
    result.interval = popts.saturate_at > 0 ? 1 : popts.interval;
    result.location = line_col(input.sources, entry.file, entry.setplay.range);
    const std::string root = fmt::format("{}/sp{}", temp.path(), i);
    std::filesystem::create_directory(root);
    // One pan for every property: `liveness` reads the cooperative world off
    // the run (the model's `uncoop` flag), so it needs no build of its own.
    Variant world = build_variant(root, "world", model, loss, o);
    const bool abstract = popts.interval > 1 || popts.saturate_at > 0;
    // The exact clock's model, built only when an over-approximation needs it
    // (docs/verification.md, "When the over-approximation cannot decide"):
    // with a perfect channel, and with the channel's loss.
    PromelaOptions exact_opts = popts;
    exact_opts.interval = 1;
    exact_opts.saturate_at = 0;
    const PromelaLayout exact_layout = promela_layout(entry.setplay, exact_opts);
    std::optional<Variant> perfect, exact, speakers;
    // directive_safety does not depend on the robots that only listen: it is
    // searched in the model without them first (docs/verification.md, "Listeners")
    std::size_t listeners = 0;
    const ModelInput::Entry without_listeners{promela_without_listeners(entry.setplay, listeners), entry.file};
    const PromelaLayout speakers_layout = promela_layout(without_listeners.setplay, popts);
    auto exact_variant = [&](std::optional<Variant>& variant, const char* name, int level) -> const Variant& {
      if (!variant) variant = build_variant(root, name, model_text(input, entry, exact_opts), level, o);
      return *variant;
    };
    for (const PromelaProperty& p : promela_properties()) {
      // What holds by the model's structure needs no search (and the largest
      // setplays' searches of these two properties do not end in the time
      // limit). Only with tick 1: a coarse tick's model is another engine's.
      std::optional<std::string> proof;
      if (o.structure == "on" && popts.tick == 1) proof = promela_structural_proof(entry.setplay, popts, p.name);
      TrailMeta meta{result.file, entry.setplay.name, p.name, o.loss, p.cooperative,
                     popts.tick, layout.repeat, o.handover};
      const PromelaLayout* trail_layout = &layout;
      Outcome out;
      if (proof) {
        out.property = &p;
        out.status = Status::proved;
        out.reason = *proof;
        out.by_structure = true;
        out.pan.finished = true;
      } else {
        // A proof without the listeners is a proof with them; a violation
        // there is real too, but its trail has fewer robots than the engine:
        // the whole model is searched for one.
        if (o.structure == "on" && std::string_view(p.name) == "directive_safety" && listeners > 0 &&
            listeners < entry.setplay.players.items.size()) {
          if (!speakers) speakers = build_variant(root, "speakers", model_text(input, without_listeners, popts), loss, o);
          Outcome reduced = check(*speakers, p, loss, popts.tick, o, speakers_layout, where, abstract);
          if (reduced.status == Status::proved || reduced.status == Status::coarse) {
            out = std::move(reduced);
            out.reason = fmt::format("searched without the {} robot{} that lead no step and no directive names (they say "
                                     "nothing and keep no directive){}",
                                     listeners, listeners == 1 ? "" : "s", out.reason.empty() ? "" : "; " + out.reason);
          }
        }
        // Under loss every run with a perfect channel is a run too (each copy
        // heard is one of the channel's choices): a violation the exact model
        // finds without loss is one with loss, and it needs no replay. Those
        // searches are small, and the over-approximation's violations of the
        // same property are often runs of the abstraction only.
        if (out.property == nullptr && o.structure == "on" && abstract && loss > 0 && !p.cooperative && popts.tick == 1) {
          Outcome without_loss = check(exact_variant(perfect, "perfect", 0), p, 0, 1, o, exact_layout, where, false);
          if (without_loss.status == Status::violated) {
            out = std::move(without_loss);
            out.reason = fmt::format("found with a perfect channel, which is one of the channel's choices under --loss {}", o.loss);
            meta.loss = "none";
            trail_layout = &exact_layout;
          }
        }
        if (out.property == nullptr) out = check(world, p, loss, popts.tick, o, layout, where, abstract);
        // The interval clock over-approximates: a violation counts only when
        // the engine replays its trail.
        if (out.status == Status::violated && abstract && trail_layout == &layout) {
          out.reason = confirm(world, out, meta, layout, entry.setplay.name, o, where);
          if (!out.reason.empty()) out.status = Status::unconfirmed;
        }
        // Undecided by the over-approximation: the exact model under the same
        // loss, whose proofs and violations both count (a violation is often
        // found long before the whole space is searched).
        if (o.structure == "on" && (out.status == Status::unconfirmed || out.status == Status::unfinished) && abstract &&
            popts.tick == 1) {
          Outcome exact_out = check(exact_variant(exact, "exact", loss), p, loss, 1, o, exact_layout, where, false);
          if (exact_out.status == Status::violated || exact_out.status == Status::proved) {
            exact_out.reason = fmt::format("decided by the exact clock (the over-approximation did not: {})", out.reason);
            out = std::move(exact_out);
            trail_layout = &exact_layout;
          } else {
            out.reason += fmt::format("; the exact clock did not decide it either ({})", exact_out.reason);
          }
        }
      }
      if ((out.status == Status::violated || out.status == Status::unconfirmed) && !o.trail_dir.empty()) {
        const std::string path = (std::filesystem::path(o.trail_dir) / trail_file_name(entry.setplay.name, p.name)).string();
        if (auto error = write_file_atomically(path, to_text(trail_document(out.spin_output, meta, *trail_layout)))) {
          std::cerr << "setplaytool verify: error: " << *error << '\n';
          failed = true;
        } else {
          out.trail_file = path;
        }
      }
      failed = failed || out.status == Status::failed;
      // Only a proof passes: a coarse "holds at tick K" is not one, nor an
      // unconfirmed violation (but no_split is a warning either way).
      violated = violated || (out.status == Status::violated && !out.warning) ||
                 (out.status == Status::unconfirmed && !out.warning) || out.status == Status::unfinished ||
                 out.status == Status::coarse;
      result.outcomes.push_back(std::move(out));
    }
    results.push_back(std::move(result));
  }
  if (o.format == "json") {
    print_json(results, o);
  } else if (o.format == "sarif") {
    print_sarif(results);
  } else {
    print_text(results, o);
  }
  if (failed) return kInternal;
  return violated ? kInputErrors : kOk;
}

}  // namespace setplay::cli
