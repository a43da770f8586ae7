// Runs fn(0..count-1) on up to `jobs` threads (fewer when the system cannot
// create more). Results must be written to
// per-index slots, so that the output order never depends on scheduling.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <new>
#include <system_error>
#include <thread>
#include <vector>

namespace setplay::driver {

template <typename F>
void parallel_for(std::size_t count, std::size_t jobs, F fn) {
  jobs = std::max<std::size_t>(1, std::min(jobs, count));
  if (jobs == 1) {
    for (std::size_t i = 0; i < count; ++i) fn(i);
    return;
  }
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  std::atomic<bool> failed{false};
  auto work = [&] {
    for (std::size_t i; !failed && (i = next.fetch_add(1)) < count;) {
      try {
        fn(i);
      } catch (...) {
        if (!failed.exchange(true)) failure = std::current_exception();
      }
    }
  };
  // A thread that cannot be created (no memory for its stack under
  // `ulimit -v`, a process limit) means fewer threads, not an abort: the
  // threads already started and this one do all the work.
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t + 1 < jobs; ++t) {
    try {
      threads.emplace_back(work);
    } catch (const std::system_error&) {
      break;
    } catch (const std::bad_alloc&) {
      break;
    }
  }
  work();
  for (auto& t : threads) t.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace setplay::driver
