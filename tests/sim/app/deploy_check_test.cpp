// `hyperdog deploy-check` as a user runs it: the manifest's hashes against sha256sum, the suite
// with the firmware in the loop passing and failing, and bad input.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "tests/common/test_files.hpp"

namespace {

namespace fs = std::filesystem;

const fs::path kImages = HYPERDOG_FW_IMAGE_DIR;  // build/firmware-arm
const fs::path kScenarios = HYPERDOG_SCENARIO_DIR;
// Bundled scenarios that pass with the unmodified firmware in the loop, and one that fails
// there (the over-current latch turns front knee servos off while trotting).
const char* const kPassInLoop[] = {"push_standing.yaml", "give_hand.yaml"};
// A scenario that fails in the loop: trot_forward.yaml asking for ten times its distance.
fs::path fail_in_loop(const fs::path& dir) {
  std::ifstream in(kScenarios / "trot_forward.yaml");
  std::stringstream text;
  text << in.rdbuf();
  std::string yaml = text.str();
  const std::string model = "model: ../models/hyperdog.urdf", far = "distance: {min_m: 0.85, max_m: 1.2";
  yaml.replace(yaml.find(model), model.size(), "model: " + (kScenarios / "../models/hyperdog.urdf").string());
  yaml.replace(yaml.find(far), far.size(), "distance: {min_m: 8.5, max_m: 12");
  const fs::path p = dir / "trot_forward.yaml";
  std::ofstream(p) << yaml;
  return p;
}

struct Result {
  int code = -1;
  std::string out;  // stdout and stderr
};

Result shell(const std::string& cmd) {
  Result r;
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf{};
  size_t n = 0;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

Result deploy_check(const std::string& args) {
  return shell(std::string(HYPERDOG_BIN) + " deploy-check " + args);
}

fs::path temp_dir(const std::string& name) {
  return hyperdog::test::fresh_temp_dir("hyperdog_deploy_check_test_" + std::to_string(getpid()) + "_" + name);
}

nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

// The oracle: coreutils' sha256sum, not the project's SHA-256.
std::string sha256sum(const fs::path& p) {
  const Result r = shell("sha256sum '" + p.string() + "'");
  return r.code == 0 ? r.out.substr(0, 64) : "sha256sum failed: " + r.out;
}

// The images' folder copied, to be broken.
fs::path copy_images(const fs::path& d) {
  const fs::path copy = d / "images";
  fs::create_directories(copy);
  for (const char* ext : {".elf", ".bin", ".hex", ".sources"})
    fs::copy_file(kImages / (std::string("hyperdog_firmware") + ext), copy / (std::string("hyperdog_firmware") + ext));
  return copy;
}

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// A second check into the same folder keeps the first one's results unless told (--force).
TEST(DeployCheck, AFolderWithResultsIsKeptWithoutForce) {
  const fs::path d = temp_dir("force");
  const std::string args = " --out " + (d / "out").string() + " " + (kScenarios / kPassInLoop[0]).string();
  ASSERT_EQ(deploy_check(args).code, 0);
  const std::string before = read_json(d / "out" / "manifest.json").dump();
  const auto stamp = fs::last_write_time(d / "out" / "suite" / "suite.json");
  const Result again = deploy_check(args);
  EXPECT_EQ(again.code, 2) << again.out;
  EXPECT_TRUE(has(again.out, "already holds a deploy check's results")) << again.out;
  EXPECT_TRUE(has(again.out, "--force")) << again.out;
  EXPECT_EQ(read_json(d / "out" / "manifest.json").dump(), before);
  EXPECT_EQ(fs::last_write_time(d / "out" / "suite" / "suite.json"), stamp);
  const Result forced = deploy_check("--force" + args);
  EXPECT_EQ(forced.code, 0) << forced.out;
  EXPECT_GT(fs::last_write_time(d / "out" / "suite" / "suite.json"), stamp);
}

TEST(DeployCheck, PassingScenariosGiveAManifestWithTheImagesHashes) {
  const fs::path d = temp_dir("pass");
  const std::string scenarios = (kScenarios / kPassInLoop[0]).string() + " " + (kScenarios / kPassInLoop[1]).string();
  const Result r = deploy_check("--jobs 2 --out " + (d / "out").string() + " " + scenarios);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(has(r.out, "deploy-check: PASS: 2 of 2 runs passed with the firmware in the loop")) << r.out;
  const nlohmann::json m = read_json(d / "out" / "manifest.json");
  EXPECT_EQ(m["format"], "hyperdog-deploy-1");
  EXPECT_EQ(m["passed"], true);
  EXPECT_EQ(m["exit_code"], 0);
  for (const char* kind : {"elf", "bin", "hex"}) {
    const fs::path image = kImages / (std::string("hyperdog_firmware.") + kind);
    EXPECT_EQ(m["firmware"][kind]["path"], fs::absolute(image).lexically_normal().string()) << kind;
    EXPECT_EQ(m["firmware"][kind]["sha256"], sha256sum(image)) << kind;
  }
  // The Intel HEX image starts with a record and ends with the end-of-file record.
  std::ifstream hex(kImages / "hyperdog_firmware.hex");
  std::string first, line, last;
  std::getline(hex, first);
  while (std::getline(hex, line))
    if (!line.empty()) last = line;
  EXPECT_EQ(first.substr(0, 1), ":");
  EXPECT_EQ(last.substr(0, 11), ":00000001FF");

  // The source hash: the SHA-256 of the list, which names every controller/ and firmware/ source
  // with its SHA-256; the source tree checks against it.
  const nlohmann::json& src = m["firmware"]["sources"];
  EXPECT_EQ(src["sha256"], sha256sum(kImages / "hyperdog_firmware.sources"));
  EXPECT_EQ(src["twin_sha256"], src["sha256"]);
  const Result check = shell("cd '" + kScenarios.parent_path().string() + "' && sha256sum -c '" +
                             (kImages / "hyperdog_firmware.sources").string() + "'");
  EXPECT_EQ(check.code, 0) << check.out;
  EXPECT_TRUE(has(check.out, "controller/src/gait.cpp: OK")) << check.out;
  EXPECT_TRUE(has(check.out, "firmware/src/firmware.cpp: OK")) << check.out;
  const Result count = shell("cd '" + kScenarios.parent_path().string() +
                             "' && find controller firmware -type f \\( -name '*.c' -o -name '*.cpp' -o -name '*.h' -o "
                             "-name '*.hpp' -o -name '*.ld' -o -name '*.cmake' -o -name CMakeLists.txt \\) | wc -l");
  EXPECT_EQ(src["files"].get<int>(), std::stoi(count.out)) << count.out;

  // The suite's results, each run in the loop.
  EXPECT_EQ(m["params"], nullptr);
  EXPECT_EQ(m["baseline"], nullptr);
  const nlohmann::json& suite = m["suite"];
  EXPECT_EQ(suite["exit_code"], 0);
  EXPECT_TRUE(has(suite["command"], " suite ")) << suite["command"];
  EXPECT_TRUE(has(suite["command"], " --firmware ")) << suite["command"];
  EXPECT_EQ(suite["counts"]["runs"], 2);
  EXPECT_EQ(suite["counts"]["passed"], 2);
  EXPECT_EQ(suite["counts"]["failed"], 0);
  ASSERT_EQ(suite["scenarios"].size(), 2u);
  EXPECT_EQ(suite["scenarios"][0]["result"], "pass");
  EXPECT_EQ(suite["scenarios"][0]["reason"], "");
  for (const nlohmann::json& s : suite["scenarios"]) {
    const std::string log =
        (fs::path(suite["dir"].get<std::string>()) / s["name"].get<std::string>() / "run.log").string();
    std::ifstream in(log);
    std::string head;
    std::getline(in, head);
    EXPECT_TRUE(has(head, " --firmware")) << log << ": " << head;
  }
}

TEST(DeployCheck, AScenarioFailingInTheLoopFailsTheGateAndIsNamed) {
  const fs::path d = temp_dir("fail");
  const Result r = deploy_check("--out " + (d / "out").string() + " " + (kScenarios / kPassInLoop[0]).string() + " " +
                                fail_in_loop(d).string());
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_TRUE(has(r.out, "deploy-check: FAIL: 1 of 2 runs did not pass with the firmware in the loop")) << r.out;
  EXPECT_TRUE(has(r.out, "\n  trot_forward FAIL: ")) << r.out;
  const nlohmann::json m = read_json(d / "out" / "manifest.json");
  EXPECT_EQ(m["passed"], false);
  EXPECT_EQ(m["exit_code"], 1);
  EXPECT_EQ(m["suite"]["counts"]["passed"], 1);
  EXPECT_EQ(m["suite"]["counts"]["failed"], 1);
  bool named = false;
  for (const nlohmann::json& s : m["suite"]["scenarios"])
    if (s["name"] == "trot_forward") {
      named = true;
      EXPECT_EQ(s["result"], "fail");
      EXPECT_FALSE(s["reason"].get<std::string>().empty());
      EXPECT_TRUE(has(r.out, s["reason"].get<std::string>())) << r.out;
    }
  EXPECT_TRUE(named) << m.dump(2);
}

TEST(DeployCheck, BadInputIsExitCode2NamingThePath) {
  const fs::path d = temp_dir("bad");
  const std::string out = " --out " + (d / "out").string() + " " + (kScenarios / kPassInLoop[0]).string();

  Result r = deploy_check("--firmware-dir " + (d / "missing").string() + out);
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_TRUE(has(r.out, (d / "missing").string() + ": no such firmware folder")) << r.out;

  r = deploy_check("--params " + (d / "none.yaml").string() + out);
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_TRUE(has(r.out, (d / "none.yaml").string() + ": --params: no such parameter file")) << r.out;

  r = deploy_check("--baseline " + (d / "none.json").string() + out);
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_TRUE(has(r.out, (d / "none.json").string() + ": cannot read the baseline manifest")) << r.out;
  std::ofstream(d / "other.json") << "{\"format\": \"hyperdog-suite-2\"}\n";
  r = deploy_check("--baseline " + (d / "other.json").string() + out);
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_TRUE(has(r.out, (d / "other.json").string() + ": format: not a deploy-check manifest")) << r.out;

  r = deploy_check("--build --firmware-dir " + kImages.string() + out);
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_TRUE(has(r.out, "--build builds this build's images")) << r.out;

  // An image missing from a folder of images.
  const fs::path images = copy_images(d);
  fs::remove(images / "hyperdog_firmware.hex");
  r = deploy_check("--firmware-dir " + images.string() + out);
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_TRUE(has(r.out, (images / "hyperdog_firmware.hex").string() + ": missing")) << r.out;

  // Images built from other sources than this hyperdog's firmware in the loop.
  fs::copy_file(kImages / "hyperdog_firmware.hex", images / "hyperdog_firmware.hex");
  std::ofstream(images / "hyperdog_firmware.sources", std::ios::app)
      << "0000000000000000000000000000000000000000000000000000000000000000  firmware/src/extra.cpp\n";
  r = deploy_check("--firmware-dir " + images.string() + out);
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_TRUE(has(r.out, "the images were built from other controller/firmware sources")) << r.out;
  EXPECT_FALSE(fs::exists(d / "out" / "manifest.json"));
  EXPECT_FALSE(fs::exists(d / "out" / "suite"));  // nothing ran

  // The same folder, repaired, is accepted: the checks above failed for what was broken.
  fs::copy_file(kImages / "hyperdog_firmware.sources", images / "hyperdog_firmware.sources",
                fs::copy_options::overwrite_existing);
  r = deploy_check("--firmware-dir " + images.string() + out);
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(read_json(d / "out" / "manifest.json")["firmware"]["dir"], images.string());
}

// SIGINT to deploy-check reaches the suite once (it runs in its own process group): the suite
// stops its run after the current step and writes suite.json, and the manifest follows.
TEST(DeployCheck, AnInterruptIsPassedOnAndTheManifestStillWritten) {
  const fs::path d = temp_dir("interrupt");
  const fs::path out = d / "out";
  const std::string scenario = (kScenarios / "rough_terrain.yaml").string();  // 10 s simulated, seconds of wall time
  const std::string log = (d / "log.txt").string();
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fd, 1);
    dup2(fd, 2);
    execl(HYPERDOG_BIN, HYPERDOG_BIN, "deploy-check", "--out", out.c_str(), scenario.c_str(), nullptr);
    _exit(127);
  }
  // Once the run is under way, the signal: the run opens its telemetry (telemetry.csv.partial
  // until the end) only after it has set up its stop handlers, whereas a signal before them
  // ends the child before its run began, however slowly it starts (as under the sanitizers).
  const fs::path telemetry = out / "suite" / "rough_terrain" / "telemetry.csv.partial";
  for (int i = 0; i < 6000 && !fs::exists(telemetry); ++i) usleep(10000);
  usleep(200000);
  kill(pid, SIGINT);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status)) << std::ifstream(log).rdbuf();
  EXPECT_EQ(WEXITSTATUS(status), 128 + SIGINT) << std::ifstream(log).rdbuf();
  const nlohmann::json m = read_json(out / "manifest.json");
  EXPECT_EQ(m["exit_code"], 128 + SIGINT);
  EXPECT_EQ(m["passed"], false);
  EXPECT_EQ(m["suite"]["counts"]["interrupted"], 1) << m.dump(2);
  EXPECT_EQ(m["suite"]["scenarios"][0]["result"], "interrupted");
  EXPECT_TRUE(has(m["suite"]["scenarios"][0]["reason"], "run interrupted at t = ")) << m.dump(2);
}

// The parameter file's hash and the baseline comparison, on a hyperdog with or without the
// commands they need (suite --params, compare): recorded when there, exit code 2 and a message
// when not.
// The parameter set's hash `hyperdog params --check FILE` prints.
std::string params_hash(const fs::path& file) {
  const Result r = shell(std::string(HYPERDOG_BIN) + " params --check '" + file.string() + "'");
  const size_t at = r.out.find("sha256 ");
  return r.code == 0 && at != std::string::npos ? r.out.substr(at + 7, 64) : "params --check failed: " + r.out;
}

// The parameter set the image was built with, the sets the runs used, --params, and the
// comparison with a baseline manifest.
TEST(DeployCheck, ParameterSetsAndTheBaselineComparison) {
  const fs::path d = temp_dir("needs");
  const std::string scenario = " " + (kScenarios / kPassInLoop[0]).string();
  const Result first = deploy_check("--out " + (d / "base").string() + scenario);
  ASSERT_EQ(first.code, 0) << first.out;
  // The image holds the model's own set; the run used it.
  const Result dump = shell(std::string(HYPERDOG_BIN) + " params --dump > '" + (d / "model.yaml").string() + "'");
  ASSERT_EQ(dump.code, 0);
  const std::string model_set = params_hash(d / "model.yaml");
  nlohmann::json m = read_json(d / "base" / "manifest.json");
  EXPECT_EQ(m["firmware"]["params_sha256"], model_set);
  ASSERT_EQ(m["parameter_sets"].size(), 1u) << m["parameter_sets"].dump();
  EXPECT_EQ(m["parameter_sets"].begin().key(), model_set);
  EXPECT_TRUE(m["runs_with_other_parameters"].empty());

  // A tuned set for the runs: recorded, and the runs named as not testing the image's set.
  std::ofstream(d / "params.yaml") << "failsafe:\n  link_hold_us: 600000\n";
  const Result r =
      deploy_check("--params " + (d / "params.yaml").string() + " --out " + (d / "params").string() + scenario);
  EXPECT_EQ(r.code, 0) << r.out;
  m = read_json(d / "params" / "manifest.json");
  EXPECT_EQ(m["params"]["file_sha256"], sha256sum(d / "params.yaml"));
  EXPECT_EQ(m["params"]["parameter_set_sha256"], params_hash(d / "params.yaml"));
  EXPECT_NE(m["params"]["parameter_set_sha256"], model_set);
  EXPECT_EQ(m["runs_with_other_parameters"], nlohmann::json::array({"push_standing"}));
  EXPECT_TRUE(has(r.out, "1 of 1 runs used a controller parameter set other than the image's")) << r.out;

  // The same firmware and scenario against the first manifest: no regression.
  const Result c = deploy_check("--baseline " + (d / "base" / "manifest.json").string() + " --out " +
                                (d / "cand").string() + scenario);
  EXPECT_EQ(c.code, 0) << c.out;
  m = read_json(d / "cand" / "manifest.json");
  EXPECT_EQ(m["baseline"]["exit_code"], 0);
  EXPECT_EQ(m["baseline"]["regressed"], false);
  EXPECT_EQ(m["baseline"]["suite_dir"], read_json(d / "base" / "manifest.json")["suite"]["dir"]);
}

}  // namespace
