#include "inputs.hpp"

#include <iostream>

#include "setplay/backends/binary_writer.hpp"
#include "setplay/backends/sexpr_writer.hpp"
#include "setplay/backends/xml_writer.hpp"

namespace setplay::cli {

Inputs read_inputs(const std::vector<std::string>& paths, SourceManager& sources, DiagnosticEngine& diagnostics,
                   std::optional<InputFormat> format) {
  Inputs inputs;
  auto files = expand_paths(paths, diagnostics);
  inputs.io_failed = diagnostics.has_errors();
  ReadOptions options;
  options.format = format;
  for (const std::string& path : files) {
    if (diagnostics.limit_reached()) break;
    auto file = load_file(path, sources, diagnostics);
    if (!file) {
      inputs.io_failed = true;
      continue;
    }
    Input in;
    in.path = path;
    in.file = *file;
    in.format = format.value_or(detect_format(sources.file(*file).text()));
    options.format = in.format;
    in.playbook = read_source(sources, *file, diagnostics, options);
    inputs.files.push_back(std::move(in));
  }
  return inputs;
}

FormattedInputs format_inputs(const std::vector<std::string>& paths, SourceManager& sources,
                              DiagnosticEngine& diagnostics, DiagnosticEngine& writer_findings) {
  FormattedInputs inputs;
  auto files = expand_paths(paths, diagnostics);
  inputs.io_failed = diagnostics.has_errors();
  for (const std::string& path : files) {
    if (diagnostics.limit_reached()) break;
    auto file = load_file(path, sources, diagnostics);
    if (!file) {
      inputs.io_failed = true;
      continue;
    }
    FormattedInput in;
    in.path = path;
    in.file = *file;
    in.format = detect_format(sources.file(*file).text());
    ReadOptions options;
    options.format = in.format;
    ir::Comments trailing;
    if (in.format == InputFormat::xml) {
      XmlStreamWriter out;
      trailing = read_source_each(sources, *file, diagnostics, [&](ir::Setplay&& sp) {
        check_xml(sp, *file, writer_findings);
        out.setplay(sp);
      }, options);
      in.text = out.finish(trailing);
    } else if (in.format == InputFormat::sexpr) {
      SexprStreamWriter out;
      trailing = read_source_each(sources, *file, diagnostics, [&](ir::Setplay&& sp) { out.setplay(sp); }, options);
      in.text = out.finish(trailing);
    } else {
      read_source_each(sources, *file, diagnostics, [](ir::Setplay&&) {}, options);
    }
    inputs.files.push_back(std::move(in));
  }
  return inputs;
}

int check_common_usage(std::string_view verb, const CommonOptions& common) {
  if (common.color != "auto" && common.color != "always" && common.color != "never") {
    std::cerr << "setplaytool " << verb << ": error: --color must be auto, always or never\n";
    return kUsageOrIo;
  }
  if (common.paths.empty()) {
    std::cerr << "setplaytool " << verb << ": error: no input: give a file, a directory or `-`\n";
    return kUsageOrIo;
  }
  return -1;
}

std::optional<std::string> write_as(InputFormat format, const ir::Playbook& playbook, DiagnosticEngine& diagnostics) {
  if (format == InputFormat::sexpr) return write_sexpr(playbook);
  if (format == InputFormat::binary) return write_binary(playbook, diagnostics);
  if (!check_xml(playbook, diagnostics)) return std::nullopt;
  return write_xml(playbook);
}

}  // namespace setplay::cli
