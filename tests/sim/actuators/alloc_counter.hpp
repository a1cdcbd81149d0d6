#pragma once
// Counts heap allocations: replaces the global operator new for the whole test binary.
// Include in exactly one source file of a binary. Count inside a window:
//   const long before = test::allocation_count(); ...step...; EXPECT_EQ(test::allocation_count(), before);

#include <atomic>
#include <cstdlib>
#include <new>

namespace hyperdog::sim::test {
inline std::atomic<long> g_allocations{0};
inline long allocation_count() { return g_allocations.load(); }
}  // namespace hyperdog::sim::test

void* operator new(std::size_t size) {
  hyperdog::sim::test::g_allocations.fetch_add(1);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
