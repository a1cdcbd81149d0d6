// Firmware-in-the-loop tests: a bundled scenario (scenarios/NAME.yaml) run with the firmware
// on an emulated board carrying the parts `FirmwareLoopOptions` names.
#pragma once

#include <filesystem>
#include <string>

#include "sim/app/firmware_loop.hpp"
#include "sim/run/runner.hpp"
#include "tests/common/expectation_lookup.hpp"

namespace hyperdog::test {

/// The bundled scenario `name` through the run loop with the firmware in the loop, to the end;
/// outputs (telemetry at 50 Hz) in a fresh temporary folder named after `name` and `tag`.
inline sim::RunResult run_bundled_in_firmware(const std::string& name, const sim::FirmwareLoopOptions& options,
                                              const std::string& tag) {
  const sim::Scenario s = sim::load_scenario(std::string(HYPERDOG_SCENARIO_DIR) + "/" + name + ".yaml");
  sim::RunOptions o;
  o.out_dir = (std::filesystem::temp_directory_path() / ("hyperdog_firmware_" + name + "_" + tag)).string();
  std::filesystem::remove_all(o.out_dir);
  o.telemetry_rate_Hz = 50.0;
  o.external_controller = sim::firmware_in_loop(options);
  return sim::run_scenario(s, sim::load_model(s.model_path), o);
}

}  // namespace hyperdog::test
