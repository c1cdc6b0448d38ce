// Counts heap allocations: malloc, calloc and realloc (which operator new and Eigen use) are
// interposed in the executable that includes this header, and counted only inside
// allocations_during(). Include it from exactly one source file of a test executable.
// Under AddressSanitizer or ThreadSanitizer, which own malloc, nothing is interposed and allocations_during()
// returns -1 (not counted): scripts/run_sanitizer_tests.sh leaves the counting tests out.
#pragma once

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)  // GCC
#define ARDL_TEST_COUNTS_ALLOCATIONS 0
#elif defined(__has_feature)  // Clang
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define ARDL_TEST_COUNTS_ALLOCATIONS 0
#endif
#endif
#ifndef ARDL_TEST_COUNTS_ALLOCATIONS
#define ARDL_TEST_COUNTS_ALLOCATIONS 1
#endif

#include <malloc.h>

#include <atomic>
#include <cstddef>

namespace ardl::test::detail {
inline std::atomic<bool> counting{false};
inline std::atomic<long> allocations{0};
}  // namespace ardl::test::detail

#if ARDL_TEST_COUNTS_ALLOCATIONS
extern "C" void* __libc_malloc(size_t);
extern "C" void* __libc_calloc(size_t, size_t);
extern "C" void* __libc_realloc(void*, size_t);

extern "C" void* malloc(size_t n) {
  if (ardl::test::detail::counting) ++ardl::test::detail::allocations;
  return __libc_malloc(n);
}
extern "C" void* calloc(size_t n, size_t s) {
  if (ardl::test::detail::counting) ++ardl::test::detail::allocations;
  return __libc_calloc(n, s);
}
extern "C" void* realloc(void* p, size_t n) {
  if (ardl::test::detail::counting) ++ardl::test::detail::allocations;
  return __libc_realloc(p, n);
}
#endif

namespace ardl::test {

/// Number of allocations while f() runs.
template <class F>
long allocations_during(F f) {
  if (!ARDL_TEST_COUNTS_ALLOCATIONS) {
    f();
    return -1;
  }
  detail::allocations = 0;
  detail::counting = true;
  f();
  detail::counting = false;
  return detail::allocations;
}

}  // namespace ardl::test
