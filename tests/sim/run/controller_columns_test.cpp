// The controller's state columns of telemetry.csv: `climbing` is 1 while the trots land with
// climbing touchdowns (scenarios/slope_level_20_up.yaml: on once the ramp is under the paws,
// never with `gait.climb_matching: false`), `descending` likewise with the descending touchdowns
// (scenarios/slope_level_20_down.yaml, `gait.descent_matching`), and `yaw_hold_rad` carries the yaw hold's body yaw
// over the paws (scenarios/yaw_hold_trot_classic.yaml: non-zero with the hold on, 0 throughout
// with it off).

#include <gtest/gtest.h>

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

TEST(ControllerColumns, ClimbingIsSetOnTheRampAndNeverWithClimbingTouchdownsOff) {
  const RunResult on = run_bundled_with("slope_level_20_up", {}, "climbing_on");
  const std::vector<double> c = column(on.telemetry_path, "climbing");
  ASSERT_EQ(c.size(), on.telemetry_rows);
  EXPECT_EQ(c.front(), 0.0);  // standing on the flat
  EXPECT_EQ(max_abs(c), 1.0);

  const RunResult off =
      run_bundled_with("slope_level_20_up", {{"params.gait.climb_matching", "false"}}, "climbing_off");
  const std::vector<double> c_off = column(off.telemetry_path, "climbing");
  ASSERT_EQ(c_off.size(), off.telemetry_rows);
  EXPECT_EQ(max_abs(c_off), 0.0);
}

TEST(ControllerColumns, DescendingIsSetOnTheRampAndNeverWithDescendingTouchdownsOff) {
  const RunResult on = run_bundled_with("slope_level_20_down", {}, "descending_on");
  const std::vector<double> d = column(on.telemetry_path, "descending");
  ASSERT_EQ(d.size(), on.telemetry_rows);
  EXPECT_EQ(d.front(), 0.0);
  EXPECT_EQ(max_abs(d), 1.0);

  const RunResult off =
      run_bundled_with("slope_level_20_down", {{"params.gait.descent_matching", "false"}}, "descending_off");
  const std::vector<double> d_off = column(off.telemetry_path, "descending");
  ASSERT_EQ(d_off.size(), off.telemetry_rows);
  EXPECT_EQ(max_abs(d_off), 0.0);
}

TEST(ControllerColumns, YawHoldCarriesTheHoldsCorrectionAndIsZeroWithTheHoldOff) {
  const RunResult on = run_bundled_with("yaw_hold_trot_classic", {{"params.yaw_hold.enabled", "true"}}, "hold_on");
  const std::vector<double> y = column(on.telemetry_path, "yaw_hold_rad");
  ASSERT_EQ(y.size(), on.telemetry_rows);
  EXPECT_GT(max_abs(y), 0.001);
  EXPECT_LE(max_abs(y), 0.5);  // within any bound the hold's parameters allow

  const RunResult off = run_bundled_with("yaw_hold_trot_classic", {{"params.yaw_hold.enabled", "false"}}, "hold_off");
  const std::vector<double> y_off = column(off.telemetry_path, "yaw_hold_rad");
  ASSERT_EQ(y_off.size(), off.telemetry_rows);
  EXPECT_EQ(max_abs(y_off), 0.0);
}

}  // namespace
}  // namespace hyperdog::sim
