#pragma once
// Child processes that are forks of this one, without exec: each runs a function and exits
// with its return value; at most N run at once; SIGINT, SIGTERM and SIGHUP are taken by wait()
// and can be passed on to the children (interrupt_all).

#include <signal.h>
#include <sys/types.h>

#include <chrono>
#include <cstddef>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace hyperdog::sim {

/// The pool cannot fork safely (this process has other threads) or was misused.
class ProcessPoolError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// This process's number of threads (the `Threads:` line of /proc/self/status). Throws
/// ProcessPoolError if it cannot be read.
int thread_count();

class ProcessPool {
 public:
  /// While the pool lives, SIGCHLD, SIGINT, SIGTERM and SIGHUP are blocked: wait() takes
  /// them with sigtimedwait. The children start with the mask and SIGCHLD action as found.
  explicit ProcessPool(size_t max_running);
  /// Stops the children still running, then restores the signal mask and SIGCHLD action.
  ~ProcessPool();
  ProcessPool(const ProcessPool&) = delete;
  ProcessPool& operator=(const ProcessPool&) = delete;

  size_t running() const { return running_.size(); }
  /// max_running children are running: start() must wait for one to end.
  bool full() const { return running_.size() >= max_running_; }

  /// Forks a child that runs `child` and exits with its return value (an exception from it
  /// terminates the child; it never returns into the parent's code). The child gets SIGTERM
  /// if this process dies. `id` names the child in wait()'s results. Returns false, with
  /// `error` set ("fork: <reason>"), if fork fails. Throws ProcessPoolError if the pool is full or this process
  /// has more than one thread (see start()'s body: a fork without exec needs a single thread).
  bool start(size_t id, const std::function<int()>& child, std::string& error);

  struct Done {
    size_t id;           // as given to start()
    int status;          // waitpid's: WIFEXITED/WEXITSTATUS, WIFSIGNALED/WTERMSIG
    double wall_time_s;  // start() to reaped
  };
  /// Waits until children end (returns them) or SIGINT, SIGTERM or SIGHUP arrives (returns
  /// it in `signal` and nothing else; the children keep running). `signal` is 0 otherwise.
  std::vector<Done> wait(int& signal);

  /// Passes `signal` on to every running child and waits for them to end, at most `grace`
  /// (then, or at another SIGINT, SIGTERM or SIGHUP, SIGKILL); returns them all.
  std::vector<Done> interrupt_all(int signal, std::chrono::milliseconds grace);

  /// Sends SIGTERM to every running child and reaps them all.
  void stop_all();

 private:
  struct Child {
    pid_t pid;
    size_t id;
    std::chrono::steady_clock::time_point start;
  };
  size_t max_running_;
  std::vector<Child> running_;
  sigset_t wait_set_{}, old_mask_{};
  struct sigaction old_chld_ {};
};

}  // namespace hyperdog::sim
