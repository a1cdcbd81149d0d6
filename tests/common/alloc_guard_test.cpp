// The allocation guard itself: fails on an allocation in its scope (each allocator entry
// point), passes within its limit, ignores what happens outside its scope and on other threads.

#include "tests/common/alloc_guard.hpp"

#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <memory>
#include <thread>
#include <vector>

#include <malloc.h>

namespace hyperdog::test {
namespace {

// Volatile stores keep the compiler from removing an allocation whose result is unused.
void malloc_and_free() {
  void* volatile p = std::malloc(16);
  std::free(p);
}

TEST(LimitMalloc, FailsOnAnAllocationInScope) {
  EXPECT_NONFATAL_FAILURE(
      {
        LimitMalloc guard;
        malloc_and_free();
      },
      "LimitMalloc: 1 heap allocations in scope, at most 0 allowed");
}

TEST(LimitMalloc, CountsEveryEntryPoint) {
  long n = 0;
  int posix_rc = -1;
  {
    LimitMalloc guard({.max_num_allocations = 10});
    int* volatile one = new int(1);
    delete one;
    void* volatile p = std::calloc(4, 4);
    p = std::realloc(p, 64);
    std::free(p);
    p = std::aligned_alloc(64, 64);
    std::free(p);
    void* q = nullptr;
    posix_rc = posix_memalign(&q, 64, 64);
    std::free(q);
    p = memalign(64, 64);
    std::free(p);
    p = valloc(64);
    std::free(p);
    p = pvalloc(64);
    std::free(p);
    auto v = std::make_unique<std::vector<double>>(100);  // two: the vector and its buffer
    v.reset();
    n = guard.num_allocations();
  }
  EXPECT_EQ(posix_rc, 0);
  EXPECT_EQ(n, 10);
}

TEST(LimitMalloc, GuardsNest) {
  // The inner guard allows one; the outer one, allowing none, sees it too.
  EXPECT_NONFATAL_FAILURE(
      {
        LimitMalloc outer;
        {
          LimitMalloc inner({.max_num_allocations = 1});
          malloc_and_free();
        }
      },
      "LimitMalloc: 1 heap allocations in scope, at most 0 allowed");
}

TEST(LimitMalloc, PassesWithinItsLimit) {
  LimitMalloc guard({.max_num_allocations = 2});
  malloc_and_free();
  malloc_and_free();
  EXPECT_EQ(guard.num_allocations(), 2);
}

TEST(LimitMalloc, DoesNotCountOutsideItsScope) {
  malloc_and_free();
  {
    LimitMalloc guard;
    EXPECT_EQ(guard.num_allocations(), 0);
  }
  malloc_and_free();
}

TEST(LimitMalloc, DoesNotCountOtherThreads) {
  // The thread is made (which allocates) before the guard and allocates while it lives.
  std::atomic<int> stage{0};
  std::thread other([&] {
    while (stage.load() != 1) {
    }
    malloc_and_free();
    stage.store(2);
  });
  {
    LimitMalloc guard;
    stage.store(1);
    while (stage.load() != 2) {
    }
  }
  other.join();
}

}  // namespace
}  // namespace hyperdog::test
