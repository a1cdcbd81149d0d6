// `hyperdog suite` and `hyperdog merge` as a user runs them: exit codes, progress, the table,
// JUnit, shards, crashes and interrupts, and bit-identical telemetry however the suite is split.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <tinyxml2.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "tests/common/test_files.hpp"

namespace {

using hyperdog::test::read_file;

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

const std::string kScenarios = HYPERDOG_SUITE_SCENARIOS;  // tests/sim/app/suite_scenarios

struct Result {
  int code = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};

// The built hyperdog with `args`, stdout and stderr apart.
Result hyperdog(const std::string& args) {
  static int calls = 0;
  const fs::path err = fs::temp_directory_path() /
                       ("hyperdog_suite_test_stderr_" + std::to_string(getpid()) + "_" + std::to_string(calls++));
  Result r;
  const std::string cmd = std::string(HYPERDOG_BIN) + " " + args + " 2>" + err.string();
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

fs::path temp_dir(const std::string& name) {
  return hyperdog::test::fresh_temp_dir("hyperdog_suite_test_" + name);
}

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// FNV-1a, 64 bit, of a file's bytes.
uint64_t hash_of(const fs::path& p) {
  uint64_t h = 14695981039346656037ull;
  for (unsigned char c : read_file(p)) h = (h ^ c) * 1099511628211ull;
  return h;
}

// Scenario name -> hash of its telemetry.csv, for every run folder under the suite's --out.
std::map<std::string, uint64_t> telemetry_hashes(const fs::path& out) {
  std::map<std::string, uint64_t> h;
  for (const fs::directory_entry& e : fs::directory_iterator(out))
    if (fs::exists(e.path() / "telemetry.csv")) h[e.path().filename().string()] = hash_of(e.path() / "telemetry.csv");
  return h;
}

// A JUnit file read back with an XML parser.
struct Case {
  std::string name, classname, result, type, message, body;  // result: pass, failure, error, skipped
  double time_s = -1.0;
};
struct Junit {
  bool parsed = false;
  int tests = -1, failures = -1, errors = -1, skipped = -1;
  std::vector<Case> cases;
};
Junit read_junit(const fs::path& p) {
  Junit j;
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(p.string().c_str()) != tinyxml2::XML_SUCCESS) return j;
  const tinyxml2::XMLElement* suites = doc.FirstChildElement("testsuites");
  const tinyxml2::XMLElement* suite = suites ? suites->FirstChildElement("testsuite") : nullptr;
  if (!suite || suite->NextSiblingElement("testsuite")) return j;
  j.parsed = true;
  j.tests = suite->IntAttribute("tests", -1);
  j.failures = suite->IntAttribute("failures", -1);
  j.errors = suite->IntAttribute("errors", -1);
  j.skipped = suite->IntAttribute("skipped", -1);
  EXPECT_EQ(suites->IntAttribute("tests", -2), j.tests);
  for (const tinyxml2::XMLElement* c = suite->FirstChildElement("testcase"); c; c = c->NextSiblingElement("testcase")) {
    Case k;
    k.name = c->Attribute("name") ? c->Attribute("name") : "";
    k.classname = c->Attribute("classname") ? c->Attribute("classname") : "";
    k.time_s = c->DoubleAttribute("time", -1.0);
    k.result = "pass";
    for (const char* kind : {"failure", "error", "skipped"})
      if (const tinyxml2::XMLElement* f = c->FirstChildElement(kind)) {
        k.result = kind;
        k.type = f->Attribute("type") ? f->Attribute("type") : "";
        k.message = f->Attribute("message") ? f->Attribute("message") : "";
        k.body = f->GetText() ? f->GetText() : "";
      }
    j.cases.push_back(k);
  }
  return j;
}

// JUnit text without its time attributes: what must not depend on how the suite was split.
std::string without_times(const std::string& xml) {
  return std::regex_replace(xml, std::regex(" time=\"[^\"]*\""), "");
}

// The live (not zombie) child processes of `parent`.
std::vector<pid_t> children_of(pid_t parent) {
  std::vector<pid_t> pids;
  for (const fs::directory_entry& e : fs::directory_iterator("/proc")) {
    const std::string n = e.path().filename().string();
    if (n.find_first_not_of("0123456789") != std::string::npos) continue;
    // "pid (comm) state ppid ...": the fields after the last ')'.
    const std::string stat = read_file(e.path() / "stat");
    const size_t paren = stat.rfind(')');
    if (paren == std::string::npos) continue;
    std::istringstream rest(stat.substr(paren + 1));
    char state = 0;
    pid_t ppid = 0;
    if (rest >> state >> ppid && ppid == parent && state != 'Z') pids.push_back(static_cast<pid_t>(std::stoi(n)));
  }
  return pids;
}

// `hyperdog ARGS...` started in the background, stdout into `log`, stderr into `err_log`
// (empty: `log` too).
pid_t start_hyperdog(const std::vector<std::string>& args, const fs::path& log, const fs::path& err_log = {}) {
  std::vector<const char*> argv = {HYPERDOG_BIN};
  for (const std::string& a : args) argv.push_back(a.c_str());
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    if (!freopen("/dev/null", "r", stdin) || !freopen(log.c_str(), "w", stdout)) _exit(127);
    if (err_log.empty() ? dup2(1, 2) < 0 : !freopen(err_log.c_str(), "w", stderr)) _exit(127);
    execv(HYPERDOG_BIN, const_cast<char* const*>(argv.data()));
    _exit(127);
  }
  return pid;
}

// `hyperdog suite ARGS...` started in the background, stdout and stderr into `log`.
pid_t start_suite(std::vector<std::string> args, const fs::path& log) {
  args.insert(args.begin(), "suite");
  return start_hyperdog(args, log);
}

// Polls `ready` every 10 ms for at most 20 s.
template <class F>
bool wait_until(F ready) {
  for (const auto t0 = Clock::now(); Clock::now() - t0 < std::chrono::seconds(20);) {
    if (ready()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

// A scenario file: the robot standing for `duration_s`, or with `extra` lines.
void write_scenario(const fs::path& f, double duration_s, const std::string& extra = "") {
  std::ofstream(f) << "model: " << HYPERDOG_MODEL << "\nduration_s: " << duration_s << "\ninitial: {drop_m: 0.01}\n"
                   << extra;
}

// ---------------------------------------------------------------------------------------
// The bundled test scenarios, run each way a test needs (once per test process): --jobs 2,
// --jobs 1, --jobs 2 again, and in two shards. By name: drop_seed2 (zz_drop.yaml),
// hold_short, trot_short.
class SuiteRuns : public testing::Test {
 protected:
  static const fs::path& dir() {
    static const fs::path d = temp_dir("runs_" + std::to_string(getpid()));
    return d;
  }
  static const Result& suite(const std::string& run) {
    static std::map<std::string, Result> done;
    const std::string d = dir().string();
    const std::map<std::string, std::string> args = {
        {"jobs2", "--jobs 2 --out " + d + "/jobs2 --junit " + d + "/jobs2.xml"},
        {"jobs1", "--jobs 1 --out " + d + "/jobs1"},
        {"again", "-j 2 --out " + d + "/again"},
        {"s1", "--shard 1/2 --jobs 2 --out " + d + "/s1"},
        {"s2", "--shard 2/2 --jobs 1 --out " + d + "/s2"},
    };
    if (!done.count(run)) done[run] = hyperdog("suite " + kScenarios + " " + args.at(run));
    return done.at(run);
  }
  static void TearDownTestSuite() {
    if (!testing::UnitTest::GetInstance()->current_test_suite()->Failed()) fs::remove_all(dir());
  }
  static inline const std::vector<std::string> kNames = {"drop_seed2", "hold_short", "trot_short"};
};

TEST_F(SuiteRuns, PassingSuiteExitsZeroWithProgressAndTable) {
  const Result& jobs2 = suite("jobs2");
  ASSERT_EQ(jobs2.code, 0) << jobs2.out << jobs2.err;
  // Progress on stderr, one line per finished scenario.
  EXPECT_TRUE(has(jobs2.err, "suite: 3 scenarios, 2 jobs")) << jobs2.err;
  for (const char* n : {"[1/3] PASS ", "[2/3] PASS ", "[3/3] PASS "}) EXPECT_TRUE(has(jobs2.err, n)) << n << jobs2.err;
  EXPECT_TRUE(std::regex_search(jobs2.err, std::regex("PASS +trot_short +2\\.0 s in [0-9.]+ s"))) << jobs2.err;
  // The table on stdout, sorted by name, and the aggregate line.
  EXPECT_TRUE(
      std::regex_search(jobs2.out, std::regex("scenario +result +sim \\[s\\] +wall \\[s\\] +x real time +reason")))
      << jobs2.out;
  size_t at = 0;
  for (const std::string& n : kNames) {
    const size_t p = jobs2.out.find(n + " ", at);
    ASSERT_NE(p, std::string::npos) << n << jobs2.out;
    EXPECT_TRUE(std::regex_search(jobs2.out.substr(p), std::regex("^" + n + " +PASS +[12]\\.00 +[0-9.]+ +[0-9.]+")))
        << jobs2.out;
    at = p;
  }
  EXPECT_TRUE(std::regex_search(jobs2.out, std::regex("3 passed, 0 failed, 0 errors of 3; 4\\.00 s simulated in "
                                                      "[0-9.]+ s wall: [0-9.]+x real time \\(2 jobs\\)")))
      << jobs2.out;
  // Outputs: one folder per scenario, and suite.json.
  for (const std::string& n : kNames)
    for (const char* f : {"summary.json", "telemetry.csv", "run.log"})
      EXPECT_TRUE(fs::exists(dir() / "jobs2" / n / f)) << n << "/" << f;
  EXPECT_TRUE(has(read_file(dir() / "jobs2" / "suite.json"), "\"passed\": 3"));
}

TEST_F(SuiteRuns, JunitHasOneTestcasePerScenario) {
  ASSERT_EQ(suite("jobs2").code, 0);
  const Junit j = read_junit(dir() / "jobs2.xml");
  ASSERT_TRUE(j.parsed) << read_file(dir() / "jobs2.xml");
  EXPECT_EQ(j.tests, 3);
  EXPECT_EQ(j.failures, 0);
  EXPECT_EQ(j.errors, 0);
  ASSERT_EQ(j.cases.size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(j.cases[i].name, kNames[i]);
    EXPECT_EQ(j.cases[i].classname, "hyperdog.scenarios");
    EXPECT_EQ(j.cases[i].result, "pass");
    EXPECT_GT(j.cases[i].time_s, 0.0);
  }
}

TEST_F(SuiteRuns, TelemetryIsBitIdenticalAcrossJobsRunsAndShards) {
  for (const char* run : {"jobs2", "jobs1", "again", "s1", "s2"})
    ASSERT_EQ(suite(run).code, 0) << run << suite(run).err;
  const Result alone = hyperdog("run " + kScenarios + "/trot_short.yaml --out " + (dir() / "alone").string());
  ASSERT_EQ(alone.code, 0) << alone.err;
  const auto h2 = telemetry_hashes(dir() / "jobs2"), h1 = telemetry_hashes(dir() / "jobs1"),
             again = telemetry_hashes(dir() / "again");
  ASSERT_EQ(h2.size(), 3u);
  EXPECT_NE(h2.at("hold_short"), h2.at("trot_short"));
  EXPECT_EQ(h1, h2);     // --jobs 1 and --jobs 2
  EXPECT_EQ(again, h2);  // the same run twice
  auto shards = telemetry_hashes(dir() / "s1");
  shards.merge(telemetry_hashes(dir() / "s2"));
  EXPECT_EQ(shards, h2);                                                       // two shards
  EXPECT_EQ(hash_of(dir() / "alone" / "telemetry.csv"), h2.at("trot_short"));  // `hyperdog run` on its own
}

TEST_F(SuiteRuns, ShardsTakeEveryNthItemAndMergeToTheSingleRun) {
  ASSERT_EQ(suite("jobs2").code, 0);
  const Result &shard1 = suite("s1"), &shard2 = suite("s2");
  ASSERT_EQ(shard1.code, 0) << shard1.err;
  ASSERT_EQ(shard2.code, 0) << shard2.err;
  // Items i with i % 2 == K - 1 of the sorted selection.
  EXPECT_TRUE(has(shard1.err, "suite: 2 scenarios (shard 1/2 of 3)")) << shard1.err;
  EXPECT_TRUE(has(shard1.out, "drop_seed2 ") && has(shard1.out, "trot_short ") && !has(shard1.out, "hold_short"))
      << shard1.out;
  EXPECT_TRUE(has(shard2.out, "hold_short ") && !has(shard2.out, "drop_seed2")) << shard2.out;
  EXPECT_TRUE(has(shard1.out, "(2 jobs, shard 1/2 of 3)")) << shard1.out;
  // Merged, in either order: the single run's JUnit but for times, and its table.
  const std::string d = dir().string();
  for (const std::string& order : {d + "/s1 " + d + "/s2", d + "/s2 " + d + "/s1/suite.json"}) {
    const Result m = hyperdog("merge " + order + " --junit " + d + "/merged.xml --out " + d + "/merged");
    ASSERT_EQ(m.code, 0) << m.out << m.err;
    EXPECT_EQ(without_times(read_file(dir() / "merged.xml")), without_times(read_file(dir() / "jobs2.xml")));
    EXPECT_TRUE(std::regex_search(
        m.out, std::regex("3 passed, 0 failed, 0 errors of 3; 4\\.00 s simulated in [0-9.]+ s "
                          "wall summed over 2 shards \\(longest [0-9.]+ s\\): [0-9.]+x real time\\n")))
        << m.out;
    for (const std::string& n : kNames) EXPECT_TRUE(has(m.out, n + " ")) << m.out;
  }
  // The merged suite.json merges again, alone, to the same JUnit.
  const Result again = hyperdog("merge " + d + "/merged --junit " + d + "/merged2.xml");
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_EQ(without_times(read_file(dir() / "merged2.xml")), without_times(read_file(dir() / "jobs2.xml")));
}

TEST_F(SuiteRuns, MergeRejectsMissingDuplicatedForeignOrCorruptShards) {
  for (const char* run : {"jobs2", "s1", "s2"}) ASSERT_EQ(suite(run).code, 0) << run << suite(run).err;
  const std::string d = dir().string();
  fs::create_directories(dir() / "corrupt");
  const std::string s2 = read_file(dir() / "s2" / "suite.json");
  std::ofstream(dir() / "corrupt" / "suite.json") << s2.substr(0, s2.size() / 2);
  fs::create_directories(dir() / "empty");
  const std::pair<std::string, std::string> cases[] = {
      {d + "/s1", "shard 2/2 missing"},
      {d + "/s1 " + d + "/s1", "are both shard 1/2"},
      {d + "/s1 " + d + "/s2 " + d + "/nope", d + "/nope: no such shard folder"},
      {d + "/s1 " + d + "/empty", d + "/empty/suite.json: not found"},
      {d + "/s1 " + d + "/corrupt", d + "/corrupt/suite.json: malformed JSON"},
      {d + "/s1 " + d + "/jobs2", "are not shards of the same suite"},
  };
  for (const auto& [args, message] : cases) {
    const Result r = hyperdog("merge " + args + " --junit " + d + "/bad.xml");
    EXPECT_EQ(r.code, 2) << args << r.out << r.err;
    EXPECT_TRUE(has(r.err, "error: ") && has(r.err, message)) << message << " in: " << r.err;
  }
  EXPECT_EQ(hyperdog("merge").code, 2);
}

// ---------------------------------------------------------------------------------------
// Seed sweeps: three short scenarios with seeds 1..3 (9 runs), the same command again, and in
// two shards merged. stand_tilt's expectation on its final heading passes for seeds 1 and 3 only.
class SeedSweep : public testing::Test {
 protected:
  static const fs::path& dir() {
    static const fs::path d = temp_dir("sweep_" + std::to_string(getpid()));
    return d;
  }
  static const Result& suite(const std::string& run) {
    static std::map<std::string, Result> done;
    const std::string d = dir().string();
    const std::map<std::string, std::string> args = {
        {"sweep", "--seeds 3 --jobs 2 --out " + d + "/sweep --junit " + d + "/sweep.xml"},
        {"again", "--seeds 3 --jobs 2 --out " + d + "/again --junit " + d + "/again.xml"},
        {"s1", "--seeds 3 --shard 1/2 --jobs 2 --out " + d + "/s1"},
        {"s2", "--seeds 3 --shard 2/2 --jobs 2 --out " + d + "/s2"},
    };
    const std::string inputs =
        kScenarios + "/zz_drop.yaml " + kScenarios + "/trot_short.yaml " + kScenarios + "/sweep/stand_tilt.yaml";
    if (!done.count(run)) done[run] = hyperdog("suite " + inputs + " " + args.at(run));
    return done.at(run);
  }
  // "name/seed-s" -> hash of its telemetry.csv, for every run under a sweep's --out.
  static std::map<std::string, uint64_t> hashes(const fs::path& out) {
    std::map<std::string, uint64_t> h;
    for (const fs::directory_entry& scenario : fs::directory_iterator(out)) {
      if (!scenario.is_directory()) continue;
      for (const auto& [name, hash] : telemetry_hashes(scenario.path()))
        h[scenario.path().filename().string() + "/" + name] = hash;
    }
    return h;
  }
  static void TearDownTestSuite() {
    if (!testing::UnitTest::GetInstance()->current_test_suite()->Failed()) fs::remove_all(dir());
  }
};

TEST_F(SeedSweep, EveryScenarioRunsWithEachSeedIntoItsOwnFolder) {
  const Result& r = suite("sweep");
  ASSERT_EQ(r.code, 1) << r.out << r.err;  // stand_tilt[seed=2] fails
  EXPECT_TRUE(has(r.err, "suite: 9 runs (seeds 1..3 of every scenario), 2 jobs")) << r.err;
  EXPECT_TRUE(std::regex_search(r.err, std::regex("PASS +trot_short\\[seed=2\\] +2\\.0 s in"))) << r.err;
  EXPECT_TRUE(has(r.out, "8 passed, 1 failed, 0 errors of 9; 12.00 s simulated")) << r.out;
  // The runs in order: scenario by scenario, seed by seed.
  size_t at = 0;
  for (const char* n : {"drop_seed2[seed=1]", "drop_seed2[seed=2]", "drop_seed2[seed=3]", "stand_tilt[seed=1]",
                        "stand_tilt[seed=2]  FAIL", "trot_short[seed=3]", "per scenario, seeds 1..3"}) {
    const size_t p = r.out.find(n, at);
    ASSERT_NE(p, std::string::npos) << n << r.out;
    at = p;
  }
  EXPECT_TRUE(std::regex_search(r.out, std::regex("\\ntrot_short +3 +3 +1\\.00  -\\n"))) << r.out;
  EXPECT_TRUE(std::regex_search(r.out, std::regex("\\nstand_tilt +3 +2 +0\\.67  -\\n"))) << r.out;
  for (const char* n : {"drop_seed2", "stand_tilt", "trot_short"})
    for (int seed = 1; seed <= 3; ++seed)
      for (const char* f : {"summary.json", "telemetry.csv", "run.log"})
        EXPECT_TRUE(fs::exists(dir() / "sweep" / n / ("seed-" + std::to_string(seed)) / f)) << n << seed << f;
  // Each summary has the seed it ran with, whatever the file says (drop_seed2's is 2).
  const nlohmann::json s3 =
      nlohmann::json::parse(read_file(dir() / "sweep" / "drop_seed2" / "seed-3" / "summary.json"));
  EXPECT_EQ(s3["seed"], 3);
  EXPECT_TRUE(has(read_file(dir() / "sweep" / "drop_seed2" / "seed-3" / "run.log"), " --seed 3\n"));
  // suite.json: every run with its seed and values, and each scenario's statistics.
  const nlohmann::json j = nlohmann::json::parse(read_file(dir() / "sweep" / "suite.json"));
  EXPECT_EQ(j["seeds"]["count"], 3);
  EXPECT_EQ(j["seeds"]["base"], 1);
  ASSERT_EQ(j["results"].size(), 9u);
  EXPECT_EQ(j["results"][4]["name"], "stand_tilt");
  EXPECT_EQ(j["results"][4]["seed"], 2);
  EXPECT_EQ(j["results"][4]["index"], 4);
  EXPECT_EQ(j["results"][4]["result"], "fail");
  ASSERT_EQ(j["scenarios"].size(), 3u);
  EXPECT_EQ(j["scenarios"][2]["name"], "trot_short");
  EXPECT_EQ(j["scenarios"][2]["runs"], 3);
  EXPECT_EQ(j["scenarios"][2]["pass_rate"], 1);
  // stand_tilt: 2 of 3 passed; its final heading's statistics computed here from the three
  // summaries (sd over n - 1, t(0.975, 2) = 4.302653) equal the suite's.
  const nlohmann::json& tilt = j["scenarios"][1];
  EXPECT_EQ(tilt["runs"], 3);
  EXPECT_EQ(tilt["passed"], 2);
  EXPECT_EQ(tilt["failed"], 1);
  EXPECT_DOUBLE_EQ(tilt["pass_rate"].get<double>(), 2.0 / 3.0);
  double yaw[3];
  for (int seed = 1; seed <= 3; ++seed) {
    const nlohmann::json s = nlohmann::json::parse(
        read_file(dir() / "sweep" / "stand_tilt" / ("seed-" + std::to_string(seed)) / "summary.json"));
    yaw[seed - 1] = s["expectations"][1]["value"].get<double>();
    EXPECT_EQ(s["expectations"][1]["passed"], seed != 2) << seed;
  }
  const double mean = (yaw[0] + yaw[1] + yaw[2]) / 3;
  const double sd = std::sqrt(
      ((yaw[0] - mean) * (yaw[0] - mean) + (yaw[1] - mean) * (yaw[1] - mean) + (yaw[2] - mean) * (yaw[2] - mean)) / 2);
  const nlohmann::json& heading = tilt["metrics"][1];
  EXPECT_EQ(heading["name"], "signal");
  EXPECT_EQ(heading["metric"], "final yaw_deg");
  EXPECT_EQ(heading["unit"], "deg");
  EXPECT_EQ(heading["n"], 3);
  EXPECT_NEAR(heading["mean"].get<double>(), mean, 1e-15);
  EXPECT_NEAR(heading["sd"].get<double>(), sd, 1e-15);
  EXPECT_NEAR(heading["ci95"][0].get<double>(), mean - 4.302653 * sd / std::sqrt(3.0), 1e-6 * sd);
  EXPECT_NEAR(heading["ci95"][1].get<double>(), mean + 4.302653 * sd / std::sqrt(3.0), 1e-6 * sd);
  // JUnit: one testcase per (scenario, seed).
  const Junit x = read_junit(dir() / "sweep.xml");
  ASSERT_TRUE(x.parsed);
  EXPECT_EQ(x.tests, 9);
  EXPECT_EQ(x.failures, 1);
  ASSERT_EQ(x.cases.size(), 9u);
  EXPECT_EQ(x.cases[0].name, "drop_seed2[seed=1]");
  EXPECT_EQ(x.cases[4].name, "stand_tilt[seed=2]");
  EXPECT_EQ(x.cases[4].result, "failure");
  EXPECT_EQ(x.cases[8].name, "trot_short[seed=3]");
}

TEST_F(SeedSweep, SameSeedsSameBitsAndAggregatesAnotherSeedOtherTelemetry) {
  for (const char* run : {"sweep", "again"}) ASSERT_EQ(suite(run).code, 1) << run << suite(run).err;
  const auto h = hashes(dir() / "sweep");
  ASSERT_EQ(h.size(), 9u);
  EXPECT_EQ(hashes(dir() / "again"), h);
  // The same aggregates, number for number (the JSON text of every scenario's statistics).
  const nlohmann::json a = nlohmann::json::parse(read_file(dir() / "sweep" / "suite.json"));
  const nlohmann::json b = nlohmann::json::parse(read_file(dir() / "again" / "suite.json"));
  EXPECT_EQ(a["scenarios"].dump(), b["scenarios"].dump());
  EXPECT_FALSE(a["scenarios"][1]["metrics"].empty());
  EXPECT_EQ(without_times(read_file(dir() / "sweep.xml")), without_times(read_file(dir() / "again.xml")));
  // Another seed, other noise: other telemetry; a run's own seed gives the unswept run's bits.
  EXPECT_NE(h.at("trot_short/seed-1"), h.at("trot_short/seed-2"));
  EXPECT_NE(h.at("stand_tilt/seed-1"), h.at("stand_tilt/seed-3"));
  const Result own = hyperdog("run " + kScenarios + "/zz_drop.yaml --out " + (dir() / "own").string());
  ASSERT_EQ(own.code, 0) << own.err;
  EXPECT_EQ(hash_of(dir() / "own" / "telemetry.csv"), h.at("drop_seed2/seed-2"));
  EXPECT_NE(hash_of(dir() / "own" / "telemetry.csv"), h.at("drop_seed2/seed-1"));
}

TEST_F(SeedSweep, ShardsSplitTheRunsAndMergeToTheSweep) {
  ASSERT_EQ(suite("sweep").code, 1) << suite("sweep").err;
  ASSERT_EQ(suite("s1").code, 1) << suite("s1").err;  // stand_tilt[seed=2], run 4
  ASSERT_EQ(suite("s2").code, 0) << suite("s2").err;
  // Runs i with i % 2 == K - 1: shard 1 has 5 of the 9, drop_seed2's seeds 1 and 3 among them.
  EXPECT_TRUE(has(suite("s1").err, "suite: 5 runs (seeds 1..3 of every scenario) (shard 1/2 of 9), 2 jobs"))
      << suite("s1").err;
  EXPECT_TRUE(has(suite("s1").out, "drop_seed2[seed=3]") && !has(suite("s1").out, "drop_seed2[seed=2]"));
  auto shards = hashes(dir() / "s1");
  shards.merge(hashes(dir() / "s2"));
  EXPECT_EQ(shards, hashes(dir() / "sweep"));
  const std::string d = dir().string();
  const Result m = hyperdog("merge " + d + "/s2 " + d + "/s1 --junit " + d + "/merged.xml --out " + d + "/merged");
  ASSERT_EQ(m.code, 1) << m.out << m.err;
  EXPECT_EQ(without_times(read_file(dir() / "merged.xml")), without_times(read_file(dir() / "sweep.xml")));
  const nlohmann::json merged = nlohmann::json::parse(read_file(dir() / "merged" / "suite.json"));
  const nlohmann::json single = nlohmann::json::parse(read_file(dir() / "sweep" / "suite.json"));
  EXPECT_EQ(merged["scenarios"].dump(), single["scenarios"].dump());
  EXPECT_TRUE(has(m.out, "per scenario, seeds 1..3")) << m.out;
  // A shard of the sweep with a shard of an unswept suite, or of other seeds: refused.
  const Result plain = hyperdog("suite " + kScenarios + "/hold_short.yaml --shard 2/2 --out " + d + "/plain");
  ASSERT_EQ(plain.code, 0) << plain.err;
  const Result mixed = hyperdog("merge " + d + "/s1 " + d + "/plain");
  EXPECT_EQ(mixed.code, 2);
  EXPECT_TRUE(has(mixed.err, "are not shards of the same suite")) << mixed.err;
  nlohmann::json other = nlohmann::json::parse(read_file(dir() / "s2" / "suite.json"));
  other["seeds"]["base"] = 2;
  for (auto& row : other["results"]) row["seed"] = row["seed"].get<int>() + 1;
  fs::create_directories(dir() / "other");
  std::ofstream(dir() / "other" / "suite.json") << other.dump(2);
  const Result foreign = hyperdog("merge " + d + "/s1 " + d + "/other");
  EXPECT_EQ(foreign.code, 2);
  EXPECT_TRUE(has(foreign.err, "(seeds 2..4) and ") &&
              has(foreign.err, "(seeds 1..3) are not shards of the same suite"))
      << foreign.err;
}

TEST(Suite, BadSeedArgumentsExitTwoBeforeAnyRun) {
  const fs::path d = temp_dir("bad_seeds");
  write_scenario(d / "a.yaml", 0.1);
  const std::pair<std::string, std::string> cases[] = {
      {"--seeds 0", "--seeds"},
      {"--seeds -2", "--seeds"},
      {"--seeds many", "--seeds"},
      {"--seeds 1000001", "--seeds"},
      {"--seed-base 5", "--seed-base requires --seeds"},
      {"--seeds 2 --seed-base -1", "--seed-base '-1': not a seed"},
      {"--seeds 2 --seed-base 1.5", "--seed-base '1.5': not a seed"},
      {"--seeds 2 --seed-base 18446744073709551615", "the last seed would not fit 64 bits"},
  };
  for (const auto& [args, message] : cases) {
    const Result r = hyperdog("suite " + (d / "a.yaml").string() + " " + args + " --out " + (d / "out").string());
    EXPECT_EQ(r.code, 2) << args << r.out << r.err;
    EXPECT_TRUE(has(r.err, message)) << message << " in: " << r.err;
    EXPECT_FALSE(fs::exists(d / "out" / "a")) << args;
  }
  // The largest base that fits runs.
  const Result top = hyperdog("suite " + (d / "a.yaml").string() +
                              " --seeds 2 --seed-base 18446744073709551614 --out " + (d / "out").string());
  EXPECT_EQ(top.code, 0) << top.err;
  EXPECT_TRUE(fs::exists(d / "out" / "a" / "seed-18446744073709551615" / "telemetry.csv"));
}

// ---------------------------------------------------------------------------------------
TEST(Suite, BadArgumentsExitTwoBeforeAnyRun) {
  const fs::path d = temp_dir("bad_args");
  write_scenario(d / "a.yaml", 0.1);
  fs::create_directories(d / "dup");
  write_scenario(d / "dup" / "one.yaml", 0.1, "name: same\n");
  write_scenario(d / "dup" / "two.yaml", 0.1, "name: same\n");
  fs::create_directories(d / "empty");
  std::ofstream(d / "empty" / "notes.txt") << "no scenarios here\n";
  const std::string a = (d / "a.yaml").string(), out = " --out " + (d / "out").string();
  const std::pair<std::string, std::string> cases[] = {
      {a + " --shard 3/2", "--shard 3/2: needs 1 <= K <= N"},
      {a + " --shard 0/2", "--shard 0/2: needs 1 <= K <= N"},
      {a + " --shard x", "--shard 'x': must be K/N"},
      {a + " --shard 1/", "--shard '1/': must be K/N"},
      {a + " --jobs 0", "--jobs"},
      {(d / "missing").string(), (d / "missing").string() + ": no such file or folder"},
      {(d / "empty").string(), (d / "empty").string() + ": no scenario files"},
      {(d / "dup").string(), "duplicate scenario name 'same': " + (d / "dup" / "one.yaml").string() + " and " +
                                 (d / "dup" / "two.yaml").string()},
      {a + " " + a, "the same scenario file given twice"},
      {a + " --camera orbit", "camera"},
  };
  for (const auto& [args, message] : cases) {
    const Result r = hyperdog("suite " + args + out);
    EXPECT_EQ(r.code, 2) << args << r.out << r.err;
    EXPECT_TRUE(has(r.err, message)) << message << " in: " << r.err;
    EXPECT_FALSE(fs::exists(d / "out" / "a")) << args;  // nothing ran
  }
  EXPECT_EQ(hyperdog("suite " + a).code, 2);  // --out is required
}

TEST(Suite, HelpAndRunQuiet) {
  for (const char* sub : {"suite --help", "merge --help"}) {
    const Result r = hyperdog(sub);
    EXPECT_EQ(r.code, 0) << sub << r.err;
    EXPECT_TRUE(has(r.out, "Usage")) << sub;
  }
  EXPECT_TRUE(has(hyperdog("suite --help").out, "--shard")) << "documents sharding";
  const std::string run_help = hyperdog("run --help").out;
  for (const char* part : {"--progress", "3 the simulation diverged", "128 + the signal"})
    EXPECT_TRUE(has(run_help, part)) << part << run_help;
  // `run --quiet`: the outputs, nothing printed.
  const fs::path d = temp_dir("quiet");
  write_scenario(d / "q.yaml", 0.2);
  const Result q = hyperdog("run " + (d / "q.yaml").string() + " --quiet --out " + (d / "out").string());
  EXPECT_EQ(q.code, 0) << q.err;
  EXPECT_EQ(q.out + q.err, "");
  EXPECT_TRUE(fs::exists(d / "out" / "summary.json"));
}

TEST(Suite, BadScenariosAreErrorsAndTheOthersStillRun) {
  const fs::path d = temp_dir("bad_scenario");
  write_scenario(d / "good.yaml", 0.5);
  write_scenario(d / "typo.yaml", 0.5, "duraton_s: 1\n");
  write_scenario(d / "rate.yaml", 0.5, "telemetry: {rate_Hz: 300}\n");  // fails in the run, not the parser
  const Result r = hyperdog("suite " + d.string() + " --jobs 2 --out " + (d / "out").string() + " --junit " +
                            (d / "junit.xml").string());
  EXPECT_EQ(r.code, 2) << r.out << r.err;
  // The good one ran; the others are errors with their reasons.
  EXPECT_TRUE(fs::exists(d / "out" / "good" / "telemetry.csv"));
  EXPECT_TRUE(has(r.out, "1 passed, 0 failed, 2 errors of 3")) << r.out;
  EXPECT_TRUE(std::regex_search(r.out, std::regex("typo +ERROR .*unknown key 'duraton_s'"))) << r.out;
  EXPECT_TRUE(std::regex_search(r.err, std::regex("ERROR typo +.*typo\\.yaml:4: .*unknown key 'duraton_s'"))) << r.err;
  const Junit j = read_junit(d / "junit.xml");
  ASSERT_TRUE(j.parsed);
  EXPECT_EQ(j.tests, 3);
  EXPECT_EQ(j.failures, 0);
  EXPECT_EQ(j.errors, 2);
  ASSERT_EQ(j.cases.size(), 3u);
  EXPECT_EQ(j.cases[0].name, "good");
  EXPECT_EQ(j.cases[0].result, "pass");
  EXPECT_EQ(j.cases[1].name, "rate");
  EXPECT_EQ(j.cases[1].result, "error");
  EXPECT_TRUE(has(j.cases[1].message, "telemetry rate")) << j.cases[1].message;
  EXPECT_TRUE(has(j.cases[1].body, "error: ")) << j.cases[1].body;  // run.log's last lines
  EXPECT_TRUE(has(read_file(d / "out" / "rate" / "run.log"), j.cases[1].message));
  EXPECT_EQ(j.cases[2].name, "typo");
  EXPECT_TRUE(has(j.cases[2].message, "typo.yaml:4: ")) << j.cases[2].message;
}

// A run that dies of a signal (a crash, or SIGKILL from the out-of-memory killer or a user) is an
// error row with its log's tail; the other runs go on.
class SuiteChildDies : public testing::TestWithParam<int> {};

TEST_P(SuiteChildDies, AsAnErrorForThatScenarioOnlyWithItsLogTail) {
  const int signal = GetParam();
  const fs::path d = temp_dir("crash_" + std::to_string(signal));
  write_scenario(d / "a_short.yaml", 0.5);
  write_scenario(d / "b_long.yaml", 600.0);
  write_scenario(d / "c_short.yaml", 0.5);
  const fs::path out = d / "out";
  // Under AddressSanitizer a SIGSEGV is the sanitizer's to report (it exits 1); the test wants
  // the crash itself, as without sanitizers.
  setenv("ASAN_OPTIONS", "handle_segv=0", 1);
  const pid_t suite = start_suite({d.string(), "--jobs", "1", "--out", out.string()}, d / "log.txt");
  ASSERT_GT(suite, 0);
  // One run at a time, the longest first: once b_long is writing telemetry, the suite's one child is it.
  std::vector<pid_t> kids;
  ASSERT_TRUE(wait_until([&] {
    kids = children_of(suite);
    return fs::exists(out / "b_long" / "telemetry.csv.partial") && kids.size() == 1;
  }));
  kill(kids[0], signal);
  int status = 0;
  ASSERT_EQ(waitpid(suite, &status, 0), suite);
  const std::string log = read_file(d / "log.txt");
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 2) << status << log;
  const std::string crashed = "crashed: signal " + std::to_string(signal) + " (" + strsignal(signal) + ")";
  EXPECT_TRUE(std::regex_search(log, std::regex("b_long +ERROR .*"))) << log;
  EXPECT_TRUE(has(log, crashed)) << log;
  EXPECT_TRUE(has(log, "2 passed, 0 failed, 1 error of 3")) << log;
  EXPECT_TRUE(fs::exists(out / "c_short" / "telemetry.csv"));  // the suite went on
  // The row in suite.json: the reason and the tail of the run's log.
  const nlohmann::json j = nlohmann::json::parse(read_file(out / "suite.json"));
  const nlohmann::json& row = j.at("results").at(1);
  EXPECT_EQ(row.at("name"), "b_long");
  EXPECT_EQ(row.at("result"), "error");
  EXPECT_EQ(row.at("error"), crashed);
  EXPECT_TRUE(has(row.at("log_tail").get<std::string>(), "$ hyperdog run " + (d / "b_long.yaml").string())) << row;
  // What the killed run had written stays, and nothing of it looks complete.
  EXPECT_TRUE(fs::exists(out / "b_long" / "telemetry.csv.partial"));
  EXPECT_FALSE(fs::exists(out / "b_long" / "telemetry.csv"));
  EXPECT_FALSE(fs::exists(out / "b_long" / "summary.json"));
}

INSTANTIATE_TEST_SUITE_P(Suite, SuiteChildDies, testing::Values(SIGSEGV, SIGKILL),
                         [](const testing::TestParamInfo<int>& p) {
                           return p.param == SIGKILL ? "Sigkill" : "Sigsegv";
                         });

TEST(Suite, InterruptStopsEveryRunAndReportsTheOnesNotStarted) {
  const fs::path d = temp_dir("interrupt");
  write_scenario(d / "a_short.yaml", 0.5);
  write_scenario(d / "long_a.yaml", 600.0);
  write_scenario(d / "long_b.yaml", 600.0);
  write_scenario(d / "zz_later.yaml", 0.5);
  const fs::path out = d / "out";
  const pid_t suite = start_suite(
      {d.string(), "--jobs", "2", "--out", out.string(), "--junit", (d / "junit.xml").string()}, d / "log.txt");
  ASSERT_GT(suite, 0);
  // The longest first: both long runs going (their telemetry being written: past their set-up),
  // the short ones waiting; then SIGINT to the suite alone.
  std::vector<pid_t> kids;
  ASSERT_TRUE(wait_until([&] {
    kids = children_of(suite);
    return kids.size() == 2 && fs::exists(out / "long_a" / "telemetry.csv.partial") &&
           fs::exists(out / "long_b" / "telemetry.csv.partial");
  })) << read_file(d / "log.txt");
  kill(suite, SIGINT);
  int status = 0;
  ASSERT_EQ(waitpid(suite, &status, 0), suite);
  const std::string log = read_file(d / "log.txt");
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 128 + SIGINT) << status << log;
  for (pid_t k : kids) EXPECT_TRUE(kill(k, 0) == -1 && errno == ESRCH) << k << " still runs";
  EXPECT_TRUE(has(log, "interrupted (Interrupt): stopped 2 running scenarios, 0 of 4 finished before")) << log;
  // The long runs got the signal, stopped after a step and wrote their summaries.
  for (const char* name : {"long_a", "long_b"}) {
    const std::string summary = read_file(out / name / "summary.json");
    EXPECT_TRUE(has(summary, "\"status\": \"interrupted\"")) << name << summary;
    EXPECT_TRUE(has(summary, "\"signal\": 2,")) << name << summary;
  }
  // The report: the stopped ones interrupted, the short ones not run.
  EXPECT_TRUE(has(log, "0 passed, 0 failed, 0 errors, 2 interrupted, 2 not run of 4")) << log;
  EXPECT_TRUE(std::regex_search(log, std::regex("long_a +INTERRUPTED .* run interrupted at t = [0-9.]+ s \\(step "
                                                "[0-9]+\\) by signal 2 \\(Interrupt\\)")))
      << log;
  const std::string suite_json = read_file(out / "suite.json");
  for (const char* part :
       {"\"name\": \"a_short\",\n      \"file\"", "\"interrupted\": 2,", "\"not_run\": 2,", "\"exit_code\": 130,"})
    EXPECT_TRUE(has(suite_json, part)) << part << "\n" << suite_json;
  const Junit j = read_junit(d / "junit.xml");
  ASSERT_TRUE(j.parsed) << read_file(d / "junit.xml");
  EXPECT_EQ(j.tests, 4);
  EXPECT_EQ(j.errors, 2);
  EXPECT_EQ(j.skipped, 2);
  ASSERT_EQ(j.cases.size(), 4u);  // in name order, whatever the order they ran in
  for (size_t i : {1u, 2u}) {
    EXPECT_EQ(j.cases[i].result, "error");
    EXPECT_EQ(j.cases[i].type, "interrupted");
    EXPECT_EQ(j.cases[i].message.rfind("run interrupted at t = ", 0), 0u) << j.cases[i].message;
  }
  for (size_t i : {0u, 3u}) EXPECT_EQ(j.cases[i].result, "skipped") << j.cases[i].name;
  EXPECT_EQ(j.cases[3].name, "zz_later");
  for (const char* name : {"a_short", "zz_later"}) EXPECT_FALSE(fs::exists(out / name / "run.log"));  // never started
}

// The rows of a telemetry file: their t_s values.
std::vector<double> telemetry_times(const fs::path& csv) {
  std::ifstream in(csv);
  std::vector<double> t;
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) t.push_back(std::stod(line.substr(0, line.find(','))));
  return t;
}

TEST(Run, InterruptFinishesTheStepWritesTheSummaryAndExits130) {
  const fs::path d = temp_dir("run_interrupt");
  write_scenario(d / "long.yaml", 600.0);
  const fs::path out = d / "out";
  const pid_t run = start_hyperdog({"run", (d / "long.yaml").string(), "--out", out.string(), "--progress"},
                                   d / "stdout.txt", d / "stderr.txt");
  ASSERT_GT(run, 0);
  // Started (telemetry open), and a progress line printed (--progress: stderr is a file here).
  ASSERT_TRUE(wait_until([&] {
    return fs::exists(out / "telemetry.csv.partial") && has(read_file(d / "stderr.txt"), "ETA");
  })) << read_file(d / "stderr.txt");
  kill(run, SIGINT);
  int status = 0;
  ASSERT_EQ(waitpid(run, &status, 0), run);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 128 + SIGINT) << status << read_file(d / "stderr.txt");
  const std::string err = read_file(d / "stderr.txt");
  EXPECT_TRUE(std::regex_search(err, std::regex("long: [0-9.]+ of 600\\.0 s simulated, [0-9.]+x real time, ETA "
                                                "[0-9.]+ s\\n")))
      << err;
  // The summary: interrupted at a step; the telemetry's rows end at that step.
  const nlohmann::json s = nlohmann::json::parse(read_file(out / "summary.json"));
  EXPECT_EQ(s.at("status"), "interrupted");
  EXPECT_EQ(s.at("passed"), false);
  const nlohmann::json& stop = s.at("interruption");
  EXPECT_EQ(stop.at("signal"), SIGINT);
  const int64_t step = stop.at("step").get<int64_t>();
  EXPECT_GT(step, 0);
  EXPECT_LT(step, 600000);
  EXPECT_EQ(s.at("steps"), step);
  EXPECT_FALSE(fs::exists(out / "telemetry.csv.partial"));  // renamed: complete up to the step
  const std::vector<double> t = telemetry_times(out / "telemetry.csv");
  ASSERT_FALSE(t.empty());
  EXPECT_EQ(t.back(), stop.at("t_s").get<double>());
  EXPECT_NEAR(t.back(), static_cast<double>(step) * 0.001, 1e-9);
  EXPECT_EQ(s.at("telemetry_rows").get<size_t>(), t.size());
  EXPECT_TRUE(has(read_file(d / "stdout.txt"), "INTERRUPTED: run interrupted at t = ")) << read_file(d / "stdout.txt");
  for (const auto& e : s.at("expectations")) EXPECT_EQ(e.at("passed"), false);
}

TEST(Run, QuietPrintsNoProgress) {
  const fs::path d = temp_dir("run_quiet");
  write_scenario(d / "long.yaml", 600.0);
  const fs::path out = d / "out";
  const pid_t run = start_hyperdog({"run", (d / "long.yaml").string(), "--out", out.string(), "--progress", "-q"},
                                   d / "stdout.txt", d / "stderr.txt");
  ASSERT_GT(run, 0);
  // Well past the first progress line's time: 20 MB of telemetry is about 1 s of the run.
  ASSERT_TRUE(wait_until([&] {
    std::error_code ec;
    return fs::file_size(out / "telemetry.csv.partial", ec) > 20'000'000 && !ec;
  }));
  kill(run, SIGTERM);
  int status = 0;
  ASSERT_EQ(waitpid(run, &status, 0), run);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 128 + SIGTERM) << status;
  EXPECT_EQ(read_file(d / "stdout.txt") + read_file(d / "stderr.txt"), "");
  EXPECT_TRUE(has(read_file(out / "summary.json"), "\"signal\": 15,"));
}

TEST(Suite, ADivergedScenarioIsItsOwnOutcomeAndMergeKeepsIt) {
  const fs::path d = temp_dir("diverged");
  write_scenario(d / "good.yaml", 0.5);
  write_scenario(d / "boom.yaml", 0.5,
                 "disturbances:\n  - push: {t: 0.2, force_N: [0, 5000, 0], duration_s: 0.3}\n"
                 "expect:\n  - no_fall: {}\n");
  const fs::path out = d / "out";
  const Result r =
      hyperdog("suite " + d.string() + " --jobs 2 --out " + out.string() + " --junit " + (d / "junit.xml").string());
  EXPECT_EQ(r.code, 3) << r.out << r.err;
  // 5 kN for 0.3 s on 5 kg: at step 224 a step gains 1.2 J that no force explains.
  const std::string reason = "run diverged at t = 0.224 s (step 224): energy_jump_J = ";
  const std::string reason_re = "run diverged at t = 0\\.224 s \\(step 224\\): energy_jump_J = [0-9.]+ J > 1 J";
  EXPECT_TRUE(std::regex_search(r.err, std::regex("DIVERGED boom +0\\.2 s in [0-9.]+ s  " + reason_re))) << r.err;
  EXPECT_TRUE(std::regex_search(r.out, std::regex("boom +DIVERGED +0\\.22 +[0-9.]+ +[0-9.]+  " + reason_re))) << r.out;
  EXPECT_TRUE(has(r.out, "1 passed, 0 failed, 0 errors, 1 diverged of 2; 0.72 s simulated")) << r.out;
  const std::string suite_json = read_file(out / "suite.json");
  EXPECT_TRUE(has(suite_json, "\"result\": \"diverged\",")) << suite_json;
  EXPECT_TRUE(has(suite_json, "\"diverged\": 1,")) << suite_json;
  // JUnit: an <error type="diverged"> with the reason; its body is the run's last lines.
  const Junit j = read_junit(d / "junit.xml");
  ASSERT_TRUE(j.parsed) << read_file(d / "junit.xml");
  EXPECT_EQ(j.tests, 2);
  EXPECT_EQ(j.failures, 0);
  EXPECT_EQ(j.errors, 1);
  ASSERT_EQ(j.cases.size(), 2u);
  EXPECT_EQ(j.cases[0].name, "boom");
  EXPECT_EQ(j.cases[0].result, "error");
  EXPECT_EQ(j.cases[0].type, "diverged");
  EXPECT_EQ(j.cases[0].message.rfind(reason, 0), 0u) << j.cases[0].message;
  EXPECT_TRUE(has(j.cases[0].body, "diverged: " + reason)) << j.cases[0].body;
  EXPECT_EQ(j.cases[1].result, "pass");
  // merge keeps the outcome: the same JUnit but for times, the same exit code and counts.
  const Result m = hyperdog("merge " + out.string() + " --junit " + (d / "merged.xml").string() + " --out " +
                            (d / "merged").string());
  EXPECT_EQ(m.code, 3) << m.out << m.err;
  EXPECT_EQ(without_times(read_file(d / "merged.xml")), without_times(read_file(d / "junit.xml")));
  EXPECT_TRUE(has(m.out, "1 passed, 0 failed, 0 errors, 1 diverged of 2")) << m.out;
  EXPECT_TRUE(has(read_file(d / "merged" / "suite.json"), "\"result\": \"diverged\","))
      << read_file(d / "merged" / "suite.json");
}

TEST(Suite, VideoPerScenarioOnRequest) {
  const fs::path d = temp_dir("video");
  write_scenario(d / "clip.yaml", 0.5);
  const Result r = hyperdog("suite " + (d / "clip.yaml").string() + " --out " + (d / "out").string() +
                            " --video --camera side --fps 10 --width 160 --height 120");
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_GT(fs::file_size(d / "out" / "clip" / "video.mp4"), 500u);
  EXPECT_TRUE(has(read_file(d / "out" / "clip" / "run.log"), "(5 frames)"))
      << read_file(d / "out" / "clip" / "run.log");
}

TEST(Suite, FailedExpectationsFailTheSuiteWithTheirReasons) {
  const fs::path d = temp_dir("expect");
  const Result r = hyperdog("suite " + kScenarios + "/expect --out " + (d / "out").string() + " --junit " +
                            (d / "junit.xml").string());
  EXPECT_EQ(r.code, 1) << r.out << r.err;
  EXPECT_TRUE(has(r.out, "1 passed, 1 failed, 0 errors of 2")) << r.out;
  // The failure's reason is the one in the run's summary.json.
  const std::string summary = read_file(d / "out" / "hold_must_walk" / "summary.json");
  const Junit j = read_junit(d / "junit.xml");
  ASSERT_TRUE(j.parsed);
  EXPECT_EQ(j.failures, 1);
  EXPECT_EQ(j.errors, 0);
  ASSERT_EQ(j.cases.size(), 2u);
  EXPECT_EQ(j.cases[0].name, "hold_must_walk");
  EXPECT_EQ(j.cases[0].result, "failure");
  const std::string prefix = "distance: ";
  ASSERT_TRUE(j.cases[0].message.rfind(prefix, 0) == 0) << j.cases[0].message;
  EXPECT_TRUE(has(summary, "\"reason\": \"" + j.cases[0].message.substr(prefix.size()) + "\"")) << summary;
  EXPECT_TRUE(has(r.out, j.cases[0].message)) << r.out;  // the table's reason column
  EXPECT_EQ(j.cases[1].result, "pass");
}

// A JUnit element's <properties> as name -> value.
std::map<std::string, std::string> properties_of(const tinyxml2::XMLElement* e) {
  std::map<std::string, std::string> out;
  const tinyxml2::XMLElement* props = e ? e->FirstChildElement("properties") : nullptr;
  for (const tinyxml2::XMLElement* p = props ? props->FirstChildElement("property") : nullptr; p;
       p = p->NextSiblingElement("property"))
    out[p->Attribute("name") ? p->Attribute("name") : ""] = p->Attribute("value") ? p->Attribute("value") : "";
  return out;
}

nlohmann::json read_json(const fs::path& p) {
  return nlohmann::json::parse(read_file(p));
}

// The controller parameter set of each run: its hash and the values unlike the model's, from
// summary.json into the suite.json row and the testcase's properties; read back by merge.
TEST(Suite, SuiteJsonAndJunitRecordTheParameterSet) {
  const fs::path d = temp_dir("params_set");
  std::ofstream(d / "tuned.yaml") << "failsafe:\n  link_hold_us: 600000\n";
  const Result r = hyperdog("suite " + kScenarios + "/trot_short.yaml --params " + (d / "tuned.yaml").string() +
                            " --out " + (d / "out").string() + " --junit " + (d / "junit.xml").string());
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  const nlohmann::json summary = read_json(d / "out" / "trot_short" / "summary.json");
  const nlohmann::json row = read_json(d / "out" / "suite.json").at("results")[0];
  EXPECT_EQ(row.at("params_sha256"), summary.at("parameters").at("sha256"));
  EXPECT_EQ(row.at("params_sha256").get<std::string>().size(), 64u);
  EXPECT_EQ(row.at("params_overrides"), nlohmann::json({{"failsafe.link_hold_us", 600000}}));
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.LoadFile((d / "junit.xml").string().c_str()), tinyxml2::XML_SUCCESS);
  const auto props =
      properties_of(doc.FirstChildElement("testsuites")->FirstChildElement("testsuite")->FirstChildElement("testcase"));
  EXPECT_EQ(props.at("params_sha256"), row.at("params_sha256"));
  EXPECT_EQ(nlohmann::json::parse(props.at("params_overrides")), row.at("params_overrides"));
  // merge reads the row back with its set.
  const Result m = hyperdog("merge " + (d / "out").string() + " --out " + (d / "merged").string());
  ASSERT_EQ(m.code, 0) << m.out << m.err;
  EXPECT_EQ(read_json(d / "merged" / "suite.json").at("results")[0].at("params_sha256"), row.at("params_sha256"));
}

TEST(Suite, SuiteJsonAndJunitRecordProvenanceAndEveryExpectationsValue) {
  const fs::path d = temp_dir("provenance");
  const Result r = hyperdog("suite " + kScenarios + "/expect --seeds 2 --out " + (d / "out").string() + " --junit " +
                            (d / "junit.xml").string());
  ASSERT_EQ(r.code, 1) << r.out << r.err;  // hold_must_walk fails its distance
  const nlohmann::json suite = read_json(d / "out" / "suite.json");
  EXPECT_EQ(suite.at("format"), "hyperdog-suite-3");
  const nlohmann::json& pv = suite.at("provenance");
  EXPECT_EQ(pv.at("drive"), "controller");
  EXPECT_TRUE(pv.at("firmware_sha256").is_null());
  EXPECT_TRUE(has(r.out, "drive: in-process controller; build: commit " + pv.at("git_commit").get<std::string>()))
      << r.out;

  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.LoadFile((d / "junit.xml").string().c_str()), tinyxml2::XML_SUCCESS);
  const tinyxml2::XMLElement* ts = doc.FirstChildElement("testsuites")->FirstChildElement("testsuite");
  const auto suite_props = properties_of(ts);
  EXPECT_EQ(suite_props.at("git_commit"), pv.at("git_commit"));
  EXPECT_EQ(suite_props.at("git_tree"), pv.at("git_tree"));
  EXPECT_EQ(suite_props.at("drive"), "controller");

  // Each run: its row and testcase carry what its summary.json says.
  const nlohmann::json& rows = suite.at("results");
  ASSERT_EQ(rows.size(), 4u);
  const tinyxml2::XMLElement* tc = ts->FirstChildElement("testcase");
  int values = 0, failed = 0;
  for (const nlohmann::json& row : rows) {
    ASSERT_NE(tc, nullptr);
    const fs::path run_dir =
        d / "out" / row.at("name").get<std::string>() / ("seed-" + std::to_string(row.at("seed").get<uint64_t>()));
    const nlohmann::json summary = read_json(run_dir / "summary.json");
    const nlohmann::json& spv = summary.at("provenance");
    EXPECT_EQ(spv.at("git_commit"), pv.at("git_commit"));
    EXPECT_EQ(row.at("model_sha256"), spv.at("model_sha256"));
    EXPECT_EQ(row.at("model_sha256").get<std::string>().size(), 64u);
    EXPECT_EQ(row.at("drive"), "servo hold");
    EXPECT_EQ(spv.at("seed"), row.at("seed"));
    const auto props = properties_of(tc);
    EXPECT_EQ(props.at("seed"), std::to_string(row.at("seed").get<uint64_t>()));
    EXPECT_EQ(props.at("model_sha256"), row.at("model_sha256"));
    EXPECT_EQ(props.at("drive"), "servo hold");
    // Every expectation: its value (read back to the same double), unit and verdict.
    for (const nlohmann::json& e : summary.at("expectations")) {
      const std::string key = "expectation." + e.at("name").get<std::string>();
      ASSERT_TRUE(props.count(key + ".value")) << key;
      EXPECT_EQ(std::stod(props.at(key + ".value")), e.at("value").get<double>()) << key;
      EXPECT_EQ(props.at(key + ".unit"), e.at("unit")) << key;
      EXPECT_EQ(props.at(key + ".metric"), e.at("metric")) << key;
      EXPECT_EQ(props.at(key + ".passed"), e.at("passed").get<bool>() ? "true" : "false") << key;
      ++values;
      failed += !e.at("passed").get<bool>();
    }
    tc = tc->NextSiblingElement("testcase");
  }
  EXPECT_EQ(values, 6);  // 2 seeds x (2 + 1) expectations
  EXPECT_EQ(failed, 2);  // hold_must_walk's distance, both seeds
  // suite.json's metrics carry the verdicts too; merge keeps provenance and properties.
  EXPECT_EQ(rows[0].at("metrics")[1].at("passed"), false);
  const Result m = hyperdog("merge " + (d / "out").string() + " --junit " + (d / "merged.xml").string() + " --out " +
                            (d / "merged").string());
  EXPECT_EQ(m.code, 1) << m.err;
  EXPECT_EQ(without_times(read_file(d / "merged.xml")), without_times(read_file(d / "junit.xml")));
  EXPECT_EQ(read_json(d / "merged" / "suite.json").at("provenance"), pv);
}

TEST(Suite, ForceIsNeededToWriteWhereAnotherRunsResultsAre) {
  const fs::path d = temp_dir("force");
  write_scenario(d / "a.yaml", 0.2);
  const fs::path out = d / "out";
  ASSERT_EQ(hyperdog("suite " + (d / "a.yaml").string() + " --out " + out.string()).code, 0);
  const std::string suite_json = read_file(out / "suite.json"), summary = read_file(out / "a" / "summary.json");
  const auto mtime = fs::last_write_time(out / "a" / "telemetry.csv");
  // Again into the same folder: refused before anything is touched.
  const Result again = hyperdog("suite " + (d / "a.yaml").string() + " --out " + out.string() + " --junit " +
                                (out / "report.xml").string());
  EXPECT_EQ(again.code, 2) << again.out << again.err;
  EXPECT_TRUE(has(again.err, "error: " + out.string() +
                                 ": already holds another run's results: " + (out / "suite.json").string() +
                                 " and 1 run summary (" + (out / "a" / "summary.json").string() + ")"))
      << again.err;
  EXPECT_TRUE(has(again.err, "give --force")) << again.err;
  EXPECT_EQ(read_file(out / "suite.json"), suite_json);
  EXPECT_EQ(read_file(out / "a" / "summary.json"), summary);
  EXPECT_EQ(fs::last_write_time(out / "a" / "telemetry.csv"), mtime);
  EXPECT_FALSE(fs::exists(out / "report.xml"));
  // A folder with only a run's summary (`hyperdog run --out OUT/x`, a seed sweep's) is refused too.
  ASSERT_EQ(hyperdog("run " + (d / "a.yaml").string() + " --quiet --out " + (d / "runs" / "x").string()).code, 0);
  const Result over_run = hyperdog("suite " + (d / "a.yaml").string() + " --out " + (d / "runs").string());
  EXPECT_EQ(over_run.code, 2) << over_run.err;
  EXPECT_TRUE(has(over_run.err, "1 run summary (" + (d / "runs" / "x" / "summary.json").string() + ")"))
      << over_run.err;
  ASSERT_EQ(hyperdog("suite " + (d / "a.yaml").string() + " --seeds 2 --out " + (d / "sweep").string()).code, 0);
  fs::remove(d / "sweep" / "suite.json");
  const Result over_sweep = hyperdog("suite " + (d / "a.yaml").string() + " --out " + (d / "sweep").string());
  EXPECT_EQ(over_sweep.code, 2) << over_sweep.err;
  EXPECT_TRUE(has(over_sweep.err, "2 run summaries (" + (d / "sweep" / "a" / "seed-1" / "summary.json").string()))
      << over_sweep.err;
  // With --force it runs and replaces them.
  const Result forced = hyperdog("suite " + (d / "a.yaml").string() + " --force --out " + out.string());
  EXPECT_EQ(forced.code, 0) << forced.err;
  EXPECT_NE(read_file(out / "suite.json"), suite_json);  // another wall time
  // An empty or fresh folder needs nothing.
  fs::create_directories(d / "empty");
  EXPECT_EQ(hyperdog("suite " + (d / "a.yaml").string() + " --out " + (d / "empty").string()).code, 0);
}

TEST(Suite, FirmwareRunsEveryControllerScenarioAndSkipsTheHoldOnes) {
  const fs::path d = temp_dir("firmware");
  const fs::path out = d / "out";
  // A short stand-up with the controller drive, the bundled short trot, and a hold scenario.
  std::ofstream(d / "stand_up.yaml") << "model: " << HYPERDOG_MODEL
                                     << "\nduration_s: 1.0\ngamepad:\n  events:\n    - {t: 0.2, tap: start}\n";
  const Result r =
      hyperdog("suite " + (d / "stand_up.yaml").string() + " " + kScenarios + "/trot_short.yaml " + kScenarios +
               "/hold_short.yaml --firmware --jobs 2 --out " + out.string() + " --junit " + (d / "junit.xml").string());
  EXPECT_TRUE(r.code == 0 || r.code == 1) << r.out << r.err;  // skipped is neither an error nor a failure
  EXPECT_TRUE(has(r.err, "firmware in the loop")) << r.err;
  EXPECT_TRUE(std::regex_search(r.out, std::regex("hold_short +SKIPPED .*the firmware runs only the controller drive")))
      << r.out;
  EXPECT_TRUE(has(r.out, ", 1 skipped of 3;")) << r.out;
  EXPECT_TRUE(has(r.out, "drive: firmware in the loop; build: commit ")) << r.out;
  EXPECT_FALSE(fs::exists(out / "hold_short" / "summary.json"));
  // The others ran with the firmware: `run --firmware`, and their summaries say so.
  for (const char* n : {"stand_up", "trot_short"}) {
    EXPECT_TRUE(has(read_file(out / n / "run.log"), " --firmware")) << n;
    const nlohmann::json summary = read_json(out / n / "summary.json");
    EXPECT_EQ(summary.at("provenance").at("drive"), "firmware") << n;
    EXPECT_EQ(summary.at("provenance").at("firmware_sha256").get<std::string>().size(), 64u) << n;
    const std::string header = read_file(out / n / "telemetry.csv").substr(0, 20000);
    EXPECT_TRUE(has(header.substr(0, header.find('\n')), ",fw_current_latched,")) << n;
  }
  // suite.json and JUnit state the drive; the hold scenario is <skipped> with the reason.
  const nlohmann::json suite = read_json(out / "suite.json");
  EXPECT_EQ(suite.at("provenance").at("drive"), "firmware");
  EXPECT_EQ(suite.at("provenance").at("firmware_sha256"),
            read_json(out / "stand_up" / "summary.json").at("provenance").at("firmware_sha256"));
  EXPECT_EQ(suite.at("aggregate").at("skipped"), 1);
  EXPECT_EQ(suite.at("results")[0].at("result"), "skipped");
  EXPECT_EQ(suite.at("results")[0].at("drive"), "servo hold");
  EXPECT_EQ(suite.at("results")[1].at("drive"), "firmware");
  const Junit j = read_junit(d / "junit.xml");
  ASSERT_TRUE(j.parsed);
  EXPECT_EQ(j.skipped, 1);
  ASSERT_EQ(j.cases.size(), 3u);
  EXPECT_EQ(j.cases[0].name, "hold_short");
  EXPECT_EQ(j.cases[0].result, "skipped");
  EXPECT_TRUE(has(j.cases[0].message, "servo hold")) << j.cases[0].message;
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.LoadFile((d / "junit.xml").string().c_str()), tinyxml2::XML_SUCCESS);
  const auto props = properties_of(doc.FirstChildElement("testsuites")->FirstChildElement("testsuite"));
  EXPECT_EQ(props.at("drive"), "firmware");
  EXPECT_EQ(props.at("firmware_sha256"), suite.at("provenance").at("firmware_sha256"));
  // A failing firmware run names its first protection event (the bundled trot latches a knee).
  for (const nlohmann::json& row : suite.at("results"))
    if (row.at("result") == "fail") {
      ASSERT_GT(row.at("events").get<int>(), 0) << row;
      EXPECT_TRUE(has(r.out, row.at("first_event").get<std::string>().substr(0, 60))) << r.out;
    }
}

TEST_F(SuiteRuns, MergeNeedsTheShardsOfOneBuildAndModel) {
  for (const char* run : {"s1", "s2"}) ASSERT_EQ(suite(run).code, 0) << run << suite(run).err;
  const std::string d = dir().string();
  const nlohmann::json s2 = read_json(dir() / "s2" / "suite.json");
  // A shard of another commit, another drive, another model file: errors naming both values.
  const std::string commit = s2.at("provenance").at("git_commit");
  nlohmann::json other_commit = s2, other_drive = s2, other_model = s2;
  other_commit["provenance"]["git_commit"] = "0123456789abcdef0123456789abcdef01234567";
  other_drive["provenance"]["drive"] = "firmware";
  other_drive["provenance"]["firmware_sha256"] = std::string(64, 'f');
  // The model of s2's row (hold_short) is trot_short's in s1: the same file.
  other_model["results"][0]["model_sha256"] = std::string(64, 'a');
  const std::string model_hash = read_json(dir() / "s1" / "suite.json").at("results")[0].at("model_sha256");
  const std::pair<nlohmann::json, std::vector<std::string>> cases[] = {
      {other_commit,
       {"commit 0123456789abcdef0123456789abcdef01234567", "commit " + commit, "not run by the same build"}},
      {other_drive, {"drive: firmware " + std::string(64, 'f'), "drive: in-process controller"}},
      {other_model, {"differs between the shards: sha256 ", std::string(64, 'a'), model_hash}},
  };
  int i = 0;
  for (const auto& [shard, parts] : cases) {
    const fs::path f = dir() / ("foreign" + std::to_string(i++));
    fs::create_directories(f);
    std::ofstream(f / "suite.json") << shard.dump(2);
    const Result r = hyperdog("merge " + d + "/s1 " + f.string());
    EXPECT_EQ(r.code, 2) << r.out << r.err;
    for (const std::string& part : parts) EXPECT_TRUE(has(r.err, part)) << part << " in: " << r.err;
  }
  // The shards themselves merge, with their provenance carried over.
  const Result m = hyperdog("merge " + d + "/s1 " + d + "/s2 --out " + d + "/merged_pv");
  ASSERT_EQ(m.code, 0) << m.err;
  EXPECT_EQ(read_json(dir() / "merged_pv" / "suite.json").at("provenance"), s2.at("provenance"));
}

// ---------------------------------------------------------------------------------------
// Merge on hand-written shard files: failures and errors, XML escaping, exit codes.
TEST(Merge, CarriesFailuresAndErrorsEscaped) {
  const fs::path d = temp_dir("merge_synthetic");
  const auto row = [](int index, const char* name, const char* result, int code, const char* failures,
                      const char* error) {
    return std::string("{\"index\": ") + std::to_string(index) + ", \"name\": \"" + name + "\", \"file\": \"s/" + name +
           ".yaml\", \"result\": \"" + result + "\", \"exit_code\": " + std::to_string(code) +
           ", \"signal\": 0, \"sim_time_s\": 2.5, \"wall_time_s\": 0.5, \"failures\": [" + failures +
           "], \"error\": \"" + error + "\", \"log_tail\": \"\"}";
  };
  const auto shard = [](int k, int n, const std::string& rows) {
    return "{\"format\": \"hyperdog-suite-1\", \"shard\": {\"index\": " + std::to_string(k) +
           ", \"count\": " + std::to_string(n) +
           "}, \"selection_size\": 3, \"jobs\": 2, \"shards_merged\": 0, "
           "\"longest_shard_wall_s\": 0, \"results\": [" +
           rows + "], \"aggregate\": {\"wall_time_s\": 1.0}}\n";
  };
  const std::string reason = R"(moved 0.01 m < 1 m & \"fast\" <x> 'q')";
  fs::create_directories(d / "a");
  fs::create_directories(d / "b");
  std::ofstream(d / "a" / "suite.json") << shard(
      1, 2,
      row(0, "alpha", "fail", 1, ("{\"name\": \"distance\", \"reason\": \"" + reason + "\"}").c_str(), "") + ", " +
          row(2, "gamma", "error", 2, "", R"(gamma.yaml:3: bad \"x\"\nsecond line)"));
  std::ofstream(d / "b" / "suite.json") << shard(2, 2, row(1, "beta", "pass", 0, "", ""));
  const Result r =
      hyperdog("merge " + (d / "b").string() + " " + (d / "a").string() + " --junit " + (d / "j.xml").string());
  EXPECT_EQ(r.code, 2) << r.out << r.err;
  const Junit j = read_junit(d / "j.xml");
  ASSERT_TRUE(j.parsed) << read_file(d / "j.xml");
  EXPECT_EQ(j.tests, 3);
  EXPECT_EQ(j.failures, 1);
  EXPECT_EQ(j.errors, 1);
  ASSERT_EQ(j.cases.size(), 3u);
  EXPECT_EQ(j.cases[0].name, "alpha");
  EXPECT_EQ(j.cases[0].result, "failure");
  EXPECT_EQ(j.cases[0].message, "distance: moved 0.01 m < 1 m & \"fast\" <x> 'q'");
  EXPECT_EQ(j.cases[1].result, "pass");
  EXPECT_EQ(j.cases[2].result, "error");
  EXPECT_EQ(j.cases[2].message, "gamma.yaml:3: bad \"x\"\nsecond line");
  EXPECT_TRUE(std::regex_search(r.out, std::regex("alpha +FAIL +2\\.50 +0\\.50 +5\\.0  distance: moved 0\\.01 m")))
      << r.out;
  EXPECT_TRUE(has(r.out, "1 passed, 1 failed, 1 error of 3; 7.50 s simulated in 2.00 s wall summed over 2 shards"))
      << r.out;
  // Without the error: exit code 1.
  std::ofstream(d / "a" / "suite.json") << shard(
      1, 2,
      row(0, "alpha", "fail", 1, "{\"name\": \"d\", \"reason\": \"r\"}", "") + ", " +
          row(2, "gamma", "pass", 0, "", ""));
  EXPECT_EQ(hyperdog("merge " + (d / "a").string() + " " + (d / "b").string()).code, 1);
  // A scenario in two shards.
  std::ofstream(d / "b" / "suite.json") << shard(2, 2, row(1, "alpha", "pass", 0, "", ""));
  const Result twice = hyperdog("merge " + (d / "a").string() + " " + (d / "b").string());
  EXPECT_EQ(twice.code, 2);
  EXPECT_TRUE(has(twice.err, "scenario 'alpha' appears in both")) << twice.err;
}

}  // namespace
