// The soak measurements (sim/app/soak.*): VmRSS and VmHWM as the kernel reports them, checked
// against memory this test touches itself, and the growth check on fabricated series, flat and
// leaking, so that `hyperdog bench --soak` and the suite soak test can fail.

#include "sim/app/soak.hpp"

#include <gtest/gtest.h>
#include <sys/mman.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <vector>

namespace hyperdog::sim {
namespace {

namespace fs = std::filesystem;

TEST(ProcessMemory, SeesMemoryThisProcessTouches) {
  const ProcessMemory before = read_process_memory();
  ASSERT_GT(before.rss_KiB, 0);
  EXPECT_GE(before.hwm_KiB, before.rss_KiB);
  // 32 MiB of anonymous pages (mapped here, not through malloc, whose policy differs under the
  // sanitizers), written page by page: VmRSS and VmHWM rise by about that much.
  constexpr size_t kBytes = 32u << 20;
  void* block = mmap(nullptr, kBytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  ASSERT_NE(block, MAP_FAILED);
  for (size_t i = 0; i < kBytes; i += 4096) static_cast<volatile char*>(block)[i] = 1;
  const ProcessMemory during = read_process_memory();
  EXPECT_GE(during.rss_KiB - before.rss_KiB, 30 * 1024);
  EXPECT_GE(during.hwm_KiB, during.rss_KiB);
  // Unmapped: VmRSS falls back, VmHWM keeps the peak (as the kernel's approximate counters saw
  // it at the unmap: within a few hundred KiB).
  ASSERT_EQ(munmap(block, kBytes), 0);
  const ProcessMemory after = read_process_memory();
  EXPECT_LT(after.rss_KiB, during.rss_KiB - 30 * 1024);
  EXPECT_GE(after.hwm_KiB - before.rss_KiB, 30 * 1024);
}

TEST(ProcessMemory, ReadsAnotherStatusFileAndMarksWhatIsMissing) {
  const fs::path dir = fs::temp_directory_path() / ("hyperdog_soak_test_" + std::to_string(getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "status") << "Name:\thyperdog\nVmPeak:\t  900 kB\nVmHWM:\t    5120 kB\nVmRSS:\t    4096 kB\n";
  std::ofstream(dir / "no_rss") << "Name:\thyperdog\nVmHWM:\t 12 kB\nVmRSS:\t kB\n";
  const ProcessMemory m = read_process_memory((dir / "status").c_str());
  EXPECT_EQ(m.rss_KiB, 4096);
  EXPECT_EQ(m.hwm_KiB, 5120);
  const ProcessMemory no_rss = read_process_memory((dir / "no_rss").c_str());
  EXPECT_EQ(no_rss.rss_KiB, -1);
  EXPECT_EQ(no_rss.hwm_KiB, 12);
  const ProcessMemory none = read_process_memory((dir / "missing").c_str());
  EXPECT_EQ(none.rss_KiB, -1);
  EXPECT_EQ(none.hwm_KiB, -1);
  fs::remove_all(dir);
}

// VmRSS per simulated minute as a soak sees it: [0] at the start, [1] after the first minute
// (pools filled), then 29 more.
std::vector<double> series(double start_KiB, double first_minute_KiB, double per_minute_KiB) {
  std::vector<double> v = {start_KiB, first_minute_KiB};
  for (int m = 2; m <= 30; ++m) v.push_back(first_minute_KiB + per_minute_KiB * (m - 1));
  return v;
}

Growth after_first_minute(const std::vector<double>& v) {
  return growth_after(std::span(v).first(2), std::span(v).subspan(2));
}

TEST(Growth, FlatAfterTheFirstMinutePassesHowEverMuchTheFirstMinuteTook) {
  const Growth g = after_first_minute(series(60000, 95000, 0));
  EXPECT_EQ(g.reference_max, 95000);
  EXPECT_EQ(g.later_max, 95000);
  EXPECT_EQ(g.growth, 0);
  EXPECT_TRUE(g.within(0));
}

TEST(Growth, ASlowLeakTripsTheBound) {
  // 8 KiB a minute: 232 KiB by minute 30, past a 64 KiB bound; 2 KiB a minute (58 KiB) is not.
  const Growth leak = after_first_minute(series(60000, 95000, 8));
  EXPECT_EQ(leak.growth, 8 * 29);
  EXPECT_FALSE(leak.within(64));
  EXPECT_TRUE(after_first_minute(series(60000, 95000, 2)).within(64));
}

TEST(Growth, APeakThatFallsBackStillCounts) {
  std::vector<double> v = series(60000, 95000, 0);
  v[17] += 4096;  // a burst, freed before the next sample
  const Growth g = after_first_minute(v);
  EXPECT_EQ(g.growth, 4096);
  EXPECT_FALSE(g.within(256));
  // Memory that shrinks is no growth.
  EXPECT_LT(after_first_minute(series(60000, 95000, -10)).growth, 0);
}

TEST(Growth, EmptyWindowsGiveNoGrowth) {
  const std::vector<double> v = {1, 2, 3};
  EXPECT_EQ(growth_after(std::span(v).first(0), v).growth, 0);
  EXPECT_EQ(growth_after(v, std::span(v).first(0)).growth, 0);
}

}  // namespace
}  // namespace hyperdog::sim
