#include "verify_spin.hpp"

#include "child_wait.hpp"
#include "interrupt_cleanup.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

extern char** environ;

namespace setplay::cli {

namespace fs = std::filesystem;

std::optional<std::string> find_program(const std::string& program) {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return std::nullopt;
  std::stringstream dirs(path);
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    if (dir.empty()) continue;
    fs::path candidate = fs::path(dir) / program;
    if (::access(candidate.c_str(), X_OK) == 0 && fs::is_regular_file(candidate)) return candidate.string();
  }
  return std::nullopt;
}

ProcessResult run_process(const std::vector<std::string>& argv, const std::string& directory, double seconds) {
  ProcessResult result;
  auto program = find_program(argv.at(0));
  if (!program) return result;
  const std::string log = directory + "/.output";
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  // The child changes directory and redirects output; posix_spawn cannot chdir
  // portably, so a plain fork/exec.
  pid_t pid = ::fork();
  if (pid < 0) return result;
  if (pid == 0) {
    ::setpgid(0, 0);
    int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    if (fd < 0 || ::chdir(directory.c_str()) != 0) ::_exit(127);
    ::dup2(fd, 1);
    ::dup2(fd, 2);
    ::close(fd);
    int null = ::open("/dev/null", O_RDONLY);
    if (null >= 0) ::dup2(null, 0);
    ::execv(program->c_str(), args.data());
    ::_exit(127);
  }
  ::setpgid(pid, pid);  // also here: the child may not have run yet
  ChildGuard stop(-pid);  // a signal to verify stops the child's whole group (cc's cc1, as)
  result.started = true;
  int status = 0;
  switch (wait_for_child(pid, status, seconds, -pid)) {
    case ChildWait::exited: break;
    case ChildWait::lost: return result;
    case ChildWait::timed_out: result.timed_out = true; break;
  }
  if (!result.timed_out) result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(log, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  result.output = text.str();
  std::error_code ignored;
  fs::remove(log, ignored);
  return result;
}

PanReport parse_pan(const std::string& output) {
  PanReport r;
  std::smatch m;
  static const std::regex errors(R"(errors: (\d+))");
  static const std::regex depth(R"(depth reached (\d+))");
  static const std::regex states(R"(([0-9.e+]+) states, stored)");
  static const std::regex transitions(R"(([0-9.e+]+) transitions \(= stored\+matched\))");
  static const std::regex memory(R"(([0-9.]+)\s+total actual memory usage)");
  static const std::regex elapsed(R"(pan: elapsed time ([0-9.e+]+) seconds)");
  if (std::regex_search(output, m, errors)) {
    r.finished = true;
    r.errors = std::stol(m[1]);
  }
  if (std::regex_search(output, m, depth)) r.depth = std::stol(m[1]);
  if (std::regex_search(output, m, states)) r.states = std::stod(m[1]);
  if (std::regex_search(output, m, transitions)) r.transitions = std::stod(m[1]);
  if (std::regex_search(output, m, memory)) r.memory_mb = std::stod(m[1]);
  if (std::regex_search(output, m, elapsed)) r.seconds = std::stod(m[1]);
  r.depth_limited = output.find("max search depth too small") != std::string::npos;
  r.memory_limited = output.find("out of memory") != std::string::npos ||
                     output.find("-DMEMLIM bound") != std::string::npos;
  return r;
}

ProcessResult run_pan(const std::vector<std::string>& argv, const std::string& directory, double seconds) {
  std::error_code error;
  static const std::regex trail(R"(model\.pml[0-9]*\.trail)");
  std::vector<fs::path> stale;
  for (const fs::directory_entry& e : fs::directory_iterator(directory, error)) {
    if (std::regex_match(e.path().filename().string(), trail)) stale.push_back(e.path());
  }
  for (const fs::path& p : stale) fs::remove(p, error);
  return run_process(argv, directory, seconds);
}

TempDir::TempDir() {
  std::string pattern = (fs::temp_directory_path() / "setplaytool-verify-XXXXXX").string();
  if (::mkdtemp(pattern.data()) != nullptr) path_ = pattern;
  if (!path_.empty()) guard_ = std::make_unique<TempTreeGuard>(path_);
}

TempDir::~TempDir() {
  guard_.reset();
  if (path_.empty()) return;
  std::error_code ignored;
  fs::remove_all(path_, ignored);
}

}  // namespace setplay::cli
