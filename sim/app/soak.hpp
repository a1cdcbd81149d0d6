#pragma once
// Soak measurements: a process's resident memory from /proc, and the growth of a sampled
// quantity (memory, open files) after a reference window. Used by `hyperdog bench --soak`
// (bench_soak.cpp) and the suite soak test (tests/sim/app/suite_soak_test.cpp).

#include <cstdint>
#include <span>

namespace hyperdog::sim {

/// A process's resident memory [KiB] as the kernel reports it; -1 where it could not be read.
struct ProcessMemory {
  int64_t rss_KiB = -1;  // VmRSS: resident now
  int64_t hwm_KiB = -1;  // VmHWM: the largest VmRSS so far
};

/// Reads VmRSS and VmHWM from a status file: "/proc/self/status" for this process,
/// "/proc/<pid>/status" for another. Allocates nothing (a fixed buffer on the stack).
ProcessMemory read_process_memory(const char* status_path = "/proc/self/status");

/// How much a sampled quantity rose after its reference window: the largest later sample
/// against the largest reference sample (a rise that falls back again still counts, so a
/// leak freed in bursts is seen too).
struct Growth {
  double reference_max = 0.0;  // the largest sample of the reference window
  double later_max = 0.0;      // the largest sample after it
  double growth = 0.0;         // later_max - reference_max (negative: it shrank)
  bool within(double bound) const { return growth <= bound; }
};

/// The growth from `reference` to `later` (both non-empty; an empty one gives 0 growth).
Growth growth_after(std::span<const double> reference, std::span<const double> later);

}  // namespace hyperdog::sim
