#pragma once
// Scripted disturbances and faults of a scenario (scenarios/README.md, "disturbances").

#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace hyperdog::sim {

/// A force on the base over [t_s, t_s + duration_s), or an impulse (one physics step).
struct Push {
  double t_s = 0.0;
  double duration_s = 0.0;                                 // 0: impulse_Ns applied in one step
  Eigen::Vector3d force_N = Eigen::Vector3d::Zero();       // world frame
  Eigen::Vector3d impulse_Ns = Eigen::Vector3d::Zero();    // world frame
  Eigen::Vector3d point_m = Eigen::Vector3d::Zero();       // on the base, in the base frame
  int line = 0;
};

/// A point mass fixed to the base from the start.
struct Payload {
  double mass_kg = 0.0;
  Eigen::Vector3d offset_m = Eigen::Vector3d::Zero();      // in the base (root link) frame
  int line = 0;
};

/// A surface's friction changes at t_s.
struct FrictionChange {
  double t_s = 0.0;
  std::string surface;   // a terrain surface name, "*" for every terrain surface
  double friction = 1.0;
  int line = 0;
};

struct ServoFault {
  enum class Kind { kDead, kStuck, kWeak };
  double t_s = 0.0;
  int channel = 0;       // servo channel 0..11
  Kind kind = Kind::kDead;
  double torque_scale = 1.0;   // kWeak: fraction of the servo's torque left (0, 1)
  int line = 0;
};

struct ImuFault {
  enum class Kind { kStuck, kNoisy };
  double t_s = 0.0;
  Kind kind = Kind::kStuck;
  double gyro_noise_radps = 0.0;    // kNoisy: extra white noise (std dev)
  double accel_noise_mps2 = 0.0;
  double attitude_noise_rad = 0.0;
  int line = 0;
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
