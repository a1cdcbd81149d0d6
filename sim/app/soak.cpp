// Soak measurements: /proc status lines and the growth of a series.

#include "sim/app/soak.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>

namespace hyperdog::sim {
namespace {

// The number after `key` (e.g. "VmRSS:") in a status text, in KiB; -1 if the key is missing.
int64_t status_KiB(const char* text, const char* key) {
  const char* at = std::strstr(text, key);
  if (at == nullptr) return -1;
  char* end = nullptr;
  const long long v = std::strtoll(at + std::strlen(key), &end, 10);
  return end == at + std::strlen(key) ? -1 : static_cast<int64_t>(v);
}

}  // namespace

ProcessMemory read_process_memory(const char* status_path) {
  ProcessMemory m;
  const int fd = open(status_path, O_RDONLY | O_CLOEXEC);
  if (fd < 0) return m;
  // /proc/<pid>/status is about 1.5 kB; the lines read come in its first half.
  char text[8192];
  size_t n = 0;
  for (ssize_t r; n < sizeof text - 1 && (r = read(fd, text + n, sizeof text - 1 - n)) > 0;)
    n += static_cast<size_t>(r);
  close(fd);
  text[n] = '\0';
  m.rss_KiB = status_KiB(text, "\nVmRSS:");
  m.hwm_KiB = status_KiB(text, "\nVmHWM:");
  return m;
}

Growth growth_after(std::span<const double> reference, std::span<const double> later) {
  Growth g;
  if (reference.empty() || later.empty()) return g;
  g.reference_max = *std::max_element(reference.begin(), reference.end());
  g.later_max = *std::max_element(later.begin(), later.end());
  g.growth = g.later_max - g.reference_max;
  return g;
}

}  // namespace hyperdog::sim
