// The feet of a run (ScenarioSim::feet(), resolve_feet): the scenario's `model: feet:` key and
// its errors (file, line and key; exit code 2 from `hyperdog run`), the default rule on the
// bundled third-party model (models/minidog/minidog.urdf, no <twin>), the feet as the one list
// the telemetry columns, stance slip, expectations, divergence checker and placement use, and
// the bundled minidog_stand scenario passing with its feet and failing `standing` with the rule
// the runs had before named feet (every leaf link with collision geometry), or with wrong feet.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "sim/run/divergence.hpp"
#include "sim/run/runner.hpp"
#include "sim/run/stance_slip.hpp"
#include "sim/run/telemetry.hpp"

namespace hyperdog::sim {
namespace {

namespace fs = std::filesystem;

const std::string kScenario = std::string(HYPERDOG_SCENARIO_DIR) + "/minidog_stand.yaml";
const std::string kModelLine = "model: ../models/minidog/minidog.urdf\n";
const std::vector<std::string> kFeet = {"FR_foot", "FL_foot", "RR_foot", "RL_foot"};

std::string text_of(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The bundled scenario with its model line replaced by `model` (YAML lines), parsed as if it
// were in scenarios/ (its model path resolves there).
std::string with_model(const std::string& model) {
  std::string text = text_of(kScenario);
  const size_t at = text.find(kModelLine);
  EXPECT_NE(at, std::string::npos) << "minidog_stand.yaml names its model on one line";
  return text.replace(at, kModelLine.size(), model);
}

std::string feet_key(const std::vector<std::string>& feet) {
  std::string out = "model:\n  file: ../models/minidog/minidog.urdf\n  feet:\n";
  for (const std::string& f : feet) out += "    - " + f + "\n";
  return out;
}

std::string scenario_error(const std::string& yaml, bool build) {
  try {
    const Scenario s = parse_scenario(yaml, kScenario);
    if (build) ScenarioSim sim(s, load_model(s.model_path));
  } catch (const ScenarioError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no ScenarioError";
  return "";
}

std::vector<std::string> names(const ModelSpec& m, const std::vector<int>& links) {
  std::vector<std::string> out;
  for (int l : links) out.push_back(m.links[static_cast<size_t>(l)].name);
  return out;
}

// Line (1-based) of the first line of `text` that contains `what`.
int line_of(const std::string& text, const std::string& what) {
  std::istringstream in(text);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n)
    if (line.find(what) != std::string::npos) return n;
  return 0;
}

RunResult run(const Scenario& s, const std::string& name) {
  RunOptions o;
  o.out_dir = (fs::temp_directory_path() / ("hyperdog_feet_test_" + name)).string();
  return run_scenario(s, load_model(s.model_path), o);
}

const ExpectationResult* find(const RunResult& r, const std::string& name) {
  for (const ExpectationResult& e : r.expectations)
    if (e.name == name) return &e;
  ADD_FAILURE() << "no expectation " << name;
  return nullptr;
}

// `hyperdog ARGS`: its exit code and its output (stdout and stderr).
std::pair<int, std::string> cli(const std::string& args) {
  FILE* p = popen((std::string(HYPERDOG_BIN) + " " + args + " 2>&1").c_str(), "r");
  if (!p) return {-1, "popen failed"};
  std::string output;
  std::array<char, 4096> buf{};
  for (size_t n; (n = fread(buf.data(), 1, buf.size(), p)) > 0;) output.append(buf.data(), n);
  const int status = pclose(p);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("hyperdog_feet_test_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(RunFeet, TheBundledThirdPartyModelStandsOnItsFootNamedLinks) {
  const Scenario s = load_scenario(kScenario);
  ASSERT_TRUE(s.feet.empty()) << "the bundled scenario uses the default rule";
  const LoadedModel model = load_model(s.model_path);
  ASSERT_FALSE(model.twin) << "the generic path: no <twin> element";
  const ScenarioSim sim(s, model);
  EXPECT_EQ(sim.feet().rule, FeetRule::kFootNames);
  EXPECT_EQ(names(sim.model(), sim.feet().links), kFeet);

  // The feet are every part's feet: telemetry columns, stance slip, divergence checker.
  const TelemetryLayout layout(sim);
  const std::vector<std::string>& cols = layout.columns();
  for (const std::string& f : kFeet) EXPECT_EQ(std::count(cols.begin(), cols.end(), f + "_fz_N"), 1) << f;
  for (const char* other : {"imu_link_fz_N", "FR_thigh_shoulder_fz_N", "base_link_fz_N"})
    EXPECT_EQ(std::count(cols.begin(), cols.end(), other), 0) << other;
  EXPECT_EQ(StanceSlip(sim.model(), sim.feet().links).feet(), 4u);
  EXPECT_EQ(DivergenceChecker(sim.model(), nullptr, sim.feet().links).links(), sim.feet().links);

  // Placed with its lowest foot point drop_m (0.03 m) above the ground.
  double lowest_m = 1e9;
  for (int l : sim.feet().links) lowest_m = std::min(lowest_m, sim.robot().link_pose(l).translation().z() - 0.018);
  EXPECT_NEAR(lowest_m, 0.03, 1e-9);
}

TEST(RunFeet, TheMinidogStandScenarioPassesAndItsFeetCarryItsWeight) {
  const Scenario s = load_scenario(kScenario);
  const RunResult r = run(s, "bundled");
  EXPECT_TRUE(r.passed);
  for (const ExpectationResult& e : r.expectations) EXPECT_TRUE(e.passed) << e.name << ": " << e.reason;
  EXPECT_EQ(r.provenance.drive, "PD hold");
  // summary.json names the feet and the rule that chose them.
  EXPECT_EQ(r.feet, kFeet);
  const std::string summary = text_of(r.summary_path);
  EXPECT_NE(summary.find("\"feet_rule\": \"foot names\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"RL_foot\""), std::string::npos) << summary;
  // The last telemetry row: the four feet's normal forces add up to the robot's weight
  // (3.701 kg, standing still), an independent check that the columns are the feet.
  std::ifstream in(r.telemetry_path);
  std::string header, row, last;
  std::getline(in, header);
  while (std::getline(in, row)) last = row;
  std::vector<std::string> cols, vals;
  for (auto [text, out] : {std::pair{&header, &cols}, std::pair{&last, &vals}}) {
    std::stringstream ss(*text);
    for (std::string c; std::getline(ss, c, ',');) out->push_back(c);
  }
  ASSERT_EQ(cols.size(), vals.size());
  double sum_N = 0.0;
  for (size_t i = 0; i < cols.size(); ++i)
    if (cols[i].size() > 5 && cols[i].compare(cols[i].size() - 5, 5, "_fz_N") == 0) sum_N += std::stod(vals[i]);
  EXPECT_NEAR(sum_N, 3.701 * 9.81, 0.05 * 3.701 * 9.81);
}

TEST(RunFeet, NamedFeetAreTheFeetInTheOrderNamed) {
  const std::vector<std::string> order = {"RL_foot", "FR_foot", "RR_foot", "FL_foot"};
  const Scenario s = parse_scenario(with_model(feet_key(order)), kScenario);
  ASSERT_EQ(s.feet.size(), 4u);
  const ScenarioSim sim(s, load_model(s.model_path));
  EXPECT_EQ(sim.feet().rule, FeetRule::kNamed);
  EXPECT_EQ(names(sim.model(), sim.feet().links), order);
  const TelemetryLayout layout(sim);
  const std::vector<std::string>& cols = layout.columns();
  const auto at = [&](const std::string& c) { return std::find(cols.begin(), cols.end(), c) - cols.begin(); };
  EXPECT_LT(at("RL_foot_x_m"), at("FR_foot_x_m"));
  EXPECT_LT(at("RR_foot_x_m"), at("FL_foot_x_m"));
  const RunResult r = run(s, "named");
  EXPECT_TRUE(r.passed);
  EXPECT_EQ(r.feet, order);
  EXPECT_EQ(r.feet_rule, "named");
}

// With every leaf link with collision geometry as a foot, as before feet could be named, the
// imu_link and the shoulders never carry load: `standing` never happens. A wrong foot (the
// imu_link for RL_foot) fails it too, while the robot stands exactly as well.
TEST(RunFeet, WithTheOldEveryLeafRuleOrWrongFeetStandingFails) {
  const LoadedModel model = load_model(load_scenario(kScenario).model_path);
  std::vector<std::string> leaves;
  for (const LinkSpec& l : model.spec.links)
    if (l.child_joints.empty() && !l.collisions.empty()) leaves.push_back(l.name);
  ASSERT_EQ(leaves.size(), 9u) << "imu_link, four shoulders, four feet";
  for (const auto& [name, feet] : {std::pair{std::string("every_leaf"), leaves},
                                   std::pair{std::string("imu_for_a_foot"),
                                             std::vector<std::string>{"FR_foot", "FL_foot", "RR_foot", "imu_link"}}}) {
    SCOPED_TRACE(name);
    const RunResult r = run(parse_scenario(with_model(feet_key(feet)), kScenario), name);
    EXPECT_FALSE(r.passed);
    const ExpectationResult* standing = find(r, "event");
    ASSERT_NE(standing, nullptr);
    EXPECT_FALSE(standing->passed);
    EXPECT_NE(standing->reason.find("no standing"), std::string::npos) << standing->reason;
    EXPECT_TRUE(find(r, "no_fall")->passed) << "the robot itself stands";
  }
}

TEST(RunFeet, ABadFeetListIsAnErrorNamingTheLineAndTheKey) {
  const std::string empty = with_model("model:\n  file: ../models/minidog/minidog.urdf\n  feet: []\n");
  EXPECT_NE(scenario_error(empty, false)
                .find("minidog_stand.yaml:" + std::to_string(line_of(empty, "  feet: []")) +
                      ": key 'model.feet': must be a list of one or more link names"),
            std::string::npos);
  EXPECT_NE(scenario_error(with_model("model:\n  file: ../models/minidog/minidog.urdf\n  feet: FR_foot\n"), false)
                .find("key 'model.feet': must be a list"),
            std::string::npos);
  EXPECT_NE(scenario_error(with_model(feet_key({"FR_foot", "{a: 1}"})), false)
                .find("key 'model.feet[1]': must be a link name"),
            std::string::npos);
  // A duplicate: its line, and the line of the first.
  const std::string dup = with_model(feet_key({"FR_foot", "FL_foot", "FR_foot"}));
  const int first = line_of(dup, "- FR_foot");
  const std::string e = scenario_error(dup, false);
  EXPECT_NE(e.find("minidog_stand.yaml:" + std::to_string(first + 2) +
                   ": key 'model.feet[2]': link 'FR_foot' is named "
                   "twice (first at line " +
                   std::to_string(first) + ")"),
            std::string::npos)
      << e;
}

TEST(RunFeet, AnUnknownLinkOrOneWithoutCollisionIsAnErrorWhenTheRunIsBuilt) {
  const std::string unknown = with_model(feet_key({"FR_foot", "FL_fot"}));
  const std::string e = scenario_error(unknown, true);
  EXPECT_NE(e.find("minidog_stand.yaml:" + std::to_string(line_of(unknown, "FL_fot")) +
                   ": key 'model.feet': link 'FL_fot' is not a link of model 'minidog' (the model's end links with "
                   "collision geometry: imu_link, FR_thigh_shoulder, FR_foot,"),
            std::string::npos)
      << e;

  // A link without collision geometry: the minidog with a camera frame, visuals left out (no meshes).
  const fs::path dir = fresh_dir("camera");
  std::string urdf = text_of(std::string(HYPERDOG_SCENARIO_DIR) + "/../models/minidog/minidog.urdf");
  for (size_t at; (at = urdf.find("<visual>")) != std::string::npos;)
    urdf.erase(at, urdf.find("</visual>", at) + std::string("</visual>").size() - at);
  urdf.insert(urdf.rfind("</robot>"),
              "<joint name=\"camera_joint\" type=\"fixed\"><parent link=\"base_link\"/><child link=\"camera\"/>"
              "</joint>\n<link name=\"camera\"/>\n");
  std::ofstream(dir / "minidog.urdf") << urdf;
  std::string yaml = with_model("model:\n  file: " + (dir / "minidog.urdf").string() +
                                "\n  feet: [FR_foot, FL_foot, camera, RL_foot]\n");
  const std::string c = scenario_error(yaml, true);
  EXPECT_NE(c.find("minidog_stand.yaml:" + std::to_string(line_of(yaml, "camera, RL_foot")) +
                   ": key 'model.feet': link 'camera' has no collision geometry"),
            std::string::npos)
      << c;
}

TEST(RunFeet, HyperdogRunExitsWithCodeTwoOnUnknownFeet) {
  const fs::path dir = fresh_dir("cli");
  const std::string model =
      fs::absolute(std::string(HYPERDOG_SCENARIO_DIR) + "/../models/minidog/minidog.urdf").lexically_normal().string();
  const std::string yaml = with_model("model:\n  file: " + model + "\n  feet: [FR_foot, FL_foot, RR_foot, RL_paw]\n");
  std::ofstream(dir / "bad_feet.yaml") << yaml;
  const auto [code, output] = cli("run " + (dir / "bad_feet.yaml").string() + " --out " + (dir / "out").string());
  EXPECT_EQ(code, 2) << output;
  EXPECT_NE(output.find("bad_feet.yaml:" + std::to_string(line_of(yaml, "RL_paw")) +
                        ": key 'model.feet': link 'RL_paw' is not a link of model 'minidog'"),
            std::string::npos)
      << output;
}

// The firmware runs the controller drive only: the minidog's PD hold is skipped, and says so.
TEST(RunFeet, TheSuiteWithTheFirmwareSkipsTheMinidogAsAPdHold) {
  const fs::path dir = fresh_dir("suite_firmware");
  const auto [code, output] = cli("suite " + kScenario + " --firmware --out " + (dir / "out").string());
  EXPECT_TRUE(code == 0 || code == 1) << output;
  EXPECT_NE(output.find("the firmware runs only the controller drive (a gamepad section); this scenario's is PD hold"),
            std::string::npos)
      << output;
  EXPECT_NE(output.find("1 skipped of 1"), std::string::npos) << output;
  EXPECT_NE(text_of((dir / "out" / "suite.json").string()).find("\"drive\": \"PD hold\""), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "out" / "minidog_stand" / "summary.json"));
}

}  // namespace
}  // namespace hyperdog::sim
