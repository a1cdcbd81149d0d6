// CSV telemetry writer and the row layout of a simulation.

#include "sim/run/telemetry.hpp"

#include <algorithm>
#include <stdexcept>

#include "sim/run/scenario_sim.hpp"
#include "sim/sensors/imu.hpp"

namespace hyperdog::sim {
namespace {

// Roll, pitch, yaw (R = Rz·Ry·Rx) of a rotation: the IMU model's convention.
Eigen::Vector3d rpy_of(const Eigen::Matrix3d& r) {
  return roll_pitch_yaw_from(Eigen::Quaterniond(r));
}

}  // namespace

void CsvWriter::open(const std::string& path, const std::vector<std::string>& columns) {
  out_.open(path);
  columns_ = columns.size();
  cells_.assign(columns_, Cell{});
  std::string header;
  for (size_t i = 0; i < columns.size(); ++i) header += (i ? "," : "") + columns[i];
  header += '\n';
  out_.write(header);
  line_.reserve(32 * columns_);
}

void CsvWriter::end_row() {
  if (col_ != columns_)
    throw std::logic_error("telemetry row has " + std::to_string(col_) + " values for " + std::to_string(columns_) +
                           " columns");
  line_ += '\n';
  out_.write(line_);
  line_.clear();
  col_ = 0;
  ++rows_;
  // Keep what is written on disk at a steady pace, so a crash loses little.
  if (rows_ % 256 == 0) out_.flush();
}

TelemetryLayout::TelemetryLayout(const ScenarioSim& sim) {
  const ModelSpec& m = sim.model();
  columns_ = {"t_s",          "base_x_m",    "base_y_m",    "base_z_m",    "base_roll_rad", "base_pitch_rad",
              "base_yaw_rad", "base_vx_mps", "base_vy_mps", "base_vz_mps", "base_wx_radps", "base_wy_radps",
              "base_wz_radps"};
  for (size_t j = 0; j < m.joints.size(); ++j)
    if (m.joints[j].type != JointType::kFixed) joints_.push_back(static_cast<int>(j));
  for (int j : joints_)
    for (const char* q : {"_q", "_qd", "_tau"}) columns_.push_back(m.joints[j].name + q);
  feet_ = sim.feet().links;
  for (int l : feet_)
    for (const char* f : {"_x_m", "_y_m", "_z_m", "_fx_N", "_fy_N", "_fz_N"}) columns_.push_back(m.links[l].name + f);
  if (const HyperdogTwin* twin = sim.twin()) {
    for (int c = 0; c < kNumServos; ++c) {
      const std::string n = "servo" + std::to_string(c) + "_" + m.joints[twin->params().servo_joint[c]].name;
      for (const char* q : {"_pulse_us", "_target_rad", "_torque_Nm", "_current_A"}) columns_.push_back(n + q);
    }
    for (int l = 0; l < kNumLegs; ++l) columns_.push_back(m.links[twin->params().paw_link[l]].name + "_compression_m");
    for (const char* c : {"battery_V", "battery_soc", "battery_current_A", "energy_J"}) columns_.push_back(c);
  }
  if (sim.controller_output())
    for (const char* c :
         {"cmd_vx_mps",       "cmd_vy_mps",     "cmd_wz_radps",   "gait",           "active",        "walking",
          "failsafe",         "fallen",         "swing_FR",       "swing_FL",       "swing_BR",      "swing_BL",
          "contact_est_FR",   "contact_est_FL", "contact_est_BR", "contact_est_BL", "ik_clamped",    "odom_vx_mps",
          "odom_vy_mps",      "odom_wz_radps",  "gait_step_x_m",  "gait_step_y_m",  "gait_turn_rad", "servo_dead_mask",
          "servo_stuck_mask", "servo_weak_mask"})
      columns_.push_back(c);
  // The controller's IMU plausibility (fault bits, controller/README.md), reach limit,
  // levelling correction (roll, pitch added to the commanded body attitude), ground estimate,
  // climbing and descending touchdowns, the yaw hold's body yaw over the paws and the classic
  // trot's matched touchdowns.
  if (sim.controller_output())
    for (const char* c : {"imu_faults", "level_scale", "level_roll_rad", "level_pitch_rad", "ground_roll_rad",
                          "ground_pitch_rad", "climbing", "descending", "yaw_hold_rad", "trot_matched"})
      columns_.push_back(c);
  // An external controller's protections (the firmware in the loop): cut-off channels as a
  // bit mask (bit = servo channel), rejected commands and watchdog expiries so far, and the
  // hottest servo's thermal load (1 = its cut-off level).
  if (sim.external_controller())
    for (const char* c : {"fw_current_latched", "fw_rejected_commands", "fw_watchdog_resets", "fw_thermal_load_max"})
      columns_.push_back(c);
}

void TelemetryLayout::write(const ScenarioSim& sim, CsvWriter& csv) const {
  const Robot& robot = sim.robot();
  const Eigen::Isometry3d pose = robot.base_pose();
  const Eigen::Vector3d rpy = rpy_of(pose.linear()), v = robot.base_linear_velocity(),
                        w = robot.base_angular_velocity();
  csv.add(sim.world().time_s());
  for (int i = 0; i < 3; ++i) csv.add(pose.translation()[i]);
  for (int i = 0; i < 3; ++i) csv.add(rpy[i]);
  for (int i = 0; i < 3; ++i) csv.add(v[i]);
  for (int i = 0; i < 3; ++i) csv.add(w[i]);
  for (int j : joints_) {
    csv.add(robot.joint_position(j));
    csv.add(robot.joint_velocity(j));
    csv.add(sim.joint_torque()[j]);
  }
  for (int l : feet_) {
    const Eigen::Vector3d p = robot.link_pose(l).translation(), f = robot.contact_force(l);
    for (int i = 0; i < 3; ++i) csv.add(p[i]);
    for (int i = 0; i < 3; ++i) csv.add(f[i]);
  }
  if (const HyperdogTwin* twin = sim.twin()) {
    const TwinReadout& r = twin->readout();
    for (int c = 0; c < kNumServos; ++c) {
      csv.add(r.pulse_us[c]);
      csv.add(r.target_rad[c]);
      csv.add(r.torque_Nm[c]);
      csv.add(r.current_A[c]);
    }
    for (int l = 0; l < kNumLegs; ++l) csv.add(r.paw_compression_m[l]);
    csv.add(r.battery_V);
    csv.add(r.battery_soc);
    csv.add(r.battery_current_A);
    csv.add(r.energy_J);
  }
  if (const controller::ControllerOutput* o = sim.controller_output()) {
    csv.add(o->vx_mps);
    csv.add(o->vy_mps);
    csv.add(o->yaw_rate_radps);
    csv.add(static_cast<int>(o->gait_type));
    csv.add(o->active);
    csv.add(o->walking);
    csv.add(static_cast<int>(o->failsafe));
    csv.add(o->fall_detected);
    for (bool b : o->in_swing) csv.add(b);
    for (bool b : o->contact) csv.add(b);
    csv.add(std::count(o->ik_clamped.begin(), o->ik_clamped.end(), true));
    csv.add(o->odom_vx_mps);
    csv.add(o->odom_vy_mps);
    csv.add(o->odom_yaw_rate_radps);
    csv.add(o->gait_step_x_m);
    csv.add(o->gait_step_y_m);
    csv.add(o->gait_turn_rad);
    // The servo fault monitor's latched faults: one bit mask per kind, bit = servo channel.
    for (controller::ServoFaultKind k :
         {controller::ServoFaultKind::kDead, controller::ServoFaultKind::kStuck, controller::ServoFaultKind::kWeak}) {
      int mask = 0;
      for (int ch = 0; ch < controller::kNumJoints; ++ch)
        if (o->servo_fault[ch] == k) mask |= 1 << ch;
      csv.add(mask);
    }
  }
  if (const controller::ControllerOutput* o = sim.controller_output()) {
    csv.add(static_cast<int>(o->imu_faults));
    csv.add(o->level_scale);
    csv.add(o->roll_correction_rad);
    csv.add(o->pitch_correction_rad);
    csv.add(o->ground_roll_rad);
    csv.add(o->ground_pitch_rad);
    csv.add(o->climbing);
    csv.add(o->descending);
    csv.add(o->yaw_hold_rad);
    csv.add(o->trot_matched);
  }
  if (const ExternalController* ext = sim.external_controller()) {
    const ProtectionStatus p = ext->protection();
    csv.add(p.latched_channels);
    csv.add(p.rejected_commands);
    csv.add(p.watchdog_resets);
    csv.add(static_cast<double>(p.thermal_load_max));
  }
  csv.end_row();
}

}  // namespace hyperdog::sim
