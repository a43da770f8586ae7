// libsetplay_check: the differential of issue 17 (docs/compat.md) in one
// process. Every file goes through the original library's parser (compiled
// from ../shared/tools/libsetplay-oracle, never copied) and through
// setplaytool's own `lint` and `fmt` (the driver calls the CLI makes), and
// the three checks of tests/compat/oracle_diff.py are made:
//
//   1  the library loads it  =>  `lint` reports no error (SP10xx, errors of
//      meaning that the library does not check, aside);
//   2  `lint --compat libsetplay` reports no error and no SP13xx  =>  the
//      library loads it;
//   3  the library loads it  =>  `fmt --dialect libsetplay` writes it (or
//      refuses `(ptVar)` in `:parameters`, SP1313), and the output loads with
//      the same write(); any output it writes for a file `lint` accepts loads;
//      every example it writes, and the output loads, but those of
//      --refused-with, which it refuses with that code alone.
//
//   libsetplay_check --work DIR [--generated N] [--first-seed S] INPUT...
//                    [--refused-with CODE FILE]... [--must-write INPUT...]
//
// INPUTs are files or folders (every *.setplay below); those after
// --must-write (the examples) `fmt --dialect libsetplay` must write, and the
// output must load, whether or not the library loads the input. A FILE of
// --refused-with (an example that uses what the library cannot express) it
// must refuse, with errors of that CODE and no other. N playbooks of
// tests/support's generator (seeds S..S+N-1, as setplay_irgen_dump writes
// them) are written into DIR and checked too. A process per file, as the
// script makes, costs ~0.3 s under ASan; here a file costs milliseconds, so
// CTest can check 10,000. The CLI itself (options, exit codes, output) stays
// the script's to test. Each disagreement is a line; the last line is the
// figures; the exit code is 1 on any disagreement, 2 on bad usage.
#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "child_runs.hpp"
#include "ir_generator.hpp"
#include "library_load.hpp"
#include "setplay/backends/sexpr_writer.hpp"
#include "setplay/driver/convert.hpp"
#include "setplay/driver/lint.hpp"

namespace {

namespace fs = std::filesystem;
using setplay::compat::library_load;
using setplay::compat::LibraryResult;

struct Case {
  std::string path;
  std::string origin;
  bool must_write = false;  // after --must-write: fmt --dialect libsetplay must write it, and the output load
  std::string refused_with;  // --refused-with: fmt --dialect libsetplay must refuse it with this code alone
};

std::string read_text(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

class Collecting : public setplay::driver::DiagnosticConsumer {
 public:
  std::vector<setplay::Diagnostic> found;
  void handle(const setplay::Diagnostic& d, const setplay::SourceManager&) override { found.push_back(d); }
  void finish(const setplay::driver::ReportSummary&, const setplay::SourceManager&) override {}
};

std::vector<setplay::Diagnostic> lint(const std::string& path, bool compat) {
  setplay::driver::LintOptions options;
  options.checks.compat_libsetplay = compat;
  options.jobs = 1;
  setplay::SourceManager sources;
  return setplay::driver::lint({path}, options, sources).diagnostics;
}

bool is_compat(const setplay::Diagnostic& d) { return setplay::info(d.kind).group == setplay::DiagnosticGroup::compat; }
bool is_meaning(const setplay::Diagnostic& d) { return d.code().substr(0, 4) == "SP10"; }

bool has(const std::vector<setplay::Diagnostic>& ds, setplay::DiagnosticKind kind) {
  return std::any_of(ds.begin(), ds.end(), [&](const setplay::Diagnostic& d) { return d.kind == kind; });
}

std::string describe(const std::vector<setplay::Diagnostic>& ds) {
  std::string out;
  for (const auto& d : ds) {
    if (out.size() > 300) break;
    out += (out.empty() ? "" : ", ") + std::string(d.code()) + " " + d.message;
  }
  return out;
}

// Which side of the check a child is at (Reporter::stage), and which reading
// of the library crashed on a file before: that reading is then a failure
// to load, and the rest of the check goes on (the library's own crashes are
// its business; under ASan they stop the child).
enum Stage : std::uint32_t { kLibrary = 1, kLint = 2, kFormat = 3, kLibraryOnOutput = 4 };
struct LibraryCrashes {
  bool on_input = false;
  bool on_output = false;
};

LibraryResult load_unless_crashed(const std::string& text, bool crashed) {
  if (!crashed) return library_load(text);
  LibraryResult r;
  r.failure = "CRASH (the library's parser crashed on it)";
  return r;
}

// The disagreements of one file, each as "KIND<TAB>why".
std::vector<std::string> check(const Case& input, const std::string& scratch, const setplay::compat::Reporter& at,
                               LibraryCrashes crashed) {
  using setplay::DiagnosticKind;
  using setplay::Severity;
  std::vector<std::string> found;
  const std::string& path = input.path;
  const bool must_write = input.must_write;
  const std::string text = read_text(path);
  at.stage(kLibrary);
  const LibraryResult o = load_unless_crashed(text, crashed.on_input);
  at.stage(kLint);
  // `lint` is `lint --compat libsetplay` without its SP13xx: the option only
  // adds the spelling notes after reading and the compat pass
  // (driver/src/lint.cpp), so one run gives both, a third of the check's time.
  const auto compat = lint(path, true);
  std::vector<setplay::Diagnostic> plain;
  std::copy_if(compat.begin(), compat.end(), std::back_inserter(plain),
               [](const setplay::Diagnostic& d) { return !is_compat(d); });

  std::vector<setplay::Diagnostic> errors;
  for (const auto& d : plain) {
    if (d.severity == Severity::error && !is_meaning(d)) errors.push_back(d);
  }
  if (o.loads && !errors.empty()) found.push_back("1\tthe library loads it, lint reports " + describe(errors));
  const bool flagged = std::any_of(compat.begin(), compat.end(),
                                   [](const setplay::Diagnostic& d) { return d.severity == Severity::error || is_compat(d); });
  if (!flagged && !o.loads) found.push_back("2\tlint --compat libsetplay is clean, the library: " + o.failure);

  // Where the library silently misreads the input, its write() is not
  // setplaytool's meaning, so the output is held to what the dialect
  // promises instead: a role that prefixes another (SP1308) and a step id
  // above 65535 (SP1317) it refuses with that code; tokens the library would
  // join across a line break (SP1310) it writes apart, so that the output
  // loads and has no join left.
  const bool prefix = has(compat, DiagnosticKind::compat_role_prefix);
  const bool wraps = has(compat, DiagnosticKind::compat_step_id_wraps);
  const bool joins = has(compat, DiagnosticKind::compat_line_join);
  setplay::driver::FormatOptions options;
  options.writer.sexpr.libsetplay = true;
  setplay::SourceManager sources;
  Collecting said;
  at.stage(kFormat);
  auto formatted = setplay::driver::format({path}, options, sources, said);
  if (!input.refused_with.empty()) {
    const bool other = std::any_of(said.found.begin(), said.found.end(), [&](const setplay::Diagnostic& d) {
      return d.severity == Severity::error && d.code() != input.refused_with;
    });
    if (formatted.outcome == setplay::driver::Outcome::ok || other ||
        !std::any_of(said.found.begin(), said.found.end(),
                     [&](const setplay::Diagnostic& d) { return d.code() == input.refused_with; })) {
      found.push_back("3	fmt --dialect libsetplay does not refuse it with " + input.refused_with + " alone: " +
                      describe(said.found));
    }
    return found;
  }
  if (prefix || wraps) {
    if (formatted.outcome == setplay::driver::Outcome::ok) {
      found.push_back("3\tfmt --dialect libsetplay writes a file the library misreads (SP1308/SP1317)");
    } else if ((prefix && !has(said.found, DiagnosticKind::compat_role_prefix)) ||
               (wraps && !has(said.found, DiagnosticKind::compat_step_id_wraps))) {
      found.push_back("3\tfmt --dialect libsetplay refuses it without SP1308/SP1317: " + describe(said.found));
    }
    return found;
  }
  if (must_write && formatted.outcome != setplay::driver::Outcome::ok) {
    found.push_back("3\tfmt --dialect libsetplay cannot write it: " + describe(said.found));
    return found;
  }
  if (formatted.outcome != setplay::driver::Outcome::ok) {
    // `(ptVar)` in :parameters loads, but crashes the library at run time
    // (the oracle's README): refused on purpose.
    if (o.loads && !has(said.found, DiagnosticKind::compat_point_parameter)) {
      found.push_back("3\tthe library loads it, fmt --dialect libsetplay fails: " + describe(said.found));
    }
    return found;
  }
  std::string out;
  for (const auto& in : formatted.files) out += in.text;
  at.stage(kLibraryOnOutput);
  const LibraryResult back = load_unless_crashed(out, crashed.on_output);
  at.stage(kLint);
  const bool lint_errors = std::any_of(plain.begin(), plain.end(),
                                       [](const setplay::Diagnostic& d) { return d.severity == Severity::error; });
  // With a join the library's reading is not setplaytool's: the output must
  // load where setplaytool's reading has no error.
  if (!back.loads && ((o.loads && !joins) || must_write || !lint_errors)) {
    found.push_back("3\tfmt --dialect libsetplay output does not load: " + back.failure);
  } else if (joins) {
    std::ofstream(scratch, std::ios::binary) << out;
    if (has(lint(scratch, true), DiagnosticKind::compat_line_join)) {
      found.push_back("3\tfmt --dialect libsetplay output still has tokens the library joins (SP1310)");
    }
  } else if (o.loads && !setplay::compat::same_writes(back.writes, o.writes)) {
    found.push_back("3\tthe library's write() of fmt --dialect libsetplay output differs from its write() of the input");
  }
  return found;
}

void collect(const std::string& root, bool must_write, std::vector<Case>& cases) {
  if (fs::is_regular_file(root)) {
    cases.push_back({root, root, must_write, {}});
    return;
  }
  std::vector<std::string> found;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    if (e.is_regular_file() && e.path().extension() == ".setplay") found.push_back(e.path().string());
  }
  std::sort(found.begin(), found.end());
  for (const auto& p : found) cases.push_back({p, p, must_write, {}});
}

}  // namespace

#if defined(__SANITIZE_ADDRESS__)
// The library's parser is not instrumented, and it crashes on some inputs
// (its README): a plain SIGSEGV ends the child, without a report per crash.
extern "C" const char* __asan_default_options() { return "handle_segv=0"; }
#endif

int main(int argc, char** argv) {
  std::vector<Case> cases;
  std::string work;
  std::uint64_t generated = 0, first_seed = 1;
  std::vector<std::pair<std::string, bool>> roots;
  std::vector<std::pair<std::string, std::string>> refused;  // file, code
  bool must_write = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&] { return i + 1 < argc ? std::string(argv[++i]) : std::string(); };
    if (a == "--work") {
      work = value();
    } else if (a == "--generated") {
      generated = std::strtoull(value().c_str(), nullptr, 10);
    } else if (a == "--first-seed") {
      first_seed = std::strtoull(value().c_str(), nullptr, 10);
    } else if (a == "--refused-with") {
      const std::string code = value();
      refused.emplace_back(value(), code);
    } else if (a == "--must-write") {
      must_write = true;
    } else {
      roots.emplace_back(a, must_write);
    }
  }
  for (const auto& [root, write] : roots) {
    if (!fs::exists(root)) {
      std::cerr << "libsetplay_check: no such file or folder: " << root << '\n';
      return 2;
    }
    collect(root, write, cases);
  }
  for (const auto& [file, code] : refused) {
    if (!fs::is_regular_file(file)) {
      std::cerr << "libsetplay_check: no such file: " << file << '\n';
      return 2;
    }
    // An example given twice (a folder after --must-write) is checked as refused.
    cases.erase(std::remove_if(cases.begin(), cases.end(),
                               [&](const Case& c) { return fs::equivalent(c.path, file); }),
                cases.end());
    cases.push_back({file, file, false, code});
  }
  if (work.empty()) {
    std::cerr << "libsetplay_check: no --work DIR\n";
    return 2;
  }
  fs::create_directories(work);
  if (generated > 0) {
    for (std::uint64_t seed = first_seed; seed < first_seed + generated; ++seed) {
      const std::string path = work + "/gen-" + std::to_string(seed) + ".setplay";
      std::ofstream(path, std::ios::binary) << setplay::write_sexpr(setplay::testing::generate_playbook(seed));
      cases.push_back({path, "generated playbook, seed " + std::to_string(seed), false, {}});
    }
  }

  std::uint64_t disagreements[4] = {0, 0, 0, 0}, crashes = 0;
  std::set<std::string> seen;  // a file run again after a crash says again what it said before
  auto on_line = [&](const std::string& line) {  // "INDEX<TAB>KIND<TAB>why"
    if (!seen.insert(line).second) return;
    const std::size_t tab = line.find('\t');
    const std::size_t i = std::strtoull(line.c_str(), nullptr, 10);
    const int kind = line[tab + 1] - '0';
    ++disagreements[kind];
    std::cout << "DISAGREE " << kind << ": " << cases[i].origin << ": " << line.substr(tab + 3) << '\n';
  };
  std::map<std::uint64_t, LibraryCrashes> library_crashes;
  std::uint64_t library_crashed = 0;
  auto on_crash = [&](const setplay::compat::Crash& crash) {
    if (!crash.alone) return false;  // the fresh child ran it to the end
    LibraryCrashes& c = library_crashes[crash.input];
    if (crash.stage == kLibrary && !c.on_input) {
      c.on_input = true;
      ++library_crashed;
      return true;  // again, with the library's reading a failure
    }
    if (crash.stage == kLibraryOnOutput && !c.on_output) {
      c.on_output = true;
      return true;
    }
    ++crashes;  // setplaytool's side crashed: a failure of the test
    std::cout << "CRASH: " << cases[crash.input].origin << ": the check died in stage " << crash.stage
              << " (wait status " << crash.status << ")\n";
    return false;
  };
  auto each = [&](std::uint64_t i, const setplay::compat::Reporter& report) {
    const auto c = library_crashes.find(i);
    for (const std::string& d : check(cases[i], work + "/out-" + std::to_string(i) + ".setplay", report,
                                      c == library_crashes.end() ? LibraryCrashes{} : c->second)) {
      report.line(std::to_string(i) + '\t' + d);
    }
  };
  if (!setplay::compat::run_in_children(cases.size(), 2000, each, on_line, on_crash)) {
    std::cerr << "libsetplay_check: cannot start a child process\n";
    return 2;
  }
  const std::uint64_t total = disagreements[1] + disagreements[2] + disagreements[3] + crashes;
  std::cout << "files " << cases.size() << ", disagreements " << total << " (kind 1: " << disagreements[1]
            << ", kind 2: " << disagreements[2] << ", kind 3: " << disagreements[3] << ", crashes of the check: " << crashes
            << "); the library's parser crashed on " << library_crashed << " of them (as not loading)\n";
  return total == 0 ? 0 : 1;
}
