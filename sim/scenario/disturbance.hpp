#pragma once
// Scripted disturbances and faults of a scenario (scenarios/README.md, "disturbances").
// Plain data from the scenario file; sim/run/disturbance_player.hpp plays them.

#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace hyperdog::sim {

/// Where a disturbance came from, for messages: "FILE:LINE: key 'disturbances[2].push': ...".
struct DisturbanceSource {
  std::string key;  // "disturbances[2].push"
  int line = 0;     // 1-based line of the list entry
};

/// A force on the base over [t_s, t_s + duration_s), or an impulse (one physics step).
struct Push {
  double t_s = 0.0;                                      // start [s]
  double duration_s = 0.0;                               // 0: impulse_Ns applied in one step [s]
  Eigen::Vector3d force_N = Eigen::Vector3d::Zero();     // world frame [N] (duration_s > 0)
  Eigen::Vector3d impulse_Ns = Eigen::Vector3d::Zero();  // world frame [N·s] (duration_s == 0)
  Eigen::Vector3d point_m = Eigen::Vector3d::Zero();     // on the base, in the base (root link) frame [m]
  DisturbanceSource source;
};

/// A point mass fixed to the base from the start.
struct Payload {
  double mass_kg = 0.0;                                // > 0 [kg]
  Eigen::Vector3d offset_m = Eigen::Vector3d::Zero();  // in the base (root link) frame [m]
  DisturbanceSource source;
};

/// A terrain surface's Coulomb friction changes at t_s.
struct FrictionChange {
  double t_s = 0.0;       // [s]
  std::string surface;    // a terrain surface name, "*" for every terrain surface
  double friction = 1.0;  // new coefficient, >= 0
  DisturbanceSource source;
};

/// A servo fails at t_s and stays failed.
struct ServoFault {
  enum class Kind { kDead, kStuck, kWeak };
  double t_s = 0.0;   // [s]
  int channel = -1;   // servo channel 0..11; -1 until `joint` is resolved against the model
  std::string joint;  // the joint the servo drives, when the file names one ("" : by channel)
  Kind kind = Kind::kDead;
  double torque_scale = 1.0;  // kWeak: fraction of the stall torque left, (0, 1)
  DisturbanceSource source;
};

/// The IMU fails at t_s (a later fault replaces an earlier one).
struct ImuFault {
  enum class Kind { kStuck, kNoisy, kSaturated, kDrift };
  double t_s = 0.0;  // [s]
  Kind kind = Kind::kStuck;
  double gyro_noise_radps = 0.0;       // kNoisy: extra white noise, 1 sigma per axis [rad/s]
  double accel_noise_mps2 = 0.0;       // kNoisy: [m/s^2]
  double attitude_noise_rad = 0.0;     // kNoisy: per Euler angle [rad]
  double gyro_full_scale_radps = 0.0;  // kSaturated: railed gyro reading [rad/s]
  double accel_full_scale_mps2 = 0.0;  // kSaturated: railed accelerometer reading [m/s^2]
  double roll_drift_radps = 0.0;       // kDrift: [rad/s]
  double pitch_drift_radps = 0.0;      // kDrift: [rad/s]
  DisturbanceSource source;
};

struct Disturbances {
  std::vector<Push> pushes;
  std::vector<Payload> payloads;
  std::vector<FrictionChange> friction_changes;
  std::vector<ServoFault> servo_faults;
  std::vector<ImuFault> imu_faults;
  bool empty() const {
    return pushes.empty() && payloads.empty() && friction_changes.empty() && servo_faults.empty() && imu_faults.empty();
  }
};

}  // namespace hyperdog::sim
