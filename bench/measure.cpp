// setplay-measure [--timeout SECONDS] [--stdout FILE] -- COMMAND [ARG...]
// Runs COMMAND once as a child process and prints, on its own stdout, one line
//   status=N wall_s=T maxrss_kib=K timed_out=0|1
// status: the child's exit status (128+signal when killed); wall_s: from just
// before the fork to the child's exit (CLOCK_MONOTONIC); maxrss_kib: the
// child's peak RSS from wait4. COMMAND's stdout goes to FILE (truncated) or is
// discarded; its stdin is /dev/null; its stderr is this program's.
//
// Why a launcher of its own: Linux carries the high-water RSS of the process
// that forks into the child across exec, so a child forked by a Python driver
// would report at least the driver's RSS. Forked from this small program, the
// floor is this program's few MiB instead (measured: run_bench.py's `/bin/true` row).
#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>

namespace {

volatile sig_atomic_t g_alarm = 0;

void on_alarm(int) { g_alarm = 1; }

double now() {
  timespec t{};
  clock_gettime(CLOCK_MONOTONIC, &t);
  return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) * 1e-9;
}

int usage() {
  std::fputs("usage: setplay-measure [--timeout SECONDS] [--stdout FILE] -- COMMAND [ARG...]\n", stderr);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  unsigned timeout = 0;
  const char* out_path = "/dev/null";
  int i = 1;
  for (; i < argc; ++i) {
    if (std::strcmp(argv[i], "--") == 0) {
      ++i;
      break;
    }
    if (std::strcmp(argv[i], "--timeout") == 0 && i + 1 < argc) {
      timeout = static_cast<unsigned>(std::strtoul(argv[++i], nullptr, 10));
    } else if (std::strcmp(argv[i], "--stdout") == 0 && i + 1 < argc) {
      out_path = argv[++i];
    } else {
      return usage();
    }
  }
  if (i >= argc) return usage();
  char** command = argv + i;

  // Opened before the clock starts: the child only inherits the descriptors.
  int out = open(out_path, O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  int in = open("/dev/null", O_RDONLY | O_CLOEXEC);
  if (out < 0 || in < 0) {
    std::perror(out < 0 ? out_path : "/dev/null");
    return 2;
  }
  struct sigaction action {};
  action.sa_handler = on_alarm;  // no SA_RESTART: wait4 returns EINTR on the alarm
  sigaction(SIGALRM, &action, nullptr);

  double start = now();
  pid_t child = fork();
  if (child < 0) {
    std::perror("fork");
    return 2;
  }
  if (child == 0) {
    if (dup2(in, STDIN_FILENO) < 0 || dup2(out, STDOUT_FILENO) < 0) _exit(126);
    execvp(command[0], command);
    std::fprintf(stderr, "setplay-measure: %s: %s\n", command[0], std::strerror(errno));
    _exit(127);
  }
  if (timeout > 0) alarm(timeout);
  int status = 0;
  rusage usage{};
  bool timed_out = false;
  while (wait4(child, &status, 0, &usage) < 0) {
    if (errno != EINTR) {
      std::perror("wait4");
      return 2;
    }
    if (g_alarm != 0 && !timed_out) {
      timed_out = true;
      kill(child, SIGKILL);
    }
  }
  double wall = now() - start;
  int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  std::printf("status=%d wall_s=%.6f maxrss_kib=%ld timed_out=%d\n", code, wall, usage.ru_maxrss, timed_out ? 1 : 0);
  return 0;
}
