// A run as an MCAP file of ROS 2 messages: HyperDog's own message types, the channels, and
// what each topic publishes when.

#include "sim/run/mcap_recording.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "sim/mcap/cdr.hpp"
#include "sim/mcap/ros2_msgs.hpp"
#include "sim/run/scenario_sim.hpp"

namespace hyperdog::sim {
namespace {

// HyperDog's own messages, with the upstream layouts (hyperdog_msgs); SI units here.
constexpr char kJoyCtrlCmds[] =
    "# states: start (robot active), walk, side_move_mode (false sideways steps, true turn on the spot)\n"
    "bool[3] states\n"
    "# 0 give hand, 1 trot, 2 walk, 3 short-swing trot\n"
    "uint8 gait_type\n"
    "# pose.position: slant x, slant y [m], body height above the paws [m];\n"
    "# pose.orientation: x roll, y pitch, z yaw [rad], w unused (0)\n"
    "geometry_msgs/msg/Pose pose\n"
    "# x, y: step length per stride [m]; z: swing height [m]\n"
    "geometry_msgs/msg/Vector3 gait_step\n";
constexpr char kGeometry[] =
    "# paw targets in the body frame [m], per leg\n"
    "geometry_msgs/msg/Point32 fr\n"
    "geometry_msgs/msg/Point32 fl\n"
    "geometry_msgs/msg/Point32 br\n"
    "geometry_msgs/msg/Point32 bl\n"
    "# body attitude over the paws: x roll, y pitch, z yaw [rad], w unused (0)\n"
    "geometry_msgs/msg/Quaternion euler_ang\n";
constexpr char kExpectationVerdict[] =
    "string name\n"
    "string kind\n"
    "string metric\n"
    "# waiting (window not started), passing, failing, passed, failed (final or for good)\n"
    "string state\n"
    "# the metric so far (final: the result), in unit; NaN when there is none\n"
    "float64 value\n"
    "string unit\n"
    "string reason\n";
constexpr char kExpectationVerdicts[] =
    "std_msgs/msg/Header header\n"
    "# true: the run's results\n"
    "bool final\n"
    "hyperdog_msgs/msg/ExpectationVerdict[] expectations\n";
constexpr char kProtectionEvent[] =
    "std_msgs/msg/Header header\n"
    "# current_latch, watchdog_reset, rejected_command, link_hold, link_lost, fallen, failsafe_cleared\n"
    "string kind\n"
    "# current_latch: the servo channel's joint and number; else empty and -1\n"
    "string channel\n"
    "int32 servo\n"
    "string detail\n"
    "string message\n";

// offered_qos_profiles as `ros2 bag` writes them: reliable, durability 1 transient local
// (a late subscriber gets the last message) or 2 volatile.
std::string qos_profile(bool transient_local) {
  const char* infinite = "\n    sec: 9223372036\n    nsec: 854775807";
  return std::string("- history: 3\n  depth: 0\n  reliability: 1\n  durability: ") + (transient_local ? "1" : "2") +
         "\n  deadline:" + infinite + "\n  lifespan:" + infinite +
         "\n  liveliness: 1\n  liveliness_lease_duration:" + infinite + "\n  avoid_ros_namespace_conventions: false";
}

mcap::Quaternion quaternion_of(const Eigen::Quaterniond& q) {
  return {q.x(), q.y(), q.z(), q.w()};
}
mcap::Vector3 vector_of(const Eigen::Vector3d& v) {
  return {v.x(), v.y(), v.z()};
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot read the model file for /robot_description");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

enum Topic {
  kJoy,
  kTeleop,
  kFoot,
  kJointCommands,
  kJointFeedback,
  kCurrentSense,
  kImu,
  kJointStates,
  kTf,
  kRobotDescription,
  kExpectations,
  kEvents,
  kNumTopics
};

// Verdict states, in the order of the names below.
enum Verdict : uint8_t { kWaiting, kPassing, kFailing, kPassed, kFailed };
constexpr const char* kVerdictNames[] = {"waiting", "passing", "failing", "passed", "failed"};

}  // namespace

mcap::MessageDefinitions hyperdog_message_definitions() {
  mcap::MessageDefinitions defs;
  defs.add("hyperdog_msgs/msg/JoyCtrlCmds", kJoyCtrlCmds);
  defs.add("hyperdog_msgs/msg/Geometry", kGeometry);
  defs.add("hyperdog_msgs/msg/ExpectationVerdict", kExpectationVerdict);
  defs.add("hyperdog_msgs/msg/ExpectationVerdicts", kExpectationVerdicts);
  defs.add("hyperdog_msgs/msg/ProtectionEvent", kProtectionEvent);
  return defs;
}

struct McapRecording::Impl {
  mcap::McapWriter writer;
  mcap::CdrWriter cdr;
  std::array<int, kNumTopics> channel{};  // -1: not recorded in this run
  std::array<uint32_t, kNumTopics> sequence{};
  uint64_t dt_ns = 0;
  // Reused message contents.
  std::vector<int> joints;  // ModelSpec indices of the moving joints (as the CSV)
  std::vector<std::string> joint_names;
  std::vector<double> position, velocity, effort;
  std::vector<mcap::TransformStamped> tf;  // [0] world -> root, then one per joint
  mcap::Imu imu;
  std::array<int32_t, 11> buttons{};
  std::vector<uint8_t> verdicts;  // last published state per expectation
  size_t events_published = 0;
  std::string root_frame;

  void put(Topic t, uint64_t t_ns) {
    writer.write_message(static_cast<uint16_t>(channel[t]), sequence[t]++, t_ns, t_ns, cdr.data(), cdr.size());
  }
  bool on(Topic t) const { return channel[t] >= 0; }

  void telemetry(const ScenarioSim& sim, uint64_t t_ns);
  void controller_topics(const ScenarioSim& sim, int64_t step, uint64_t t_ns);
  void imu_sample(const ScenarioSim& sim, uint64_t t_ns);
  void verdicts_live(const ExpectationTracker& expectations, uint64_t t_ns, bool always);
  void events(const ProtectionEvents& e);
};

McapRecording::McapRecording(const ScenarioSim& sim, const std::string& path, mcap::Compression compression,
                             const std::string& model_path)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  const std::string urdf = read_text(model_path);
  const ModelSpec& model = sim.model();
  const bool has_controller = sim.controller_output() != nullptr, has_twin = sim.twin() != nullptr;
  m.dt_ns = sim.rates().dt_us * 1000;

  // Schemas and channels; a topic without its source in this run gets no channel.
  const mcap::MessageDefinitions defs = hyperdog_message_definitions();
  struct Channel {
    Topic topic;
    const char* name;
    const char* type;
    bool recorded;
  };
  const Channel channels[] = {
      {kJoy, "/joy", "sensor_msgs/msg/Joy", has_controller},
      {kTeleop, "/Hyperdog_teleop_cmds", "hyperdog_msgs/msg/JoyCtrlCmds", has_controller},
      {kFoot, "/Hyperdog_foot_coordinate", "hyperdog_msgs/msg/Geometry", has_controller && has_twin},
      {kJointCommands, "/Hyperdog_joints/Commands", "std_msgs/msg/Float32MultiArray", has_controller && has_twin},
      {kJointFeedback, "/Joint_feedback", "std_msgs/msg/Float32MultiArray", has_twin},
      {kCurrentSense, "/Current_sense", "std_msgs/msg/Float32MultiArray", has_twin},
      {kImu, "/imu/data", "sensor_msgs/msg/Imu", has_twin},
      {kJointStates, "/joint_states", "sensor_msgs/msg/JointState", true},
      {kTf, "/tf", "tf2_msgs/msg/TFMessage", true},
      {kRobotDescription, "/robot_description", "std_msgs/msg/String", true},
      {kExpectations, "/hyperdog/expectations", "hyperdog_msgs/msg/ExpectationVerdicts", true},
      {kEvents, "/hyperdog/events", "hyperdog_msgs/msg/ProtectionEvent", true},
  };
  mcap::WriterOptions options;
  options.compression = compression;
  m.writer.open(path, options);
  std::map<std::string, uint16_t> schema_ids;
  m.channel.fill(-1);
  for (const Channel& c : channels) {
    if (!c.recorded) continue;
    auto s = schema_ids.find(c.type);
    if (s == schema_ids.end())
      s = schema_ids.emplace(c.type, m.writer.add_schema(c.type, "ros2msg", defs.schema(c.type))).first;
    m.channel[c.topic] = m.writer.add_channel(s->second, c.name, "cdr",
                                              {{"offered_qos_profiles", qos_profile(c.topic == kRobotDescription)}});
  }

  // The message parts that stay: joint names, tf frames, IMU frame and covariances.
  for (size_t j = 0; j < model.joints.size(); ++j)
    if (model.joints[j].type != JointType::kFixed) {
      m.joints.push_back(static_cast<int>(j));
      m.joint_names.push_back(model.joints[j].name);
    }
  m.position.resize(m.joints.size());
  m.velocity.resize(m.joints.size());
  m.effort.resize(m.joints.size());
  m.root_frame = model.links[0].name;
  m.tf.push_back({0, "world", m.root_frame, {}});
  for (const JointSpec& j : model.joints)
    m.tf.push_back({0, model.links[j.parent_link].name, model.links[j.child_link].name, {}});
  if (const HyperdogTwin* twin = sim.twin()) {
    const ImuParams& p = twin->params().imu;
    m.imu.frame_id = m.root_frame;
    for (int i = 0; i < 3; ++i) {
      m.imu.orientation_covariance[4 * i] = p.orientation_noise_rad * p.orientation_noise_rad;
      m.imu.angular_velocity_covariance[4 * i] = p.gyro_noise_radps * p.gyro_noise_radps;
      m.imu.linear_acceleration_covariance[4 * i] = p.accel_noise_mps2 * p.accel_noise_mps2;
    }
  }

  mcap::encode_string(m.cdr, urdf);
  m.put(kRobotDescription, 0);
}

McapRecording::~McapRecording() = default;

void McapRecording::Impl::telemetry(const ScenarioSim& sim, uint64_t t_ns) {
  const Robot& robot = sim.robot();
  for (size_t i = 0; i < joints.size(); ++i) {
    position[i] = robot.joint_position(joints[i]);
    velocity[i] = robot.joint_velocity(joints[i]);
    effort[i] = sim.joint_torque()[joints[i]];
  }
  mcap::encode_joint_state(cdr, t_ns, "", joint_names, position, velocity, effort);
  put(kJointStates, t_ns);

  // The root in world, then every joint's child in its parent (from the links' world poses).
  const Eigen::Isometry3d base = robot.base_pose();
  tf[0].stamp_ns = t_ns;
  tf[0].transform = {vector_of(base.translation()), quaternion_of(Eigen::Quaterniond(base.linear()))};
  const ModelSpec& model = sim.model();
  for (size_t j = 0; j < model.joints.size(); ++j) {
    const Eigen::Isometry3d rel =
        robot.link_pose(model.joints[j].parent_link).inverse() * robot.link_pose(model.joints[j].child_link);
    tf[j + 1].stamp_ns = t_ns;
    tf[j + 1].transform = {vector_of(rel.translation()), quaternion_of(Eigen::Quaterniond(rel.linear()))};
  }
  mcap::encode_tf_message(cdr, tf);
  put(kTf, t_ns);

  if (const HyperdogTwin* twin = sim.twin()) {
    mcap::encode_float32_multi_array(cdr, twin->sensors().servo_angle_rad, "servo_angle_rad");
    put(kJointFeedback, t_ns);
    mcap::encode_float32_multi_array(cdr, twin->sensors().servo_current_A, "servo_current_A");
    put(kCurrentSense, t_ns);
  }
}

void McapRecording::Impl::controller_topics(const ScenarioSim& sim, int64_t step, uint64_t t_ns) {
  const controller::ControllerOutput* o = sim.controller_output();
  const TickRates& r = sim.rates();
  if (o == nullptr || step % r.control_steps != 0) return;
  // The gamepad message the controller took in this step (as ScenarioSim::run_controller).
  const double t = static_cast<double>(step) * sim.scenario().timestep_s;
  if (step % r.message_steps == 0 && !sim.scenario().gamepad.link_down(t)) {
    const controller::Gamepad pad = sim.scenario().gamepad.state_at(t);
    for (size_t b = 0; b < pad.buttons.size(); ++b) buttons[b] = pad.buttons[b];
    mcap::encode_joy(cdr, t_ns, "", pad.axes, buttons);
    put(kJoy, t_ns);

    const controller::TeleopCommands& c = o->command;
    cdr.begin();
    for (bool b : {c.active, c.walk, c.side_rotation}) cdr.write_bool(b);
    cdr.write_u8(static_cast<uint8_t>(c.gait_type));
    mcap::write_vector3(cdr, {c.slant_x_m, c.slant_y_m, c.height_m});
    mcap::write_quaternion(cdr, {c.roll_rad, c.pitch_rad, c.yaw_rad, 0.0});
    mcap::write_vector3(cdr, {c.step_x_m, c.step_y_m, c.swing_height_m});
    put(kTeleop, t_ns);
  }
  // The commands of a PWM frame: the paw targets and the servo-space angles the pulses carry.
  if (on(kFoot) && step >= r.pwm_phase_steps && (step - r.pwm_phase_steps) % r.pwm_steps == 0) {
    cdr.begin();
    for (const controller::Vec3f& p : o->paw_target_body_m) mcap::write_point32(cdr, p[0], p[1], p[2]);
    mcap::write_quaternion(cdr, {o->body_pose.roll_rad, o->body_pose.pitch_rad, o->body_pose.yaw_rad, 0.0});
    put(kFoot, t_ns);
    mcap::encode_float32_multi_array(cdr, o->servo_angle_rad, "servo_angle_rad");
    put(kJointCommands, t_ns);
  }
}

void McapRecording::Impl::imu_sample(const ScenarioSim& sim, uint64_t t_ns) {
  const controller::Imu& s = sim.twin()->sensors().imu;
  // R = Rz(yaw) Ry(pitch) Rx(roll), the IMU model's convention.
  const Eigen::Quaterniond q = Eigen::AngleAxisd(s.yaw_rad, Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(s.pitch_rad, Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(s.roll_rad, Eigen::Vector3d::UnitX());
  imu.stamp_ns = t_ns;
  imu.orientation = quaternion_of(q);
  imu.angular_velocity = {s.gyro_radps[0], s.gyro_radps[1], s.gyro_radps[2]};
  imu.linear_acceleration = {s.accel_mps2[0], s.accel_mps2[1], s.accel_mps2[2]};
  mcap::encode_imu(cdr, imu);
  put(kImu, t_ns);
}

void McapRecording::Impl::verdicts_live(const ExpectationTracker& expectations, uint64_t t_ns, bool always) {
  const std::vector<LiveExpectation> live = expectations.live();
  bool changed = always || verdicts.size() != live.size();
  verdicts.resize(live.size());
  for (size_t i = 0; i < live.size(); ++i) {
    const LiveExpectation& e = live[i];
    const uint8_t v = !e.started ? kWaiting : e.failed ? kFailed : e.result.passed ? kPassing : kFailing;
    changed = changed || verdicts[i] != v;
    verdicts[i] = v;
  }
  if (!changed) return;
  cdr.begin();
  mcap::write_header(cdr, t_ns, "");
  cdr.write_bool(false);
  cdr.write_count(live.size());
  for (size_t i = 0; i < live.size(); ++i) {
    const ExpectationResult& r = live[i].result;
    for (const std::string* s : {&r.name, &r.kind, &r.metric}) cdr.write_string(*s);
    cdr.write_string(kVerdictNames[verdicts[i]]);
    cdr.write_f64(live[i].started ? r.value : std::nan(""));
    cdr.write_string(r.unit);
    cdr.write_string(r.reason);
  }
  put(kExpectations, t_ns);
}

void McapRecording::Impl::events(const ProtectionEvents& e) {
  for (; events_published < e.events().size(); ++events_published) {
    const ProtectionEvent& p = e.events()[events_published];
    const uint64_t t_ns = static_cast<uint64_t>(p.step) * dt_ns;
    cdr.begin();
    mcap::write_header(cdr, t_ns, "");
    cdr.write_string(p.kind);
    cdr.write_string(p.channel);
    cdr.write_i32(p.servo);
    cdr.write_string(p.detail);
    cdr.write_string(p.message());
    put(kEvents, t_ns);
  }
}

void McapRecording::start(const ScenarioSim& sim, const ExpectationTracker& expectations) {
  impl_->telemetry(sim, 0);
  impl_->verdicts_live(expectations, 0, true);
}

void McapRecording::after_step(const ScenarioSim& sim, bool telemetry_row, const ProtectionEvents& events,
                               const ExpectationTracker& expectations) {
  Impl& m = *impl_;
  const int64_t k = sim.steps();
  const uint64_t t_ns = static_cast<uint64_t>(k) * m.dt_ns;
  // Inputs and commands carry the time of the step that used them (k - 1), states after it.
  const uint64_t step_ns = t_ns - m.dt_ns;
  m.controller_topics(sim, k - 1, step_ns);
  if (m.on(kImu) && (k - 1) % sim.twin()->params().imu.steps_per_sample == 0) m.imu_sample(sim, t_ns);
  m.events(events);
  if (telemetry_row) {
    m.telemetry(sim, t_ns);
    m.verdicts_live(expectations, t_ns, false);
  }
}

void McapRecording::finish(uint64_t t_ns, const std::vector<ExpectationResult>& results) {
  Impl& m = *impl_;
  m.cdr.begin();
  mcap::write_header(m.cdr, t_ns, "");
  m.cdr.write_bool(true);
  m.cdr.write_count(results.size());
  for (const ExpectationResult& r : results) {
    for (const std::string* s : {&r.name, &r.kind, &r.metric}) m.cdr.write_string(*s);
    m.cdr.write_string(kVerdictNames[r.passed ? kPassed : kFailed]);
    m.cdr.write_f64(r.value);
    m.cdr.write_string(r.unit);
    m.cdr.write_string(r.reason);
  }
  m.put(kExpectations, t_ns);
  m.writer.close();
}

void McapRecording::flush() {
  impl_->writer.flush();
}

uint64_t McapRecording::messages() const {
  return impl_->writer.messages();
}

}  // namespace hyperdog::sim
