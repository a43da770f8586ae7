#include "graphviz.hpp"

#include <fcntl.h>
#include <pthread.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <vector>

#include <fmt/format.h>

#include "child_wait.hpp"
#include "interrupt_cleanup.hpp"
#include "setplay/ir/number_format.hpp"

extern char** environ;

namespace setplay::cli {

namespace {

// A temporary file that removes itself, also when SIGINT, SIGTERM or SIGHUP
// ends the tool.
class TempFile {
 public:
  TempFile() {
    std::error_code ec;
    auto dir = std::filesystem::temp_directory_path(ec);
    path_ = (ec ? std::filesystem::path("/tmp") : dir) / "setplaytool-XXXXXX";
    std::string buffer = path_.string();
    int fd = mkstemp(buffer.data());
    if (fd >= 0) {
      close(fd);
      path_ = buffer;
      guard_ = std::make_unique<TempFileGuard>(buffer);
      ok_ = true;
    }
  }
  ~TempFile() {
    if (ok_) std::filesystem::remove(path_);
  }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  bool ok() const { return ok_; }
  std::string path() const { return path_.string(); }

 private:
  std::filesystem::path path_;
  std::unique_ptr<TempFileGuard> guard_;
  bool ok_ = false;
};

std::optional<std::string> slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

std::optional<std::string> find_dot() {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return std::nullopt;
  std::string_view rest = path;
  while (true) {
    auto colon = rest.find(':');
    std::string dir(rest.substr(0, colon));
    if (dir.empty()) dir = ".";
    std::string candidate = dir + "/dot";
    struct stat st {};
    if (stat(candidate.c_str(), &st) == 0 && S_ISREG(st.st_mode) && access(candidate.c_str(), X_OK) == 0) return candidate;
    if (colon == std::string_view::npos) return std::nullopt;
    rest.remove_prefix(colon + 1);
  }
}

DotRun run_dot(const std::string& dot_path, std::string_view dot_text, std::string_view format,
               double timeout_seconds) {
  TempFile in, out, err;
  if (!in.ok() || !out.ok() || !err.ok()) return {std::nullopt, "cannot create a temporary file for `dot`"};
  {
    std::ofstream f(in.path(), std::ios::binary);
    f << dot_text;
    if (!f.flush()) return {std::nullopt, "cannot write a temporary file for `dot`"};
  }
  // Files rather than pipes: no deadlock however large the drawing.
  std::string type = "-T" + std::string(format);
  std::string out_path = out.path();
  std::string in_path = in.path();
  std::string program = dot_path, dash_o = "-o";
  std::vector<char*> argv = {program.data(), type.data(), in_path.data(), dash_o.data(), out_path.data(), nullptr};
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 2, err.path().c_str(), O_WRONLY | O_TRUNC, 0);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  // `dot` shares the tool's process group (a terminal's Ctrl-C reaches
  // both); a signal sent to the tool alone is passed on to it. The signals
  // wait while `dot` starts and is registered (it gets an empty mask), so
  // that none falls between the two.
  sigset_t stop, before;
  sigemptyset(&stop);
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&stop, sig);
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  sigset_t none;
  sigemptyset(&none);
  posix_spawnattr_setsigmask(&attributes, &none);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGMASK);
  pthread_sigmask(SIG_BLOCK, &stop, &before);
  pid_t pid = 0;
  int rc = posix_spawn(&pid, dot_path.c_str(), &actions, &attributes, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attributes);
  std::optional<ChildGuard> child;
  if (rc == 0) child.emplace(pid);
  pthread_sigmask(SIG_SETMASK, &before, nullptr);
  if (rc != 0) return {std::nullopt, "cannot run `" + dot_path + "`"};
  int status = 0;
  switch (wait_for_child(pid, status, timeout_seconds, pid)) {
    case ChildWait::exited: break;
    case ChildWait::lost: return {std::nullopt, "lost track of `dot`"};
    case ChildWait::timed_out:
      return {std::nullopt, fmt::format("`dot` did not finish within {} s (--dot-timeout) and was stopped, so "
                                        "nothing was written; give a longer limit (0: none), or draw fewer setplays "
                                        "(--setplay NAME)",
                                        ir::format_number(timeout_seconds))};
  }
  child.reset();
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::string message = slurp(err.path()).value_or("");
    while (!message.empty() && (message.back() == '\n' || message.back() == '\r')) message.pop_back();
    return {std::nullopt, "`dot` failed" + (message.empty() ? std::string() : ": " + message)};
  }
  auto bytes = slurp(out_path);
  if (!bytes) return {std::nullopt, "cannot read what `dot` wrote"};
  return {std::move(bytes), ""};
}

}  // namespace setplay::cli
