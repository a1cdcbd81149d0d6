// hyperdog suite: scenario files, each run as `hyperdog run` in its own child process, at
// most --jobs at once; a table, suite.json and JUnit at the end.

#include <fcntl.h>
#include <sched.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "render/options.hpp"
#include "sim/app/commands.hpp"
#include "sim/app/junit.hpp"
#include "sim/app/suite_report.hpp"
#include "sim/scenario/scenario.hpp"

namespace hyperdog::sim {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr size_t kLogTailLines = 20;  // run.log lines kept for an error

// One scenario file of the selection.
struct Item {
  std::string file;   // as given (or the folder joined with the file name)
  std::string name;   // the scenario's name; the file stem if it does not parse
  std::string error;  // why it cannot run; empty: it can
};

// "K/N" with 1 <= K <= N.
void parse_shard(const std::string& s, int& k, int& n) {
  const size_t slash = s.find('/');
  const auto number = [](std::string_view v, int& out) {
    const auto r = std::from_chars(v.data(), v.data() + v.size(), out);
    return !v.empty() && r.ec == std::errc() && r.ptr == v.data() + v.size();
  };
  if (slash == std::string::npos || !number(std::string_view(s).substr(0, slash), k) ||
      !number(std::string_view(s).substr(slash + 1), n))
    throw SuiteError("--shard '" + s + "': must be K/N, e.g. 1/4");
  if (n < 1 || k < 1 || k > n) throw SuiteError("--shard " + s + ": needs 1 <= K <= N");
}

// A name that can be a folder under --out.
bool folder_name_ok(const std::string& n) {
  return !n.empty() && n != "." && n != ".." && n.find('/') == std::string::npos && n.find('\0') == std::string::npos;
}

// Folders contribute their *.yaml and *.yml files (sorted by name, not recursive), files
// themselves. Each is parsed now for its name; the list is sorted by name.
std::vector<Item> collect(const std::vector<std::string>& inputs) {
  std::vector<Item> items;
  for (const std::string& in : inputs) {
    std::error_code ec;
    if (fs::is_directory(in, ec)) {
      std::vector<fs::path> files;
      for (const fs::directory_entry& e : fs::directory_iterator(in, ec)) {
        const std::string ext = e.path().extension().string();
        if ((ext == ".yaml" || ext == ".yml") && e.is_regular_file(ec)) files.push_back(e.path());
      }
      if (ec) throw SuiteError(in + ": cannot list the folder: " + ec.message());
      std::sort(files.begin(), files.end(), [](const fs::path& a, const fs::path& b) { return a.filename() < b.filename(); });
      if (files.empty()) throw SuiteError(in + ": no scenario files (*.yaml, *.yml) in this folder");
      for (const fs::path& f : files) items.push_back({f.string(), "", ""});
    } else if (fs::exists(in, ec)) {
      items.push_back({in, "", ""});
    } else {
      throw SuiteError(in + ": no such file or folder");
    }
  }
  if (items.empty()) throw SuiteError("no scenario files given");
  // Parse every file: its name, and bad files reported before anything runs.
  for (Item& it : items) {
    it.name = fs::path(it.file).stem().string();
    try {
      it.name = load_scenario(it.file).name;
      if (!folder_name_ok(it.name)) it.error = it.file + ": name '" + it.name + "' cannot be an output folder name";
    } catch (const std::exception& e) {
      it.error = e.what();
    }
  }
  // Sorted by name; a name twice would share an output folder.
  std::stable_sort(items.begin(), items.end(), [](const Item& a, const Item& b) { return a.name < b.name; });
  for (size_t i = 1; i < items.size(); ++i) {
    const Item &a = items[i - 1], &b = items[i];
    if (a.name != b.name) continue;
    std::error_code ec;
    if (fs::equivalent(a.file, b.file, ec)) throw SuiteError(b.file + ": the same scenario file given twice");
    throw SuiteError("duplicate scenario name '" + a.name + "': " + a.file + " and " + b.file +
                     " (their output folders would collide; give one another `name:`)");
  }
  return items;
}

int default_jobs() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) == 0 && CPU_COUNT(&set) > 0) return CPU_COUNT(&set);
  return std::max(1u, std::thread::hardware_concurrency());
}

std::string shortest(double d) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, d);
  return std::string(buf, r.ptr);
}

// The last lines of a file.
std::string tail_lines(const fs::path& p, size_t n) {
  std::ifstream in(p, std::ios::binary);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) {
    lines.push_back(line);
    if (lines.size() > n) lines.erase(lines.begin());
  }
  std::string out;
  for (const std::string& l : lines) out += l + "\n";
  return out;
}

// A run's one-line error: its last "error: " line, else its last line.
std::string error_line(const std::string& log, int code) {
  std::istringstream in(log);
  std::string last, last_error;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("error: ", 0) == 0) last_error = line.substr(7);
    if (!line.empty()) last = line;
  }
  if (!last_error.empty()) return last_error;
  return "exit code " + std::to_string(code) + (last.empty() ? "" : ": " + last);
}

// The verdict of a run that exited with 0 or 1, from its summary.json.
void read_summary(const fs::path& path, int code, SuiteRow& row) {
  try {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error("cannot open the file");
    const nlohmann::json s = nlohmann::json::parse(in);
    const bool passed = s.at("passed").get<bool>();
    row.sim_time_s = s.at("sim_time_s").get<double>();
    const nlohmann::json& expectations = s.at("expectations");
    if (!expectations.is_array()) throw std::runtime_error("expectations: not an array");
    for (const nlohmann::json& e : expectations)
      if (!e.at("passed").get<bool>()) row.failures.push_back({e.at("name").get<std::string>(), e.at("reason").get<std::string>()});
    if (passed != (code == kExitOk)) {
      row.error = "exit code " + std::to_string(code) + " but summary.json says passed: " + (passed ? "true" : "false");
      return;
    }
    row.outcome = passed ? Outcome::kPass : Outcome::kFail;
  } catch (const std::exception& e) {  // nlohmann::json::exception, or the two above
    row.error = "exit code " + std::to_string(code) + " without a readable " + path.string() + ": " + e.what();
  }
}

// One run in a child process: `hyperdog run FILE --out OUT/<name>` as a fork of this process
// (no exec: loading the binary's shared libraries again would cost more than a short run),
// stdout and stderr in OUT/<name>/run.log. Returns the exit code.
int run_child(const RunArgs& run, const std::string& log) {
  const int null = open("/dev/null", O_RDONLY);
  const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (null < 0 || fd < 0 || dup2(null, 0) < 0 || dup2(fd, 1) < 0 || dup2(fd, 2) < 0) return kExitBadInput;
  close(null);
  close(fd);
  std::printf("$ hyperdog run %s --out %s", run.scenario.c_str(), run.out_dir.c_str());
  if (run.video.wanted())
    std::printf(" --video %s --camera %s --fps %s --width %d --height %d", run.video.video_path.c_str(),
                run.video.render.camera.c_str(), shortest(run.video.render.fps).c_str(), run.video.render.width,
                run.video.render.height);
  std::printf("\n");
  int code = kExitBadInput;
  try {
    code = run_command(run);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
  }
  std::fflush(stdout);
  std::fflush(stderr);
  return code;
}

// The child processes, at most --jobs at once.
class Pool {
 public:
  Pool(bool video, const render::RenderOptions& render) : video_(video), render_(render) {
    sigemptyset(&wait_set_);
    for (int s : {SIGCHLD, SIGINT, SIGTERM, SIGHUP}) sigaddset(&wait_set_, s);
    // SIGCHLD gets a handler (it is never called: the signal stays blocked) so that an
    // inherited SIG_IGN cannot make the kernel reap the children for us.
    struct sigaction sa {};
    sa.sa_handler = [](int) {};
    sigaction(SIGCHLD, &sa, &old_chld_);
    sigprocmask(SIG_BLOCK, &wait_set_, &old_mask_);
  }
  ~Pool() {
    sigprocmask(SIG_SETMASK, &old_mask_, nullptr);
    sigaction(SIGCHLD, &old_chld_, nullptr);
  }

  /// Starts a run; false (and row.error set) if it could not start.
  bool start(const Item& item, const fs::path& out, SuiteRow& row, size_t row_index) {
    std::error_code ec;
    fs::create_directories(out, ec);
    if (!fs::is_directory(out)) {
      row.error = out.string() + ": cannot create the output folder" + (ec ? ": " + ec.message() : "");
      return false;
    }
    for (const char* f : {"summary.json", "telemetry.csv", "video.mp4"}) fs::remove(out / f, ec);  // no stale outputs
    RunArgs run;
    run.scenario = item.file;
    run.out_dir = out.string();
    if (video_) {
      run.video.video_path = (out / "video.mp4").string();
      run.video.render = render_;
    }
    std::fflush(stdout);  // nothing buffered may be written twice
    std::fflush(stderr);
    const pid_t parent = getpid();
    const pid_t pid = fork();
    if (pid == 0) {
      // The child: stops if the suite dies, signals as the suite found them, then the run.
      prctl(PR_SET_PDEATHSIG, SIGTERM);
      if (getppid() != parent) _exit(kExitBadInput);
      sigaction(SIGCHLD, &old_chld_, nullptr);
      sigprocmask(SIG_SETMASK, &old_mask_, nullptr);
      _exit(run_child(run, (out / "run.log").string()));
    }
    if (pid < 0) {
      row.error = std::string("cannot start the run: fork: ") + std::strerror(errno);
      return false;
    }
    running_.push_back({pid, row_index, Clock::now()});
    return true;
  }

  size_t running() const { return running_.size(); }

  struct Done {
    size_t row_index;
    int status;         // waitpid's
    double wall_time_s;
  };
  /// Waits until a run ends (returns them) or a termination signal arrives (returns it in
  /// `signal`, nothing ended).
  std::vector<Done> wait(int& signal) {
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
          done.push_back({running_[i].row_index, status,
                          std::chrono::duration<double>(Clock::now() - running_[i].start).count()});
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

  /// Terminates and reaps every running child.
  void kill_all() {
    for (const Child& c : running_) kill(c.pid, SIGTERM);
    for (const Child& c : running_) {
      int status = 0;
      waitpid(c.pid, &status, 0);
    }
    running_.clear();
  }

 private:
  struct Child {
    pid_t pid;
    size_t row_index;
    Clock::time_point start;
  };
  bool video_;                      // OUT/<name>/video.mp4 for every run
  render::RenderOptions render_;
  std::vector<Child> running_;
  sigset_t wait_set_{}, old_mask_{};
  struct sigaction old_chld_ {};
};

// The verdict of a finished run.
void finish(int status, const fs::path& out, SuiteRow& row) {
  row.log_tail = tail_lines(out / "run.log", kLogTailLines);
  if (WIFSIGNALED(status)) {
    row.signal = WTERMSIG(status);
    row.error = "crashed: signal " + std::to_string(row.signal) + " (" + strsignal(row.signal) + ")";
    return;
  }
  row.exit_code = WEXITSTATUS(status);
  if (row.exit_code == kExitOk || row.exit_code == kExitFailed) read_summary(out / "summary.json", row.exit_code, row);
  else row.error = error_line(row.log_tail, row.exit_code);
  if (row.outcome != Outcome::kError) row.log_tail.clear();
}

void print_progress(size_t done, size_t total, size_t name_width, const SuiteRow& row) {
  const int digits = static_cast<int>(std::to_string(total).size());
  const char* result = row.outcome == Outcome::kPass ? "PASS" : (row.outcome == Outcome::kFail ? "FAIL" : "ERROR");
  std::fprintf(stderr, "[%*zu/%zu] %-5s %-*s", digits, done, total, result, static_cast<int>(name_width), row.name.c_str());
  if (row.outcome != Outcome::kError || row.exit_code >= 0 || row.signal != 0)
    std::fprintf(stderr, " %6.1f s in %.2f s", row.sim_time_s, row.wall_time_s);
  const std::string why = first_reason(row);
  if (!why.empty()) std::fprintf(stderr, "  %s", why.c_str());
  std::fprintf(stderr, "\n");
}

}  // namespace

int suite_command(const SuiteArgs& args) {
  try {
    // Arguments and the selection: every problem here stops the suite before any run.
    int shard_k = 1, shard_n = 1;
    parse_shard(args.shard, shard_k, shard_n);
    render::validate(args.render);
    const std::vector<Item> all = collect(args.inputs);
    std::vector<size_t> mine;
    for (size_t i = 0; i < all.size(); ++i)
      if (static_cast<int>(i % static_cast<size_t>(shard_n)) == shard_k - 1) mine.push_back(i);
    const int jobs = std::max(1, std::min<int>(args.jobs > 0 ? args.jobs : default_jobs(), static_cast<int>(mine.size())));

    // Outputs: the folder, no stale suite.json, a writable JUnit path.
    std::error_code ec;
    const fs::path out_dir = args.out_dir;
    fs::create_directories(out_dir, ec);
    if (!fs::is_directory(out_dir)) throw SuiteError(args.out_dir + ": cannot create the output folder");
    fs::remove(out_dir / "suite.json", ec);
    if (!args.junit_path.empty() && !std::ofstream(args.junit_path, std::ios::trunc))
      throw SuiteError(args.junit_path + ": cannot write the JUnit file");

    SuiteReport report;
    report.shard_index = shard_k;
    report.shard_count = shard_n;
    report.selection_size = static_cast<int64_t>(all.size());
    report.jobs = jobs;
    size_t name_width = 0;
    for (size_t i : mine) {
      SuiteRow row;
      row.index = static_cast<int64_t>(i);
      row.name = all[i].name;
      row.file = all[i].file;
      report.rows.push_back(row);
      name_width = std::max(name_width, row.name.size());
    }
    std::fprintf(stderr, "suite: %zu scenario%s", mine.size(), mine.size() == 1 ? "" : "s");
    if (shard_n > 1) std::fprintf(stderr, " (shard %d/%d of %zu)", shard_k, shard_n, all.size());
    std::fprintf(stderr, ", %d job%s, outputs in %s/\n", jobs, jobs == 1 ? "" : "s", args.out_dir.c_str());

    // The run loop: keep `jobs` children busy; bad scenarios are done at once.
    size_t done = 0;
    const auto t0 = Clock::now();
    Pool pool(args.video, args.render);
    size_t next = 0;
    int stop_signal = 0;
    while (next < report.rows.size() || pool.running() > 0) {
      while (pool.running() < static_cast<size_t>(jobs) && next < report.rows.size()) {
        const size_t r = next++;
        SuiteRow& row = report.rows[r];
        const Item& item = all[static_cast<size_t>(row.index)];
        if (!item.error.empty()) {
          row.error = item.error;
          print_progress(++done, report.rows.size(), name_width, row);
          continue;
        }
        if (!pool.start(item, out_dir / row.name, row, r)) print_progress(++done, report.rows.size(), name_width, row);
      }
      if (pool.running() == 0) continue;
      for (const Pool::Done& d : pool.wait(stop_signal)) {
        SuiteRow& row = report.rows[d.row_index];
        row.wall_time_s = d.wall_time_s;
        finish(d.status, out_dir / row.name, row);
        print_progress(++done, report.rows.size(), name_width, row);
      }
      if (stop_signal != 0) break;
    }
    if (stop_signal != 0) {
      const size_t killed = pool.running();
      pool.kill_all();
      std::fprintf(stderr, "interrupted (%s): stopped %zu running scenario%s, %zu of %zu finished; no suite.json written\n",
                   strsignal(stop_signal), killed, killed == 1 ? "" : "s", done, report.rows.size());
      return 128 + stop_signal;
    }
    report.wall_time_s = std::chrono::duration<double>(Clock::now() - t0).count();

    // Outputs and the table.
    write_suite_json(report, (out_dir / "suite.json").string());
    if (!args.junit_path.empty()) write_junit(report, args.junit_path);
    print_table(report, stdout);
    return exit_code_of(report);
  } catch (const SuiteError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
  } catch (const render::RenderError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
  }
  return kExitBadInput;
}

}  // namespace hyperdog::sim
