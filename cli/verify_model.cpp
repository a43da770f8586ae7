#include "verify_model.hpp"

#include <iostream>

#include <fmt/format.h>

#include "drawing.hpp"
#include "inputs.hpp"
#include "setplay/semantic/check.hpp"

namespace setplay::cli {

int load_for_model(std::string_view verb, const CommonOptions& common, const std::string& setplay_name,
                   ModelInput& input) {
  if (int code = check_common_usage(verb, common); code >= 0) return code;
  DiagnosticPrinter printer(common);
  DiagnosticEngine diagnostics(common.max_errors);
  Inputs inputs = read_inputs(common.paths, input.sources, diagnostics);
  for (const Input& in : inputs.files) {
    if (!diagnostics.has_errors()) check(in.playbook, diagnostics);
  }
  printer.flush(diagnostics, input.sources);
  if (inputs.io_failed || diagnostics.has_errors()) {
    printer.summary(diagnostics);
    return inputs.io_failed ? kUsageOrIo : kInputErrors;
  }
  std::vector<std::string> names;
  for (Input& in : inputs.files) {
    for (ir::Setplay& sp : in.playbook.setplays) {
      names.push_back(sp.name);
      if (setplay_name.empty() || sp.name == setplay_name) input.setplays.push_back({std::move(sp), in.file});
    }
  }
  if (input.setplays.empty()) {
    if (!setplay_name.empty()) return no_setplay_named(verb, setplay_name, names);
    std::cerr << "setplaytool " << verb << ": error: the input holds no setplay\n";
    return kInputErrors;
  }
  return -1;
}

std::string line_col(const SourceManager& sources, FileId file, SourceRange range) {
  if (file == kNoFile || file >= sources.size()) return fmt::format("@{}", range.begin);
  LineColumn lc = sources.file(file).line_column(range.begin);
  return fmt::format("{}:{}", lc.line, lc.column);
}

std::string model_text(const ModelInput& input, const ModelInput::Entry& entry, PromelaOptions options) {
  options.where = [&](SourceRange range) { return line_col(input.sources, entry.file, range); };
  return write_promela(entry.setplay, options);
}

int convert_to_promela(const CommonOptions& common, const std::string& setplay_name, const std::string& output) {
  ModelInput input;
  if (int code = load_for_model("convert", common, setplay_name, input); code >= 0) return code;
  if (input.setplays.size() > 1) {
    std::cerr << "setplaytool convert: error: a model holds one setplay and the input has "
              << input.setplays.size() << ": choose one with --setplay NAME:";
    for (const auto& e : input.setplays) std::cerr << " `" << e.setplay.name << "`";
    std::cerr << '\n';
    return kUsageOrIo;
  }
  return write_output("convert", output, model_text(input, input.setplays.front(), {}));
}

}  // namespace setplay::cli
