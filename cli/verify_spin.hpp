// Running SPIN: `spin -a`, the C compiler on pan.c, pan for one property, and
// `spin -t` to replay a trail; each a child process with a time limit, its
// output captured. And what pan's report says.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace setplay::cli {

struct ProcessResult {
  bool started = false;
  bool timed_out = false;
  int exit_code = -1;  // -1: killed by a signal
  std::string output;  // stdout and stderr, interleaved
};

// Runs argv[0] (searched in PATH) in `directory`; kills it after `seconds`.
ProcessResult run_process(const std::vector<std::string>& argv, const std::string& directory, double seconds);

// Runs pan (`argv`) in `directory` after removing every trail file a pan run
// before it left there (model.pml.trail, model.pml1.trail, ...): verify runs
// pan once per property in one directory, and a trail left by one run (cut by
// the time limit, say) must never be read as the next one's.
ProcessResult run_pan(const std::vector<std::string>& argv, const std::string& directory, double seconds);

// The full path of `program` in PATH, if there is one.
std::optional<std::string> find_program(const std::string& program);

struct PanReport {
  bool finished = false;       // pan ran to its summary
  long errors = 0;
  bool depth_limited = false;  // "max search depth too small": the search was cut
  bool memory_limited = false;
  double states = 0;           // stored states
  double transitions = 0;
  double memory_mb = 0;
  double seconds = 0;
  long depth = 0;
};

PanReport parse_pan(const std::string& output);

class TempTreeGuard;

// A temporary directory removed (with everything in it) on destruction, and
// on SIGINT, SIGTERM or SIGHUP (interrupt_cleanup.hpp; SIGKILL cannot be caught).
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::string& path() const { return path_; }
  bool ok() const { return !path_.empty(); }

 private:
  std::string path_;
  std::unique_ptr<TempTreeGuard> guard_;
};

}  // namespace setplay::cli
