// hyperdog bench --memory: peak resident memory of `hyperdog run` (headless and with a video)
// and of `hyperdog suite --jobs 2`, each this binary in a child process watched through /proc.

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "sim/app/commands.hpp"
#include "sim/app/soak.hpp"

#ifndef HYPERDOG_SCENARIO_DIR
#define HYPERDOG_SCENARIO_DIR "scenarios"
#endif

namespace hyperdog::sim {
namespace {

namespace fs = std::filesystem;

// Time between two samples of the watched processes.
constexpr auto kSampleInterval = std::chrono::milliseconds(5);
// Pss and the mapped files cost more to read: every this many samples.
constexpr int kDeepSampleEvery = 4;
// The suite's runs at once.
constexpr int kSuiteJobs = 2;

class MemoryBenchError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

double MiB(int64_t KiB) {
  return static_cast<double>(KiB) / 1024.0;
}

// Distinct shared objects a process maps (paths in /proc/<pid>/maps named *.so or *.so.N...,
// the program's own file not counted);
// -1 if the file cannot be read (the process has ended).
int shared_objects(pid_t pid) {
  std::ifstream maps("/proc/" + std::to_string(pid) + "/maps");
  if (!maps) return -1;
  std::set<std::string> paths;
  std::string line;
  while (std::getline(maps, line)) {
    const size_t slash = line.find('/');
    if (slash == std::string::npos) continue;
    const std::string path = line.substr(slash);
    const size_t base = path.rfind('/');
    const size_t so = path.find(".so", base);
    // The loader's cache (/etc/ld.so.cache) is mapped while it loads and is no shared object.
    if (so != std::string::npos && (so + 3 == path.size() || path[so + 3] == '.') &&
        path.compare(base + 1, std::string::npos, "ld.so.cache") != 0)
      paths.insert(path);
  }
  return paths.empty() ? -1 : static_cast<int>(paths.size());
}

// Proportional set size [KiB] (shared pages divided among the processes that map them), -1 unreadable.
int64_t pss_KiB(pid_t pid) {
  std::ifstream rollup("/proc/" + std::to_string(pid) + "/smaps_rollup");
  for (std::string line; std::getline(rollup, line);)
    if (line.rfind("Pss:", 0) == 0) return std::strtoll(line.c_str() + 4, nullptr, 10);
  return -1;
}

// The children of a single-threaded process (its main thread's children list).
std::vector<pid_t> children_of(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/task/" + std::to_string(pid) + "/children");
  std::vector<pid_t> out;
  for (pid_t c; in >> c;) out.push_back(c);
  return out;
}

ProcessMemory memory_of(pid_t pid) {
  const std::string status = "/proc/" + std::to_string(pid) + "/status";
  return read_process_memory(status.c_str());
}

// What one process reached while it was watched.
struct Peak {
  int64_t hwm_KiB = -1;  // the last VmHWM read (VmHWM only grows)
  int libraries = -1;    // the most shared objects seen mapped
};

// One command of this binary, run in a child process and watched until it ends.
struct Watched {
  int exit_code = -1;           // -1: ended by a signal
  int64_t maxrss_KiB = -1;      // wait4's ru_maxrss: the largest peak RSS of the child and of its own children
  Peak top;                     // the child
  std::map<pid_t, Peak> below;  // its children (a suite's runs)
  size_t most_alive = 0;        // the most children seen at once
  int64_t rss_sum_KiB = 0;      // the highest sum of VmRSS over the processes alive at one sample
  int64_t pss_sum_KiB = 0;      // the highest sum of Pss, likewise (every kDeepSampleEvery samples)
  double wall_s = 0.0;
};

void sample(pid_t pid, Peak& peak, bool deep, int64_t& rss_sum, int64_t& pss_sum) {
  const ProcessMemory m = memory_of(pid);
  if (m.hwm_KiB < 0) return;  // ended between the listing and the read
  peak.hwm_KiB = std::max(peak.hwm_KiB, m.hwm_KiB);
  rss_sum += m.rss_KiB;
  if (deep) {
    peak.libraries = std::max(peak.libraries, shared_objects(pid));
    pss_sum += std::max<int64_t>(0, pss_KiB(pid));
  }
}

// Runs `exe args...` with stdout and stderr into `log`, sampling it and its children.
Watched watch(const std::string& exe, const std::vector<std::string>& args, const std::string& log) {
  std::vector<std::string> argv_s = {exe};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  const int log_fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (log_fd < 0) throw MemoryBenchError(log + ": " + std::strerror(errno));
  // A close-on-exec pipe: it reads end-of-file once the child has exec'd (no sample sees the
  // fork's copy of this process), or the exec's errno.
  int exec_pipe[2];
  if (pipe2(exec_pipe, O_CLOEXEC) != 0) {
    close(log_fd);
    throw MemoryBenchError(std::string("pipe: ") + std::strerror(errno));
  }
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid < 0) {
    close(log_fd);
    close(exec_pipe[0]);
    close(exec_pipe[1]);
    throw MemoryBenchError(std::string("fork: ") + std::strerror(errno));
  }
  if (pid == 0) {
    dup2(log_fd, STDOUT_FILENO);
    dup2(log_fd, STDERR_FILENO);
    execv(exe.c_str(), argv.data());
    const int e = errno;
    (void)!write(exec_pipe[1], &e, sizeof e);
    _exit(127);
  }
  close(log_fd);
  close(exec_pipe[1]);
  int exec_errno = 0;
  ssize_t got = 0;
  do got = read(exec_pipe[0], &exec_errno, sizeof exec_errno);
  while (got < 0 && errno == EINTR);
  close(exec_pipe[0]);
  if (got > 0) {
    waitpid(pid, nullptr, 0);
    throw MemoryBenchError(exe + ": exec: " + std::strerror(exec_errno));
  }
  Watched w;
  for (int k = 0;; ++k) {
    int status = 0;
    rusage usage{};
    const pid_t r = wait4(pid, &status, WNOHANG, &usage);
    if (r == pid) {
      w.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      w.maxrss_KiB = usage.ru_maxrss;  // KiB on Linux
      break;
    }
    if (r < 0 && errno != EINTR) throw MemoryBenchError(std::string("wait4: ") + std::strerror(errno));
    // The child and its children now: the peaks, and the sums over those alive together.
    const bool deep = k % kDeepSampleEvery == 0;
    int64_t rss_sum = 0, pss_sum = 0;
    sample(pid, w.top, deep, rss_sum, pss_sum);
    const std::vector<pid_t> children = children_of(pid);
    w.most_alive = std::max(w.most_alive, children.size());
    for (pid_t c : children) sample(c, w.below[c], deep, rss_sum, pss_sum);
    w.rss_sum_KiB = std::max(w.rss_sum_KiB, rss_sum);
    if (deep) w.pss_sum_KiB = std::max(w.pss_sum_KiB, pss_sum);
    std::this_thread::sleep_for(kSampleInterval);
  }
  w.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return w;
}

// A watched command that did not do its work (bad input, a crash) is a failed measurement;
// a run whose expectations fail (exit code 1) still measured its memory.
void check_ran(const Watched& w, const std::string& what, const std::string& log) {
  if (w.exit_code == 0 || w.exit_code == 1) return;
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  throw MemoryBenchError(what + " exited with " +
                         (w.exit_code < 0 ? std::string("a signal") : "code " + std::to_string(w.exit_code)) +
                         " (its output, " + log + "):\n" + text.str());
}

void print_run(const char* label, const Watched& w) {
  std::printf("  %-44s peak RSS %7.1f MiB   shared objects mapped %4d   (%.1f s)\n", label, MiB(w.maxrss_KiB),
              w.top.libraries, w.wall_s);
}

}  // namespace

int bench_memory_command(const BenchArgs& args) {
  const std::string scenario =
      args.memory_scenario.empty() ? std::string(HYPERDOG_SCENARIO_DIR) + "/trot_forward.yaml" : args.memory_scenario;
  const std::string suite_dir = args.memory_suite.empty() ? std::string(HYPERDOG_SCENARIO_DIR) : args.memory_suite;
  std::error_code ec;
  if (!fs::is_regular_file(scenario, ec)) {
    std::fprintf(stderr, "error: --memory-scenario %s: no such file\n", scenario.c_str());
    return kExitBadInput;
  }
  if (!fs::is_directory(suite_dir, ec)) {
    std::fprintf(stderr, "error: --memory-suite %s: no such folder\n", suite_dir.c_str());
    return kExitBadInput;
  }
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) {
    std::fprintf(stderr, "error: cannot find this program (/proc/self/exe): %s\n", ec.message().c_str());
    return kExitBadInput;
  }
  // The runs' outputs go to a fresh temporary folder, removed at the end (kept on an error).
  const char* tmp = std::getenv("TMPDIR");
  std::string templ = std::string(tmp != nullptr && tmp[0] != '\0' ? tmp : "/tmp") + "/hyperdog-bench-memory-XXXXXX";
  if (mkdtemp(templ.data()) == nullptr) {
    std::fprintf(stderr, "error: %s: %s\n", templ.c_str(), std::strerror(errno));
    return kExitBadInput;
  }
  const fs::path work = templ;
  const std::string name = fs::path(scenario).stem().string();
  try {
    std::printf("hyperdog bench --memory: %s, each command in a child process\n", exe.c_str());
    std::printf(
        "  peak RSS of a run: the kernel's (wait4 ru_maxrss, the VmHWM at exit); the suite's parts sampled\n"
        "  from /proc every %lld ms (VmHWM per process, VmRSS and Pss summed over the processes alive at once)\n",
        static_cast<long long>(kSampleInterval.count()));
    // One run headless, one with a video (the renderer module loaded).
    const Watched headless =
        watch(exe, {"run", scenario, "--out", (work / "run").string(), "--quiet"}, (work / "run.log").string());
    check_ran(headless, "run " + scenario, (work / "run.log").string());
    print_run(("run " + name + " (headless)").c_str(), headless);
    const Watched video = watch(exe,
                                {"run", scenario, "--out", (work / "video").string(), "--quiet", "--video",
                                 (work / "video" / "video.mp4").string()},
                                (work / "video.log").string());
    check_ran(video, "run " + scenario + " --video", (work / "video.log").string());
    print_run(("run " + name + " --video (640x480, 30 fps)").c_str(), video);

    // The suite: its parent and at most kSuiteJobs runs at once.
    const Watched suite =
        watch(exe, {"suite", suite_dir, "--jobs", std::to_string(kSuiteJobs), "--out", (work / "suite").string()},
              (work / "suite.log").string());
    check_ran(suite, "suite " + suite_dir, (work / "suite.log").string());
    std::vector<int64_t> child_peaks;
    for (const auto& [pid, peak] : suite.below)
      if (peak.hwm_KiB >= 0) child_peaks.push_back(peak.hwm_KiB);
    std::sort(child_peaks.rbegin(), child_peaks.rend());
    int64_t bound_KiB = std::max<int64_t>(0, suite.top.hwm_KiB);
    for (size_t i = 0; i < child_peaks.size() && i < static_cast<size_t>(kSuiteJobs); ++i) bound_KiB += child_peaks[i];
    std::printf("  suite %s --jobs %d: %zu runs seen in %.1f s, at most %zu at once\n", suite_dir.c_str(), kSuiteJobs,
                suite.below.size(), suite.wall_s, suite.most_alive);
    std::printf("    %-42s peak RSS %7.1f MiB   shared objects mapped %4d\n", "parent (sampled VmHWM)",
                MiB(suite.top.hwm_KiB), suite.top.libraries);
    std::printf("    %-42s peak RSS %7.1f MiB   (largest of any process, wait4: %.1f MiB)\n",
                "largest run (sampled VmHWM)", MiB(child_peaks.empty() ? -1 : child_peaks.front()),
                MiB(suite.maxrss_KiB));
    std::printf("    %-42s RSS %7.1f MiB   Pss %7.1f MiB\n", "highest sum over processes alive at once",
                MiB(suite.rss_sum_KiB), MiB(suite.pss_sum_KiB));
    std::printf("    %-42s     %7.1f MiB   (parent + the %d largest runs' peaks)\n", "upper bound", MiB(bound_KiB),
                kSuiteJobs);
  } catch (const MemoryBenchError& e) {
    std::fprintf(stderr, "error: %s\n  (outputs kept in %s)\n", e.what(), work.c_str());
    return kExitBadInput;
  }
  fs::remove_all(work, ec);
  return kExitOk;
}

}  // namespace hyperdog::sim
