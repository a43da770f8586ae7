// What an interrupted run must undo: temporary files to remove and child
// processes to stop when SIGINT, SIGTERM or SIGHUP arrives. The handler only
// calls async-signal-safe functions (unlink, kill, sigaction, raise) on
// fixed-size tables, then lets the signal end the process as it would have.
// SIGKILL cannot be caught: what it leaves is listed in docs/hardening.md.
#pragma once

#include <string>

#include <sys/types.h>

namespace setplay::cli {

// Removes `path` on one of those signals while it is alive. Registration
// installs the handlers on first use (a signal the parent set to be ignored,
// as `nohup` does for SIGHUP, stays ignored). Paths longer than PATH_MAX or
// beyond the table's few slots are not registered (best effort).
class TempFileGuard {
 public:
  explicit TempFileGuard(const std::string& path);
  ~TempFileGuard();
  TempFileGuard(const TempFileGuard&) = delete;
  TempFileGuard& operator=(const TempFileGuard&) = delete;

 private:
  int slot_ = -1;
};

// Removes the directory tree `path` on one of those signals while it is
// alive, after the children are stopped: the handler forks `rm -rf` (fork,
// execv and waitpid are async-signal-safe; a recursive walk is not).
class TempTreeGuard {
 public:
  explicit TempTreeGuard(const std::string& path);
  ~TempTreeGuard();
  TempTreeGuard(const TempTreeGuard&) = delete;
  TempTreeGuard& operator=(const TempTreeGuard&) = delete;

 private:
  int slot_ = -1;
};

// Sends SIGTERM to `pid` (a negative pid: that process group) on one of those
// signals while it is alive.
class ChildGuard {
 public:
  explicit ChildGuard(pid_t pid);
  ~ChildGuard();
  ChildGuard(const ChildGuard&) = delete;
  ChildGuard& operator=(const ChildGuard&) = delete;

 private:
  int slot_ = -1;
};

}  // namespace setplay::cli
