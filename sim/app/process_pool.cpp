// The process pool: fork, wait with sigtimedwait, stop on a termination signal.

#include "sim/app/process_pool.hpp"

#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>

namespace hyperdog::sim {
namespace {

using Clock = std::chrono::steady_clock;

// Exit code of a child whose parent died before the child could ask for PDEATHSIG.
constexpr int kExitParentGone = 2;

// The child's function, behind noexcept: an exception ends the child in std::terminate
// instead of unwinding into the parent's code, which the child is a copy of.
int run_child(const std::function<int()>& child) noexcept {
  return child();
}

}  // namespace

int thread_count() {
  std::ifstream in("/proc/self/status");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("Threads:", 0) == 0) return std::stoi(line.substr(8));
  throw ProcessPoolError("cannot count this process's threads: no Threads: line in /proc/self/status");
}

ProcessPool::ProcessPool(size_t max_running) : max_running_(max_running) {
  sigemptyset(&wait_set_);
  for (int s : {SIGCHLD, SIGINT, SIGTERM, SIGHUP}) sigaddset(&wait_set_, s);
  // SIGCHLD gets a handler (it is never called: the signal stays blocked) so that an
  // inherited SIG_IGN cannot make the kernel reap the children for us.
  struct sigaction sa {};
  sa.sa_handler = [](int) {};
  sigaction(SIGCHLD, &sa, &old_chld_);
  sigprocmask(SIG_BLOCK, &wait_set_, &old_mask_);
}

ProcessPool::~ProcessPool() {
  stop_all();
  sigprocmask(SIG_SETMASK, &old_mask_, nullptr);
  sigaction(SIGCHLD, &old_chld_, nullptr);
}

bool ProcessPool::start(size_t id, const std::function<int()>& child, std::string& error) {
  if (full())
    throw ProcessPoolError("process pool: start() with " + std::to_string(max_running_) + " children running");
  if (const int threads = thread_count(); threads != 1)
    throw ProcessPoolError("cannot fork a child process: this process has " + std::to_string(threads) +
                           " threads, and a fork without exec is only safe with one");
  std::fflush(stdout);  // nothing buffered may be written twice
  std::fflush(stderr);
  const pid_t parent = getpid();
  // The child is a fork of this process without exec: it runs `child` on a copy of the
  // parent's memory. That is only safe because the parent has no other threads (checked
  // above: a lock another thread held at the fork would stay locked in the child forever)
  // and, in the suite, has simulated nothing (no physics or renderer state to inherit).
  const pid_t pid = fork();
  if (pid == 0) {
    // The child: stops if the parent dies, signals as the parent found them, then the function.
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (getppid() != parent) _exit(kExitParentGone);
    sigaction(SIGCHLD, &old_chld_, nullptr);
    sigprocmask(SIG_SETMASK, &old_mask_, nullptr);
    _exit(run_child(child));
  }
  if (pid < 0) {
    error = std::string("fork: ") + std::strerror(errno);
    return false;
  }
  running_.push_back({pid, id, Clock::now()});
  return true;
}

std::vector<ProcessPool::Done> ProcessPool::wait(int& signal) {
  sigset_t stop_set;
  sigemptyset(&stop_set);
  for (int s : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&stop_set, s);
  for (;;) {
    // A stop first: after Ctrl-C the children die of the same SIGINT, and are not crashes.
    const timespec now{0, 0};
    signal = sigtimedwait(&stop_set, nullptr, &now);
    if (signal > 0) return {};
    signal = 0;
    std::vector<Done> done;
    for (size_t i = 0; i < running_.size();) {
      int status = 0;
      if (waitpid(running_[i].pid, &status, WNOHANG) == running_[i].pid) {
        done.push_back(
            {running_[i].id, status, std::chrono::duration<double>(Clock::now() - running_[i].start).count()});
        running_.erase(running_.begin() + static_cast<std::ptrdiff_t>(i));
      } else {
        ++i;
      }
    }
    if (!done.empty()) return done;
    // Sleep until a child ends or we are told to stop; the timeout only bounds a lost wakeup.
    const timespec timeout{1, 0};
    const int s = sigtimedwait(&wait_set_, nullptr, &timeout);
    if (s == SIGINT || s == SIGTERM || s == SIGHUP) {
      signal = s;
      return {};
    }
  }
}

std::vector<ProcessPool::Done> ProcessPool::interrupt_all(int signal, std::chrono::milliseconds grace) {
  for (const Child& c : running_) kill(c.pid, signal);
  std::vector<Done> done;
  const Clock::time_point deadline = Clock::now() + grace;
  bool killed = false;
  while (!running_.empty()) {
    // Reap what has ended.
    for (size_t i = 0; i < running_.size();) {
      int status = 0;
      if (waitpid(running_[i].pid, &status, killed ? 0 : WNOHANG) == running_[i].pid) {
        done.push_back(
            {running_[i].id, status, std::chrono::duration<double>(Clock::now() - running_[i].start).count()});
        running_.erase(running_.begin() + static_cast<std::ptrdiff_t>(i));
      } else {
        ++i;
      }
    }
    if (running_.empty() || killed) break;
    // Wait for the next SIGCHLD; past the grace, or at another stop signal, SIGKILL the rest.
    const auto left = std::chrono::duration_cast<std::chrono::nanoseconds>(deadline - Clock::now());
    int s = -1;
    if (left.count() > 0) {
      const timespec timeout{static_cast<time_t>(left.count() / 1000000000),
                             static_cast<long>(left.count() % 1000000000)};
      s = sigtimedwait(&wait_set_, nullptr, &timeout);
    }
    if (left.count() <= 0 || s == SIGINT || s == SIGTERM || s == SIGHUP) {
      for (const Child& c : running_) kill(c.pid, SIGKILL);
      killed = true;
    }
  }
  return done;
}

void ProcessPool::stop_all() {
  for (const Child& c : running_) kill(c.pid, SIGTERM);
  for (const Child& c : running_) {
    int status = 0;
    waitpid(c.pid, &status, 0);
  }
  running_.clear();
}

}  // namespace hyperdog::sim
