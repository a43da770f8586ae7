#include "interrupt_cleanup.hpp"

#include <atomic>
#include <cerrno>
#include <climits>
#include <csignal>
#include <cstring>
#include <iterator>

#include <sys/wait.h>
#include <unistd.h>

namespace setplay::cli {

namespace {

constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP};

// A slot is free (0) or holds a path (1). The path is copied before the
// state is published, so the handler never reads a half-written one.
struct FileSlot {
  std::atomic<int> state{0};
  char path[PATH_MAX];
};
FileSlot g_files[8];
FileSlot g_trees[2];
const char* const kRemover = "/bin/rm";
std::atomic<pid_t> g_children[4];
std::atomic<bool> g_installed{false};

void on_signal(int sig) {
  for (FileSlot& s : g_files) {
    if (s.state.load(std::memory_order_acquire) == 1) ::unlink(s.path);
  }
  for (auto& child : g_children) {
    pid_t pid = child.load(std::memory_order_acquire);
    if (pid != 0) ::kill(pid, SIGTERM);
  }
  for (FileSlot& s : g_trees) {
    if (s.state.load(std::memory_order_acquire) != 1) continue;
    pid_t remover = ::fork();
    if (remover == 0) {
      char* const argv[] = {const_cast<char*>("rm"), const_cast<char*>("-rf"), const_cast<char*>("--"), s.path, nullptr};
      ::execv(kRemover, argv);
      ::_exit(127);
    }
    if (remover > 0) {
      int status = 0;
      while (::waitpid(remover, &status, 0) < 0 && errno == EINTR) {
      }
    }
  }
  // The default action, now: the signal is blocked while this handler runs,
  // so it is delivered (and ends the process) as the handler returns.
  struct sigaction dfl {};
  dfl.sa_handler = SIG_DFL;
  sigemptyset(&dfl.sa_mask);
  ::sigaction(sig, &dfl, nullptr);
  ::raise(sig);
}

void install() {
  if (g_installed.exchange(true)) return;
  for (int sig : kSignals) {
    struct sigaction old {};
    if (::sigaction(sig, nullptr, &old) != 0 || old.sa_handler == SIG_IGN) continue;
    struct sigaction action {};
    action.sa_handler = on_signal;
    sigemptyset(&action.sa_mask);
    for (int other : kSignals) sigaddset(&action.sa_mask, other);  // one cleanup at a time
    action.sa_flags = SA_RESTART;
    ::sigaction(sig, &action, nullptr);
  }
}

// Claims a free slot of `table` for `path` (installing the handlers first);
// -1 when the path is too long or every slot is taken (best effort).
template <std::size_t Size>
int claim(FileSlot (&table)[Size], const std::string& path) {
  install();
  if (path.size() >= PATH_MAX) return -1;
  for (int i = 0; i < static_cast<int>(Size); ++i) {
    int expected = 0;
    // 2 reserves the slot while the path is copied; the handler skips it.
    if (table[i].state.compare_exchange_strong(expected, 2)) {
      std::memcpy(table[i].path, path.c_str(), path.size() + 1);
      table[i].state.store(1, std::memory_order_release);
      return i;
    }
  }
  return -1;
}

template <std::size_t Size>
void release(FileSlot (&table)[Size], int slot) {
  if (slot >= 0) table[slot].state.store(0, std::memory_order_release);
}

}  // namespace

TempFileGuard::TempFileGuard(const std::string& path) : slot_(claim(g_files, path)) {}
TempFileGuard::~TempFileGuard() { release(g_files, slot_); }

TempTreeGuard::TempTreeGuard(const std::string& path) : slot_(claim(g_trees, path)) {}
TempTreeGuard::~TempTreeGuard() { release(g_trees, slot_); }

ChildGuard::ChildGuard(pid_t pid) {
  install();
  for (int i = 0; i < static_cast<int>(std::size(g_children)); ++i) {
    pid_t expected = 0;
    if (g_children[i].compare_exchange_strong(expected, pid)) {
      slot_ = i;
      return;
    }
  }
}

ChildGuard::~ChildGuard() {
  if (slot_ >= 0) g_children[slot_].store(0, std::memory_order_release);
}

}  // namespace setplay::cli
