// What every verb shares: common options, input expansion, diagnostic output
// and exit codes.
#pragma once

#include <string>
#include <vector>

#include <boost/program_options.hpp>

#include "setplay/diagnostics/engine.hpp"
#include "setplay/diagnostics/render.hpp"
#include "setplay/diagnostics/source.hpp"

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
  std::vector<std::string> paths;
};

// Adds --color, --max-errors and the positional PATH... to `options`.
void add_common_options(po::options_description& options, po::positional_options_description& positional,
                        CommonOptions& common);

// Parses argv for a verb; prints help or a usage error. Returns an exit code to
// stop with, or -1 to go on.
int parse_verb_options(const std::string& verb, const std::string& synopsis, int argc, char** argv,
                       po::options_description& options, po::positional_options_description& positional);

// PATH... -> files: a directory stands for every `*.setplay` below it (sorted;
// symlinked directories are not followed, so loops cannot happen; a file reached
// twice through symlinks is listed once), `-` for stdin.
// Missing paths are reported (SP0901) and left out.
std::vector<std::string> expand_paths(const std::vector<std::string>& paths, DiagnosticEngine& diagnostics);

// Renders and prints (to stderr) the diagnostics collected so far.
class DiagnosticPrinter {
 public:
  explicit DiagnosticPrinter(const CommonOptions& options);
  void flush(DiagnosticEngine& diagnostics, const SourceManager& sources);
  // "2 errors and 1 warning generated" when anything was reported.
  void summary(const DiagnosticEngine& diagnostics) const;

 private:
  RenderOptions render_;
};

}  // namespace setplay::cli
