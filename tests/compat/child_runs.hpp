// Inputs run in child processes, a batch per child: the original library
// leaks what it parses and may crash, and a crash must cost one input, not
// the run. A child reports through a pipe, one line per finding, so what a
// crashed child found is kept; the parent goes on after the input it died on.
#pragma once

#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <iostream>
#include <streambuf>
#include <string>

namespace setplay::compat {

// What a child is at, in memory shared with the parent: the input, and the
// stage of its check (which side of the comparison), so that a crash names both.
struct ChildState {
  std::uint64_t current = 0;
  std::uint32_t stage = 0;
};

// Where a child's findings go: one line each, written at once.
class Reporter {
 public:
  Reporter(int fd, ChildState* state) : fd_(fd), state_(state) {}
  void line(const std::string& text) const {
    std::string l = text + '\n';
    if (write(fd_, l.data(), l.size()) < 0) _exit(5);
  }
  void stage(std::uint32_t s) const { state_->stage = s; }

 private:
  int fd_;
  ChildState* state_;
};

// The library reports every parse failure on std::cerr: a million lines,
// each an unbuffered write. A child drops them without a system call.
class NullBuffer : public std::streambuf {
 protected:
  int overflow(int c) override { return c == traits_type::eof() ? 0 : c; }
  std::streamsize xsputn(const char*, std::streamsize n) override { return n; }
};

// How a child died at an input: its exit status, the stage it was at, and
// whether it dies on that input alone (in a fresh child) or only after
// other inputs in the same process (the library's undefined behaviour left
// the heap broken; the fresh child then checked the input to the end).
struct Crash {
  std::uint64_t input;
  int status;
  std::uint32_t stage;
  bool alone;
};

namespace detail {

// Runs [begin, end) in one child; returns its wait status.
template <typename Each, typename OnLine>
int run_child(std::uint64_t begin, std::uint64_t end, ChildState* state, Each& each, OnLine& on_line) {
  state->current = begin;
  state->stage = 0;
  int fds[2];
  if (pipe(fds) != 0) return -1;
  std::cout.flush();
  pid_t child = fork();
  if (child < 0) return -1;
  if (child == 0) {
    close(fds[0]);
    static NullBuffer null;
    std::cerr.rdbuf(&null);
    Reporter reporter(fds[1], state);
    for (std::uint64_t i = begin; i < end; ++i) {
      state->current = i;
      state->stage = 0;
      each(i, reporter);
    }
    _exit(0);
  }
  close(fds[1]);
  std::string pending;
  char buf[4096];
  for (ssize_t n; (n = read(fds[0], buf, sizeof buf)) > 0;) {
    pending.append(buf, static_cast<std::size_t>(n));
    for (std::size_t nl; (nl = pending.find('\n')) != std::string::npos; pending.erase(0, nl + 1)) {
      on_line(pending.substr(0, nl));
    }
  }
  close(fds[0]);
  int status = 0;
  waitpid(child, &status, 0);
  return status;
}

}  // namespace detail

// each(i, reporter) for i in [0, count), `batch` inputs a child; on_line(text)
// for each line the children report, in order; on_crash(Crash) for an input
// a child died on, which returns true to have that input run alone once more
// (the caller has learnt what to do without the side that crashed), false to
// go on after it. Returns false when the children cannot be started.
template <typename Each, typename OnLine, typename OnCrash>
bool run_in_children(std::uint64_t count, std::uint64_t batch, Each each, OnLine on_line, OnCrash on_crash) {
  auto* state = static_cast<ChildState*>(
      mmap(nullptr, sizeof(ChildState), PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0));
  if (state == MAP_FAILED) return false;
  auto ok = [](int status) { return WIFEXITED(status) && WEXITSTATUS(status) == 0; };
  std::uint64_t next = 0;
  while (next < count) {
    const int status = detail::run_child(next, std::min(count, next + batch), state, each, on_line);
    if (status == -1) return false;
    if (ok(status)) {
      next = std::min(count, next + batch);
      continue;
    }
    Crash crash{state->current, status, state->stage, true};
    if (crash.input != next) {  // other inputs ran before it: try it alone
      const int again = detail::run_child(crash.input, crash.input + 1, state, each, on_line);
      if (again == -1) return false;
      if (ok(again)) {
        crash.alone = false;
      } else {
        crash.status = again;
        crash.stage = state->stage;
      }
    }
    // A crash that was not alone has had its verdict from the fresh child.
    for (int retries = 0; on_crash(crash) && crash.alone && retries < 4; ++retries) {
      const int again = detail::run_child(crash.input, crash.input + 1, state, each, on_line);
      if (again == -1) return false;
      if (ok(again)) break;
      crash = Crash{crash.input, again, state->stage, true};
    }
    next = crash.input + 1;
  }
  munmap(state, sizeof(ChildState));
  return true;
}

}  // namespace setplay::compat
