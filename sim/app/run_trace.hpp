#pragma once
// One run's telemetry.csv read back for `hyperdog compare` and the HTML report: the few
// series the plots show and the run metrics derived from them. Only the needed columns are
// parsed (std::from_chars); the rest of each line is skipped.

#include <array>
#include <stdexcept>
#include <string>
#include <vector>

namespace hyperdog::sim {

/// A telemetry file that cannot be read, or has no `t_s` column.
class TraceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A completed stance phase of one paw, as the telemetry's samples see it.
struct PawSlip {
  double t_s = 0.0;     // the sample where the paw lifted off
  double slip_m = 0.0;  // horizontal distance of the paw between touchdown and liftoff
  int paw = 0;          // index into RunTrace::paws
};

/// The series of one run, one value per telemetry row; an empty vector: the run has no such
/// column (a run without the twin has no servos or battery).
struct RunTrace {
  std::vector<double> t_s;
  std::vector<double> forward_speed_mps;  // base velocity along its heading: vx cos(yaw) + vy sin(yaw)
  std::vector<double> height_m;           // base_z_m
  std::vector<double> roll_deg, pitch_deg, yaw_deg;
  std::vector<double> servo_current_A;     // sum of every servo's current
  std::vector<double> battery_power_W;     // battery_V * battery_current_A
  std::vector<std::string> paws;           // contact links, telemetry order ("FR_paw_link")
  std::vector<std::vector<bool>> contact;  // per paw, per row: vertical contact force > kContactForce_N
  std::vector<PawSlip> slips;              // completed stance phases, in time order
};

/// A paw is in contact when its vertical contact force exceeds this [N].
constexpr double kContactForce_N = 1.0;

/// Reads `path`. Throws TraceError naming the file on a missing file, a missing t_s column or
/// a row that does not parse.
RunTrace read_run_trace(const std::string& path);

/// Metrics of the run the summary does not hold, over the telemetry rows: the largest |roll|
/// and |pitch|; the mean forward speed and base height, the RMS of roll and pitch (NaN without
/// rows or without the column).
struct TraceMetrics {
  double max_abs_roll_deg = 0.0;
  double max_abs_pitch_deg = 0.0;
  double mean_forward_speed_mps = 0.0;
  double mean_height_m = 0.0;
  double rms_roll_deg = 0.0;  // sqrt(mean(roll^2)): the attitude's offset and its oscillation
  double rms_pitch_deg = 0.0;
};
TraceMetrics trace_metrics(const RunTrace& t);

}  // namespace hyperdog::sim
