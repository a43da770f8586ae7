// What `fmt` and `convert` share: reading every input with the reader alone
// (semantic checks are `lint`'s job; formatting needs only a readable file)
// and writing a playbook in either syntax.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "common.hpp"
#include "setplay/backends/sexpr_writer.hpp"
#include "setplay/frontend/read.hpp"

namespace setplay::cli {

struct Input {
  std::string path;  // as given, for messages and for writing back
  FileId file = kNoFile;
  InputFormat format = InputFormat::sexpr;
  ir::Playbook playbook;
};

struct Inputs {
  std::vector<Input> files;
  bool io_failed = false;  // a path could not be read
};

// Expands PATH... (see expand_paths) and reads every file; `format` forces
// the syntax instead of detecting it from the content.
Inputs read_inputs(const std::vector<std::string>& paths, SourceManager& sources, DiagnosticEngine& diagnostics,
                   std::optional<InputFormat> format = std::nullopt);

// The inputs' setplays as one playbook, in order (convert, encode). Comments
// after the last setplay of one file stand before the first setplay of the
// next, as they would in one file. The names a decoder invents for a stripped
// binary (`setplay0`) are numbered again by position in the result, avoiding
// every real name, so that two stripped inputs give a playbook that lints.
ir::Playbook merge(std::vector<Input>& inputs);

// fmt's reading: each text input is written in its own syntax while it is
// read, one setplay at a time, so that no playbook is ever held whole. What
// the writer cannot represent goes to `writer_findings`; a binary input is
// read (to report its errors) but gets no text.
struct FormattedInput {
  std::string path;
  FileId file = kNoFile;
  InputFormat format = InputFormat::sexpr;
  std::string text;  // the canonical text
};
struct FormattedInputs {
  std::vector<FormattedInput> files;
  bool io_failed = false;
};
// `sexpr` is how s-expression inputs are written (`--dialect libsetplay`).
FormattedInputs format_inputs(const std::vector<std::string>& paths, SourceManager& sources,
                              DiagnosticEngine& diagnostics, DiagnosticEngine& writer_findings,
                              const SexprWriteOptions& sexpr = {});

// Checks --color and that there is an input; prints the usage error and
// returns an exit code, or -1 when all is well.
int check_common_usage(std::string_view verb, const CommonOptions& common);

}  // namespace setplay::cli
