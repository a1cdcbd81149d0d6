// The allocation guard: the C allocator's entry points, counted per thread, forwarding to
// glibc's own (__libc_*), which is the documented way to interpose on glibc's malloc.

#include "tests/common/alloc_guard.hpp"

#include <gtest/gtest.h>

#include <cerrno>
#include <cstddef>

extern "C" {
void* __libc_malloc(size_t);
void* __libc_calloc(size_t, size_t);
void* __libc_realloc(void*, size_t);
void* __libc_memalign(size_t, size_t);
void* __libc_valloc(size_t);
void* __libc_pvalloc(size_t);
void __libc_free(void*);
}

namespace hyperdog::test {
namespace {

// Per thread: allocations since the thread began, and guards alive. Static TLS of the
// executable (initial-exec), so reading it never allocates.
constinit thread_local long t_allocations __attribute__((tls_model("initial-exec"))) = 0;
constinit thread_local int t_guards __attribute__((tls_model("initial-exec"))) = 0;

void count() {
  ++t_allocations;
  if (t_guards > 0) allocation_in_guard();
}

bool power_of_two(size_t n) {
  return n != 0 && (n & (n - 1)) == 0;
}

}  // namespace

__attribute__((noinline)) void allocation_in_guard() {
  asm volatile("");
}  // a real call: a breakpoint spot

LimitMalloc::LimitMalloc(LimitMallocParams params, std::source_location where)
    : params_(params), where_(where), start_(t_allocations) {
  ++t_guards;
}

LimitMalloc::~LimitMalloc() {
  const long n = num_allocations();
  --t_guards;
  if (n > params_.max_num_allocations)
    ADD_FAILURE_AT(where_.file_name(), static_cast<int>(where_.line()))
        << "LimitMalloc: " << n << " heap allocations in scope, at most " << params_.max_num_allocations
        << " allowed (gdb: break hyperdog::test::allocation_in_guard)";
}

long LimitMalloc::num_allocations() const {
  return t_allocations - start_;
}

}  // namespace hyperdog::test

using hyperdog::test::count;

extern "C" {

void* malloc(size_t n) {
  count();
  return __libc_malloc(n);
}

void* calloc(size_t n, size_t size) {
  count();
  return __libc_calloc(n, size);
}

void* realloc(void* p, size_t n) {
  count();
  return __libc_realloc(p, n);
}

void free(void* p) {
  __libc_free(p);
}

void* memalign(size_t alignment, size_t n) {
  count();
  return __libc_memalign(alignment, n);
}

void* aligned_alloc(size_t alignment, size_t n) {
  if (!hyperdog::test::power_of_two(alignment)) {
    errno = EINVAL;
    return nullptr;
  }
  return memalign(alignment, n);
}

int posix_memalign(void** out, size_t alignment, size_t n) {
  if (!hyperdog::test::power_of_two(alignment) || alignment % sizeof(void*) != 0) return EINVAL;
  const int saved = errno;
  void* p = memalign(alignment, n);
  if (!p) return ENOMEM;
  errno = saved;
  *out = p;
  return 0;
}

void* valloc(size_t n) {
  count();
  return __libc_valloc(n);
}

void* pvalloc(size_t n) {
  count();
  return __libc_pvalloc(n);
}

}  // extern "C"
