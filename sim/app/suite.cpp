// hyperdog suite: scenario files, each run as `hyperdog run` in its own child process, at
// most --jobs at once; a table, suite.json and JUnit at the end.

#include <fcntl.h>
#include <sched.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <thread>

#include "render/options.hpp"
#include "sim/app/build_info.hpp"
#include "sim/app/commands.hpp"
#include "sim/app/junit.hpp"
#include "sim/app/launch_order.hpp"
#include "sim/app/process_pool.hpp"
#include "sim/app/report_html.hpp"
#include "sim/app/suite_report.hpp"
#include "sim/model/loaded_model.hpp"
#include "sim/run/output_file.hpp"
#include "sim/scenario/scenario.hpp"

namespace hyperdog::sim {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr size_t kLogTailLines = 20;  // run.log lines kept for an error
// How long interrupted runs get to finish their step and write their outputs before SIGKILL.
constexpr std::chrono::seconds kStopGrace{10};

// One scenario file of the selection.
struct Item {
  std::string file;              // as given (or the folder joined with the file name)
  std::string name;              // the scenario's name; the file stem if it does not parse
  std::string error;             // why it cannot run; empty: it can
  std::optional<uint64_t> seed;  // the scenario's own `seed`; none if it does not parse
  std::string drive;             // "controller", "servo hold", "PD hold"; empty if it does not parse
  double steps = 0.0;            // physics steps of one run (duration / timestep); 0 if it does not parse
  bool imu_drift = false;        // a drifting IMU: the twin's board estimate drifts (not with the firmware)
  bool pwm_phase = false;        // a randomize.pwm_phase_ms range: the firmware sets its own phase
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
      for (fs::directory_iterator it(in, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string ext = it->path().extension().string();
        std::error_code file_ec;  // a file that cannot be checked is not a scenario
        if ((ext == ".yaml" || ext == ".yml") && it->is_regular_file(file_ec)) files.push_back(it->path());
      }
      if (ec) throw SuiteError(in + ": cannot list the folder: " + ec.message());
      std::sort(files.begin(), files.end(),
                [](const fs::path& a, const fs::path& b) { return a.filename() < b.filename(); });
      if (files.empty()) throw SuiteError(in + ": no scenario files (*.yaml, *.yml) in this folder");
      for (const fs::path& f : files) items.push_back({f.string(), "", "", std::nullopt, ""});
    } else if (fs::exists(in, ec)) {
      items.push_back({in, "", "", std::nullopt, ""});
    } else {
      throw SuiteError(in + ": no such file or folder");
    }
  }
  if (items.empty()) throw SuiteError("no scenario files given");
  // Parse every file: its name, and bad files reported before anything runs.
  for (Item& it : items) {
    it.name = fs::path(it.file).stem().string();
    try {
      const Scenario s = load_scenario(it.file);
      it.name = s.name;
      it.seed = s.seed;
      it.steps = s.duration_s / s.timestep_s;
      for (const ImuFault& f : s.disturbances.imu_faults)
        it.imu_drift = it.imu_drift || f.kind == ImuFault::Kind::kDrift;
      for (const RandomRange& r : s.randomize.ranges) it.pwm_phase = it.pwm_phase || r.name == "pwm_phase_ms";
      // A hold is the servo models' with a <twin> element and actuator models, else a PD.
      it.drive = s.drive == Drive::kController                        ? "controller"
                 : s.actuator_models && load_model(s.model_path).twin ? "servo hold"
                                                                      : "PD hold";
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

// The summary.json of each run folder in an output folder (OUT/<name>/ and
// OUT/<name>/seed-<s>/), sorted: another run's results.
std::vector<fs::path> earlier_summaries(const fs::path& out) {
  std::vector<fs::path> found;
  const auto summary_in = [&found](const fs::path& dir) {
    std::error_code e;
    if (fs::exists(dir / "summary.json", e)) found.push_back(dir / "summary.json");
  };
  std::error_code ec;
  for (fs::directory_iterator it(out, ec), end; !ec && it != end; it.increment(ec)) {
    std::error_code e;
    if (!it->is_directory(e)) continue;
    summary_in(it->path());
    for (fs::directory_iterator sub(it->path(), e), sub_end; !e && sub != sub_end; sub.increment(e)) {
      std::error_code d;
      if (sub->path().filename().string().rfind("seed-", 0) == 0 && sub->is_directory(d)) summary_in(sub->path());
    }
  }
  std::sort(found.begin(), found.end());
  return found;
}

// Refuses an output folder that holds another run's results (a suite.json, a run's
// summary.json), unless --force.
void check_out_dir_free(const SuiteArgs& args) {
  if (args.force) return;
  const fs::path out = args.out_dir;
  std::error_code ec;
  const bool suite_json = fs::exists(out / "suite.json", ec);
  const std::vector<fs::path> summaries = earlier_summaries(out);
  if (!suite_json && summaries.empty()) return;
  std::string what = suite_json ? (out / "suite.json").string() : "";
  if (!summaries.empty())
    what += std::string(suite_json ? " and " : "") + std::to_string(summaries.size()) + " run summar" +
            (summaries.size() == 1 ? "y" : "ies") + " (" + summaries.front().string() +
            (summaries.size() > 1 ? ", ..." : "") + ")";
  throw SuiteError(args.out_dir + ": already holds another run's results: " + what +
                   "; give --force to replace them, or choose another --out");
}

// Removes a run folder's outputs of an earlier run.
void remove_stale_outputs(const fs::path& out) {
  std::error_code ec;
  for (const char* f : {"summary.json", "summary.json.partial", "telemetry.csv", "telemetry.csv.partial", "video.mp4",
                        "run.mcap", "run.mcap.partial"})
    fs::remove(out / f, ec);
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
  if (last.empty())
    return "exit code " + std::to_string(code) + "; run.log is empty (is its folder full or unwritable?)";
  return "exit code " + std::to_string(code) + ": " + last;
}

// The verdict of a run that wrote a summary.json (exit code 0, 1, 3 or 128 + a signal): its
// status and expectations; the exit code must agree with them.
void read_summary(const fs::path& path, int code, SuiteRow& row) {
  row.metrics.clear();
  try {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error("cannot open the file");
    const nlohmann::json s = nlohmann::json::parse(in);
    const bool passed = s.at("passed").get<bool>();
    const std::string status = s.at("status").get<std::string>();
    row.sim_time_s = s.at("sim_time_s").get<double>();
    const nlohmann::json& expectations = s.at("expectations");
    if (!expectations.is_array()) throw std::runtime_error("expectations: not an array");
    // Provenance and protection events (a summary without them: none recorded).
    row.model = s.at("model").get<std::string>();
    if (const auto pv = s.find("provenance"); pv != s.end()) {
      row.model_sha256 = pv->at("model_sha256").get<std::string>();
      row.drive = pv->at("drive").get<std::string>();
    }
    if (const auto pa = s.find("parameters"); pa != s.end()) {
      row.params_sha256 = pa->at("sha256").get<std::string>();
      row.params_overrides = pa->at("overrides").dump();
    }
    if (const auto ev = s.find("events"); ev != s.end()) {
      if (!ev->is_array()) throw std::runtime_error("events: not an array");
      row.events = static_cast<int64_t>(ev->size()) + s.value("events_dropped", int64_t{0});
      if (!ev->empty()) row.first_event = ev->front().at("message").get<std::string>();
    }
    if (status == "diverged" || status == "interrupted") {
      const nlohmann::json& stop = s.at(status == "diverged" ? "divergence" : "interruption");
      const int expected = status == "diverged" ? kExitDiverged : 128 + stop.at("signal").get<int>();
      if (code != expected) {
        row.error = "exit code " + std::to_string(code) + " but summary.json says status: " + status;
        return;
      }
      row.outcome = status == "diverged" ? Outcome::kDiverged : Outcome::kInterrupted;
      row.error = stop.at("reason").get<std::string>();
      return;
    }
    if (status != "completed") throw std::runtime_error("status: '" + status + "' is not a status");
    for (const nlohmann::json& e : expectations) {
      if (!e.at("passed").get<bool>())
        row.failures.push_back({e.at("name").get<std::string>(), e.at("reason").get<std::string>()});
      const nlohmann::json& value = e.at("value");  // null: none measured
      row.metrics.push_back({e.at("name").get<std::string>(), e.at("metric").get<std::string>(),
                             e.at("unit").get<std::string>(),
                             value.is_null() ? std::numeric_limits<double>::quiet_NaN() : value.get<double>(),
                             e.at("passed").get<bool>()});
    }
    if (passed != (code == kExitOk) || (code != kExitOk && code != kExitFailed)) {
      row.error = "exit code " + std::to_string(code) + " but summary.json says passed: " + (passed ? "true" : "false");
      return;
    }
    row.outcome = passed ? Outcome::kPass : Outcome::kFail;
  } catch (const std::exception& e) {  // nlohmann::json::exception, or the ones above
    row.error = "exit code " + std::to_string(code) + " without a readable " + path.string() + ": " + e.what();
  }
}

// Why the firmware in the loop cannot run this scenario (empty: it can).
std::string firmware_skip_reason(const Item& item) {
  // The firmware runs the controller drive only.
  if (item.drive != "controller")
    return "the firmware runs only the controller drive (a gamepad section); this scenario's is " + item.drive;
  // A drifting IMU drifts the twin's board attitude estimate, its gyro and accelerometer stay
  // true; the firmware runs its own filter on the emulated MPU-9250's readings.
  if (item.imu_drift)
    return "an IMU drift fault drifts the twin's board attitude estimate (gyro and accelerometer stay true); the "
           "firmware in the loop runs its own attitude filter on the emulated MPU-9250";
  // A scenario that draws its PWM phase: the firmware in the loop has its own frame.
  if (item.pwm_phase)
    return "the scenario draws its PWM frame's phase (randomize.pwm_phase_ms); the firmware in the loop sets its own";
  return "";
}

// One run in a child process: `hyperdog run FILE --out OUT/<name>` as a fork of this process
// (no exec: starting the binary again, its 19 shared libraries loaded and relocated, costs
// about 11 ms of CPU per run, sim/README.md "What a run loads"),
// stdout and stderr in OUT/<name>/run.log. Returns the exit code.
int run_child(const RunArgs& run, const std::string& log) {
  const int null = open("/dev/null", O_RDONLY);
  const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (null < 0 || fd < 0 || dup2(null, 0) < 0 || dup2(fd, 1) < 0 || dup2(fd, 2) < 0) return kExitBadInput;
  close(null);
  close(fd);
  // Line by line into the log, so a run that is killed leaves every line it printed.
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  std::printf("$ hyperdog run %s --out %s", run.scenario.c_str(), run.out_dir.c_str());
  if (run.seed) std::printf(" --seed %llu", static_cast<unsigned long long>(*run.seed));
  if (run.firmware) std::printf(" --firmware");
  if (!run.params_file.empty()) std::printf(" --params %s", run.params_file.c_str());
  if (!run.contact_model.empty()) std::printf(" --contact-model %s", run.contact_model.c_str());
  if (run.draw_pwm_phase) std::printf(" --draw-pwm-phase");
  if (!run.mcap_path.empty())
    std::printf(" --mcap %s --mcap-compression %s", run.mcap_path.c_str(), run.mcap_compression.c_str());
  if (run.video.wanted())
    std::printf(" --video %s --camera %s --fps %s --width %d --height %d", run.video.video_path.c_str(),
                run.video.render.camera.c_str(), shortest(run.video.render.fps).c_str(), run.video.render.width,
                run.video.render.height);
  if (run.video.wanted() && !run.video.render.hud) std::printf(" --hud off");
  if (run.video.wanted() && run.video.render.hud && run.video.render.hud_scale != 1.0)
    std::printf(" --hud-scale %s", shortest(run.video.render.hud_scale).c_str());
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

// Starts a run in a child process: its output folder, emptied of a previous run's outputs,
// then the fork. False (and row.error set) if it could not start.
bool start_run(ProcessPool& pool, const SuiteArgs& args, const Item& item, const fs::path& out, SuiteRow& row,
               size_t row_index) {
  std::error_code ec;
  fs::create_directories(out, ec);
  if (!fs::is_directory(out, ec)) {
    row.error = out.string() + ": cannot create the output folder" + (ec ? ": " + ec.message() : "");
    return false;
  }
  remove_stale_outputs(out);
  RunArgs run;
  run.scenario = item.file;
  run.out_dir = out.string();
  if (args.seeds > 0) run.seed = row.seed;
  run.firmware = args.firmware;
  run.params_file = args.params_file;
  run.contact_model = args.contact_model;
  run.draw_pwm_phase = args.draw_pwm_phase;
  if (args.video) {
    run.video.video_path = (out / "video.mp4").string();
    run.video.render = args.render;
  }
  if (args.mcap) {
    run.mcap_path = (out / "run.mcap").string();
    run.mcap_compression = args.mcap_compression;
  }
  const std::string log = (out / "run.log").string();
  std::string error;
  if (pool.start(
          row_index, [&] { return run_child(run, log); }, error))
    return true;
  row.error = "cannot start the run: " + error;
  return false;
}

// The verdict of a finished run. `stop_signal`: the signal the suite passed on to its runs
// (0: none); a run that died of it, or exited with 128 + it, was interrupted.
void finish(int status, const fs::path& out, SuiteRow& row, int stop_signal) {
  row.log_tail = tail_lines(out / "run.log", kLogTailLines);
  if (WIFSIGNALED(status)) {
    row.signal = WTERMSIG(status);
    if (stop_signal != 0 && row.signal == stop_signal) {
      row.outcome = Outcome::kInterrupted;
      row.error = "interrupted by signal " + std::to_string(row.signal) + " (" + strsignal(row.signal) +
                  ") before its run began";
    } else {
      row.error = "crashed: signal " + std::to_string(row.signal) + " (" + strsignal(row.signal) + ")";
    }
  } else {
    row.exit_code = WEXITSTATUS(status);
    if (row.exit_code == kExitOk || row.exit_code == kExitFailed || row.exit_code == kExitDiverged ||
        (row.exit_code > 128 && fs::exists(out / "summary.json")))
      read_summary(out / "summary.json", row.exit_code, row);
    else
      row.error = error_line(row.log_tail, row.exit_code);
  }
  // The row keeps the log only where the report shows it; swapped with an empty string, its
  // buffer is freed (clear() would keep it: a run.log's worth per row for the whole suite).
  if (row.outcome != Outcome::kError && row.outcome != Outcome::kDiverged) std::string().swap(row.log_tail);
}

void print_progress(size_t done, size_t total, size_t name_width, const SuiteReport& report, const SuiteRow& row) {
  const int digits = static_cast<int>(std::to_string(total).size());
  std::fprintf(stderr, "[%*zu/%zu] %-5s %-*s", digits, done, total, label(row.outcome), static_cast<int>(name_width),
               run_name(report, row).c_str());
  if ((row.outcome != Outcome::kError && row.outcome != Outcome::kNotRun && row.outcome != Outcome::kSkipped) ||
      row.exit_code >= 0 || row.signal != 0)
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
    if (!args.params_file.empty()) {  // a bad parameter file would fail every run
      try {
        load_params_file(args.params_file);
      } catch (const ScenarioError& e) {
        throw SuiteError(e.what());
      }
    }
    // A bad --contact-model would fail every run: refused before any starts.
    PawContact contact = PawContact::kSolver;
    if (!args.contact_model.empty() && !parse_paw_contact(args.contact_model, contact))
      throw SuiteError("--contact-model '" + args.contact_model + "': must be solver or compliant");
    if (args.draw_pwm_phase && args.firmware)
      throw SuiteError("--draw-pwm-phase: the firmware in the loop sets its own PWM phase: drop one of the two");
    uint64_t seed_base = 1;
    if (args.seeds < 0) throw SuiteError("--seeds " + std::to_string(args.seeds) + ": must be at least 1");
    if (args.seeds > 0) {
      if (!parse_seed(args.seed_base, seed_base))
        throw SuiteError("--seed-base '" + args.seed_base +
                         "': not a seed (a non-negative integer below 2^64 in decimal digits, as a scenario's `seed`)");
      if (seed_base > std::numeric_limits<uint64_t>::max() - static_cast<uint64_t>(args.seeds - 1))
        throw SuiteError("--seed-base " + args.seed_base + " --seeds " + std::to_string(args.seeds) +
                         ": the last seed would not fit 64 bits");
    }
    render::validate(args.render);
    const std::vector<Item> all = collect(args.inputs);
    // The units of work: each scenario, or with --seeds N each (scenario, seed) pair, scenario by
    // scenario; unit i is scenario i / N with the seed base + i % N. Shards split the units.
    const size_t per_scenario = args.seeds > 0 ? static_cast<size_t>(args.seeds) : 1;
    const size_t units = all.size() * per_scenario;
    std::vector<size_t> mine;
    for (size_t i = 0; i < units; ++i)
      if (static_cast<int>(i % static_cast<size_t>(shard_n)) == shard_k - 1) mine.push_back(i);
    const int jobs =
        std::max(1, std::min<int>(args.jobs > 0 ? args.jobs : default_jobs(), static_cast<int>(mine.size())));

    // Outputs: another run's results are kept unless --force; the folder, no stale suite.json,
    // a writable JUnit path.
    check_out_dir_free(args);
    std::error_code ec;
    const fs::path out_dir = args.out_dir;
    fs::create_directories(out_dir, ec);
    if (!fs::is_directory(out_dir, ec)) throw SuiteError(args.out_dir + ": cannot create the output folder");
    fs::remove(out_dir / "suite.json", ec);
    try {  // the report's files can be created where they go; a stale JUnit file is removed
      OutputFile((out_dir / "suite.json").string()).discard();
      if (!args.junit_path.empty()) {
        OutputFile(args.junit_path).discard();
        fs::remove(args.junit_path, ec);
      }
    } catch (const OutputError& e) {
      throw SuiteError(e.what());
    }

    SuiteReport report;
    report.shard_index = shard_k;
    report.shard_count = shard_n;
    report.selection_size = static_cast<int64_t>(units);
    report.jobs = jobs;
    report.seeds = args.seeds;
    report.seed_base = seed_base;
    report.provenance = {git_commit(), git_tree(), args.firmware, args.firmware ? firmware_source_sha256() : ""};
    size_t name_width = 0;
    for (size_t i : mine) {
      const Item& item = all[i / per_scenario];
      SuiteRow row;
      row.index = static_cast<int64_t>(i);
      row.name = item.name;
      row.file = item.file;
      row.seed = args.seeds > 0 ? std::optional<uint64_t>(seed_base + i % per_scenario) : item.seed;
      report.rows.push_back(row);
      name_width = std::max(name_width, run_name(report, report.rows.back()).size());
    }
    // A run's output folder: OUT/<name>/, in a sweep OUT/<name>/seed-<s>/.
    const auto run_dir = [&](const SuiteRow& row) {
      return args.seeds > 0 ? out_dir / row.name / ("seed-" + std::to_string(*row.seed)) : out_dir / row.name;
    };
    if (args.seeds > 0)
      std::fprintf(stderr, "suite: %zu run%s (seeds %llu..%llu of every scenario)", mine.size(),
                   mine.size() == 1 ? "" : "s", static_cast<unsigned long long>(seed_base),
                   static_cast<unsigned long long>(seed_base + static_cast<uint64_t>(args.seeds - 1)));
    else
      std::fprintf(stderr, "suite: %zu scenario%s", mine.size(), mine.size() == 1 ? "" : "s");
    if (shard_n > 1) std::fprintf(stderr, " (shard %d/%d of %zu)", shard_k, shard_n, units);
    std::fprintf(stderr, ", %d job%s, %s%s%s, outputs in %s/\n", jobs, jobs == 1 ? "" : "s",
                 args.firmware ? "firmware in the loop" : "in-process controller",
                 args.contact_model.empty() ? "" : ", contact model ", args.contact_model.c_str(),
                 args.out_dir.c_str());

    // The run loop: keep `jobs` children busy, the longest runs first (so that the last to
    // start are short and the jobs end together); bad scenarios are done at once.
    // A scenario that cannot run costs nothing and is reported first.
    std::vector<double> steps;
    for (const SuiteRow& row : report.rows) {
      const Item& item = all[static_cast<size_t>(row.index) / per_scenario];
      steps.push_back(item.error.empty() ? item.steps : std::numeric_limits<double>::infinity());
    }
    const std::vector<size_t> order = longest_first(steps);
    size_t done = 0;
    const auto t0 = Clock::now();
    ProcessPool pool(static_cast<size_t>(jobs));
    size_t next = 0;
    int stop_signal = 0;
    while (next < report.rows.size() || pool.running() > 0) {
      while (!pool.full() && next < report.rows.size()) {
        const size_t r = order[next++];
        SuiteRow& row = report.rows[r];
        const Item& item = all[static_cast<size_t>(row.index) / per_scenario];
        if (!item.error.empty()) {
          row.error = item.error;
          print_progress(++done, report.rows.size(), name_width, report, row);
          continue;
        }
        // What the firmware in the loop cannot run is skipped, its folder left without an
        // earlier run's outputs.
        if (const std::string why = args.firmware ? firmware_skip_reason(item) : ""; !why.empty()) {
          row.outcome = Outcome::kSkipped;
          row.drive = item.drive;
          row.error = "skipped: " + why;
          remove_stale_outputs(run_dir(row));
          print_progress(++done, report.rows.size(), name_width, report, row);
          continue;
        }
        if (!start_run(pool, args, item, run_dir(row), row, r))
          print_progress(++done, report.rows.size(), name_width, report, row);
      }
      if (pool.running() == 0) continue;
      for (const ProcessPool::Done& d : pool.wait(stop_signal)) {
        SuiteRow& row = report.rows[d.id];
        row.wall_time_s = d.wall_time_s;
        finish(d.status, run_dir(row), row, 0);
        print_progress(++done, report.rows.size(), name_width, report, row);
      }
      if (stop_signal != 0) break;
    }
    if (stop_signal != 0) {
      // Interrupted: the signal goes on to the running scenarios, which stop after their step
      // and write their summaries; the ones not started are not run. The report still follows.
      const size_t stopped = pool.running();
      const size_t finished = done;
      for (const ProcessPool::Done& d : pool.interrupt_all(stop_signal, kStopGrace)) {
        SuiteRow& row = report.rows[d.id];
        row.wall_time_s = d.wall_time_s;
        finish(d.status, run_dir(row), row, stop_signal);
        print_progress(++done, report.rows.size(), name_width, report, row);
      }
      for (size_t i = next; i < order.size(); ++i) {
        report.rows[order[i]].outcome = Outcome::kNotRun;
        report.rows[order[i]].error =
            std::string("not run: the suite was interrupted (") + strsignal(stop_signal) + ")";
      }
      std::fprintf(stderr, "interrupted (%s): stopped %zu running scenario%s, %zu of %zu finished before\n",
                   strsignal(stop_signal), stopped, stopped == 1 ? "" : "s", finished, report.rows.size());
    }
    report.wall_time_s = std::chrono::duration<double>(Clock::now() - t0).count();

    // Outputs and the table: a file that cannot be written costs neither the other nor the table.
    std::vector<std::string> write_errors;
    try {
      write_suite_json(report, (out_dir / "suite.json").string());
      // OUT/report.html: the suite's plots and metrics, read back from what it wrote.
      if (const std::string e = write_suite_report_html(out_dir.string()); !e.empty()) write_errors.push_back(e);
    } catch (const SuiteError& e) {
      write_errors.push_back(e.what());
    }
    try {
      if (!args.junit_path.empty()) write_junit(report, args.junit_path);
    } catch (const SuiteError& e) {
      write_errors.push_back(e.what());
    }
    print_table(report, stdout);
    for (const std::string& e : write_errors) std::fprintf(stderr, "error: %s\n", e.c_str());
    if (stop_signal != 0) return 128 + stop_signal;
    return write_errors.empty() ? exit_code_of(report) : kExitBadInput;
  } catch (const SuiteError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
  } catch (const render::RenderError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
  } catch (const ProcessPoolError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
  }
  return kExitBadInput;
}

}  // namespace hyperdog::sim
