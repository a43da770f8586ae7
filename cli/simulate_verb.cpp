// setplaytool simulate PLAYBOOK: runs a setplay in a deterministic kinematic
// world (a preview, not physics), one engine per robot, through a lossy
// channel (docs/runtime.md).
#include <fstream>
#include <iostream>
#include <sstream>

#include "drawing.hpp"
#include "setplay/runtime/engine.hpp"
#include "setplay/simulate/episode.hpp"
#include "simulate_page.hpp"
#include "simulate_replay.hpp"
#include "simulate_report.hpp"
#include "verbs.hpp"

namespace setplay::cli {

namespace {

constexpr const char* kSynopsis =
    "simulate PLAYBOOK [--setplay NAME] [--scenario FILE] [--league L] [--seed N] [--loss P] [--delay K]\n"
    "                   [--repeat R] [--runs N] [--trace text|json] [-o OUT.html]\n"
    "       setplaytool simulate PLAYBOOK --replay TRAIL [--setplay NAME]\n\n"
    "Runs a setplay with one engine per robot (setplay::runtime) in a deterministic kinematic world:\n"
    "a PREVIEW, not a physics engine (point robots at a top speed, a ball on straight lines, idealised\n"
    "skills). Robots share nothing and talk through a channel that loses (--loss), delays (--delay)\n"
    "and, in 2D, carries one message per team per cycle. Prints a trace, or with --runs a robustness\n"
    "table; -o also writes the run's animated replay (one HTML file that needs no network). Exit 1\n"
    "when the setplay has errors, the scenario is bad, or an expectation fails. --replay runs a\n"
    "`verify --trail-dir` counterexample through the engine instead";

}  // namespace

int run_simulate(int argc, char** argv) {
  CommonOptions common;
  std::string setplay_name, scenario_path, league_name, trace = "text", output;
  std::size_t seed = 1;
  double loss = 0;
  int delay = 0, repeat = 0;
  std::size_t runs = 1;
  std::string replay;  // a verify trail (simulate_replay.hpp)
  po::options_description options("simulate options");
  po::positional_options_description positional;
  options.add_options()
      ("setplay", po::value(&setplay_name)->value_name("NAME"), "the setplay to run (default: the scenario's, else the first)")
      ("scenario", po::value(&scenario_path)->value_name("FILE"), "a scenario file (TOML, docs/runtime.md §12); default: the participants "
                                              "at their step-0 positions, jerseys 2..11")
      ("league", po::value(&league_name)->value_name("2d|3d|msl|ssl|spl"), "2d (default), 3d, msl, ssl or spl, when there is no scenario")
      ("seed", count_value(&seed)->value_name("N"), "the channel's random seed (default 1); --runs uses SEED..SEED+N-1")
      ("loss", po::value(&loss)->value_name("P"), "the probability that a robot does not hear a message (default 0)")
      ("delay", po::value(&delay)->value_name("K"), "extra cycles before a message is heard (default 0)")
      ("repeat", po::value(&repeat)->value_name("R"), "copies of each message (default: 2 in 2D, 3 elsewhere)")
      ("runs", count_value(&runs)->value_name("N"), "run N episodes and print the robustness table instead of a trace")
      ("trace", po::value(&trace)->value_name("text|json"), "text (default) or json (docs/runtime.md §13)")
      ("output,o", po::value(&output)->value_name("OUT.html"), "also write the run's animated replay (HTML, "
                                                               "self-contained), atomically; the trace still goes to "
                                                               "standard output")
      ("replay", po::value(&replay)->value_name("TRAIL"), "replay a `verify --trail-dir` counterexample in the engine; exit 0 when it fails the same way");
  add_common_options(options, positional, common);
  if (int code = parse_verb_options("simulate", kSynopsis, argc, argv, options, positional); code >= 0) return code;
  const auto usage = [](const std::string& message) {
    std::cerr << "setplaytool simulate: error: " << message << '\n';
    return kUsageOrIo;
  };
  if (common.paths.size() != 1) return usage("give exactly one PLAYBOOK");
  if (!replay.empty()) {
    if (!output.empty() || runs > 1 || !scenario_path.empty())
      return usage("--replay takes its world from the trail: it cannot be used with -o, --runs or --scenario");
    return run_replay(common, setplay_name, replay);
  }
  if (trace != "text" && trace != "json") return usage("--trace must be text or json");
  if (!(loss >= 0 && loss <= 1)) return usage("--loss must be between 0 and 1");
  if (delay < 0 || delay > 1000) return usage("--delay must be 0..1000");
  if (repeat < 0 || repeat > 255) return usage("--repeat must be 0..255");
  if (runs < 1 || runs > 10'000'000) return usage("--runs must be 1..10000000");
  if (!output.empty()) {
    if (runs > 1) return usage("-o replays one run: it cannot be used with --runs");
    if (output == "-") return usage("-o needs a file name: the trace goes to standard output");
    if (output == scenario_path) return usage("-o `" + output + "` is the scenario file");
  }
  std::optional<geometry::League> league_option;
  if (!league_name.empty()) {
    league_option = geometry::parse_league(league_name);
    if (!league_option) return usage("unknown league `" + league_name + "`: use 2d, 3d, msl, ssl or spl");
  }
  // The scenario first: it may name the setplay.
  std::optional<simulate::Scenario> scenario;
  if (!scenario_path.empty()) {
    std::ifstream in(scenario_path, std::ios::binary);
    if (!in) return usage("cannot read `" + scenario_path + "`");
    std::stringstream text;
    text << in.rdbuf();
    std::string error;
    scenario = simulate::read_scenario(text.str(), scenario_path, error);
    if (!scenario) {
      std::cerr << error << '\n';
      return kInputErrors;
    }
    if (league_option && *league_option != scenario->league) {
      return usage("--league " + league_name + " contradicts the scenario's league `" +
                   std::string(geometry::profile(scenario->league).key) + "`");
    }
    if (setplay_name.empty() && scenario->setplay) setplay_name = *scenario->setplay;
  }
  DrawingInput input;
  if (int code = load_for_drawing("simulate", common, setplay_name, input, output); code >= 0) return code;
  const ir::Setplay& setplay = input.playbook.setplays.front();
  if (setplay.players.items.size() > runtime::kMaxPlayers || setplay.parameters.size() > runtime::kMaxParameters) {
    std::cerr << "setplaytool simulate: error: `" << setplay.name << "` has more than " << runtime::kMaxPlayers
              << " players or " << runtime::kMaxParameters << " parameters, the engine's limits\n";
    return kInputErrors;
  }
  if (!scenario) scenario = simulate::default_scenario(setplay, league_option.value_or(geometry::League::sim2d));

  SimulateRun run;
  run.setplay = &setplay;
  run.scenario = &*scenario;
  run.channel = simulate::ChannelOptions{loss, delay, repeat, seed};
  run.repeat = repeat > 0 ? repeat : (scenario->league == geometry::League::sim2d ? 2 : 3);

  if (runs > 1) {
    Tally tally;
    for (std::size_t i = 0; i < runs; ++i) {
      simulate::ChannelOptions c = run.channel;
      c.seed = seed + i;
      tally.add(simulate::run_episode(setplay, *scenario, c, simulate::Record{}));
    }
    std::cout << robustness_table(run, tally);
    return kOk;
  }
  const simulate::Episode episode =
      simulate::run_episode(setplay, *scenario, run.channel, simulate::Record{true, !output.empty()});
  const std::vector<std::string> failed = failed_expectations(*scenario, episode);
  if (!output.empty()) {
    const std::string title = scenario_path.empty() ? common.paths.front() : scenario_path;
    if (int code = write_output("simulate", output, replay_html(run, episode, title)); code != kOk) return code;
  }
  std::cout << (trace == "json" ? json_trace(run, episode, failed) : text_trace(run, episode));
  for (const std::string& f : failed) {
    std::cerr << (scenario_path.empty() ? "setplaytool simulate" : scenario_path) << ": error: expectation failed: " << f
              << '\n';
  }
  return failed.empty() ? kOk : kInputErrors;
}

}  // namespace setplay::cli
