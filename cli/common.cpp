#include "common.hpp"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <set>
#include <system_error>
#include <utility>

#include <fmt/format.h>
#include <unistd.h>

#include "setplay/diagnostics/suggest.hpp"
#include "setplay/driver/consumer.hpp"

namespace setplay::cli {

namespace fs = std::filesystem;

namespace {

// Refuses what std::from_chars does not read in full as an unsigned number:
// "-1" (which lexical_cast would wrap to 2^64 - 1), "+3", "1.5", "", "10x".
class CountValue : public po::typed_value<std::size_t> {
 public:
  explicit CountValue(std::size_t* target) : po::typed_value<std::size_t>(target) {}

  void xparse(boost::any& store, const std::vector<std::string>& tokens) const override {
    po::validators::check_first_occurrence(store);
    const std::string& text = po::validators::get_single_string(tokens);
    std::size_t n = 0;
    const char* end = text.data() + text.size();
    auto [stop, ec] = std::from_chars(text.data(), end, n);
    if (text.empty() || ec != std::errc() || stop != end) {
      po::error_with_option_name e(ec == std::errc::result_out_of_range
                                       ? "the argument ('%value%') for option '%canonical_option%' is too large"
                                       : "the argument ('%value%') for option '%canonical_option%' is invalid: "
                                         "expected a whole number, 0 or more");
      e.set_substitute("value", text);
      throw e;
    }
    store = n;
  }
};

// The long names a misspelt option may have meant (`--fromat` -> `--format`).
std::vector<std::string> long_names(const po::options_description& options,
                                    const po::positional_options_description& positional) {
  std::vector<std::string> hidden;
  for (unsigned i = 0; i < positional.max_total_count() && i < 1; ++i) hidden.push_back(positional.name_for_position(i));
  std::vector<std::string> names;
  for (const auto& o : options.options()) {
    if (std::find(hidden.begin(), hidden.end(), o->long_name()) == hidden.end()) names.push_back(o->long_name());
  }
  return names;
}

// `--col=always` -> `col`: the word to match against the option names.
std::string bare_option(std::string name) {
  name = name.substr(0, name.find('='));
  name.erase(0, name.find_first_not_of('-'));
  return name;
}

}  // namespace

po::typed_value<std::size_t>* count_value(std::size_t* target) {
  auto* value = new CountValue(target);
  value->value_name("N");
  return value;
}

std::optional<std::string> nearest_name(std::string_view word, const std::vector<std::string>& candidates) {
  std::vector<std::string_view> views(candidates.begin(), candidates.end());
  if (auto near = nearest(word, views)) return std::string(*near);
  // A prefix of exactly one name (`--col` for `--color`): guessing is off,
  // but saying what it would have guessed helps.
  std::optional<std::string> only;
  if (word.size() < 2) return only;
  for (std::string_view c : views) {
    if (c.substr(0, word.size()) != word) continue;
    if (only) return std::nullopt;
    only = std::string(c);
  }
  return only;
}

std::string did_you_mean(std::string_view word, const std::vector<std::string>& candidates, std::string_view prefix) {
  auto near = nearest_name(word, candidates);
  return near ? fmt::format("; did you mean `{}{}`?", prefix, *near) : std::string();
}

void add_common_options(po::options_description& options, po::positional_options_description& positional,
                        CommonOptions& common) {
  options.add_options()
      ("color", po::value(&common.color)->default_value("auto")->value_name("auto|always|never"),
       "colour diagnostics: auto colours when stderr is a terminal and NO_COLOR is unset")
      ("max-errors", count_value(&common.max_errors)->notifier([&common](std::size_t) { common.max_errors_given = true; }),
       "stop after N errors (default 20; 0: no limit)")
      ("quiet,q", po::bool_switch(&common.quiet), "print errors only (no warnings or notes)")
      ("path", po::value(&common.paths)->value_name("PATH"), "input file, directory or `-` for stdin");
  positional.add("path", -1);
}

int parse_verb_options(const std::string& verb, const std::string& synopsis, int argc, char** argv,
                       po::options_description& options, po::positional_options_description& positional,
                       std::string_view exit_codes) {
  bool help = false;
  options.add_options()("help,h", po::bool_switch(&help), "show this help");
  // No prefix guessing: `--col=always` and `--form json` are refused, so
  // that an option added later can never change what an old command means.
  const int style = po::command_line_style::default_style & ~po::command_line_style::allow_guessing;
  try {
    po::variables_map vm;
    po::store(po::command_line_parser(argc, argv).options(options).positional(positional).style(style).run(), vm);
    po::notify(vm);
  } catch (const po::unknown_option& e) {
    std::string name = e.get_option_name();
    std::string hint = name.starts_with("--") ? did_you_mean(bare_option(name), long_names(options, positional), "--")
                                              : std::string();
    std::cerr << fmt::format("setplaytool {}: error: {}{}\nTry `setplaytool {} --help`.\n", verb, e.what(), hint, verb);
    return kUsageOrIo;
  } catch (const po::error& e) {
    std::cerr << fmt::format("setplaytool {}: error: {}\nTry `setplaytool {} --help`.\n", verb, e.what(), verb);
    return kUsageOrIo;
  }
  if (!help) return -1;
  // The positional arguments are in the synopsis, not among the options.
  po::options_description visible(verb + " options");
  std::vector<std::string> shown = long_names(options, positional);
  for (const auto& o : options.options()) {
    if (std::find(shown.begin(), shown.end(), o->long_name()) != shown.end()) visible.add(o);
  }
  std::cout << fmt::format("usage: setplaytool {}\n\n", synopsis) << visible << '\n';
  if (synopsis.find("PATH") != std::string::npos) {
    std::cout << "PATH is a file, `-` for standard input, or a directory: every *.setplay and\n"
                 "*.spb file below it, and every *.xml file in the setplay namespace.\n\n";
  }
  std::cout << "exit codes:\n" << exit_codes;
  return kOk;
}

int output_is_input(std::string_view verb, const std::string& output, const std::string& input) {
  std::cerr << fmt::format("setplaytool {}: error: the output `{}` is also an input{}; write to another file\n", verb,
                           output, input == output ? "" : fmt::format(" (`{}`)", input));
  return kUsageOrIo;
}

int no_setplay_named(std::string_view verb, const std::string& name, const std::vector<std::string>& names) {
  std::cerr << "setplaytool " << verb << ": error: no setplay named `" << name << "`";
  if (!names.empty()) {
    std::cerr << "; there are:";
    for (const std::string& n : names) std::cerr << " `" << n << "`";
  }
  std::cerr << '\n';
  return kInputErrors;
}

int check_binary_stdout(std::string_view verb, const std::string& output) {
  if ((output.empty() || output == "-") && isatty(STDOUT_FILENO) != 0) {
    std::cerr << fmt::format("setplaytool {}: error: binary output is not written to a terminal: give -o FILE "
                             "or redirect standard output\n", verb);
    return kUsageOrIo;
  }
  return -1;
}

DiagnosticPrinter::DiagnosticPrinter(const CommonOptions& options) : quiet_(options.quiet) {
  if (options.color == "always") {
    render_.color = true;
  } else if (options.color == "never") {
    render_.color = false;
  } else {
    const char* term = std::getenv("TERM");
    render_.color = isatty(STDERR_FILENO) != 0 && std::getenv("NO_COLOR") == nullptr &&
                    !(term != nullptr && std::string_view(term) == "dumb");
  }
}

void DiagnosticPrinter::flush(DiagnosticEngine& diagnostics, const SourceManager& sources) {
  driver::TextConsumer text = consumer();
  driver::deliver(diagnostics, sources, text);
  std::cerr.flush();
}

driver::TextConsumer DiagnosticPrinter::consumer() const { return driver::TextConsumer(std::cerr, render_, quiet_); }

void DiagnosticPrinter::summary(const DiagnosticEngine& diagnostics) const {
  std::cerr << driver::summary_text({0, diagnostics.error_count(), diagnostics.warning_count()}, quiet_);
}

}  // namespace setplay::cli
