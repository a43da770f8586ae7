// setplaytool fmt PATH...: print, rewrite (-i) or check (--check) the
// canonical form. A file is formatted in its own syntax; a file with errors is
// never touched, and when any input has errors nothing is written at all.
#include <algorithm>
#include <iostream>

#include "atomic_write.hpp"
#include "common.hpp"
#include "dialect.hpp"
#include "diff.hpp"
#include "inputs.hpp"
#include "setplay/driver/convert.hpp"
#include "verbs.hpp"

namespace setplay::cli {

int run_fmt(int argc, char** argv) {
  CommonOptions common;
  bool in_place = false;
  bool check = false;
  WriteOptions write;
  std::string dialect;
  po::options_description options("fmt options");
  po::positional_options_description positional;
  options.add_options()
      ("in-place,i", po::bool_switch(&in_place), "rewrite the files (atomically) instead of printing them")
      ("check", po::bool_switch(&check), "print a diff for every file that is not canonical and exit 1")
      ("break-links", po::bool_switch(&write.break_links), kBreakLinksHelp)
      ("dialect", po::value(&dialect)->value_name("libsetplay"), kDialectHelp);
  add_common_options(options, positional, common);
  constexpr std::string_view kExitCodes =
      "  0  success: printed, rewritten, or (--check) every file canonical\n"
      "  1  errors in the input, or (--check) a file that is not canonical\n"
      "  2  usage error, or a file that cannot be read or written\n"
      "  3  internal error\n";
  if (int code = parse_verb_options("fmt", "fmt [-i | --check] [options] PATH...", argc, argv, options, positional,
                                    kExitCodes);
      code >= 0) {
    return code;
  }
  if (int code = check_common_usage("fmt", common); code >= 0) return code;
  const auto sexpr_options = sexpr_dialect("fmt", dialect);
  if (!sexpr_options) return kUsageOrIo;
  if (in_place && check) {
    std::cerr << "setplaytool fmt: error: `--in-place` and `--check` exclude each other\n";
    return kUsageOrIo;
  }
  if (in_place && std::find(common.paths.begin(), common.paths.end(), "-") != common.paths.end()) {
    std::cerr << "setplaytool fmt: error: standard input cannot be rewritten in place\n";
    return kUsageOrIo;
  }

  DiagnosticPrinter printer(common);
  driver::TextConsumer consumer = printer.consumer();
  SourceManager sources;
  driver::FormatOptions format_options;
  format_options.max_errors = common.max_errors;
  format_options.writer.sexpr = *sexpr_options;
  driver::FormatResult formatted = driver::format(common.paths, format_options, sources, consumer);
  if (formatted.outcome == driver::Outcome::binary_input) {
    std::cerr << "setplaytool fmt: error: `" << formatted.binary_input
              << "` is a binary playbook; `setplaytool decode` prints it as text\n";
  }
  if (int code = exit_code_of(formatted.outcome); code >= 0) return code;

  // A file that cannot be written (full disk, read-only directory) stays as
  // it was and is reported; the other files are still rewritten, as each
  // replacement is atomic and independent of the others.
  bool differs = false;
  bool write_failed = false;
  for (const driver::FormattedInput& in : formatted.files) {
    std::string_view original = sources.file(in.file).text();
    if (check) {
      std::string diff = unified_diff(original, in.text, in.path, in.path);
      differs = differs || !diff.empty();
      std::cout << diff;
    } else if (in_place) {
      if (original == in.text) continue;  // an unchanged file keeps its time stamp
      if (auto error = write_file_atomically(in.path, in.text, write)) {
        std::cerr << "setplaytool fmt: error: " << *error << '\n';
        write_failed = true;
      }
    } else {
      std::cout << in.text;
    }
  }
  std::cout.flush();
  if (write_failed) return kUsageOrIo;
  return differs ? kInputErrors : kOk;
}

}  // namespace setplay::cli
