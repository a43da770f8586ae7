#include "setplay/driver/inputs.hpp"

#include <set>

#include <fmt/format.h>

#include "setplay/driver/paths.hpp"

namespace setplay::driver {

bool each_loaded_file(const std::vector<std::string>& paths, SourceManager& sources, DiagnosticEngine& diagnostics,
                      const std::function<void(const std::string& path, FileId file)>& read,
                      const std::string& output, std::optional<std::string>* output_is_input) {
  auto files = expand_paths(paths, diagnostics);
  if (auto input = input_that_is(output, files)) {
    if (output_is_input != nullptr) *output_is_input = std::move(input);
    return false;
  }
  bool ok = !diagnostics.has_errors();
  for (const std::string& path : files) {
    if (diagnostics.limit_reached()) break;
    auto file = load_file(path, sources, diagnostics);
    if (!file) {
      ok = false;
      continue;
    }
    read(path, *file);
  }
  return ok;
}

Inputs read_inputs(const std::vector<std::string>& paths, SourceManager& sources, DiagnosticEngine& diagnostics,
                   const ReadOptions& options, const std::string& output) {
  Inputs inputs;
  const bool ok = each_loaded_file(paths, sources, diagnostics, [&](const std::string& path, FileId file) {
    Input in;
    in.path = path;
    in.file = file;
    in.format = options.format.value_or(detect_format(sources.file(file).text()));
    ReadOptions read = options;
    read.format = in.format;
    in.playbook = read_source(sources, file, diagnostics, read);
    inputs.files.push_back(std::move(in));
  }, output, &inputs.output_is_input);
  inputs.io_failed = !ok && !inputs.output_is_input;
  return inputs;
}

namespace {
void renumber_invented_names(ir::Playbook& book) {
  std::set<std::string> taken;
  for (const ir::Setplay& sp : book.setplays) {
    if (!sp.name_invented) taken.insert(sp.name);
  }
  std::size_t next = 0;
  for (ir::Setplay& sp : book.setplays) {
    if (!sp.name_invented) continue;
    do {
      sp.name = fmt::format("setplay{}", next++);
    } while (taken.count(sp.name) != 0);
  }
}
}  // namespace

ir::Playbook merge(std::vector<Input>& inputs) {
  if (inputs.size() == 1) return std::move(inputs.front().playbook);
  ir::Playbook out;
  ir::Comments carried;
  for (Input& in : inputs) {
    ir::Playbook& book = in.playbook;
    if (!carried.empty() && !book.setplays.empty()) {
      ir::Comments& first = book.setplays.front().comments;
      first.insert(first.begin(), carried.begin(), carried.end());
      carried.clear();
    }
    for (ir::Setplay& sp : book.setplays) out.setplays.push_back(std::move(sp));
    carried.insert(carried.end(), book.trailing_comments.begin(), book.trailing_comments.end());
  }
  out.trailing_comments = std::move(carried);
  renumber_invented_names(out);
  return out;
}

}  // namespace setplay::driver
