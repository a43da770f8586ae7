// setplaytool encode [-o FILE.spb] PATH...: the compact binary form for robots
// (docs/binary-format.md) of one playbook from all inputs, as `convert --to
// binary`. Only the reader runs, as for `fmt`; an input with errors writes
// nothing. -o is replaced atomically; without it (or with `-o -`) the bytes go
// to standard output, unless that is a terminal.
#include <iostream>

#include "atomic_write.hpp"
#include "common.hpp"
#include "inputs.hpp"
#include "verbs.hpp"

namespace setplay::cli {

int run_encode(int argc, char** argv) {
  CommonOptions common;
  std::string output = "-";
  bool strip = false;
  WriteOptions write;
  po::options_description options("encode options");
  po::positional_options_description positional;
  options.add_options()
      ("output,o", po::value(&output)->value_name("FILE"),
       "write to FILE, atomically (default `-`: standard output, never a terminal)")
      ("strip", po::bool_switch(&strip), "drop `;` comments, `:comment` text and setplay names")
      ("break-links", po::bool_switch(&write.break_links), kBreakLinksHelp);
  add_common_options(options, positional, common);
  if (int code = parse_verb_options("encode", "encode [-o FILE.spb] [--strip] [options] PATH...", argc, argv, options,
                                    positional);
      code >= 0) {
    return code;
  }
  if (int code = check_common_usage("encode", common); code >= 0) return code;
  if (int code = check_binary_stdout("encode", output); code >= 0) return code;

  DiagnosticPrinter printer(common);
  driver::TextConsumer consumer = printer.consumer();
  SourceManager sources;
  driver::ConvertResult encoded =
      driver::encode(common.paths, {strip, common.max_errors, output}, sources, consumer);
  if (encoded.outcome == driver::Outcome::output_is_input) return output_is_input("encode", output, encoded.output_is_input);
  if (int code = exit_code_of(encoded.outcome); code >= 0) return code;
  const std::string& bytes = encoded.output;
  if (output == "-") {
    std::cout.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    std::cout.flush();
    return std::cout ? kOk : kUsageOrIo;
  }
  if (auto error = write_file_atomically(output, bytes, write)) {
    std::cerr << "setplaytool encode: error: " << *error << '\n';
    return kUsageOrIo;
  }
  return kOk;
}

}  // namespace setplay::cli
