// A counting replacement of the global allocation functions, armed on
// demand: the proof that the engine does not allocate once a play runs
// (tests/unit/test_runtime_engine.cpp) and the benchmark's allocations per
// cycle (bench/bench_runtime.cpp). Include it in exactly ONE source file of
// a program: it defines the replaceable operators, which cannot be inline.
#pragma once

#include <atomic>
#include <cstdlib>
#include <new>

namespace setplay::test {
inline std::atomic<bool> g_counting{false};
inline std::atomic<long> g_allocations{0};
}  // namespace setplay::test

// GCC cannot see that these malloc/free pairs match once it inlines them.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif

void* operator new(std::size_t size) {
  if (setplay::test::g_counting.load(std::memory_order_relaxed)) {
    setplay::test::g_allocations.fetch_add(1, std::memory_order_relaxed);
  }
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
// Every replaceable form that a plain delete can meet is replaced too, so
// that nothing allocated by a library's (or a sanitizer's) operator new is
// given to free(): Catch2 allocates with the nothrow form.
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  if (setplay::test::g_counting.load(std::memory_order_relaxed)) {
    setplay::test::g_allocations.fetch_add(1, std::memory_order_relaxed);
  }
  return std::malloc(size == 0 ? 1 : size);
}
void* operator new[](std::size_t size) { return ::operator new(size); }
void* operator new[](std::size_t size, const std::nothrow_t& tag) noexcept { return ::operator new(size, tag); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
