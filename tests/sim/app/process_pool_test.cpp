// Tests of sim/app/process_pool: children forked with a function, at most N at once, their
// exit codes and signals collected; a stop signal ends them all; no fork with a second thread.

#include "sim/app/process_pool.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <functional>
#include <future>
#include <stdexcept>
#include <thread>

namespace hyperdog::sim {
namespace {

std::function<int()> exits_with(int code) {
  return [code] { return code; };
}

// Every child until the pool is empty, by id.
std::vector<ProcessPool::Done> wait_all(ProcessPool& pool) {
  std::vector<ProcessPool::Done> all;
  while (pool.running() > 0) {
    int signal = 0;
    for (const ProcessPool::Done& d : pool.wait(signal)) all.push_back(d);
    EXPECT_EQ(signal, 0);
    if (signal != 0) break;
  }
  std::sort(all.begin(), all.end(), [](const auto& a, const auto& b) { return a.id < b.id; });
  return all;
}

TEST(ProcessPool, ForksChildrenAndCollectsExitCodesAndSignals) {
  ASSERT_EQ(thread_count(), 1);
  ProcessPool pool(2);
  std::string error;
  // The child's memory is a copy: what it changes, the parent never sees.
  int touched = 0;
  const auto touch = [&] {
    touched = 1;
    return 0;
  };
  const auto crash = [] {
    raise(SIGKILL);
    return 0;
  };
  ASSERT_TRUE(pool.start(0, touch, error)) << error;
  ASSERT_TRUE(pool.start(1, exits_with(3), error)) << error;
  EXPECT_TRUE(pool.full());
  EXPECT_THROW(pool.start(2, exits_with(0), error), ProcessPoolError);
  std::vector<ProcessPool::Done> done = wait_all(pool);
  ASSERT_TRUE(pool.start(2, crash, error)) << error;
  ASSERT_TRUE(pool.start(3, exits_with(42), error)) << error;
  for (const ProcessPool::Done& d : wait_all(pool)) done.push_back(d);
  EXPECT_EQ(touched, 0);
  ASSERT_EQ(done.size(), 4u);
  for (size_t i = 0; i < done.size(); ++i) {
    EXPECT_EQ(done[i].id, i);
    EXPECT_GE(done[i].wall_time_s, 0.0);
  }
  EXPECT_TRUE(WIFEXITED(done[0].status) && WEXITSTATUS(done[0].status) == 0);
  EXPECT_TRUE(WIFEXITED(done[1].status) && WEXITSTATUS(done[1].status) == 3);
  EXPECT_TRUE(WIFSIGNALED(done[2].status) && WTERMSIG(done[2].status) == SIGKILL);
  EXPECT_TRUE(WIFEXITED(done[3].status) && WEXITSTATUS(done[3].status) == 42);
  EXPECT_EQ(pool.running(), 0u);
}

TEST(ProcessPool, AnExceptionEndsTheChildNotTheParentsCode) {
  ProcessPool pool(1);
  std::string error;
  const auto throws = []() -> int {
    const rlimit no_core{0, 0};  // the abort leaves no core file
    setrlimit(RLIMIT_CORE, &no_core);
    throw std::runtime_error("from the child");
  };
  ASSERT_TRUE(pool.start(0, throws, error)) << error;
  const std::vector<ProcessPool::Done> done = wait_all(pool);
  ASSERT_EQ(done.size(), 1u);
  EXPECT_TRUE(WIFSIGNALED(done[0].status) && WTERMSIG(done[0].status) == SIGABRT) << done[0].status;
}

TEST(ProcessPool, StopSignalStopsEveryChild) {
  ProcessPool pool(3);
  std::string error;
  const auto sleep_forever = [] {
    pause();
    return 0;
  };
  for (size_t i = 0; i < 3; ++i) ASSERT_TRUE(pool.start(i, sleep_forever, error)) << error;
  // SIGTERM to this process: blocked while the pool lives, taken by wait().
  raise(SIGTERM);
  int signal = 0;
  EXPECT_TRUE(pool.wait(signal).empty());
  EXPECT_EQ(signal, SIGTERM);
  EXPECT_EQ(pool.running(), 3u);
  pool.stop_all();
  EXPECT_EQ(pool.running(), 0u);
  EXPECT_EQ(waitpid(-1, nullptr, WNOHANG), -1);  // all reaped: no child left
}

// A child that handles SIGINT ends as it chooses (exit 130); one that ignores it is killed
// when the grace is over.
volatile std::sig_atomic_t g_child_interrupted = 0;

TEST(ProcessPool, InterruptPassesTheSignalOnAndWaitsThenKills) {
  ProcessPool pool(2);
  std::string error;
  int ready[2];
  ASSERT_EQ(pipe(ready), 0);
  const auto handles = [&] {
    std::signal(SIGINT, [](int) { g_child_interrupted = 1; });
    const char c = 'h';
    if (write(ready[1], &c, 1) != 1) return 1;
    while (!g_child_interrupted) pause();
    return 128 + SIGINT;
  };
  const auto ignores = [&] {
    std::signal(SIGINT, SIG_IGN);
    const char c = 'i';
    if (write(ready[1], &c, 1) != 1) return 1;
    for (;;) pause();
    return 0;
  };
  ASSERT_TRUE(pool.start(0, handles, error)) << error;
  ASSERT_TRUE(pool.start(1, ignores, error)) << error;
  char buf[2];
  ASSERT_EQ(read(ready[0], buf, 1) + read(ready[0], buf + 1, 1), 2);  // both set up
  std::vector<ProcessPool::Done> done = pool.interrupt_all(SIGINT, std::chrono::milliseconds(300));
  close(ready[0]);
  close(ready[1]);
  EXPECT_EQ(pool.running(), 0u);
  ASSERT_EQ(done.size(), 2u);
  std::sort(done.begin(), done.end(), [](const auto& a, const auto& b) { return a.id < b.id; });
  EXPECT_TRUE(WIFEXITED(done[0].status) && WEXITSTATUS(done[0].status) == 130) << done[0].status;
  EXPECT_TRUE(WIFSIGNALED(done[1].status) && WTERMSIG(done[1].status) == SIGKILL) << done[1].status;
  EXPECT_EQ(waitpid(-1, nullptr, WNOHANG), -1);  // all reaped
}

TEST(ProcessPool, RefusesToForkWithASecondThread) {
  ProcessPool pool(1);
  std::promise<void> release;
  std::thread other([f = release.get_future()]() mutable { f.wait(); });
  EXPECT_EQ(thread_count(), 2);
  std::string error;
  try {
    pool.start(0, exits_with(0), error);
    ADD_FAILURE() << "forked with two threads";
  } catch (const ProcessPoolError& e) {
    EXPECT_EQ(std::string(e.what()),
              "cannot fork a child process: this process has 2 threads, and a fork without exec is only safe with one");
  }
  EXPECT_EQ(pool.running(), 0u);
  release.set_value();
  other.join();
  // One thread again (the kernel counts a joined thread until it is released): the pool forks.
  for (int i = 0; i < 1000 && thread_count() != 1; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  ASSERT_EQ(thread_count(), 1);
  ASSERT_TRUE(pool.start(0, exits_with(0), error)) << error;
  const std::vector<ProcessPool::Done> done = wait_all(pool);
  ASSERT_EQ(done.size(), 1u);
  EXPECT_TRUE(WIFEXITED(done[0].status) && WEXITSTATUS(done[0].status) == 0);
}

}  // namespace
}  // namespace hyperdog::sim
