#pragma once
// A scoped heap-allocation guard for tests, after Drake's LimitMalloc:
//
//   {
//     hyperdog::test::LimitMalloc guard;  // {.max_num_allocations = 0}
//     sim.step();
//   }  // fails the test (ADD_FAILURE at the guard's line) if step() allocated
//
// Counts every malloc, calloc, realloc, aligned_alloc, posix_memalign, memalign, valloc and
// pvalloc made on the guard's thread while it lives; operator new and Bullet's and Eigen's
// allocators go through malloc. Allocations on other threads are not counted. Guards nest.
//
// Linking hyperdog_test_alloc replaces the C allocator's entry points of the whole binary
// (forwarding to glibc's), so it is not built under the sanitizers, which own malloc.
//
// To find an allocation the guard reports: `break hyperdog::test::allocation_in_guard` in gdb,
// then `bt`.

#include <source_location>

namespace hyperdog::test {

struct LimitMallocParams {
  int max_num_allocations = 0;  // allocations allowed in the scope before the test fails
};

class LimitMalloc {
 public:
  explicit LimitMalloc(LimitMallocParams params = {}, std::source_location where = std::source_location::current());
  ~LimitMalloc();
  LimitMalloc(const LimitMalloc&) = delete;
  LimitMalloc& operator=(const LimitMalloc&) = delete;

  /// Allocations on this thread since the guard was made.
  long num_allocations() const;

 private:
  LimitMallocParams params_;
  std::source_location where_;
  long start_;  // this thread's allocation count when the guard was made
};

/// Called on every allocation made while a guard is active on the thread (a breakpoint spot).
void allocation_in_guard();

}  // namespace hyperdog::test
