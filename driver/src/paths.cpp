#include "setplay/driver/paths.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <string_view>
#include <system_error>
#include <utility>

#include <fmt/format.h>
#include <sys/stat.h>

#include "setplay/backends/xml_writer.hpp"

namespace setplay::driver {

namespace fs = std::filesystem;

namespace {

// An XML file belongs to a directory's inputs when its root element is in the
// setplay namespace; other XML (build files, editor settings) is left alone.
// Only the prolog and the root's start tag are read, at most 16 KiB.
bool is_setplay_xml(const fs::path& path) {
  char buffer[16 << 10];
  std::ifstream in(path, std::ios::binary);
  in.read(buffer, sizeof buffer);
  std::string_view text(buffer, static_cast<std::size_t>(in.gcount()));
  if (text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);
  for (;;) {
    auto lt = text.find('<');
    if (lt == std::string_view::npos) return false;
    text.remove_prefix(lt);
    std::string_view close = text.starts_with("<!--") ? "-->" : text.starts_with("<?") || text.starts_with("<!") ? ">" : "";
    if (close.empty()) break;
    auto end = text.find(close);
    if (end == std::string_view::npos) return false;
    text.remove_prefix(end + close.size());
  }
  auto end = text.find('>');
  return end != std::string_view::npos && text.substr(0, end).find(kXmlWriterNamespace) != std::string_view::npos;
}

bool is_setplay_file(const fs::path& path) {
  const fs::path extension = path.extension();
  return extension == ".setplay" || extension == ".spb" || (extension == ".xml" && is_setplay_xml(path));
}

}  // namespace

std::vector<std::string> expand_paths(const std::vector<std::string>& paths, DiagnosticEngine& diagnostics) {
  std::vector<std::string> files;
  // Every file by identity, so that one reached twice (given twice, given and
  // found in a directory, or through a symlink) is read once: otherwise its
  // setplays are reported as duplicates of themselves (SP1011, SP1012). The
  // value: the name it was listed as, and by which argument.
  std::map<std::pair<dev_t, ino_t>, std::pair<std::string, std::size_t>> seen;
  for (std::size_t arg = 0; arg < paths.size(); ++arg) {
    const std::string& path = paths[arg];
    std::size_t repeated = 0;  // files an earlier argument listed already
    std::string first_repeat;
    auto add = [&](std::string file) {
      struct stat info {};
      if (::stat(file.c_str(), &info) == 0) {
        auto [it, fresh] = seen.emplace(std::pair(info.st_dev, info.st_ino), std::pair(file, arg));
        if (!fresh) {
          // A symlink to a file of the same directory walk is silent.
          if (it->second.second != arg && repeated++ == 0) first_repeat = it->second.first;
          return;
        }
      }
      files.push_back(std::move(file));
    };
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
    const bool directory = fs::is_directory(status);
    if (!directory) {
      add(path);
    } else {
      std::vector<std::string> found;
      fs::recursive_directory_iterator it(path, fs::directory_options::skip_permission_denied, ec), end;
      for (; !ec && it != end; it.increment(ec)) {
        std::error_code file_ec;
        if (it->is_regular_file(file_ec) && is_setplay_file(it->path())) found.push_back(it->path().string());
      }
      if (ec) diagnostics.report(diag::cannot_read(Location{}, path, ec.message()));
      if (found.empty() && !ec) diagnostics.report(diag::no_input_in_directory(Location{}, path));
      std::sort(found.begin(), found.end());
      for (std::string& file : found) add(std::move(file));
    }
    if (repeated == 0) continue;
    std::string what = directory ? fmt::format("`{}` holds {} file{} given before", path, repeated, repeated == 1 ? "" : "s")
                       : first_repeat == path ? fmt::format("`{}` is given twice", path)
                                              : fmt::format("`{}` is the same file as `{}`", path, first_repeat);
    diagnostics.report(diag::duplicate_input(Location{}, what));
  }
  return files;
}

std::optional<std::string> input_that_is(const std::string& output, const std::vector<std::string>& files) {
  struct stat out {};
  if (output.empty() || output == "-" || ::stat(output.c_str(), &out) != 0) return std::nullopt;
  for (const std::string& file : files) {
    struct stat in {};
    if (file != "-" && ::stat(file.c_str(), &in) == 0 && in.st_dev == out.st_dev && in.st_ino == out.st_ino) return file;
  }
  return std::nullopt;
}

}  // namespace setplay::driver
