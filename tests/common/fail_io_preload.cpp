// Fault injection for tests, loaded with LD_PRELOAD: write(2) and fsync(2) on a file whose path
// contains $HYPERDOG_FAIL_IO_PATH fail with EIO, as a dying disk's would. $HYPERDOG_FAIL_IO_CALL
// ("write" or "fsync") limits it to one of the two; unset, both fail. Without
// $HYPERDOG_FAIL_IO_PATH every call goes straight through.

#include <dlfcn.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace {

// Whether `call` on `fd` is to fail: the fd's path (from /proc/self/fd) holds the pattern.
bool should_fail(int fd, const char* call) {
  const char* part = std::getenv("HYPERDOG_FAIL_IO_PATH");
  if (part == nullptr || *part == '\0') return false;
  const char* which = std::getenv("HYPERDOG_FAIL_IO_CALL");
  if (which != nullptr && *which != '\0' && std::strcmp(which, call) != 0) return false;
  char link[64];
  char target[4096];
  std::snprintf(link, sizeof link, "/proc/self/fd/%d", fd);
  const ssize_t n = readlink(link, target, sizeof target - 1);
  if (n <= 0) return false;
  target[n] = '\0';
  return std::strstr(target, part) != nullptr;
}

template <class F>
F next_symbol(const char* name) {
  return reinterpret_cast<F>(dlsym(RTLD_NEXT, name));
}

}  // namespace

extern "C" ssize_t write(int fd, const void* buf, size_t count) {
  static const auto real = next_symbol<ssize_t (*)(int, const void*, size_t)>("write");
  if (should_fail(fd, "write")) {
    errno = EIO;
    return -1;
  }
  return real(fd, buf, count);
}

extern "C" int fsync(int fd) {
  static const auto real = next_symbol<int (*)(int)>("fsync");
  if (should_fail(fd, "fsync")) {
    errno = EIO;
    return -1;
  }
  return real(fd);
}
