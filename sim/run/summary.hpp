#pragma once
// summary.json: one run's scenario, how it ended (status), verdicts, timing, final pose, motion,
// energy and outputs.

#include <string>
#include <utility>
#include <vector>

#include "sim/run/runner.hpp"
#include "sim/scenario/scenario.hpp"

namespace hyperdog::sim {

/// The controller's parameter set of a run (summary "parameters"; left out when sha256 is empty).
struct SummaryParameters {
  std::string sha256;              // params_sha256 of the resolved set; empty: no controller parameters
  std::vector<std::string> files;  // parameter files read (the scenario's, then --params)
  std::vector<std::pair<std::string, std::string>> overrides;  // name, value text: differences from the model's
};

/// How the run was driven and sampled: what the summary tells beyond the RunResult.
struct SummaryRunInfo {
  std::string drive;               // "controller", "servo hold" or "PD hold"
  bool firmware_in_loop = false;   // the firmware (host build) ran the controller drive
  double telemetry_rate_Hz = 0.0;  // the rate the telemetry was sampled at
};

/// Writes the summary of a finished run: SUMMARY.partial, then renamed to `path` (an earlier
/// summary is replaced at once, never truncated). Throws RunError if it cannot.
/// `parameters`: the controller's parameter set (no "parameters" key when its sha256 is empty).
void write_summary(const std::string& path, const RunResult& result, const Scenario& scenario,
                   const SummaryRunInfo& info, const SummaryParameters& parameters = {});

}  // namespace hyperdog::sim
