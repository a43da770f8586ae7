// What every verb shares: common options, input expansion, diagnostic output
// and exit codes.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <boost/program_options.hpp>

#include "setplay/diagnostics/engine.hpp"
#include "setplay/diagnostics/render.hpp"
#include "setplay/diagnostics/source.hpp"
#include "setplay/driver/consumer.hpp"
#include "setplay/driver/paths.hpp"

namespace setplay::cli {

namespace po = boost::program_options;

enum ExitCode : int {
  kOk = 0,
  kInputErrors = 1,
  kUsageOrIo = 2,
  kInternal = 3,
};

struct CommonOptions {
  std::string color = "auto";
  std::size_t max_errors = 20;
  bool max_errors_given = false;  // --max-errors was on the command line
  bool quiet = false;             // print errors only
  std::vector<std::string> paths;
};

// Adds --color, --max-errors, --quiet and the positional PATH... to `options`.
// PATH is positional only: --help does not list it.
void add_common_options(po::options_description& options, po::positional_options_description& positional,
                        CommonOptions& common);

// A count option (-j, --max-errors): a whole number, 0 or more. `-1`, `1.5`
// or `10x` are usage errors (exit 2), never a wrap to a huge size_t.
po::typed_value<std::size_t>* count_value(std::size_t* target);

// The exit-code table of a verb's --help; most verbs share the default.
inline constexpr std::string_view kDefaultExitCodes =
    "  0  success\n"
    "  1  errors in the input\n"
    "  2  usage error, or a file that cannot be read or written\n"
    "  3  internal error\n";

// Parses argv for a verb; prints help or a usage error. Returns an exit code to
// stop with, or -1 to go on. Options must be spelt in full (no prefix
// guessing); an unknown one gets a "did you mean".
int parse_verb_options(const std::string& verb, const std::string& synopsis, int argc, char** argv,
                       po::options_description& options, po::positional_options_description& positional,
                       std::string_view exit_codes = kDefaultExitCodes);

// The candidate a misspelt `word` most likely means (diagnostics' nearest(),
// or else the one candidate `word` is a prefix of).
std::optional<std::string> nearest_name(std::string_view word, const std::vector<std::string>& candidates);
// "; did you mean `X`?" for a word near one of `candidates`, else "".
std::string did_you_mean(std::string_view word, const std::vector<std::string>& candidates,
                         std::string_view prefix = "");

// PATH... -> files (driver/paths.hpp).
using driver::expand_paths;

// `-o FILE` must not be one of the inputs (`encode -o in.setplay in.setplay`
// would replace the source). The reading finds it, where PATH... is expanded
// (driver::Inputs::output_is_input, Outcome::output_is_input); this prints
// the usage error for `input` and returns 2.
int output_is_input(std::string_view verb, const std::string& output, const std::string& input);

// `--setplay NAME` matched none of the setplays read (`names`): prints the
// error with the names there are and returns 1.
int no_setplay_named(std::string_view verb, const std::string& name, const std::vector<std::string>& names);

// Binary output (encode, convert --to binary, graph --render png) goes to
// standard output only when that is not a terminal. Prints the usage error
// and returns 2, or -1.
int check_binary_stdout(std::string_view verb, const std::string& output);

// Renders and prints (to stderr) the diagnostics collected so far.
class DiagnosticPrinter {
 public:
  explicit DiagnosticPrinter(const CommonOptions& options);
  // With --quiet only errors are printed (with their notes).
  void flush(DiagnosticEngine& diagnostics, const SourceManager& sources);
  // "2 errors and 1 warning generated" when anything was reported (with
  // --quiet, only errors are counted).
  void summary(const DiagnosticEngine& diagnostics) const;
  // The same output through the driver's consumer interface.
  driver::TextConsumer consumer() const;

 private:
  RenderOptions render_;
  bool quiet_ = false;
};

}  // namespace setplay::cli
