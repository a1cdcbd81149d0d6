// `hyperdog compare` through the CLI on two small real suites: the baseline and a candidate
// whose trot scenario moves at a quarter of the stick (tests/sim/app/compare_scenarios/), so
// its distance really changes and fails; the outputs, exit codes, bad input, `hyperdog
// suite`'s report.html, and the report rendered by headless Chromium.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>

#include "tests/common/test_files.hpp"

namespace {

using hyperdog::test::read_file;
namespace fs = std::filesystem;

const std::string kScenarios = HYPERDOG_COMPARE_SCENARIOS;
const fs::path kWork = HYPERDOG_COMPARE_WORK;

struct Result {
  int code = -1;
  std::string out, err;
};

// A shell command, stdout and stderr apart.
Result shell(const std::string& cmd) {
  static int calls = 0;
  const fs::path err = fs::temp_directory_path() /
                       ("hyperdog_compare_test_stderr_" + std::to_string(getpid()) + "_" + std::to_string(calls++));
  Result r;
  FILE* p = popen((cmd + " 2>" + err.string()).c_str(), "r");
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

Result hyperdog(const std::string& args) {
  return shell(std::string(HYPERDOG_BIN) + " " + args);
}

// The suites, run once per build of hyperdog and of this test and shared by the tests (their processes
// take turns through a lock file): kWork/base and kWork/cand, seeds 1..3, and kWork/other_seeds,
// the baseline's scenarios with seeds 11 and 12.
const fs::path& suites() {
  static const fs::path dir = [] {
    fs::create_directories(kWork);
    const int lock = open((kWork / "lock").c_str(), O_CREAT | O_RDWR, 0644);
    flock(lock, LOCK_EX);
    const fs::path stamp = kWork / "done";
    const bool fresh = fs::exists(stamp) && fs::last_write_time(stamp) >= fs::last_write_time(HYPERDOG_BIN) &&
                       fs::last_write_time(stamp) >= fs::last_write_time("/proc/self/exe") &&
                       fs::last_write_time(stamp) >= fs::last_write_time(kScenarios + "/cand/trot_c.yaml");
    if (!fresh) {
      fs::remove(stamp);
      const Result b =
          hyperdog("suite " + kScenarios + "/base --seeds 3 --jobs 2 --force --out " + (kWork / "base").string());
      const Result c =
          hyperdog("suite " + kScenarios + "/cand --seeds 3 --jobs 2 --force --out " + (kWork / "cand").string());
      const Result o = hyperdog("suite " + kScenarios + "/base --seeds 2 --seed-base 11 --jobs 2 --force --out " +
                                (kWork / "other_seeds").string());
      // The baseline passes; the candidate's trot fails its distance.
      EXPECT_EQ(b.code, 0) << b.out << b.err;
      EXPECT_EQ(c.code, 1) << c.out << c.err;
      EXPECT_EQ(o.code, 0) << o.out << o.err;
      if (b.code == 0 && c.code == 1 && o.code == 0) std::ofstream(stamp) << "ok\n";
    }
    flock(lock, LOCK_UN);
    close(lock);
    return kWork;
  }();
  return dir;
}

// `hyperdog compare` of two of the suites into a fresh folder under kWork.
Result compare(const std::string& base, const std::string& cand, const std::string& out, const std::string& more = "") {
  fs::remove_all(kWork / out);
  return hyperdog("compare " + (suites() / base).string() + " " + (suites() / cand).string() + " --out " +
                  (kWork / out).string() + " " + more);
}

nlohmann::json scenario(const nlohmann::json& j, const std::string& name) {
  for (const auto& s : j["scenarios"])
    if (s["name"] == name) return s;
  return nullptr;
}
nlohmann::json metric(const nlohmann::json& s, const std::string& key) {
  for (const auto& m : s["metrics"])
    if (m["key"] == key) return m;
  return nullptr;
}

TEST(Compare, ARegressedCandidateExitsOneWithTheNewlyFailingScenarioFirst) {
  const Result r = compare("base", "cand", "cmp_bc");
  EXPECT_EQ(r.code, 1) << r.out << r.err;
  // The table: trot_c first, newly failing, its distance worse.
  const size_t trot = r.out.find("trot_c "), hold = r.out.find("hold_c ");
  ASSERT_NE(trot, std::string::npos) << r.out;
  ASSERT_NE(hold, std::string::npos) << r.out;
  EXPECT_LT(trot, hold) << r.out;
  EXPECT_NE(r.out.find("newly_failing"), std::string::npos) << r.out;
  EXPECT_TRUE(std::regex_search(r.out, std::regex(R"(worse +distance )"))) << r.out;
  EXPECT_NE(r.out.find("1 newly failing, 0 worse, 0 better, 0 changed, 1 same"), std::string::npos) << r.out;
}

TEST(Compare, CompareJsonHoldsTheVerdictsDirectionsAndPairing) {
  const Result r = compare("base", "cand", "cmp_json");
  ASSERT_EQ(r.code, 1) << r.err;
  const nlohmann::json j = nlohmann::json::parse(read_file(kWork / "cmp_json" / "compare.json"));
  EXPECT_EQ(j["format"], "hyperdog-compare-1");
  EXPECT_EQ(j["exit_code"], 1);
  EXPECT_EQ(j["counts"]["newly_failing"], 1);
  EXPECT_EQ(j["counts"]["same"], 1);
  EXPECT_EQ(j["scenarios"][0]["name"], "trot_c");
  const nlohmann::json trot = scenario(j, "trot_c"), hold = scenario(j, "hold_c");
  EXPECT_EQ(trot["status"], "newly_failing");
  EXPECT_EQ(trot["baseline"]["passed"], 3);
  EXPECT_EQ(trot["candidate"]["passed"], 0);
  // distance has a min bound: higher is better; the candidate moved less.
  const nlohmann::json d = metric(trot, "distance");
  EXPECT_EQ(d["direction"], "higher");
  EXPECT_EQ(d["verdict"], "worse");
  EXPECT_EQ(d["paired"], true);
  EXPECT_EQ(d["n_pairs"], 3);
  EXPECT_LT(d["diff"].get<double>(), -0.01);
  EXPECT_LT(d["ci"][1].get<double>(), 0.0);
  EXPECT_LE(d["ci"][0].get<double>(), d["diff"].get<double>());
  // max_tilt and no_fall: lower is better; height's range: its middle.
  EXPECT_EQ(metric(trot, "max_tilt")["direction"], "lower");
  EXPECT_EQ(metric(trot, "no_fall")["direction"], "lower");
  EXPECT_EQ(metric(hold, "height")["direction"], "target");
  EXPECT_DOUBLE_EQ(metric(hold, "height")["target"].get<double>(), 0.225);
  // The run metrics of summary.json and the telemetry.
  for (const char* k : {"run.mean_forward_speed_mps", "run.max_abs_roll_deg", "run.max_abs_pitch_deg",
                        "run.mean_stance_slip_m", "run.energy_J", "run.final_height_m"})
    EXPECT_FALSE(metric(trot, k).is_null()) << k;
  EXPECT_LT(metric(trot, "run.mean_forward_speed_mps")["diff"].get<double>(), 0.0);
  // The identical scenario: every metric the same, a zero interval.
  EXPECT_EQ(hold["status"], "same");
  for (const auto& m : hold["metrics"]) {
    EXPECT_EQ(m["verdict"], "same") << m.dump();
    EXPECT_EQ(m["diff"], 0) << m.dump();
  }
}

TEST(Compare, TheSameSuiteTwiceExitsZero) {
  const Result r = compare("base", "base", "cmp_bb");
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("0 newly failing, 0 worse, 0 better, 0 changed, 2 same"), std::string::npos) << r.out;
  EXPECT_NE(read_file(kWork / "cmp_bb" / "summary.md").find("No scenario newly fails"), std::string::npos);
}

TEST(Compare, SuitesWithoutACommonSeedAreComparedUnpairedAndSaySo) {
  const Result r = compare("base", "other_seeds", "cmp_unpaired");
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("unpaired: no seed in both suites"), std::string::npos) << r.out;
  const nlohmann::json j = nlohmann::json::parse(read_file(kWork / "cmp_unpaired" / "compare.json"));
  const nlohmann::json d = metric(scenario(j, "trot_c"), "distance");
  EXPECT_EQ(d["paired"], false);
  EXPECT_EQ(d["n_pairs"], 0);
  EXPECT_EQ(d["n_baseline"], 3);
  EXPECT_EQ(d["n_candidate"], 2);
  EXPECT_NE(
      read_file(kWork / "cmp_unpaired" / "report.html").find("baseline seed 1, candidate seed 11 (no seed in common)"),
      std::string::npos);
}

TEST(Compare, TheReversedComparisonIsBetter) {
  // The candidate as the baseline: trot_c passes more often and moves further.
  const Result r = compare("cand", "base", "cmp_cb");
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  const nlohmann::json j = nlohmann::json::parse(read_file(kWork / "cmp_cb" / "compare.json"));
  EXPECT_EQ(scenario(j, "trot_c")["status"], "better");
  EXPECT_EQ(metric(scenario(j, "trot_c"), "distance")["verdict"], "better");
}

TEST(Compare, ToleranceFileTurnsAChangeIntoARegression) {
  // The yaw change has no direction by default (changed); with `direction: higher` and a
  // small tolerance it is worse, with a large one the same.
  const fs::path tol = kWork / "tol_yaw.yaml";
  std::ofstream(tol) << "metrics:\n  run.final_x_m: {direction: higher, abs: 0.001}\n";
  const Result r = compare("base", "cand", "cmp_tol", "--tolerances " + tol.string());
  ASSERT_EQ(r.code, 1) << r.err;
  const nlohmann::json j = nlohmann::json::parse(read_file(kWork / "cmp_tol" / "compare.json"));
  EXPECT_EQ(metric(scenario(j, "trot_c"), "run.final_x_m")["verdict"], "worse");
  std::ofstream(tol) << "metrics:\n  run.final_x_m: {direction: higher, abs: 1.0}\n";
  const Result loose = compare("base", "cand", "cmp_tol", "--tolerances " + tol.string());
  const nlohmann::json k = nlohmann::json::parse(read_file(kWork / "cmp_tol" / "compare.json"));
  EXPECT_EQ(metric(scenario(k, "trot_c"), "run.final_x_m")["verdict"], "same");
}

TEST(Compare, SummaryMarkdownListsTheRegressions) {
  ASSERT_EQ(compare("base", "cand", "cmp_md").code, 1);
  const std::string md = read_file(kWork / "cmp_md" / "summary.md");
  EXPECT_NE(md.find("## HyperDog compare: regressions"), std::string::npos) << md;
  EXPECT_NE(md.find("**1** newly failing"), std::string::npos) << md;
  EXPECT_NE(md.find("| trot_c | newly_failing | distance |"), std::string::npos) << md;
  EXPECT_NE(md.find("seed 1: pass -> fail"), std::string::npos) << md;
  EXPECT_EQ(md.find("hold_c"), std::string::npos) << md;
}

TEST(Compare, BadInputExitsTwoNamingTheCulprit) {
  const fs::path empty = kWork / "empty_suite";
  fs::remove_all(empty);
  fs::create_directories(empty);
  const std::string base = (suites() / "base").string();
  Result r = hyperdog("compare " + base + " " + (kWork / "no_such_folder").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("no_such_folder: no such folder"), std::string::npos) << r.err;
  r = hyperdog("compare " + base + " " + empty.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("empty_suite/suite.json: not found"), std::string::npos) << r.err;
  std::ofstream(empty / "suite.json") << "{\"format\": \"hyperdog-suite-2\"";
  r = hyperdog("compare " + base + " " + empty.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("malformed JSON"), std::string::npos) << r.err;
  const fs::path tol = kWork / "tol_bad.yaml";
  std::ofstream(tol) << "metrics:\n  distance: {abs: 0.1, relative: 0.2}\n";
  r = hyperdog("compare " + base + " " + base + " --out " + (kWork / "cmp_bad").string() + " --tolerances " +
               tol.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("tol_bad.yaml:2: unknown key 'metrics.distance.relative'"), std::string::npos) << r.err;
  // --video needs the runs' videos.
  r = hyperdog("compare " + base + " " + base + " --out " + (kWork / "cmp_bad").string() + " --video");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("video.mp4: not found (--video needs both suites run with --video)"), std::string::npos)
      << r.err;
}

// compare --video: per scenario, the plotted runs' videos side by side in OUT/<scenario>.mp4.
TEST(Compare, VideoPutsBothRunsSideBySide) {
  const fs::path dir = kWork / "video";
  fs::remove_all(dir);
  for (const char* side : {"base", "cand"}) {
    const Result s = hyperdog("suite " + kScenarios + "/" + side + "/hold_c.yaml --video --width 96 --height 64 " +
                              "--fps 10 --jobs 1 --out " + (dir / side).string());
    ASSERT_EQ(s.code, 0) << s.out << s.err;
  }
  const Result r = hyperdog("compare " + (dir / "base").string() + " " + (dir / "cand").string() + " --out " +
                            (dir / "cmp").string() + " --video --quiet");
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  const fs::path video = dir / "cmp" / "hold_c.mp4";
  ASSERT_TRUE(fs::exists(video)) << r.err;
  // Two 96 px pictures beside each other.
  const Result probe = hyperdog("video-compare " + video.string() + " " + video.string() + " --out " +
                                (dir / "probe.mp4").string() + " --labels ,");
  EXPECT_EQ(probe.code, 0) << probe.err;
  EXPECT_NE(probe.out.find("384x"), std::string::npos) << probe.out;
}

// The links and resources of a page: none may leave the file.
void expect_self_contained(const std::string& html) {
  EXPECT_EQ(html.find("http://"), std::string::npos);
  EXPECT_EQ(html.find("https://"), std::string::npos);
  EXPECT_EQ(html.find("src="), std::string::npos);
  EXPECT_EQ(html.find("<link"), std::string::npos);
  EXPECT_EQ(html.find("@import"), std::string::npos);
  EXPECT_EQ(html.find("url("), std::string::npos);
}

int count_of(const std::string& text, const std::string& what) {
  int n = 0;
  for (size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + what.size())) ++n;
  return n;
}

TEST(CompareReport, IsSelfContainedWithBothSuitesPlotted) {
  ASSERT_EQ(compare("base", "cand", "cmp_html").code, 1);
  const std::string html = read_file(kWork / "cmp_html" / "report.html");
  expect_self_contained(html);
  // Nine plots per scenario, each with the baseline's and the candidate's line.
  EXPECT_EQ(count_of(html, "<svg "), 2 * 9);
  EXPECT_GE(count_of(html, "<path class=\"base\""), 2 * 7);
  EXPECT_GE(count_of(html, "<path class=\"cand\""), 2 * 7);
  EXPECT_NE(html.find("Plotted: seed 1, the first seed both suites ran"), std::string::npos);
  EXPECT_NE(html.find("<tr class=\"nf\"><td><a href=\"#s-trot_c\">trot_c</a>"), std::string::npos);
  // The counts compare.json gives are the page's.
  const nlohmann::json j = nlohmann::json::parse(read_file(kWork / "cmp_html" / "compare.json"));
  EXPECT_EQ(j["report"]["svg"], count_of(html, "<svg "));
  EXPECT_EQ(j["report"]["paths"], count_of(html, "<path "));
  EXPECT_EQ(j["report"]["rows"], 2);
}

TEST(CompareReport, SuiteWritesItsOwnReport) {
  const std::string html = read_file(suites() / "base" / "report.html");
  ASSERT_FALSE(html.empty()) << "no report.html in the suite's --out";
  expect_self_contained(html);
  EXPECT_NE(html.find("HyperDog suite report"), std::string::npos);
  EXPECT_EQ(count_of(html, "<svg "), 2 * 9);
  EXPECT_EQ(count_of(html, "<path class=\"cand\""), 0);
}

// Headless Chromium: `chromium` or `chromium-browser` on PATH.
std::string chromium() {
  for (const char* name : {"chromium", "chromium-browser"}) {
    const Result r = shell(std::string("command -v ") + name);
    if (r.code == 0 && !r.out.empty()) return r.out.substr(0, r.out.find('\n'));
  }
  return "";
}

TEST(CompareReport, RendersInHeadlessChromiumWithTheExpectedElementsAndNoErrors) {
  const std::string browser = chromium();
  ASSERT_FALSE(browser.empty()) << "chromium is not installed: tools/install-deps.sh installs it (Debian package "
                                   "`chromium`); this test renders report.html with it";
  ASSERT_EQ(compare("base", "cand", "cmp_browser").code, 1);
  const fs::path html = kWork / "cmp_browser" / "report.html";
  const fs::path png = kWork / "cmp_browser" / "report.png";
  const fs::path profile = kWork / "cmp_browser" / "profile";
  const std::string common =
      " --headless --no-sandbox --disable-gpu --no-first-run --user-data-dir=" + profile.string() +
      " --virtual-time-budget=5000 ";
  // The DOM after the page's script ran, and its console.
  const Result dom =
      shell("timeout 120 " + browser + common + "--enable-logging=stderr --v=0 --dump-dom file://" + html.string());
  ASSERT_EQ(dom.code, 0) << dom.err;
  const std::smatch m = [&] {
    std::smatch s;
    std::regex_search(dom.out, s, std::regex("data-report-counts=\"([^\"]*)\""));
    return s;
  }();
  ASSERT_FALSE(m.empty()) << "the page's script did not run (no data-report-counts)";
  const std::string counts_text = std::regex_replace(m[1].str(), std::regex("&quot;"), "\"");
  const nlohmann::ordered_json seen = nlohmann::ordered_json::parse(counts_text);
  const nlohmann::json want = nlohmann::json::parse(read_file(kWork / "cmp_browser" / "compare.json"))["report"];
  EXPECT_EQ(seen["svg"].get<int>(), want["svg"].get<int>());
  EXPECT_EQ(seen["paths"].get<int>(), want["paths"].get<int>());
  EXPECT_EQ(seen["rows"].get<int>(), want["rows"].get<int>());
  EXPECT_EQ(seen["svg"].get<int>(), 18);
  // The page's console line, as Chromium logs it.
  const std::string console_line = "hyperdog-report " + seen.dump();
  EXPECT_NE(dom.err.find(console_line), std::string::npos) << "no console line '" << console_line << "':\n" << dom.err;
  EXPECT_EQ(dom.err.find("Uncaught"), std::string::npos) << dom.err;
  EXPECT_EQ(dom.err.find("hyperdog-report-error"), std::string::npos) << dom.err;
  // A screenshot: a PNG of the requested size with more than a blank page in it.
  fs::remove(png);
  const Result shot = shell("timeout 120 " + browser + common + "--window-size=1280,2000 --screenshot=" + png.string() +
                            " file://" + html.string());
  ASSERT_EQ(shot.code, 0) << shot.err;
  ASSERT_TRUE(fs::exists(png)) << shot.err;
  const std::string bytes = read_file(png);
  ASSERT_GT(bytes.size(), 24u);
  EXPECT_EQ(bytes.substr(1, 3), "PNG");
  const auto be32 = [&](size_t at) {
    return (static_cast<uint32_t>(static_cast<unsigned char>(bytes[at])) << 24) |
           (static_cast<uint32_t>(static_cast<unsigned char>(bytes[at + 1])) << 16) |
           (static_cast<uint32_t>(static_cast<unsigned char>(bytes[at + 2])) << 8) |
           static_cast<uint32_t>(static_cast<unsigned char>(bytes[at + 3]));
  };
  EXPECT_EQ(be32(16), 1280u);
  EXPECT_EQ(be32(20), 2000u);
  // A white page compresses to a few kB; plots and tables do not.
  EXPECT_GT(bytes.size(), 50000u);
}

}  // namespace
