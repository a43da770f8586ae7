#include "common.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <set>
#include <system_error>
#include <utility>

#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

namespace setplay::cli {

namespace fs = std::filesystem;

void add_common_options(po::options_description& options, po::positional_options_description& positional,
                        CommonOptions& common) {
  options.add_options()
      ("color", po::value(&common.color)->default_value("auto")->value_name("auto|always|never"),
       "colour diagnostics: auto colours when stderr is a terminal and NO_COLOR is unset")
      ("max-errors", po::value(&common.max_errors)->default_value(20)->value_name("N"),
       "stop after N errors (0: no limit)")
      ("path", po::value(&common.paths)->value_name("PATH"), "input file, directory or `-` for stdin");
  positional.add("path", -1);
}

int parse_verb_options(const std::string& verb, const std::string& synopsis, int argc, char** argv,
                       po::options_description& options, po::positional_options_description& positional) {
  bool help = false;
  options.add_options()("help,h", po::bool_switch(&help), "show this help");
  try {
    po::variables_map vm;
    po::store(po::command_line_parser(argc, argv).options(options).positional(positional).run(), vm);
    po::notify(vm);
  } catch (const po::error& e) {
    std::cerr << fmt::format("setplaytool {}: error: {}\nTry `setplaytool {} --help`.\n", verb, e.what(), verb);
    return kUsageOrIo;
  }
  if (help) {
    std::cout << fmt::format("usage: setplaytool {}\n\n", synopsis) << options << '\n';
    return kOk;
  }
  return -1;
}

std::vector<std::string> expand_paths(const std::vector<std::string>& paths, DiagnosticEngine& diagnostics) {
  std::vector<std::string> files;
  // Files found in directories, by identity: a symlink to a file that is also
  // found directly (`alias.setplay -> a.setplay`) would be read twice, and its
  // setplays reported as duplicates of themselves.
  std::set<std::pair<dev_t, ino_t>> seen;
  for (const std::string& path : paths) {
    if (path == "-") {
      files.push_back(path);
      continue;
    }
    std::error_code ec;
    auto status = fs::status(path, ec);
    if (ec || !fs::exists(status)) {
      diagnostics.report(diag::cannot_read(Location{}, path, ec ? ec.message() : "No such file or directory"));
      continue;
    }
    if (!fs::is_directory(status)) {
      files.push_back(path);
      continue;
    }
    std::vector<std::string> found;
    fs::recursive_directory_iterator it(path, fs::directory_options::skip_permission_denied, ec), end;
    for (; !ec && it != end; it.increment(ec)) {
      std::error_code file_ec;
      if (it->path().extension() == ".setplay" && it->is_regular_file(file_ec)) found.push_back(it->path().string());
    }
    if (ec) diagnostics.report(diag::cannot_read(Location{}, path, ec.message()));
    std::sort(found.begin(), found.end());
    for (std::string& file : found) {
      struct stat info {};
      if (::stat(file.c_str(), &info) == 0 && !seen.emplace(info.st_dev, info.st_ino).second) continue;
      files.push_back(std::move(file));
    }
  }
  return files;
}

DiagnosticPrinter::DiagnosticPrinter(const CommonOptions& options) {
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
  for (const Diagnostic& d : diagnostics.take()) std::cerr << render(d, sources, render_);
  std::cerr.flush();
}

void DiagnosticPrinter::summary(const DiagnosticEngine& diagnostics) const {
  std::size_t errors = diagnostics.error_count();
  std::size_t warnings = diagnostics.warning_count();
  if (errors == 0 && warnings == 0) return;
  std::string text;
  if (errors > 0) text = fmt::format("{} error{}", errors, errors == 1 ? "" : "s");
  if (warnings > 0) {
    text += fmt::format("{}{} warning{}", text.empty() ? "" : " and ", warnings, warnings == 1 ? "" : "s");
  }
  std::cerr << text << " generated\n";
}

}  // namespace setplay::cli
