// hyperdog deploy-check: the gate before a firmware image is flashed. It hashes the images and
// the sources they were built from, runs the suite with the firmware in the loop (a child
// `hyperdog suite --firmware` of this same binary) and, given an earlier manifest, compares the
// two suites (a child `hyperdog compare`); everything goes into OUT/manifest.json.

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/app/build_info.hpp"
#include "sim/app/commands.hpp"
#include "sim/app/suite_report.hpp"
#include "sim/model/sha256.hpp"
#include "sim/run/json_format.hpp"
#include "sim/run/output_file.hpp"

#ifndef HYPERDOG_BUILD_DIR
#error "HYPERDOG_BUILD_DIR: the build folder (sim/app/CMakeLists.txt defines it)"
#endif

namespace hyperdog::sim {
namespace {

namespace fs = std::filesystem;

constexpr char kManifestFormat[] = "hyperdog-deploy-1";
constexpr char kImageStem[] = "hyperdog_firmware";  // the board image (not the QEMU one)
constexpr const char* kImageKinds[] = {"elf", "bin", "hex"};
constexpr char kSourcesComputed[] = "at build time, by firmware/cmake/source_hash.cmake";

/// Bad input: a missing image, parameter file or manifest; a binary without a command.
class DeployError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The running child, for the signal handler: SIGINT, SIGTERM and SIGHUP are passed on to it
// (it runs in its own process group, so a terminal's Ctrl-C reaches it once, through here).
volatile sig_atomic_t g_child_pid = 0;
void pass_signal_on(int sig) {
  if (g_child_pid > 0) kill(static_cast<pid_t>(g_child_pid), sig);
}

// Where a child's stdout and stderr go.
enum class ChildOutput { kInherit, kFile, kCapture };

struct ChildResult {
  int exit_code = -1;  // -1: killed by a signal
  int signal = 0;      // the signal that killed it
  std::string output;  // kCapture: stdout and stderr
};

std::string self_exe() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw DeployError(std::string("cannot find this program (/proc/self/exe): ") + ec.message());
  return p.string();
}

// Runs `argv` (argv[0]: the program) and waits for it.
ChildResult run_child(const std::vector<std::string>& argv, ChildOutput mode, const std::string& log = "") {
  int pipe_fd[2] = {-1, -1};
  if (mode == ChildOutput::kCapture && pipe2(pipe_fd, O_CLOEXEC) != 0)
    throw DeployError(std::string("cannot start ") + argv[0] + ": pipe: " + std::strerror(errno));
  int log_fd = -1;
  if (mode == ChildOutput::kFile) {
    log_fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (log_fd < 0) throw DeployError(log + ": cannot create: " + std::strerror(errno));
  }
  std::vector<char*> cargv;
  for (const std::string& a : argv) cargv.push_back(const_cast<char*>(a.c_str()));
  cargv.push_back(nullptr);
  std::fflush(stdout);
  std::fflush(stderr);
  const pid_t pid = fork();
  if (pid < 0) throw DeployError(std::string("cannot start ") + argv[0] + ": fork: " + std::strerror(errno));
  if (pid == 0) {
    setpgid(0, 0);
    const int out = mode == ChildOutput::kCapture ? pipe_fd[1] : log_fd;
    if (out >= 0 && (dup2(out, 1) < 0 || dup2(out, 2) < 0)) _exit(127);
    execv(cargv[0], cargv.data());
    std::fprintf(stderr, "error: cannot run %s: %s\n", cargv[0], std::strerror(errno));
    _exit(127);
  }
  g_child_pid = pid;
  ChildResult r;
  if (mode == ChildOutput::kCapture) {
    close(pipe_fd[1]);
    char buf[4096];
    for (ssize_t n; (n = read(pipe_fd[0], buf, sizeof buf)) != 0;) {
      if (n > 0)
        r.output.append(buf, static_cast<size_t>(n));
      else if (errno != EINTR)
        break;
    }
    close(pipe_fd[0]);
  }
  if (log_fd >= 0) close(log_fd);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) throw DeployError(std::string("waiting for ") + argv[0] + ": " + std::strerror(errno));
  g_child_pid = 0;
  if (WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
  return r;
}

std::string command_line(const std::vector<std::string>& argv) {
  std::string s;
  for (const std::string& a : argv) s += (s.empty() ? "" : " ") + a;
  return s;
}

// Whether this binary has a subcommand (`hyperdog --help` lists it) or a subcommand has an
// option (`hyperdog SUB --help` lists it): the commands other builds may lack.
bool help_lists(const std::string& exe, const std::vector<std::string>& help_args, const std::string& word) {
  std::vector<std::string> argv{exe};
  argv.insert(argv.end(), help_args.begin(), help_args.end());
  argv.push_back("--help");
  const ChildResult r = run_child(argv, ChildOutput::kCapture);
  std::istringstream in(r.output);
  for (std::string line; std::getline(in, line);) {
    std::istringstream words(line);
    std::string first;
    words >> first;
    if (first == word || first.rfind(word + ",", 0) == 0 || first.rfind(word + "=", 0) == 0) return true;
  }
  return false;
}

std::string absolute(const std::string& p) {
  return fs::absolute(p).lexically_normal().string();
}

// A file that must exist: its absolute path and SHA-256. `hint`: how to make it.
OrderedJson hashed_file(const std::string& path, const std::string& hint) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw DeployError(path + ": missing (" + hint + ")");
  try {
    return OrderedJson{{"path", absolute(path)}, {"sha256", sha256_file_hex(path)}};
  } catch (const std::runtime_error& e) {
    throw DeployError(e.what());
  }
}

size_t count_lines(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  size_t n = 0;
  for (std::string line; std::getline(in, line);) n += line.empty() ? 0 : 1;
  return n;
}

// The images and their source list in `dir`; the list must be the one this binary was built
// from, or the suite would test other code than the images hold.
// The parameter set's SHA-256 the image carries (firmware/hal/stm32/main.cpp:
// "hyperdog-params-sha256:<64 hex>"), or "" when the image holds no such string.
std::string image_params_sha256(const std::string& bin) {
  std::ifstream in(bin, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), {});
  static constexpr char kMarker[] = "hyperdog-params-sha256:";
  const size_t at = bytes.find(kMarker);
  if (at == std::string::npos || bytes.size() < at + sizeof kMarker - 1 + 64) return "";
  const std::string hex = bytes.substr(at + sizeof kMarker - 1, 64);
  return hex.find_first_not_of("0123456789abcdef") == std::string::npos ? hex : "";
}

OrderedJson firmware_json(const std::string& dir, const std::string& build_hint) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw DeployError(dir + ": no such firmware folder (" + build_hint + ", or pass --firmware-dir)");
  OrderedJson fw{{"dir", absolute(dir)}};
  for (const char* kind : kImageKinds)
    fw[kind] = hashed_file((fs::path(dir) / (std::string(kImageStem) + "." + kind)).string(), build_hint);
  const std::string list = (fs::path(dir) / (std::string(kImageStem) + ".sources")).string();
  OrderedJson sources = hashed_file(list, "the images' source list; " + build_hint);
  const std::string images_sha = sources["sha256"];
  if (images_sha != firmware_source_sha256())
    throw DeployError(list + ": the images were built from other controller/firmware sources (SHA-256 " + images_sha +
                      ") than this hyperdog's firmware in the loop (" + firmware_source_sha256() +
                      "): rebuild both (cmake --build " HYPERDOG_BUILD_DIR ")");
  fw["sources"] = OrderedJson{{"sha256", images_sha},
                              {"files", count_lines(list)},
                              {"list", sources["path"]},
                              {"computed", kSourcesComputed},
                              {"twin_sha256", firmware_source_sha256()}};
  const std::string params_sha = image_params_sha256((fs::path(dir) / (std::string(kImageStem) + ".bin")).string());
  fw["params_sha256"] = params_sha.empty() ? OrderedJson(nullptr) : OrderedJson(params_sha);
  return fw;
}

// The baseline manifest's suite folder (it must hold a suite.json).
std::string baseline_suite_dir(const std::string& manifest) {
  std::ifstream in(manifest, std::ios::binary);
  if (!in) throw DeployError(manifest + ": cannot read the baseline manifest: " + std::strerror(errno));
  OrderedJson m;
  try {
    m = OrderedJson::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw DeployError(manifest + ": not a JSON manifest: " + e.what());
  }
  if (!m.is_object() || !m.contains("format") || m["format"] != kManifestFormat)
    throw DeployError(manifest + ": format: not a deploy-check manifest (\"" + std::string(kManifestFormat) + "\")");
  if (!m.contains("suite") || !m["suite"].is_object() || !m["suite"].contains("dir") || !m["suite"]["dir"].is_string())
    throw DeployError(manifest + ": suite.dir: missing or not a string");
  const std::string dir = m["suite"]["dir"];
  std::error_code ec;
  if (!fs::is_regular_file(fs::path(dir) / "suite.json", ec))
    throw DeployError(manifest + ": suite.dir: " + dir + "/suite.json missing (the baseline's suite folder is gone)");
  return dir;
}

// The suite's results from its suite.json: counts, and each run's outcome and first reason.
OrderedJson suite_results(const SuiteReport& report, std::vector<std::string>& not_passed) {
  const SuiteTotals t = totals(report);
  OrderedJson counts{{"runs", report.rows.size()}, {"passed", t.passed}, {"failed", t.failed},
                     {"diverged", t.diverged},     {"errors", t.errors}, {"interrupted", t.interrupted},
                     {"not_run", t.not_run}};
  OrderedJson runs = OrderedJson::array();
  for (const SuiteRow& row : report.rows) {
    const std::string reason = first_reason(row);
    runs.push_back(OrderedJson{{"name", row.name},
                               {"seed", row.seed ? OrderedJson(*row.seed) : OrderedJson(nullptr)},
                               {"file", row.file},
                               {"result", to_string(row.outcome)},
                               {"reason", reason}});
    if (row.outcome != Outcome::kPass)
      not_passed.push_back(run_name(report, row) + " " + label(row.outcome) + (reason.empty() ? "" : ": " + reason));
  }
  return OrderedJson{{"counts", counts}, {"scenarios", runs}};
}

int check(const DeployCheckArgs& args) {
  const std::string exe = self_exe();
  const bool own_images = args.firmware_dir.empty();
  const std::string firmware_dir = own_images ? HYPERDOG_FW_IMAGE_DIR : args.firmware_dir;
  const std::string build_hint = own_images ? "build the images: cmake --build " HYPERDOG_BUILD_DIR
                                              ", or deploy-check --build"
                                            : "a folder of images cross-built by the firmware build";

  // Inputs first: every problem here stops the check before anything runs.
  if (args.build && !own_images)
    throw DeployError("--build builds this build's images (" HYPERDOG_FW_IMAGE_DIR "), not --firmware-dir " +
                      args.firmware_dir);
  OrderedJson params = nullptr;
  if (!args.params.empty()) {
    std::error_code ec;
    if (!fs::is_regular_file(args.params, ec)) throw DeployError(args.params + ": --params: no such parameter file");
    if (!help_lists(exe, {"suite"}, "--params"))
      throw DeployError("--params " + args.params + ": this hyperdog's suite has no --params (parameter files)");
    try {
      // parameter_set_sha256: the set's own hash as the runs record it (filled after the suite).
      params = OrderedJson{{"file", absolute(args.params)},
                           {"file_sha256", sha256_file_hex(args.params)},
                           {"parameter_set_sha256", nullptr}};
    } catch (const std::runtime_error& e) {
      throw DeployError(e.what());
    }
  }
  std::string base_suite;
  if (!args.baseline.empty()) {
    base_suite = baseline_suite_dir(args.baseline);
    if (!help_lists(exe, {}, "compare"))
      throw DeployError("--baseline " + args.baseline +
                        ": this hyperdog has no compare command (hyperdog compare BASELINE CANDIDATE)");
  }
  if (args.build) {
    const std::vector<std::string> build{HYPERDOG_CMAKE, "--build", HYPERDOG_BUILD_DIR, "--target",
                                         "hyperdog_firmware_images"};
    std::fprintf(stderr, "deploy-check: $ %s\n", command_line(build).c_str());
    const ChildResult b = run_child(build, ChildOutput::kInherit);
    if (b.exit_code != 0) throw DeployError("building the firmware images failed (" + command_line(build) + ")");
  }
  OrderedJson firmware = firmware_json(firmware_dir, build_hint);
  std::fprintf(stderr, "deploy-check: %s.elf sha256 %s; sources %s (%zu files)\n",
               (fs::path(firmware_dir) / kImageStem).string().c_str(),
               firmware["elf"]["sha256"].get<std::string>().c_str(),
               firmware["sources"]["sha256"].get<std::string>().c_str(), firmware["sources"]["files"].get<size_t>());

  // The output folder, without an earlier check's manifest.
  const fs::path out = args.out_dir;
  std::error_code ec;
  fs::create_directories(out, ec);
  if (!fs::is_directory(out, ec)) throw DeployError(args.out_dir + ": cannot create the output folder");
  const fs::path manifest = out / "manifest.json";
  // A deploy check's folder holds its results (a baseline for the next one): kept unless --force.
  for (const fs::path& p : {manifest, out / "suite" / "suite.json"})
    if (!args.force && fs::exists(p, ec))
      throw DeployError(args.out_dir + " already holds a deploy check's results (" + p.string() +
                        "): choose another --out, or pass --force to replace them");
  fs::remove(manifest, ec);
  try {
    OutputFile(manifest.string()).discard();
  } catch (const OutputError& e) {
    throw DeployError(e.what());
  }

  // The suite with the firmware in the loop.
  const fs::path suite_dir = out / "suite";
  std::vector<std::string> suite{exe, "suite"};
  if (args.scenarios.empty()) suite.push_back(HYPERDOG_SCENARIO_DIR);
  for (const std::string& sc : args.scenarios) suite.push_back(absolute(sc));  // as the manifest names them
  suite.insert(suite.end(), {"--firmware", "--out", suite_dir.string(), "--junit", (out / "junit.xml").string()});
  if (args.force) suite.push_back("--force");
  if (args.jobs > 0) suite.insert(suite.end(), {"--jobs", std::to_string(args.jobs)});
  if (!args.params.empty()) suite.insert(suite.end(), {"--params", absolute(args.params)});
  std::fprintf(stderr, "deploy-check: $ %s\n", command_line(suite).c_str());
  const ChildResult s = run_child(suite, ChildOutput::kInherit);
  const fs::path suite_json = suite_dir / "suite.json";
  if (!fs::exists(suite_json, ec))
    throw DeployError("the suite wrote no " + suite_json.string() + " (exit code " + std::to_string(s.exit_code) +
                      (s.signal ? ", signal " + std::to_string(s.signal) : "") + "): see its messages above");
  std::vector<std::string> not_passed;
  SuiteReport report;
  try {
    report = read_suite_json(suite_json.string());
  } catch (const SuiteError& e) {
    throw DeployError(e.what());
  }
  OrderedJson results = suite_results(report, not_passed);
  int code = s.signal ? 128 + s.signal : s.exit_code;

  // The parameter sets the runs used, against the one the image was built with: a run whose set
  // differs (a scenario's own `controller:` switches or params) did not test the image's.
  OrderedJson sets = OrderedJson::object();
  std::vector<std::string> other_sets;
  const OrderedJson& image_sha = firmware["params_sha256"];
  for (const SuiteRow& row : report.rows) {
    if (row.params_sha256.empty()) continue;
    if (!sets.contains(row.params_sha256)) sets[row.params_sha256] = OrderedJson::array();
    sets[row.params_sha256].push_back(run_name(report, row));
    if (!image_sha.is_null() && row.params_sha256 != image_sha.get<std::string>())
      other_sets.push_back(run_name(report, row));
  }
  if (!params.is_null() && sets.size() == 1) params["parameter_set_sha256"] = sets.begin().key();

  // The comparison with the baseline's suite.
  OrderedJson baseline = nullptr;
  bool regressed = false;
  if (!base_suite.empty()) {
    const fs::path compare_dir = out / "compare";
    const fs::path log = out / "compare.log";
    const std::vector<std::string> compare{exe,     "compare",           base_suite, absolute(suite_dir.string()),
                                           "--out", compare_dir.string()};
    std::fprintf(stderr, "deploy-check: $ %s\n", command_line(compare).c_str());
    const ChildResult c = run_child(compare, ChildOutput::kFile, log.string());
    std::ifstream in(log, std::ios::binary);
    std::printf("%s", std::string(std::istreambuf_iterator<char>(in), {}).c_str());
    if (c.exit_code != kExitOk && c.exit_code != kExitFailed)
      throw DeployError("hyperdog compare failed (exit code " + std::to_string(c.exit_code) + "; " + log.string() +
                        ")");
    regressed = c.exit_code == kExitFailed;
    baseline = OrderedJson{{"manifest", absolute(args.baseline)},
                           {"suite_dir", base_suite},
                           {"compare_dir", absolute(compare_dir.string())},
                           {"log", absolute(log.string())},
                           {"exit_code", c.exit_code},
                           {"regressed", regressed}};
    if (regressed && code == kExitOk) code = kExitFailed;
  }

  // The manifest, then the verdict.
  OrderedJson m;
  m["format"] = kManifestFormat;
  m["passed"] = code == kExitOk;
  m["exit_code"] = code;
  m["firmware"] = firmware;
  m["params"] = params;
  m["parameter_sets"] = sets;
  m["runs_with_other_parameters"] = other_sets;
  m["suite"] = OrderedJson{{"dir", absolute(suite_dir.string())},
                           {"command", command_line(suite)},
                           {"exit_code", s.signal ? 128 + s.signal : s.exit_code},
                           {"counts", results["counts"]},
                           {"scenarios", results["scenarios"]}};
  m["baseline"] = baseline;
  try {
    write_file_atomically(manifest.string(), json_text(m));
  } catch (const OutputError& e) {
    throw DeployError(e.what());
  }
  const SuiteTotals t = totals(report);
  if (!other_sets.empty()) {
    std::printf("deploy-check: note: %zu of %zu runs used a controller parameter set other than the image's (%s):\n",
                other_sets.size(), report.rows.size(), image_sha.get<std::string>().c_str());
    for (const std::string& n : other_sets) std::printf("  %s\n", n.c_str());
  }
  if (not_passed.empty() && !regressed) {
    std::printf("deploy-check: PASS: %d of %zu runs passed with the firmware in the loop%s; %s\n", t.passed,
                report.rows.size(), base_suite.empty() ? "" : ", no regression against the baseline",
                manifest.string().c_str());
  } else {
    std::printf("deploy-check: FAIL: %zu of %zu runs did not pass with the firmware in the loop%s; %s\n",
                not_passed.size(), report.rows.size(), regressed ? ", and the comparison found a regression" : "",
                manifest.string().c_str());
    for (const std::string& n : not_passed) std::printf("  %s\n", n.c_str());
  }
  return code;
}

}  // namespace

int deploy_check_command(const DeployCheckArgs& args) {
  struct sigaction sa {};
  sa.sa_handler = pass_signal_on;
  sigemptyset(&sa.sa_mask);
  struct sigaction old[3];
  const int signals[3] = {SIGINT, SIGTERM, SIGHUP};
  for (int i = 0; i < 3; ++i) sigaction(signals[i], &sa, &old[i]);
  int code = kExitBadInput;
  try {
    code = check(args);
  } catch (const DeployError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
  }
  for (int i = 0; i < 3; ++i) sigaction(signals[i], &old[i], nullptr);
  return code;
}

}  // namespace hyperdog::sim
