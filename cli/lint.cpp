// setplaytool lint PATH...: the options and the configuration, then one
// driver::lint (setplay/driver/lint.hpp: files read and checked in parallel,
// reported in input order) and the report in the format asked for.
#include <algorithm>
#include <fstream>
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "common.hpp"
#include "config.hpp"
#include "fix.hpp"
#include "setplay/driver/lint.hpp"
#include "setplay/frontend/read.hpp"
#include "setplay/geometry/league.hpp"
#include "setplay/semantic/check.hpp"
#include "verbs.hpp"

namespace setplay::cli {

namespace {

struct LintOptions {
  std::string format = "text";
  std::size_t jobs = 0;
  std::string league;
  std::vector<std::string> region_files;
  std::vector<std::string> regions;
  std::string compat;
  std::vector<std::string> disable;
  std::vector<std::string> enable;
  bool werror = false;
  bool fix = false;
  bool diff = false;
};

// One region name per line; `;` or `#` start a comment. Loaded as playbooks
// are (load_file: the size limit, special files, SP0901/SP0903).
bool read_region_file(const std::string& path, std::vector<std::string>& names, SourceManager& sources,
                      DiagnosticEngine& diagnostics) {
  auto file = load_file(path, sources, diagnostics);
  if (!file) return false;
  std::string_view text = sources.file(*file).text();
  for (std::size_t begin = 0; begin < text.size();) {
    std::size_t nl = std::min(text.find('\n', begin), text.size());
    std::string_view line = text.substr(begin, nl - begin);
    begin = nl + 1;
    line = line.substr(0, line.find_first_of(";#"));
    auto b = line.find_first_not_of(" \t\r");
    if (b == std::string_view::npos) continue;
    auto e = line.find_last_not_of(" \t\r");
    names.emplace_back(line.substr(b, e - b + 1));
  }
  return true;
}

constexpr std::string_view kLintExitCodes =
    "  0  no errors (warnings do not count, unless --werror)\n"
    "  1  errors in the input (with --werror, warnings too)\n"
    "  2  usage error, a bad setplaytool.toml, or a file that cannot be read\n"
    "  3  internal error\n";

int usage_error(const std::string& message) {
  std::cerr << "setplaytool lint: error: " << message << '\n';
  return kUsageOrIo;
}

}  // namespace

int run_lint(int argc, char** argv) {
  CommonOptions common;
  LintOptions lint;
  ConfigChoice config_choice;
  LintConfig config;
  po::options_description options("lint options");
  po::positional_options_description positional;
  add_common_options(options, positional, common);
  options.add_options()
      ("format", po::value(&lint.format)->default_value("text")->value_name("text|json|sarif|github"),
       "diagnostics as text (stderr), or as JSON, SARIF 2.1.0 or GitHub Actions annotations (stdout); "
       "the last three carry every finding unless --max-errors is given")
      ("jobs,j", count_value(&lint.jobs)->default_value(0), "check N files at a time (0: one per core)")
      ("league", po::value(&lint.league)->value_name("2d|3d|msl|ssl|spl"),
       "check against a league's field and message budget (docs/leagues.md)")
      ("regions", po::value(&lint.region_files)->value_name("FILE"),
       "named regions the team defines, one per line (repeatable)")
      ("region", po::value(&lint.regions)->value_name("NAME"), "one more named region (repeatable)")
      ("compat", po::value(&lint.compat)->value_name("libsetplay"),
       "also flag what the original FC Portugal library cannot load")
      ("disable", po::value(&lint.disable)->value_name("CODE"), "do not report warning CODE (repeatable)")
      ("enable", po::value(&lint.enable)->value_name("CODE"), "report warning CODE even if disabled (repeatable)")
      ("werror", po::bool_switch(&lint.werror), "treat warnings as errors")
      ("fix", po::bool_switch(&lint.fix), "apply the safe fix-its (atomically, as `fmt -i`), say what changed, lint again")
      ("diff", po::bool_switch(&lint.diff), "with --fix: print the fixes as a diff (stdout) instead of writing them")
      ("config", po::value(&config_choice.file)->value_name("FILE"),
       "read this configuration instead of the setplaytool.toml found above the current directory")
      ("no-config", po::bool_switch(&config_choice.none), "read no configuration file");
  if (int code = parse_verb_options("lint", "lint [options] [PATH...]", argc, argv, options, positional, kLintExitCodes);
      code >= 0) {
    return code;
  }
  if (!config_choice.file.empty() && config_choice.none) return usage_error("--config and --no-config exclude each other");
  // The command line overrides the configuration: its PATHs replace the
  // file's, its values stand instead, and its lists add to the file's.
  if (int code = read_lint_config(config_choice, common, config); code >= 0) return code;
  if (common.paths.empty()) common.paths = config.paths;
  if (lint.league.empty()) lint.league = config.league.value_or("");
  if (lint.compat.empty()) lint.compat = config.compat.value_or("");
  lint.werror = lint.werror || config.werror.value_or(false);
  lint.region_files.insert(lint.region_files.begin(), config.regions.begin(), config.regions.end());
  lint.regions.insert(lint.regions.begin(), config.region.begin(), config.region.end());
  lint.disable.insert(lint.disable.begin(), config.disable.begin(), config.disable.end());
  // `enable` wins over `disable` in a policy, so a code the command line
  // disables leaves the file's `enable` list first.
  std::erase_if(config.enable, [&](const std::string& code) {
    return std::any_of(lint.disable.begin(), lint.disable.end(),
                       [&](const std::string& off) { return find_diagnostic(off) == find_diagnostic(code); });
  });
  lint.enable.insert(lint.enable.begin(), config.enable.begin(), config.enable.end());
  if (common.color != "auto" && common.color != "always" && common.color != "never") {
    return usage_error("--color must be auto, always or never");
  }
  if (lint.format != "text" && lint.format != "json" && lint.format != "sarif" && lint.format != "github") {
    return usage_error("--format must be text, json, sarif or github");
  }
  if (lint.diff && !lint.fix) return usage_error("--diff shows what --fix would change: give both");
  if (lint.diff && lint.format != "text") return usage_error("--fix --diff prints a diff on stdout: use --format text");
  if (lint.fix && !lint.diff && std::find(common.paths.begin(), common.paths.end(), "-") != common.paths.end()) {
    return usage_error("standard input cannot be fixed in place: use --fix --diff");
  }
  // A machine reads every finding; the cap is for people reading a terminal.
  if (lint.format != "text" && !common.max_errors_given) common.max_errors = 0;
  if (common.paths.empty()) {
    return usage_error(fmt::format("no input: give a file, a directory or `-`, or `paths` in {}", kConfigName));
  }

  CheckOptions check_options;
  if (!lint.league.empty()) {
    check_options.league = geometry::parse_league(lint.league);
    if (!check_options.league) return usage_error(fmt::format("unknown league `{}`: expected 2d, 3d, msl, ssl or spl", lint.league));
  }
  if (!lint.compat.empty() && lint.compat != "libsetplay") {
    return usage_error(fmt::format("unknown --compat target `{}`: expected libsetplay", lint.compat));
  }
  check_options.compat_libsetplay = !lint.compat.empty();
  for (const auto& code : lint.disable) {
    auto kind = find_diagnostic(code);
    if (!kind) return usage_error(fmt::format("--disable: `{}` is not a diagnostic code", code));
    if (info(*kind).default_severity == Severity::error) {
      return usage_error(fmt::format("--disable: `{}` is an error of the input and cannot be disabled", code));
    }
  }
  for (const auto& code : lint.enable) {
    auto kind = find_diagnostic(code);
    if (!kind) return usage_error(fmt::format("--enable: `{}` is not a diagnostic code", code));
    // Enabling one compatibility check runs that pass, with only the enabled ones shown.
    if (info(*kind).group == DiagnosticGroup::compat && !check_options.compat_libsetplay) {
      check_options.compat_libsetplay = true;
      for (DiagnosticKind k : all_diagnostic_kinds()) {
        if (info(k).group == DiagnosticGroup::compat) lint.disable.emplace_back(info(k).code);
      }
    }
  }
  check_options.extra_regions = lint.regions;
  {
    SourceManager region_sources;
    DiagnosticEngine region_diagnostics(common.max_errors);
    for (const auto& file : lint.region_files) {
      if (!read_region_file(file, check_options.extra_regions, region_sources, region_diagnostics)) {
        DiagnosticPrinter printer(common);
        printer.flush(region_diagnostics, region_sources);
        printer.summary(region_diagnostics);
        return kUsageOrIo;
      }
    }
  }
  driver::LintOptions lint_options{check_options, DiagnosticPolicy{lint.disable, lint.enable, lint.werror},
                                   common.max_errors, lint.jobs};
  SourceManager sources;
  driver::LintResult result = driver::lint(common.paths, lint_options, sources);
  bool write_failed = false;
  auto relint = [&](const std::string& path, std::string_view text) {
    return driver::lint_text(path, text, check_options);
  };
  if (lint.fix && apply_fixes(result.diagnostics, sources, relint, lint.diff, write_failed) > 0 && !lint.diff) {
    sources = SourceManager();
    result = driver::lint(common.paths, lint_options, sources);  // what is left
  }

  std::unique_ptr<driver::DiagnosticConsumer> consumer;
  if (lint.format == "text") {
    consumer = std::make_unique<driver::TextConsumer>(DiagnosticPrinter(common).consumer());
  } else if (lint.format == "json") {
    consumer = std::make_unique<driver::JsonConsumer>(std::cout);
  } else if (lint.format == "sarif") {
    consumer = std::make_unique<driver::SarifConsumer>(std::cout, driver::SarifOptions{SETPLAY_VERSION, SETPLAY_DOCS_URL, {}});
  } else {
    consumer = std::make_unique<driver::GithubConsumer>(std::cout);
  }
  driver::report(result, sources, *consumer);
  if (result.io_failed || write_failed) return kUsageOrIo;
  return result.has_errors() ? kInputErrors : kOk;
}

}  // namespace setplay::cli
