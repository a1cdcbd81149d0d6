// Firmware-in-the-loop tests: a bundled scenario (scenarios/NAME.yaml) run with the firmware
// on an emulated board carrying the parts `FirmwareLoopOptions` names.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "sim/app/firmware_loop.hpp"
#include "sim/run/runner.hpp"
#include "sim/scenario/params_yaml.hpp"
#include "tests/common/expectation_lookup.hpp"

namespace hyperdog::test {

/// The bundled scenario `name` through the run loop with the firmware in the loop, to the end;
/// outputs (telemetry at 50 Hz) in a fresh temporary folder named after `name` and `tag`.
/// `params_yaml`: controller parameters over the scenario's (a parameter file's text); `seed`,
/// when given, replaces the file's seed.
inline sim::RunResult run_bundled_in_firmware(const std::string& name, const sim::FirmwareLoopOptions& options,
                                              const std::string& tag, const std::string& params_yaml = "",
                                              std::optional<uint64_t> seed = std::nullopt) {
  sim::Scenario s = sim::load_scenario(std::string(HYPERDOG_SCENARIO_DIR) + "/" + name + ".yaml");
  if (seed) s.seed = *seed;
  if (!params_yaml.empty()) s.controller_params.append(sim::parse_params_text(params_yaml, name + " (test)"));
  sim::RunOptions o;
  o.out_dir = (std::filesystem::temp_directory_path() / ("hyperdog_firmware_" + name + "_" + tag)).string();
  std::filesystem::remove_all(o.out_dir);
  o.telemetry_rate_Hz = 50.0;
  o.external_controller = sim::firmware_in_loop(options);
  return sim::run_scenario(s, sim::load_model(s.model_path), o);
}

/// A firmware feature's scenario check: the bundled scenario `name` passes every expectation
/// with the feature (`on`) and fails `expectation` without it (`off`); `what_off` names the
/// feature-off case in the failure message ("the angle blend"), `tag` the runs' out folders,
/// `params_yaml` controller parameters for both runs.
inline void expect_firmware_feature_needed(const std::string& name, const std::string& expectation,
                                           const sim::FirmwareLoopOptions& on, const sim::FirmwareLoopOptions& off,
                                           const std::string& what_off, const std::string& tag,
                                           const std::string& params_yaml = "") {
  const sim::RunResult with = run_bundled_in_firmware(name, on, tag + "_on", params_yaml);
  EXPECT_TRUE(with.passed) << name;
  for (const sim::ExpectationResult& e : with.expectations) EXPECT_TRUE(e.passed) << name << ": " << e.reason;
  const sim::RunResult without = run_bundled_in_firmware(name, off, tag + "_off", params_yaml);
  EXPECT_TRUE(failed(without, expectation)) << name << ": " << expectation << " passed with " << what_off;
}

}  // namespace hyperdog::test
