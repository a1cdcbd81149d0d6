// `hyperdog suite` over many short scenarios: the parent (the suite, which forks one child per
// scenario) keeps its open files and its resident memory from the first fifth of the finished
// scenarios to the last, never has more children than --jobs (a zombie left unreaped would
// add one) and leaves no process behind. HYPERDOG_SUITE_SOAK_SCENARIOS sets the count
// (default 60); CTest runs 60 in the default suite and 200 under the label `long`.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "sim/app/soak.hpp"

namespace hyperdog::sim {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr int kJobs = 2;
constexpr std::chrono::milliseconds kPollPeriod{20};
// Resident memory the parent may gain between the windows: the failed and broken rows finished
// in between keep their reasons and log tails (a few hundred bytes each, two rows of every ten),
// and glibc's heap does not hand out freed chunks in order. A run.log's worth kept by every
// row (about 1 KiB) shows as 40 to 44 KiB with 60 scenarios and 148 KiB with 200.
constexpr double kMaxRssGrowth_KiB = 24.0;

int scenario_count() {
  const char* v = std::getenv("HYPERDOG_SUITE_SOAK_SCENARIOS");
  return v && std::atoi(v) > 0 ? std::atoi(v) : 60;
}

// Scenario i of the soak; by i % 10: a 0.1 s stand (0-5), a 0.2 s start-up of the controller
// (6, 7), a stand with an expectation that fails (8), a run that fails when it is built (9).
std::string scenario_text(int i) {
  const std::string head =
      "name: soak_" + std::to_string(1000 + i) + "\nmodel: " + HYPERDOG_MODEL + "\nseed: " + std::to_string(i) + "\n";
  const std::string stand = "initial: {drop_m: 0.005}\ntelemetry: {rate_Hz: 100}\n";
  switch (i % 10) {
    case 6:
    case 7:
      return head +
             "duration_s: 0.2\ninitial: {drop_m: 0.002}\ngamepad:\n  events:\n    - {t: 0.02, tap: start}\n"
             "expect:\n  - no_fall: {}\n";
    case 8:
      return head + "duration_s: 0.1\n" + stand + "expect:\n  - height: {min_m: 1.0, name: too_high}\n";
    case 9:
      return head + "duration_s: 0.1\n" + stand +
             "disturbances:\n  - servo_fault: {t: 0.05, servo: no_such_joint, mode: dead}\n";
    default:
      return head + "duration_s: 0.1\n" + stand + "expect:\n  - no_fall: {}\n";
  }
}

// The parent as sampled from outside.
struct Sample {
  int done = 0;        // scenarios finished (progress lines so far)
  double fds = 0;      // entries of /proc/PID/fd
  double rss_KiB = 0;  // VmRSS
  int children = 0;    // processes whose parent it is, zombies included
};

// Entries of /proc/PID/fd; -1 if the folder cannot be read (the process has ended).
int open_files(pid_t pid) {
  std::error_code ec;
  int n = 0;
  for (fs::directory_iterator it("/proc/" + std::to_string(pid) + "/fd", ec), end; !ec && it != end; it.increment(ec))
    ++n;
  return ec ? -1 : n;
}

// Processes (any state) whose parent is `pid`.
int children_of(pid_t pid) {
  int n = 0;
  std::error_code ec;
  for (fs::directory_iterator it("/proc", ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    // Read with read(2): a process that ends meanwhile makes it fail (ESRCH), which the
    // stream library would throw.
    const int fd = open((it->path() / "stat").c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) continue;
    char buf[512];
    const ssize_t len = read(fd, buf, sizeof buf);
    close(fd);
    if (len <= 0) continue;
    const std::string stat(buf, static_cast<size_t>(len));
    // "pid (comm) state ppid ...": the fields after the last ')'.
    const size_t paren = stat.rfind(')');
    if (paren == std::string::npos) continue;
    std::istringstream rest(stat.substr(paren + 1));
    char state = 0;
    pid_t ppid = 0;
    if (rest >> state >> ppid && ppid == pid) ++n;
  }
  return n;
}

// The samples whose count of finished scenarios lies in [lo, hi].
std::vector<Sample> between(const std::vector<Sample>& all, int lo, int hi) {
  std::vector<Sample> out;
  for (const Sample& s : all)
    if (s.done >= lo && s.done <= hi) out.push_back(s);
  return out;
}

std::vector<double> field(const std::vector<Sample>& s, double Sample::*f) {
  std::vector<double> out;
  for (const Sample& x : s) out.push_back(x.*f);
  return out;
}

TEST(SuiteSoak, ParentKeepsItsOpenFilesAndMemoryAndLeavesNoChildren) {
  const int n = scenario_count();
  const fs::path dir = fs::temp_directory_path() / ("hyperdog_suite_soak_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "scenarios");
  for (int i = 0; i < n; ++i)
    std::ofstream(dir / "scenarios" / ("soak_" + std::to_string(1000 + i) + ".yaml")) << scenario_text(i);

  // Orphans of the suite come to this process, so that none can hide after the suite ends.
  ASSERT_EQ(prctl(PR_SET_CHILD_SUBREAPER, 1), 0);
  int err_pipe[2];
  ASSERT_EQ(pipe2(err_pipe, O_CLOEXEC), 0);
  const std::string scenarios = (dir / "scenarios").string(), out = (dir / "out").string(),
                    jobs = std::to_string(kJobs), log = (dir / "suite.out").string();
  const pid_t suite = fork();
  ASSERT_GE(suite, 0);
  if (suite == 0) {
    if (!freopen("/dev/null", "r", stdin) || !freopen(log.c_str(), "w", stdout) || dup2(err_pipe[1], 2) < 0) _exit(127);
    execl(HYPERDOG_BIN, HYPERDOG_BIN, "suite", scenarios.c_str(), "--jobs", jobs.c_str(), "--out", out.c_str(),
          static_cast<char*>(nullptr));
    _exit(127);
  }
  close(err_pipe[1]);
  fcntl(err_pipe[0], F_SETFL, O_NONBLOCK);

  // Every kPollPeriod: the progress lines so far (one per finished scenario), then the parent.
  std::vector<Sample> samples;
  std::string err, line;
  int done = 0, status = 0;
  const Clock::time_point t0 = Clock::now();
  for (;;) {
    char buf[4096];
    for (ssize_t r; (r = read(err_pipe[0], buf, sizeof buf)) > 0;) {
      err.append(buf, static_cast<size_t>(r));
      for (ssize_t k = 0; k < r; ++k) {
        if (buf[k] != '\n') {
          line += buf[k];
          continue;
        }
        if (line.rfind("[", 0) == 0) ++done;
        line.clear();
      }
    }
    if (waitpid(suite, &status, WNOHANG) == suite) break;
    Sample s;
    s.done = done;
    s.fds = open_files(suite);
    s.rss_KiB =
        static_cast<double>(read_process_memory(("/proc/" + std::to_string(suite) + "/status").c_str()).rss_KiB);
    s.children = children_of(suite);
    if (s.fds > 0 && s.rss_KiB > 0) samples.push_back(s);
    std::this_thread::sleep_for(kPollPeriod);
  }
  close(err_pipe[0]);
  const double wall_s = std::chrono::duration<double>(Clock::now() - t0).count();

  // The suite ran them all: the failing ones make exit code 2 (a run error beats a failure).
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2) << err;
  EXPECT_EQ(done, n) << err;
  std::ifstream in(dir / "out" / "suite.json");
  const nlohmann::json report = nlohmann::json::parse(in);
  ASSERT_EQ(report.at("results").size(), static_cast<size_t>(n));
  int failing = 0, broken = 0;
  for (int i = 0; i < n; ++i) failing += i % 10 == 8, broken += i % 10 == 9;
  EXPECT_EQ(report.at("aggregate").at("passed").get<int>(), n - failing - broken) << err;
  EXPECT_EQ(report.at("aggregate").at("failed").get<int>(), failing);
  EXPECT_EQ(report.at("aggregate").at("errors").get<int>(), broken);

  // No process left: every descendant of the suite has been reaped (orphans would be ours).
  int orphan_status = 0;
  const pid_t left = waitpid(-1, &orphan_status, WNOHANG);
  const bool none_left = left == -1 && errno == ECHILD;
  EXPECT_TRUE(none_left) << "waitpid(-1) after the suite: " << left << " (a process of the suite outlived it)";
  int max_children = 0;
  for (const Sample& s : samples) max_children = std::max(max_children, s.children);
  EXPECT_LE(max_children, kJobs);

  // The first fifth of the finished scenarios against the last fifth (before the report).
  const int fifth = std::max(1, n / 5);
  const std::vector<Sample> first = between(samples, 1, fifth), last = between(samples, n - fifth, n - 1);
  ASSERT_GE(first.size(), 3u) << "too few samples to compare";
  ASSERT_GE(last.size(), 3u) << "too few samples to compare";
  // Open files: the fewest (the parent at rest) must not rise, the most (a summary or run.log
  // being read at that moment) by at most that one file.
  const auto min_of = [](const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); };
  const std::vector<double> fds_first = field(first, &Sample::fds), fds_last = field(last, &Sample::fds);
  const Growth fd_peak = growth_after(fds_first, fds_last);
  const double fd_rest_growth = min_of(fds_last) - min_of(fds_first);
  const Growth rss = growth_after(field(first, &Sample::rss_KiB), field(last, &Sample::rss_KiB));
  std::printf("suite soak: %d scenarios, --jobs %d, %.1f s wall, %zu samples of the parent every %lld ms\n", n, kJobs,
              wall_s, samples.size(), static_cast<long long>(kPollPeriod.count()));
  std::printf("  open files: at rest %.0f -> %.0f, at most %.0f -> %.0f (first fifth -> last fifth)\n",
              min_of(fds_first), min_of(fds_last), fd_peak.reference_max, fd_peak.later_max);
  std::printf("  VmRSS [KiB]: at most %.0f -> %.0f (%+.0f KiB, bound %.0f)\n", rss.reference_max, rss.later_max,
              rss.growth, kMaxRssGrowth_KiB);
  std::printf("  children at once: at most %d (--jobs %d); %s\n", max_children, kJobs,
              none_left ? "none left after the suite" : "a process LEFT after the suite");
  std::printf("  %-18s %8s %14s %14s\n", "finished", "samples", "open files", "VmRSS [KiB]");
  for (int k = 0; k < 10; ++k) {
    const int lo = n * k / 10, hi = n * (k + 1) / 10 - 1;
    const std::vector<Sample> part = between(samples, lo, hi);
    if (part.empty()) continue;
    const std::vector<double> f = field(part, &Sample::fds), r = field(part, &Sample::rss_KiB);
    std::printf("  %5d to %-9d %8zu %6.0f to %-5.0f %6.0f to %.0f\n", lo, hi, part.size(), min_of(f),
                *std::max_element(f.begin(), f.end()), min_of(r), *std::max_element(r.begin(), r.end()));
  }
  EXPECT_LE(fd_rest_growth, 0.0);
  EXPECT_TRUE(fd_peak.within(1.0)) << fd_peak.growth;
#ifndef HYPERDOG_SANITIZED
  EXPECT_TRUE(rss.within(kMaxRssGrowth_KiB)) << rss.growth << " KiB";
#else
  // ASan's quarantine holds freed memory (up to 256 MB) instead of reusing it: the parent's
  // VmRSS grows with every allocation, so only open files and children are checked here.
  std::printf("  (sanitizer build: the VmRSS bound is not checked)\n");
#endif
  fs::remove_all(dir);
}

}  // namespace
}  // namespace hyperdog::sim
