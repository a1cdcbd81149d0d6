#pragma once
// The hyperdog CLI's subcommands; each returns the process exit code.

#include <string>

#include "sim/app/video.hpp"

namespace hyperdog::sim {

/// Exit codes shared by every subcommand.
constexpr int kExitOk = 0;
constexpr int kExitFailed = 1;    // ran, an expectation failed
constexpr int kExitBadInput = 2;  // bad model, scenario, command line or output path

int model_info_command(const std::string& urdf_path);

struct RunArgs {
  std::string scenario;
  std::string out_dir;
  double telemetry_rate_Hz = 0.0;
  bool firmware = false;  // firmware-in-the-loop
  VideoArgs video;        // --video / --frames and their render options
};
int run_command(const RunArgs& args);

struct BenchArgs {
  std::string model;
  double seconds = 5.0;   // simulated seconds timed per repeat
  int repeat = 5;         // repeats; the median is reported
};
int bench_command(const BenchArgs& args);

}  // namespace hyperdog::sim
