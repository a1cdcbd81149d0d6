#pragma once
// ROS 2 message definitions (the `ros2msg` schema encoding `ros2 bag` and Foxglove read) and
// CDR encoders for the standard types a robot log uses: builtin_interfaces/Time,
// std_msgs/{Header, String, Float32MultiArray}, sensor_msgs/{Joy, Imu, JointState},
// geometry_msgs/{Vector3, Point, Point32, Quaternion, Pose, Transform, TransformStamped},
// tf2_msgs/TFMessage. Generic: a robot's own types are added to MessageDefinitions by the
// recorder that uses them, and encoded with CdrWriter's primitives.

#include <array>
#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "sim/mcap/cdr.hpp"

namespace hyperdog::mcap {

/// Message definitions by full name ("pkg/msg/Name"), the standard ones preloaded.
class MessageDefinitions {
 public:
  MessageDefinitions();
  /// Adds a definition (field lines as in a .msg file; complex types written "pkg/Name" or
  /// "pkg/msg/Name"). Throws std::invalid_argument for a name already defined or not of the
  /// form pkg/msg/Name.
  void add(const std::string& name, const std::string& text);
  bool has(const std::string& name) const { return defs_.count(name) > 0; }
  /// Every defined name, sorted.
  std::vector<std::string> names() const;
  /// One definition's text; throws std::invalid_argument for an unknown name.
  const std::string& definition(const std::string& name) const;
  /// The schema data of a message type as `ros2 bag` writes it: the definition, then for
  /// every type it depends on (directly or not; each once, in order of first use) a line of 80
  /// '=', a line "MSG: pkg/msg/Name" and that definition. Throws std::invalid_argument naming
  /// a type that is not defined.
  std::string schema(const std::string& name) const;

 private:
  std::map<std::string, std::string> defs_;
};

/// The complex field types a definition names, as full names ("pkg/msg/Name"), each once, in
/// order of first appearance; primitives (bool, intN, floatN, string, ...) are left out; a
/// bare "Name" is taken to be of `package`.
std::vector<std::string> field_types(const std::string& text, std::string_view package = "");

struct Vector3 {
  double x = 0, y = 0, z = 0;
};
struct Quaternion {
  double x = 0, y = 0, z = 0, w = 1;
};
struct Transform {
  Vector3 translation;  // [m]
  Quaternion rotation;
};
/// geometry_msgs/msg/TransformStamped: child frame in the parent (frame_id) frame.
struct TransformStamped {
  uint64_t stamp_ns = 0;
  std::string frame_id;
  std::string child_frame_id;
  Transform transform;
};
/// sensor_msgs/msg/Imu.
struct Imu {
  uint64_t stamp_ns = 0;
  std::string frame_id;
  Quaternion orientation;
  std::array<double, 9> orientation_covariance{};  // row-major, about x, y, z [rad^2]
  Vector3 angular_velocity;                        // [rad/s]
  std::array<double, 9> angular_velocity_covariance{};
  Vector3 linear_acceleration;  // [m/s^2]
  std::array<double, 9> linear_acceleration_covariance{};
};

// Parts of messages (no encapsulation header: call inside an encoder, after begin()).
void write_time(CdrWriter& w, uint64_t t_ns);  // builtin_interfaces/Time: int32 sec, uint32 nanosec
void write_header(CdrWriter& w, uint64_t stamp_ns, std::string_view frame_id);
void write_vector3(CdrWriter& w, const Vector3& v);  // also geometry_msgs/Point (same layout)
void write_point32(CdrWriter& w, float x, float y, float z);
void write_quaternion(CdrWriter& w, const Quaternion& q);
void write_transform(CdrWriter& w, const Transform& t);
void write_transform_stamped(CdrWriter& w, const TransformStamped& t);

// Whole messages: each starts a new message in `w` (begin()).
void encode_string(CdrWriter& w, std::string_view data);  // std_msgs/msg/String
void encode_joy(CdrWriter& w, uint64_t stamp_ns, std::string_view frame_id, std::span<const float> axes,
                std::span<const int32_t> buttons);  // sensor_msgs/msg/Joy
void encode_imu(CdrWriter& w, const Imu& imu);      // sensor_msgs/msg/Imu
/// sensor_msgs/msg/JointState; position, velocity and effort each empty or one per name.
void encode_joint_state(CdrWriter& w, uint64_t stamp_ns, std::string_view frame_id, std::span<const std::string> names,
                        std::span<const double> position, std::span<const double> velocity,
                        std::span<const double> effort);
void encode_tf_message(CdrWriter& w, std::span<const TransformStamped> transforms);  // tf2_msgs/msg/TFMessage
/// std_msgs/msg/Float32MultiArray with one dimension named `label` (size = stride = data size).
void encode_float32_multi_array(CdrWriter& w, std::span<const float> data, std::string_view label);

}  // namespace hyperdog::mcap
