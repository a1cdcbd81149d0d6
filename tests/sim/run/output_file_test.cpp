// OutputFile: nothing under the final name before commit(), an earlier file replaced only then,
// and every failed write (no such folder, a full file system, a file size limit) an OutputError
// naming the file at the write that failed.

#include "sim/run/output_file.hpp"
#include "tests/common/test_files.hpp"

#include <gtest/gtest.h>
#include <sched.h>
#include <sys/mount.h>
#include <sys/resource.h>
#include <unistd.h>

#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace hyperdog::sim {
namespace {

using hyperdog::test::read_file;

namespace fs = std::filesystem;

fs::path temp_dir(const std::string& name) {
  return hyperdog::test::fresh_temp_dir("hyperdog_output_file_test_" + name + "_" + std::to_string(getpid()));
}

// The message of the OutputError that `f` throws; empty if it throws none.
template <class F>
std::string error_of(F f) {
  try {
    f();
  } catch (const OutputError& e) {
    return e.what();
  }
  return "";
}

TEST(OutputFile, NothingUnderTheFinalNameBeforeCommit) {
  const fs::path d = temp_dir("commit");
  const std::string path = (d / "summary.json").string();
  OutputFile f(path);
  f.write("{\"a\": 1}\n");
  f.flush();
  EXPECT_FALSE(fs::exists(path));
  EXPECT_EQ(read_file(path + ".partial"), "{\"a\": 1}\n");
  f.commit();
  EXPECT_EQ(read_file(path), "{\"a\": 1}\n");
  EXPECT_FALSE(fs::exists(path + ".partial"));
  EXPECT_FALSE(f.is_open());
}

TEST(OutputFile, AnEarlierFileIsReplacedOnlyAtCommit) {
  const fs::path d = temp_dir("replace");
  const std::string path = (d / "out.txt").string();
  std::ofstream(path) << "old";
  OutputFile f(path);
  f.write(std::string(200'000, 'x'));  // past the buffer: on the disk already
  EXPECT_EQ(read_file(path), "old");
  f.commit();
  EXPECT_EQ(read_file(path), std::string(200'000, 'x'));
}

TEST(OutputFile, WithoutCommitThePartialFileKeepsEveryByte) {
  const fs::path d = temp_dir("no_commit");
  const std::string path = (d / "telemetry.csv").string();
  std::string expected;
  {
    OutputFile f(path);
    for (int i = 0; i < 10'000; ++i) {
      const std::string row = std::to_string(i) + ",1.5,-2\n";
      f.write(row);
      expected += row;
    }
  }  // as when an exception leaves the run
  EXPECT_FALSE(fs::exists(path));
  EXPECT_EQ(read_file(path + ".partial"), expected);
}

TEST(OutputFile, DiscardRemovesThePartialFile) {
  const fs::path d = temp_dir("discard");
  const std::string path = (d / "probe").string();
  OutputFile f(path);
  f.write("x");
  f.discard();
  EXPECT_FALSE(fs::exists(path + ".partial"));
  EXPECT_FALSE(fs::exists(path));
}

TEST(OutputFile, AFolderThatIsNotThereIsAnErrorNamingTheFile) {
  const fs::path d = temp_dir("missing");
  const std::string path = (d / "no" / "summary.json").string();
  EXPECT_EQ(error_of([&] { OutputFile f(path); }), path + ".partial: cannot create: No such file or directory");
  EXPECT_EQ(error_of([&] { write_file_atomically(path, "x"); }),
            path + ".partial: cannot create: No such file or directory");
}

TEST(OutputFile, AFileSizeLimitFailsTheWriteThatCrossesIt) {
  const fs::path d = temp_dir("fsize");
  const std::string path = (d / "big.csv").string();
  // The soft limit only, restored after; SIGXFSZ ignored, so the write returns EFBIG.
  rlimit old{};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &old), 0);
  const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
  rlimit small = old;
  small.rlim_cur = 100'000;
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
  std::string error;
  size_t written = 0;
  {
    OutputFile f(path);
    error = error_of([&] {
      for (int i = 0; i < 1000; ++i) f.write(std::string(1000, 'y'));
    });
    written = f.bytes_written();
  }
  setrlimit(RLIMIT_FSIZE, &old);
  std::signal(SIGXFSZ, old_handler);
  EXPECT_EQ(error,
            path + ": write failed: File too large (the 100000 bytes written before are in " + path + ".partial)");
  EXPECT_EQ(written, 100'000u);
  EXPECT_EQ(fs::file_size(path + ".partial"), 100'000u);
  EXPECT_FALSE(fs::exists(path));
}

TEST(OutputFile, AWholeFileThatFailsLeavesNoPartialCopy) {
  const fs::path d = temp_dir("whole");
  const std::string path = (d / "suite.json").string();
  rlimit old{};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &old), 0);
  const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
  rlimit small = old;
  small.rlim_cur = 1000;
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
  const std::string error = error_of([&] { write_file_atomically(path, std::string(5000, 'j')); });
  setrlimit(RLIMIT_FSIZE, &old);
  std::signal(SIGXFSZ, old_handler);
  EXPECT_EQ(error.rfind(path + ": write failed: File too large", 0), 0u) << error;
  EXPECT_FALSE(fs::exists(path));
  EXPECT_FALSE(fs::exists(path + ".partial"));
}

TEST(OutputFile, AFullFileSystemFailsAtTheWriteNotOnlyAtCommit) {
  const fs::path d = temp_dir("full");
  // A 64 kB tmpfs in a mount namespace of this process's own.
  if (unshare(CLONE_NEWNS) != 0 || mount("none", "/", nullptr, MS_REC | MS_PRIVATE, nullptr) != 0 ||
      mount("tmpfs", d.c_str(), "tmpfs", 0, "size=65536") != 0)
    GTEST_SKIP() << "cannot mount a tmpfs here: " << std::strerror(errno);
  const std::string path = (d / "telemetry.csv").string();
  OutputFile f(path);
  int writes = 0;
  const std::string error = error_of([&] {
    for (; writes < 1000; ++writes) f.write(std::string(1000, 'z'));
  });
  EXPECT_LT(writes, 200);  // it stopped soon after the disk filled
  EXPECT_EQ(error.rfind(path + ": write failed: No space left on device (the ", 0), 0u) << error;
  EXPECT_LE(f.bytes_written(), 65536u);
  EXPECT_EQ(fs::file_size(path + ".partial"), f.bytes_written());
  EXPECT_FALSE(fs::exists(path));
  umount(d.c_str());
}

}  // namespace
}  // namespace hyperdog::sim
