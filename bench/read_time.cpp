// setplay-read-time FILE [RUNS]: setplay::read_buffer of FILE in memory, RUNS
// times (default 5); prints the best and the median CPU time and MiB/s. The
// reader alone, without start-up, file I/O or semantic checks, and small
// enough to build against an older tree's libraries for a before/after
// comparison in one run (docs/performance.md, "The s-expression reader's speed").
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "setplay/diagnostics/engine.hpp"
#include "setplay/frontend/read.hpp"

namespace {
double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) * 1e-9;
}
}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: setplay-read-time FILE [RUNS]\n");
    return 2;
  }
  std::ifstream in(argv[1], std::ios::binary);
  if (!in) {
    std::fprintf(stderr, "setplay-read-time: cannot read %s\n", argv[1]);
    return 2;
  }
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  const int runs = argc > 2 ? std::max(1, std::atoi(argv[2])) : 5;
  std::vector<double> times;
  std::size_t setplays = 0;
  std::size_t diagnostics = 0;
  for (int r = 0; r < runs; ++r) {
    setplay::SourceManager sources;
    setplay::DiagnosticEngine engine;
    const double start = cpu_seconds();
    {
      auto book = setplay::read_buffer(text, argv[1], sources, engine);
      setplays = book.setplays.size();
    }  // the playbook is freed inside the timing, as in setplay-bench
    times.push_back(cpu_seconds() - start);
    diagnostics = engine.diagnostics().size();
  }
  std::sort(times.begin(), times.end());
  const double mib = static_cast<double>(text.size()) / (1024.0 * 1024.0);
  const double median = times[times.size() / 2];
  std::printf("%s: %.2f MiB, %zu setplays, %zu diagnostics, %d runs: best %.4f s (%.1f MiB/s), median %.4f s (%.1f MiB/s)\n",
              argv[1], mib, setplays, diagnostics, runs, times.front(), mib / times.front(), median, mib / median);
  return 0;
}
