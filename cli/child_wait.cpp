#include "child_wait.hpp"

#include <signal.h>
#include <sys/wait.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <thread>

namespace setplay::cli {

namespace {

bool reap(pid_t pid, int& status) {
  pid_t waited = 0;
  while ((waited = ::waitpid(pid, &status, 0)) < 0 && errno == EINTR) {
  }
  return waited == pid;
}

}  // namespace

ChildWait wait_for_child(pid_t pid, int& status, double seconds, pid_t kill_target) {
  if (!(seconds > 0)) return reap(pid, status) ? ChildWait::exited : ChildWait::lost;
  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
  // Short naps first, so that a quick child costs no waiting.
  auto nap = std::chrono::milliseconds(1);
  for (;;) {
    const pid_t waited = ::waitpid(pid, &status, WNOHANG);
    if (waited == pid) return ChildWait::exited;
    if (waited < 0 && errno != EINTR) return ChildWait::lost;
    const auto now = Clock::now();
    if (now >= deadline) break;
    std::this_thread::sleep_for(std::min<Clock::duration>(nap, deadline - now));
    nap = std::min(2 * nap, std::chrono::milliseconds(50));
  }
  ::kill(kill_target, SIGKILL);
  reap(pid, status);
  return ChildWait::timed_out;
}

}  // namespace setplay::cli
