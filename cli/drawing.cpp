#include "drawing.hpp"

#include <cmath>
#include <filesystem>
#include <iostream>
#include <optional>

#include "atomic_write.hpp"
#include "graphviz.hpp"
#include "inputs.hpp"
#include "setplay/semantic/check.hpp"
#include "setplay/semantic/step_graph.hpp"

namespace setplay::cli {

namespace {

constexpr std::size_t kPrintBatch = 4096;  // diagnostics rendered at a time

// The setplay's name; for several, the file's name without its folder and
// extension (or "setplays" for several files) and how many there are.
std::string page_title(const Inputs& inputs, const ir::Playbook& playbook) {
  if (playbook.setplays.size() == 1) return playbook.setplays.front().name;
  std::string stem = "setplays";
  if (inputs.files.size() == 1 && inputs.files.front().path != "-") {
    stem = std::filesystem::path(inputs.files.front().path).stem().string();
  }
  return stem + " \u00b7 " + std::to_string(playbook.setplays.size()) + " setplays";
}

}  // namespace

void add_dot_timeout_option(po::options_description& options, double& seconds) {
  seconds = kDefaultDotTimeout;
  options.add_options()("dot-timeout", po::value(&seconds)->value_name("SECONDS"),
                        "stop `dot` after SECONDS and write nothing (default 60; 0: no limit)");
}

int check_dot_timeout(std::string_view verb, double seconds) {
  if (std::isfinite(seconds) && seconds >= 0) return -1;
  std::cerr << "setplaytool " << verb << ": error: --dot-timeout must be a number of seconds, 0 or more\n";
  return kUsageOrIo;
}

int load_for_drawing(std::string_view verb, const CommonOptions& common, const std::string& setplay_name,
                     DrawingInput& input, const std::string& output) {
  if (int code = check_common_usage(verb, common); code >= 0) return code;
  DiagnosticPrinter printer(common);
  SourceManager& sources = input.sources;
  DiagnosticEngine diagnostics(common.max_errors);
  Inputs inputs = read_inputs(common.paths, sources, diagnostics, {}, output);
  if (inputs.output_is_input) return output_is_input(verb, output, *inputs.output_is_input);
  for (const Input& in : inputs.files) {
    if (!diagnostics.has_errors()) check(in.playbook, diagnostics);
  }
  printer.flush(diagnostics, sources);
  if (inputs.io_failed || diagnostics.has_errors()) {
    printer.summary(diagnostics);
    return inputs.io_failed ? kUsageOrIo : kInputErrors;
  }
  std::vector<std::string> names;
  for (Input& in : inputs.files) {
    for (ir::Setplay& sp : in.playbook.setplays) {
      names.push_back(sp.name);
      if (setplay_name.empty() || sp.name == setplay_name) {
        input.playbook.setplays.push_back(std::move(sp));
        input.files.push_back(in.file);
      }
    }
  }
  if (!setplay_name.empty() && input.playbook.setplays.empty()) return no_setplay_named(verb, setplay_name, names);
  if (input.playbook.setplays.empty()) {
    std::cerr << "setplaytool " << verb << ": error: the input holds no setplay to draw\n";
    return kInputErrors;
  }
  input.title = page_title(inputs, input.playbook);
  return -1;
}

int draw_each(std::string_view verb, const CommonOptions& common, const std::string& setplay_name,
              const std::string& output, const std::function<void(std::string_view)>& sink) {
  if (int code = check_common_usage(verb, common); code >= 0) return code;
  DiagnosticPrinter printer(common);
  SourceManager sources;
  DiagnosticEngine diagnostics(common.max_errors);
  // As load_for_drawing: every reader's diagnostics first, then each file's
  // semantic findings while there is no error. The findings wait here; the
  // drawing stops at the first error, since nothing of it will be written.
  std::vector<std::vector<Diagnostic>> findings;
  bool finding_error = false;
  std::vector<std::string> names;
  std::size_t drawn = 0;
  DotStreamWriter dot;
  std::optional<std::string> writes_input;
  const bool loaded = driver::each_loaded_file(common.paths, sources, diagnostics, [&](const std::string&, FileId file) {
    std::vector<Diagnostic>& found = findings.emplace_back();
    ReadOptions read;
    read.format = detect_format(sources.file(file).text());
    read_source_each(sources, file, diagnostics, [&](ir::Setplay&& sp) {
      names.push_back(sp.name);
      if (diagnostics.has_errors()) return;
      const std::size_t before = found.size();
      check_setplay(sp, file, found);
      for (std::size_t i = before; i < found.size(); ++i) finding_error |= found[i].severity == Severity::error;
      if (finding_error || (!setplay_name.empty() && sp.name != setplay_name)) return;
      std::vector<DotStepFacts> facts;
      if (auto flags = step_flags(sp)) {
        for (const StepFlags& f : *flags) facts.push_back({f.reachable, f.can_finish});
      }
      dot.setplay(std::move(sp), std::move(facts));
      ++drawn;
      if (std::string text = dot.take_text(); !text.empty()) sink(text);
    }, read);
  }, output, &writes_input);
  if (writes_input) return output_is_input(verb, output, *writes_input);
  // Printed as they are reported, in batches, so that the findings are not
  // held twice (here and in the engine): the same text in the same order.
  printer.flush(diagnostics, sources);
  for (std::vector<Diagnostic>& found : findings) {
    if (diagnostics.has_errors()) break;
    for (Diagnostic& d : found) {
      diagnostics.report(std::move(d));
      if (diagnostics.diagnostics().size() >= kPrintBatch) printer.flush(diagnostics, sources);
    }
    std::vector<Diagnostic>().swap(found);
  }
  printer.flush(diagnostics, sources);
  if (!loaded || diagnostics.has_errors()) {
    printer.summary(diagnostics);
    return !loaded ? kUsageOrIo : kInputErrors;
  }
  if (!setplay_name.empty() && drawn == 0) return no_setplay_named(verb, setplay_name, names);
  if (drawn == 0) {
    std::cerr << "setplaytool " << verb << ": error: the input holds no setplay to draw\n";
    return kInputErrors;
  }
  sink(dot.finish());
  return -1;
}

int write_output(std::string_view verb, const std::string& path, std::string_view content) {
  if (path.empty() || path == "-") {
    std::cout << content;
    std::cout.flush();
    return std::cout ? kOk : kUsageOrIo;
  }
  if (auto error = write_file_atomically(path, content)) {
    std::cerr << "setplaytool " << verb << ": error: " << *error << '\n';
    return kUsageOrIo;
  }
  return kOk;
}

}  // namespace setplay::cli
