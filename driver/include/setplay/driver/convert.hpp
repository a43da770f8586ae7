// `fmt`, `convert` and `encode` as library calls: read the inputs (the reader
// alone), report through a consumer, and return the text or bytes to write.
// Writing it (stdout, -i, -o, --check's diff) is the caller's business.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "setplay/backends/dot_writer.hpp"
#include "setplay/backends/sexpr_writer.hpp"
#include "setplay/diagnostics/source.hpp"
#include "setplay/driver/consumer.hpp"
#include "setplay/driver/inputs.hpp"

namespace setplay::driver {

// What the text writers are given, passed through to the backends unchanged.
struct WriterOptions {
  SexprWriteOptions sexpr;
};

// How each call ended; the diagnostics have gone to the consumer.
enum class Outcome {
  ok,
  input_errors,  // an input (or what the writer had to say of it) has errors
  io_failed,     // a path could not be read
  binary_input,  // fmt only: an input is a binary playbook, which has no layout
  output_is_input,  // convert, encode: the file to write is an input; nothing was read or reported
};

// One input of fmt: its text as the writer of its own syntax puts it.
struct FormattedInput {
  std::string path;
  FileId file = kNoFile;
  InputFormat format = InputFormat::sexpr;
  std::string text;  // the canonical text; empty for a binary input
};

struct FormatOptions {
  std::size_t max_errors = 20;  // 0: no cap
  WriterOptions writer;
};

struct FormatResult {
  Outcome outcome = Outcome::ok;
  std::vector<FormattedInput> files;  // each input's canonical text, in its own syntax
  std::string binary_input;           // with Outcome::binary_input: its path
  ReportSummary summary;
};

// Every input in its canonical form. A file with errors, or an input set
// with any, gives no outcome but input_errors; nothing is written anywhere.
FormatResult format(const std::vector<std::string>& paths, const FormatOptions& options, SourceManager& sources,
                    DiagnosticConsumer& consumer);

enum class Target { sexpr, xml, binary, dot };

// Where convert hands its output over, piece by piece in order, as it is
// made. The text targets (sexpr, xml, dot) are written a setplay at a time
// while the inputs are read, so that the playbook is never held whole. The
// pieces are good only when the outcome is ok: on any other outcome the
// caller throws away what it was given (nothing of it may reach the user).
using OutputSink = std::function<void(std::string_view)>;

struct ConvertOptions {
  Target to = Target::sexpr;
  std::optional<InputFormat> from;  // the inputs' syntax; none: from their content
  bool strip = false;               // binary: drop comments, `:comment` text and names
  std::size_t max_errors = 20;
  WriterOptions writer;
  std::string output_file;  // where the caller will write the result, if a file: must not be an input
  OutputSink sink;          // none: the output is returned in ConvertResult::output
};

struct ConvertResult {
  Outcome outcome = Outcome::ok;
  std::string output;  // the text or the bytes, with Outcome::ok (and no sink for a text target)
  ReportSummary summary;
  std::string output_is_input;  // with Outcome::output_is_input: the input that is `output_file`
};

// All inputs as one playbook (merge), written as `to` says.
ConvertResult convert(const std::vector<std::string>& paths, const ConvertOptions& options, SourceManager& sources,
                      DiagnosticConsumer& consumer);

struct EncodeOptions {
  bool strip = false;
  std::size_t max_errors = 20;
  std::string output_file;  // as in ConvertOptions
};

// convert to binary, the syntax of each input from its content.
ConvertResult encode(const std::vector<std::string>& paths, const EncodeOptions& options, SourceManager& sources,
                     DiagnosticConsumer& consumer);

// The graph facts of every setplay, for write_dot (via semantic step_flags).
DotOptions dot_options_for(const ir::Playbook& playbook);

}  // namespace setplay::driver
