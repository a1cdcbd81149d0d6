// The controller's state columns of telemetry.csv: `climbing` is 1 while the trots land with
// climbing touchdowns (scenarios/slope_level_20_up.yaml: on once the ramp is under the paws,
// never with `gait.climb_matching: false`), `descending` likewise with the descending touchdowns
// (scenarios/slope_level_20_down.yaml, `gait.descent_matching`), and `yaw_hold_rad` carries the yaw hold's body yaw
// over the paws (scenarios/yaw_hold_trot_classic.yaml: non-zero with the hold on, 0 throughout
// with it off), and `trot_matched` is 1 while the classic trot lands with its matched touchdowns
// (scenarios/speed_trot_full_stick.yaml: on the stick's ramp, not at full stick).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "sim/run/runner.hpp"
#include "tests/common/scenario_variant.hpp"

namespace hyperdog::sim {
namespace {

using test::run_bundled_with;

// One column of a telemetry.csv, by its header name; empty if there is no such column.
std::vector<double> column(const std::string& csv_path, const std::string& name) {
  std::ifstream in(csv_path);
  std::string line;
  std::getline(in, line);
  std::stringstream header(line);
  std::string cell;
  int index = -1;
  for (int i = 0; std::getline(header, cell, ','); ++i)
    if (cell == name) index = i;
  std::vector<double> values;
  if (index < 0) return values;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    for (int i = 0; std::getline(row, cell, ','); ++i)
      if (i == index) values.push_back(std::stod(cell));
  }
  return values;
}

double max_abs(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

// Column NAME of the bundled SCENARIO run with SETTINGS; fails the test unless it has a value
// for every telemetry row.
std::vector<double> run_column(const std::string& scenario, const std::vector<test::ControllerSetting>& settings,
                               const std::string& tag, const std::string& name) {
  const RunResult r = run_bundled_with(scenario, settings, tag);
  std::vector<double> values = column(r.telemetry_path, name);
  EXPECT_EQ(values.size(), r.telemetry_rows) << scenario << " (" << tag << "): column " << name;
  if (values.empty()) values.push_back(std::nan(""));  // no column: the checks below fail too
  return values;
}

TEST(ControllerColumns, ClimbingIsSetOnTheRampAndNeverWithClimbingTouchdownsOff) {
  const std::vector<double> on = run_column("slope_level_20_up", {}, "climbing_on", "climbing");
  EXPECT_EQ(on.front(), 0.0);  // standing on the flat
  EXPECT_EQ(max_abs(on), 1.0);
  const std::vector<double> off =
      run_column("slope_level_20_up", {{"params.gait.climb_matching", "false"}}, "climbing_off", "climbing");
  EXPECT_EQ(max_abs(off), 0.0);
}

TEST(ControllerColumns, DescendingIsSetOnTheRampAndNeverWithDescendingTouchdownsOff) {
  const std::vector<double> on = run_column("slope_level_20_down", {}, "descending_on", "descending");
  EXPECT_EQ(on.front(), 0.0);
  EXPECT_EQ(max_abs(on), 1.0);
  const std::vector<double> off =
      run_column("slope_level_20_down", {{"params.gait.descent_matching", "false"}}, "descending_off", "descending");
  EXPECT_EQ(max_abs(off), 0.0);
}

TEST(ControllerColumns, YawHoldCarriesTheHoldsCorrectionAndIsZeroWithTheHoldOff) {
  const std::vector<double> on =
      run_column("yaw_hold_trot_classic", {{"params.yaw_hold.enabled", "true"}}, "hold_on", "yaw_hold_rad");
  EXPECT_GT(max_abs(on), 0.001);
  EXPECT_LE(max_abs(on), 0.5);  // within any bound the hold's parameters allow
  const std::vector<double> off =
      run_column("yaw_hold_trot_classic", {{"params.yaw_hold.enabled", "false"}}, "hold_off", "yaw_hold_rad");
  EXPECT_EQ(max_abs(off), 0.0);
}

// The full-stick classic trot: matched from the start through the stick's ramp, linear once
// the stride passes gait.trot_matching_off_stride_m; never with the classic-trot touchdowns off.
TEST(ControllerColumns, TrotMatchedIsSetOnTheRampAndClearedAtFullStick) {
  const std::vector<double> on = run_column("speed_trot_full_stick", {}, "trot_matched_on", "trot_matched");
  EXPECT_EQ(on.front(), 0.0);  // standing, no gait yet
  const auto first = std::find(on.begin(), on.end(), 1.0);
  ASSERT_NE(first, on.end());
  EXPECT_NE(std::find(first, on.end(), 0.0), on.end());  // linear at full stick
  const std::vector<double> off =
      run_column("speed_trot_full_stick", {{"params.gait.trot_matching", "false"}}, "trot_matched_off", "trot_matched");
  EXPECT_EQ(max_abs(off), 0.0);
}

}  // namespace
}  // namespace hyperdog::sim
