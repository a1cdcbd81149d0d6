#pragma once
// One physics step as the expectation kinds see it: plain values filled by the run's
// ExpectationTracker (sim/run/expectations.cpp) once per step. The base's pose and motion are
// always there; the rest only when some expectation of the run asks for it (ObservationNeeds),
// so a run pays for what its expectations read. The spans point into buffers the tracker
// preallocates: filling an Observation allocates nothing.

#include <Eigen/Geometry>
#include <cstdint>
#include <span>
#include <vector>

#include "hyperdog/controller/controller.hpp"

namespace hyperdog::sim {

/// What the expectations of a run read beyond the base's pose and motion; each kind sets its
/// flags when its monitor starts, the tracker computes their union every step.
struct ObservationNeeds {
  bool rpy = false;             // Observation::rpy_rad
  bool yaw = false;             // yaw_unwrapped_rad
  bool height = false;          // height_m
  bool contact = false;         // base_contact
  bool foot_forces = false;     // foot_force_z_N
  bool tracking_error = false;  // tracking_error_deg
  bool stance = false;          // in_stance, slip_speed_mps, slip_travel_m, in_swing, paw_height_m
  std::vector<int> links;       // link_height_m of these ModelSpec links
};

struct Observation {
  int64_t step = 0;      // physics steps done
  double t_s = 0.0;      // simulated time [s]
  bool initial = false;  // the state before the first step: the controller and the actuator
                         // models have not run, their outputs and readouts are not yet a state

  // The base, world frame (always).
  Eigen::Vector3d p_m = Eigen::Vector3d::Zero();    // base origin [m]
  Eigen::Vector3d v_mps = Eigen::Vector3d::Zero();  // base origin velocity [m/s]
  double wz_radps = 0.0;                            // world z angular rate [rad/s]
  double speed_mps = 0.0;                           // horizontal speed [m/s]
  double tilt_deg = 0.0;                            // body z from world z [deg]

  // Only when needed (the ObservationNeeds flag of the same name).
  Eigen::Vector3d rpy_rad = Eigen::Vector3d::Zero();  // roll, pitch, yaw, R = Rz·Ry·Rx [rad]
  double yaw_unwrapped_rad = 0.0;                     // yaw: unwrapped since the run's start [rad]
  double height_m = 0.0;                       // base origin above the terrain under it (z = 0 where there is none) [m]
  bool base_contact = false;                   // contact: the base link touches anything
  std::span<const double> foot_force_z_N;      // foot_forces: per contact link, world z contact force [N]
  std::span<const double> tracking_error_deg;  // per servo channel |target - angle| (PD models: per held
                                               // joint |hold target - joint|) [deg]; NaN: no target (no pulse)
  std::span<const uint8_t> in_stance;          // stance: per contact link (StanceSlip's order, its phases:
                                               //   the controller's or the contact force's); empty in
  std::span<const double> slip_speed_mps;      //   the initial state; contact point slip speed [m/s],
  std::span<const double> slip_travel_m;       //   travel over the ground this step [m] (StanceSlip),
  std::span<const uint8_t> in_swing;           //   the controller's swing (0 without its phases),
  std::span<const double> paw_height_m;        //   contact point above the terrain [m]
  std::span<const double> link_height_m;       // links: per ModelSpec link, origin above the terrain
                                               //   under it [m]; set for the needed links only

  // The controller drive's last output; null without the controller drive.
  const controller::ControllerOutput* controller = nullptr;

  // The twin's actuator models; empty spans and zeros without them.
  std::span<const double> servo_current_A;    // per servo channel, supply current [A]
  std::span<const double> paw_compression_m;  // per leg, paw spring compression [m]
  double battery_V = 0.0;                     // terminal voltage [V]
  double battery_soc = 0.0;                   // state of charge, 0..1
  double battery_current_A = 0.0;             // total servo current [A]
  double energy_J = 0.0;                      // drawn since the start [J]
};

}  // namespace hyperdog::sim
