// The paw contact choice from the scenario file to the world: the top-level `contact_model`
// key (strict: a bad value names the file, line and key), the override that `--contact-model`
// passes, WorldParams::contact_model of the built world, and summary.json's provenance through
// `hyperdog run` and `hyperdog suite`. Each side is set explicitly: none of these depends on the
// physics' default or on the two contact models behaving differently.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "sim/model/loaded_model.hpp"
#include "sim/run/scenario_sim.hpp"
#include "sim/scenario/scenario.hpp"
#include "tests/common/run_command.hpp"

namespace hyperdog::sim {
namespace {
namespace fs = std::filesystem;

constexpr char kPath[] = "/tmp/contact_model.yaml";

// A one-second stand of the HyperDog; `extra` from line 3.
std::string stand(const std::string& extra) {
  return std::string("model: ") + HYPERDOG_MODEL + "\nduration_s: 1\n" + extra;
}

std::string error_of(const std::string& yaml, const ScenarioOverrides& o = {}) {
  try {
    parse_scenario(yaml, kPath, o);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

TEST(ContactModel, TheKeyParses) {
  EXPECT_FALSE(parse_scenario(stand(""), kPath).contact_model.has_value());
  EXPECT_EQ(parse_scenario(stand("contact_model: solver\n"), kPath).contact_model, PawContact::kSolver);
  EXPECT_EQ(parse_scenario(stand("contact_model: compliant\n"), kPath).contact_model, PawContact::kCompliant);
  PawContact c = PawContact::kSolver;
  EXPECT_TRUE(parse_paw_contact("compliant", c));
  EXPECT_EQ(c, PawContact::kCompliant);
  EXPECT_STREQ(to_string(c), "compliant");
  EXPECT_STREQ(to_string(PawContact::kSolver), "solver");
  EXPECT_FALSE(parse_paw_contact("Solver", c));
  EXPECT_FALSE(parse_paw_contact("", c));
}

TEST(ContactModel, ABadValueNamesFileLineAndKey) {
  EXPECT_EQ(error_of(stand("seed: 3\ncontact_model: penalty\n")),
            std::string(kPath) + ":4: key 'contact_model': must be 'solver' or 'compliant', got 'penalty'");
  EXPECT_EQ(error_of(stand("contact_model: \"\"\n")),
            std::string(kPath) + ":3: key 'contact_model': must be 'solver' or 'compliant', got ''");
  // A nested key of that name is not the top-level one.
  EXPECT_NE(error_of(stand("model_options:\n  contact_model: solver\n")).find("model_options"), std::string::npos);
  // The override does not hide a bad value in the file.
  ScenarioOverrides o;
  o.contact_model = PawContact::kSolver;
  EXPECT_NE(error_of(stand("contact_model: penalty\n"), o).find(":3: key 'contact_model'"), std::string::npos);
}

TEST(ContactModel, TheOverrideReplacesTheFilesChoice) {
  ScenarioOverrides o;
  o.contact_model = PawContact::kSolver;
  EXPECT_EQ(parse_scenario(stand("contact_model: compliant\n"), kPath, o).contact_model, PawContact::kSolver);
  o.contact_model = PawContact::kCompliant;
  EXPECT_EQ(parse_scenario(stand(""), kPath, o).contact_model, PawContact::kCompliant);
}

TEST(ContactModel, TheBuiltWorldUsesIt) {
  const LoadedModel model = load_model(HYPERDOG_MODEL);
  for (const auto& [text, expected] :
       {std::pair{"solver", ContactModel::kSolver}, std::pair{"compliant", ContactModel::kCompliant}}) {
    const Scenario s = parse_scenario(stand(std::string("contact_model: ") + text + "\n"), kPath);
    const ScenarioSim sim(s, model);
    EXPECT_EQ(sim.world().params().contact_model, expected) << text;
  }
}

// `hyperdog run` and `hyperdog suite`: summary.json's provenance says which contact the run used.
class ContactModelCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("contact_model_cli_" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    scenario_ = (dir_ / "stand.yaml").string();
    std::ofstream(scenario_) << stand("contact_model: compliant\n");
  }
  void TearDown() override { fs::remove_all(dir_); }
  static test::CommandResult hyperdog(const std::string& args) {
    return test::run_command(std::string(HYPERDOG_BIN) + " " + args);
  }
  static std::string contact_of(const fs::path& summary) {
    std::ifstream in(summary);
    std::stringstream text;
    text << in.rdbuf();
    return nlohmann::json::parse(text.str()).at("provenance").at("contact_model").get<std::string>();
  }
  fs::path dir_;
  std::string scenario_;
};

TEST_F(ContactModelCli, RunRecordsTheScenariosChoiceAndTheOverride) {
  const test::CommandResult file = hyperdog("run " + scenario_ + " --quiet --out " + (dir_ / "file").string());
  ASSERT_EQ(file.code, 0) << file.output;
  EXPECT_EQ(contact_of(dir_ / "file" / "summary.json"), "compliant");
  const test::CommandResult over =
      hyperdog("run " + scenario_ + " --quiet --contact-model solver --out " + (dir_ / "over").string());
  ASSERT_EQ(over.code, 0) << over.output;
  EXPECT_EQ(contact_of(dir_ / "over" / "summary.json"), "solver");
}

TEST_F(ContactModelCli, SuitePassesItToEveryRun) {
  const test::CommandResult r =
      hyperdog("suite " + scenario_ + " --seeds 2 --jobs 2 --contact-model solver --out " + (dir_ / "s").string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("contact model solver"), std::string::npos) << r.output;
  for (const char* seed : {"seed-1", "seed-2"}) {
    EXPECT_EQ(contact_of(dir_ / "s" / "stand" / seed / "summary.json"), "solver") << seed;
    std::ifstream log(dir_ / "s" / "stand" / seed / "run.log");
    std::string first;
    std::getline(log, first);
    EXPECT_NE(first.find("--contact-model solver"), std::string::npos) << first;
  }
}

TEST_F(ContactModelCli, ABadValueIsACommandLineError) {
  for (const char* cmd : {"run", "suite"}) {
    const test::CommandResult r =
        hyperdog(std::string(cmd) + " " + scenario_ + " --contact-model bullet --out " + (dir_ / "bad").string());
    EXPECT_EQ(r.code, 2) << cmd << ": " << r.output;
    EXPECT_NE(r.output.find("--contact-model"), std::string::npos) << cmd << ": " << r.output;
    EXPECT_FALSE(fs::exists(dir_ / "bad" / "summary.json")) << cmd;
  }
}

}  // namespace
}  // namespace hyperdog::sim
