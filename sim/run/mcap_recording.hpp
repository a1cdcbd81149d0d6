#pragma once
// A run recorded as an MCAP file of ROS 2 messages (CDR, ros2msg schemas), on the topics of
// HyperDog's ROS 2 pipeline, with simulated time [ns] as log and publish time:
//   /joy                       sensor_msgs/msg/Joy            each gamepad message the controller gets
//   /Hyperdog_teleop_cmds      hyperdog_msgs/msg/JoyCtrlCmds  the teleop commands, with each /joy
//   /Hyperdog_foot_coordinate  hyperdog_msgs/msg/Geometry     paw targets and body attitude, each PWM frame
//   /Hyperdog_joints/Commands  std_msgs/msg/Float32MultiArray servo-space targets, each PWM frame
//   /Joint_feedback            std_msgs/msg/Float32MultiArray measured servo angles, telemetry times
//   /Current_sense             std_msgs/msg/Float32MultiArray measured servo currents, telemetry times
//   /imu/data                  sensor_msgs/msg/Imu            each IMU sample
//   /joint_states              sensor_msgs/msg/JointState     telemetry times (the CSV's rows)
//   /tf                        tf2_msgs/msg/TFMessage         telemetry times: world -> root link, every joint
//   /robot_description         std_msgs/msg/String            the model file, once at t = 0 (transient local)
//   /hyperdog/expectations     hyperdog_msgs/msg/ExpectationVerdicts  at t = 0, on a change, at the end
//   /hyperdog/events           hyperdog_msgs/msg/ProtectionEvent      each protection event
// Controller topics need the controller drive, servo and IMU topics the twin's models.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "sim/mcap/mcap_writer.hpp"
#include "sim/mcap/ros2_msgs.hpp"
#include "sim/run/expectations.hpp"
#include "sim/run/protection_events.hpp"

namespace hyperdog::sim {

class ScenarioSim;

/// The standard definitions and HyperDog's own (hyperdog_msgs/msg/JoyCtrlCmds, Geometry,
/// ExpectationVerdict, ExpectationVerdicts, ProtectionEvent).
mcap::MessageDefinitions hyperdog_message_definitions();

class McapRecording {
 public:
  /// Opens PATH.partial, writes the schemas, the channels and /robot_description (the text of
  /// `model_path`). Throws mcap::McapError (the file) or std::runtime_error (the model file).
  McapRecording(const ScenarioSim& sim, const std::string& path, mcap::Compression compression,
                const std::string& model_path);
  ~McapRecording();
  McapRecording(const McapRecording&) = delete;
  McapRecording& operator=(const McapRecording&) = delete;

  /// The state before the first step: the telemetry topics and the verdicts at t = 0.
  void start(const ScenarioSim& sim, const ExpectationTracker& expectations);
  /// After every step: what is due in it. `telemetry_row`: the CSV wrote a row now.
  /// Allocates nothing once the buffers have grown, but for verdicts (at telemetry rows).
  void after_step(const ScenarioSim& sim, bool telemetry_row, const ProtectionEvents& events,
                  const ExpectationTracker& expectations);
  /// The final verdicts at `t_ns`, then closes the file (renamed to PATH). Throws mcap::McapError.
  void finish(uint64_t t_ns, const std::vector<ExpectationResult>& results);
  /// Writes what is buffered so far (a crash later keeps it readable).
  void flush();
  /// Messages written so far.
  uint64_t messages() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hyperdog::sim
