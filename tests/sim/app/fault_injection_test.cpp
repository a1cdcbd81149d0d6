// Faults around the runner, as they happen to a user: an output folder that is a file or on a
// read-only or full file system, a file size limit, an I/O error, a run killed mid-write. Each
// must end with a clear error (exit code 2) naming the file, and keep what was written before.
// The file systems are tmpfs mounts in this test process's own mount namespace (they vanish
// with it); where mounting is not permitted those tests are skipped, saying so.

#include <gtest/gtest.h>
#include <sched.h>
#include <signal.h>
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "tests/common/test_files.hpp"

namespace {

using hyperdog::test::read_file;

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct Result {
  int code = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

fs::path temp_dir(const std::string& name) {
  return hyperdog::test::fresh_temp_dir("hyperdog_fault_test_" + name + "_" + std::to_string(getpid()));
}

// `sh -c "PREFIX hyperdog ARGS"`: stdout and stderr apart; PREFIX sets limits or the environment.
Result hyperdog(const std::string& args, const std::string& prefix = "") {
  static int calls = 0;
  const fs::path err = fs::temp_directory_path() /
                       ("hyperdog_fault_test_stderr_" + std::to_string(getpid()) + "_" + std::to_string(calls++));
  const std::string cmd = prefix + " " + HYPERDOG_BIN + " " + args + " 2>" + err.string();
  Result r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf{};
  size_t n = 0;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.err = read_file(err);
  fs::remove(err);
  return r;
}

// A standing scenario of `duration_s` in `dir`: about 60 kB of telemetry per simulated second.
fs::path write_scenario(const fs::path& dir, const std::string& name, double duration_s) {
  const fs::path f = dir / (name + ".yaml");
  std::ofstream(f) << "model: " << HYPERDOG_MODEL << "\nduration_s: " << duration_s
                   << "\ninitial: {drop_m: 0.01}\ntelemetry: {rate_Hz: 100}\n";
  return f;
}

// A tmpfs of `bytes` at `dir`, read-only if asked, in this process's own mount namespace (made
// on the first call); the children of the test see it. False, with `why`, if not permitted.
bool mount_tmpfs(const fs::path& dir, size_t bytes, bool read_only, std::string& why) {
  static bool unshared = false;
  if (!unshared) {
    if (unshare(CLONE_NEWNS) != 0 || mount("none", "/", nullptr, MS_REC | MS_PRIVATE, nullptr) != 0) {
      why = std::string("no mount namespace of its own: ") + std::strerror(errno);
      return false;
    }
    unshared = true;
  }
  fs::create_directories(dir);
  const std::string options = "size=" + std::to_string(bytes);
  if (mount("tmpfs", dir.c_str(), "tmpfs", read_only ? MS_RDONLY : 0, options.c_str()) != 0) {
    why = std::string("mount tmpfs: ") + std::strerror(errno);
    return false;
  }
  return true;
}

// The rows of a (possibly cut short) telemetry file: complete lines with the header's columns.
size_t complete_rows(const fs::path& csv) {
  std::ifstream in(csv);
  std::string header, line;
  if (!std::getline(in, header)) return 0;
  const auto columns = std::count(header.begin(), header.end(), ',');
  size_t rows = 0;
  while (std::getline(in, line) && !in.eof() && std::count(line.begin(), line.end(), ',') == columns) ++rows;
  return rows;
}

// ---------------------------------------------------------------------------------------
// Output folders that cannot be one.

TEST(Faults, AnOutputFolderThatIsAFileIsBadOutput) {
  const fs::path d = temp_dir("file_as_folder");
  const fs::path scenario = write_scenario(d, "stand", 0.1);
  std::ofstream(d / "taken") << "a file\n";
  for (const fs::path& out : {d / "taken", d / "taken" / "below"}) {
    const Result r = hyperdog("run " + scenario.string() + " --out " + out.string());
    EXPECT_EQ(r.code, 2) << out << r.err;
    EXPECT_TRUE(has(r.err, "error: " + out.string() + ": cannot create the output folder")) << r.err;
    const Result s = hyperdog("suite " + scenario.string() + " --out " + out.string());
    EXPECT_EQ(s.code, 2) << out << s.err;
    EXPECT_TRUE(has(s.err, "error: " + out.string() + ": cannot create the output folder")) << s.err;
  }
  EXPECT_EQ(read_file(d / "taken"), "a file\n");  // untouched
}

TEST(Faults, AReadOnlyFileSystemIsBadOutputBeforeAnyRun) {
  const fs::path d = temp_dir("read_only");
  const fs::path scenario = write_scenario(d, "stand", 0.1);
  std::string why;
  if (!mount_tmpfs(d / "ro", 1 << 20, true, why)) GTEST_SKIP() << why;
  const Result r = hyperdog("run " + scenario.string() + " --out " + (d / "ro").string());
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_TRUE(
      has(r.err, "error: " + (d / "ro" / "telemetry.csv.partial").string() + ": cannot create: Read-only file system"))
      << r.err;
  const Result s = hyperdog("suite " + scenario.string() + " --out " + (d / "ro").string());
  EXPECT_EQ(s.code, 2) << s.err;
  EXPECT_TRUE(
      has(s.err, "error: " + (d / "ro" / "suite.json.partial").string() + ": cannot create: Read-only file system"))
      << s.err;
  EXPECT_FALSE(has(s.err, "[1/1]")) << s.err;  // nothing ran
  umount((d / "ro").c_str());
}

// ---------------------------------------------------------------------------------------
// Writes that fail part way: a full disk, a file size limit, an I/O error.

TEST(Faults, AFullDiskStopsTheRunWithExitTwoAndKeepsTheRowsWritten) {
  const fs::path d = temp_dir("full_run");
  const fs::path scenario = write_scenario(d, "stand", 10.0);  // about 600 kB of telemetry
  std::string why;
  if (!mount_tmpfs(d / "full", 128 << 10, false, why)) GTEST_SKIP() << why;
  const fs::path out = d / "full" / "out";
  const Result r = hyperdog("run " + scenario.string() + " --out " + out.string());
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_TRUE(has(r.err, "error: " + (out / "telemetry.csv").string() + ": write failed: No space left on device"))
      << r.err;
  EXPECT_TRUE(has(r.err, "bytes written before are in " + (out / "telemetry.csv.partial").string())) << r.err;
  EXPECT_TRUE(has(r.err, "; the run stopped at t = ")) << r.err;
  // Nothing looks complete; what was written is kept.
  EXPECT_FALSE(fs::exists(out / "telemetry.csv"));
  EXPECT_FALSE(fs::exists(out / "summary.json"));
  EXPECT_GT(complete_rows(out / "telemetry.csv.partial"), 10u);
  EXPECT_LT(complete_rows(out / "telemetry.csv.partial"), 1000u);
  umount((d / "full").c_str());
}

TEST(Faults, AFullDiskUnderTheSuiteIsAnErrorPerRunAndTheReportStillFollows) {
  const fs::path d = temp_dir("full_suite");
  std::string why;
  fs::create_directories(d / "scenarios");
  for (const char* name : {"a", "b", "c"}) write_scenario(d / "scenarios", name, 10.0);
  if (!mount_tmpfs(d / "full", 256 << 10, false, why)) GTEST_SKIP() << why;
  const fs::path out = d / "full" / "out";
  const Result r = hyperdog("suite " + (d / "scenarios").string() + " --jobs 1 --out " + out.string() + " --junit " +
                            (d / "junit.xml").string());
  EXPECT_EQ(r.code, 2) << r.err;
  // Every run an error; the table printed; suite.json cannot be written, the JUnit file can.
  EXPECT_TRUE(has(r.out, "0 passed, 0 failed, 3 errors of 3")) << r.out << r.err;
  EXPECT_TRUE(
      has(r.err, "error: " + (out / "suite.json").string() + ": write failed: No space left on device") ||
      has(r.err, "error: " + (out / "suite.json.partial").string() + ": cannot create: No space left on device"))
      << r.err;
  EXPECT_FALSE(fs::exists(out / "suite.json"));
  EXPECT_FALSE(fs::exists(out / "suite.json.partial"));
  EXPECT_TRUE(has(r.err, "[1/3] ERROR a ") &&
              has(r.err, (out / "a" / "telemetry.csv").string() + ": write failed: No space left on device"))
      << r.err;
  EXPECT_TRUE(has(r.err, "[2/3] ERROR b    0.0 s in ")) << r.err;
  EXPECT_TRUE(has(read_file(d / "junit.xml"), "errors=\"3\"")) << read_file(d / "junit.xml");
  for (const char* name : {"a", "b", "c"}) EXPECT_FALSE(fs::exists(out / name / "summary.json")) << name;
  umount((d / "full").c_str());
}

TEST(Faults, AFileSizeLimitIsBadOutputNotADeath) {
  const fs::path d = temp_dir("fsize");
  const fs::path scenario = write_scenario(d, "stand", 10.0);
  // sh's ulimit -f counts 512-byte blocks: 64 kB. Without SIGXFSZ ignored the run would die of it.
  const Result r = hyperdog("run " + scenario.string() + " --out " + (d / "out").string(), "ulimit -f 128;");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_TRUE(has(r.err, "error: " + (d / "out" / "telemetry.csv").string() + ": write failed: File too large"))
      << r.err;
  EXPECT_FALSE(fs::exists(d / "out" / "telemetry.csv"));
  EXPECT_FALSE(fs::exists(d / "out" / "summary.json"));
}

// `hyperdog ARGS` with write(2) or fsync(2) failing with EIO on files whose path holds `pattern`.
Result with_io_error(const std::string& args, const std::string& pattern, const std::string& call) {
  return hyperdog(args, "ASAN_OPTIONS=verify_asan_link_order=0 LD_PRELOAD=" + std::string(HYPERDOG_FAIL_IO) +
                            " HYPERDOG_FAIL_IO_PATH=" + pattern + " HYPERDOG_FAIL_IO_CALL=" + call);
}

TEST(Faults, AnIoErrorOnTheSummaryIsBadOutputAndTheTelemetryIsKept) {
  const fs::path d = temp_dir("eio_summary");
  const fs::path scenario = write_scenario(d, "stand", 0.5);
  const fs::path out = d / "out";
  // The injector is live: without a pattern the run passes.
  const Result ok = with_io_error("run " + scenario.string() + " --out " + out.string(), "", "");
  ASSERT_EQ(ok.code, 0) << ok.err;
  const Result r = with_io_error("run " + scenario.string() + " --out " + out.string(), "summary.json", "write");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_TRUE(has(r.err, "error: " + (out / "summary.json").string() + ": write failed: Input/output error")) << r.err;
  EXPECT_FALSE(fs::exists(out / "summary.json"));  // nor the one of the run before
  EXPECT_EQ(complete_rows(out / "telemetry.csv"), 51u);
}

TEST(Faults, AnIoErrorAtFsyncKeepsTheTelemetryPartial) {
  const fs::path d = temp_dir("eio_fsync");
  const fs::path scenario = write_scenario(d, "stand", 0.5);
  const fs::path out = d / "out";
  const Result r = with_io_error("run " + scenario.string() + " --out " + out.string(), "telemetry.csv", "fsync");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_TRUE(has(r.err, "error: " + (out / "telemetry.csv").string() + ": write failed (fsync): Input/output error"))
      << r.err;
  EXPECT_FALSE(fs::exists(out / "telemetry.csv"));
  EXPECT_FALSE(fs::exists(out / "summary.json"));
  EXPECT_EQ(complete_rows(out / "telemetry.csv.partial"), 51u);
}

TEST(Faults, StdoutOnAFullDiskFailsTheCommand) {
  const fs::path d = temp_dir("stdout_full");
  const fs::path scenario = write_scenario(d, "stand", 0.1);
  const Result r = hyperdog("run " + scenario.string() + " --out " + (d / "out").string() + " >/dev/full");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_TRUE(has(r.err, "error: writing the standard output failed: No space left on device")) << r.err;
  EXPECT_TRUE(fs::exists(d / "out" / "summary.json"));  // the run's own outputs are complete
}

// ---------------------------------------------------------------------------------------
// A run killed in the middle of writing.

TEST(Faults, ARunKilledMidWriteLeavesNothingThatLooksComplete) {
  const fs::path d = temp_dir("killed");
  const fs::path scenario = write_scenario(d, "stand", 600.0);
  const fs::path out = d / "out";
  const pid_t pid = fork();
  if (pid == 0) {
    if (!freopen("/dev/null", "w", stdout) || !freopen("/dev/null", "w", stderr)) _exit(127);
    execl(HYPERDOG_BIN, HYPERDOG_BIN, "run", scenario.c_str(), "--out", out.c_str(), "-q", nullptr);
    _exit(127);
  }
  ASSERT_GT(pid, 0);
  // Well into the run: 100 kB of telemetry.
  bool started = false;
  for (const auto t0 = Clock::now(); !started && Clock::now() - t0 < std::chrono::seconds(60);) {
    std::error_code ec;
    started = fs::file_size(out / "telemetry.csv.partial", ec) > 100'000 && !ec;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  kill(pid, SIGKILL);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(started);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << status;
  EXPECT_FALSE(fs::exists(out / "telemetry.csv"));
  EXPECT_FALSE(fs::exists(out / "summary.json"));
  EXPECT_GT(complete_rows(out / "telemetry.csv.partial"), 10u);  // the rows up to the kill
  // The next run into the folder starts clean and ends complete.
  const fs::path short_scenario = write_scenario(d, "short", 0.1);
  const Result r = hyperdog("run " + short_scenario.string() + " --out " + out.string());
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_FALSE(fs::exists(out / "telemetry.csv.partial"));
  EXPECT_EQ(complete_rows(out / "telemetry.csv"), 11u);
  EXPECT_TRUE(fs::exists(out / "summary.json"));
}

}  // namespace
