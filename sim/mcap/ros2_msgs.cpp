// ROS 2 message definitions, schema texts and CDR encoders of the standard types.

#include "sim/mcap/ros2_msgs.hpp"

#include <algorithm>
#include <set>
#include <stdexcept>

namespace hyperdog::mcap {
namespace {

// The standard definitions, fields only (as the .msg files of the ROS 2 interface packages).
const std::map<std::string, std::string>& standard_definitions() {
  static const std::map<std::string, std::string> defs = {
      {"builtin_interfaces/msg/Time", "int32 sec\nuint32 nanosec\n"},
      {"std_msgs/msg/Header", "builtin_interfaces/msg/Time stamp\nstring frame_id\n"},
      {"std_msgs/msg/String", "string data\n"},
      {"std_msgs/msg/MultiArrayDimension", "string label\nuint32 size\nuint32 stride\n"},
      {"std_msgs/msg/MultiArrayLayout", "std_msgs/msg/MultiArrayDimension[] dim\nuint32 data_offset\n"},
      {"std_msgs/msg/Float32MultiArray", "std_msgs/msg/MultiArrayLayout layout\nfloat32[] data\n"},
      {"geometry_msgs/msg/Vector3", "float64 x\nfloat64 y\nfloat64 z\n"},
      {"geometry_msgs/msg/Point", "float64 x\nfloat64 y\nfloat64 z\n"},
      {"geometry_msgs/msg/Point32", "float32 x\nfloat32 y\nfloat32 z\n"},
      {"geometry_msgs/msg/Quaternion", "float64 x 0\nfloat64 y 0\nfloat64 z 0\nfloat64 w 1\n"},
      {"geometry_msgs/msg/Pose", "geometry_msgs/msg/Point position\ngeometry_msgs/msg/Quaternion orientation\n"},
      {"geometry_msgs/msg/Transform", "geometry_msgs/msg/Vector3 translation\ngeometry_msgs/msg/Quaternion rotation\n"},
      {"geometry_msgs/msg/TransformStamped",
       "std_msgs/msg/Header header\nstring child_frame_id\ngeometry_msgs/msg/Transform transform\n"},
      {"tf2_msgs/msg/TFMessage", "geometry_msgs/msg/TransformStamped[] transforms\n"},
      {"sensor_msgs/msg/Joy", "std_msgs/msg/Header header\nfloat32[] axes\nint32[] buttons\n"},
      {"sensor_msgs/msg/Imu",
       "std_msgs/msg/Header header\n"
       "geometry_msgs/msg/Quaternion orientation\nfloat64[9] orientation_covariance\n"
       "geometry_msgs/msg/Vector3 angular_velocity\nfloat64[9] angular_velocity_covariance\n"
       "geometry_msgs/msg/Vector3 linear_acceleration\nfloat64[9] linear_acceleration_covariance\n"},
      {"sensor_msgs/msg/JointState",
       "std_msgs/msg/Header header\nstring[] name\nfloat64[] position\nfloat64[] velocity\nfloat64[] effort\n"},
  };
  return defs;
}

bool is_primitive(std::string_view t) {
  static const std::set<std::string_view> kPrimitives = {"bool",   "byte",  "char",   "float32", "float64",
                                                         "int8",   "uint8", "int16",  "uint16",  "int32",
                                                         "uint32", "int64", "uint64", "string",  "wstring"};
  return kPrimitives.count(t) > 0;
}

// "pkg/msg/Name" from "pkg/Name" or "pkg/msg/Name"; a bare "Name" is of `package`.
std::string full_name(std::string_view t, std::string_view package) {
  const size_t slash = t.find('/');
  if (slash == std::string_view::npos) return std::string(package) + "/msg/" + std::string(t);
  if (t.find('/', slash + 1) != std::string_view::npos) return std::string(t);
  return std::string(t.substr(0, slash)) + "/msg/" + std::string(t.substr(slash + 1));
}

std::vector<std::string> field_types_in(const std::string& text, std::string_view package) {
  std::vector<std::string> out;
  size_t pos = 0;
  while (pos < text.size()) {
    size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    std::string_view line(text.data() + pos, end - pos);
    pos = end + 1;
    // The type is the first word: cut comments, leading blanks, array and bound suffixes.
    line = line.substr(0, line.find('#'));
    const size_t b = line.find_first_not_of(" \t\r");
    if (b == std::string_view::npos) continue;
    line = line.substr(b);
    std::string_view type = line.substr(0, line.find_first_of(" \t"));
    type = type.substr(0, type.find('['));
    type = type.substr(0, type.find("<="));
    if (is_primitive(type)) continue;
    std::string name = full_name(type, package);
    bool seen = false;
    for (const std::string& o : out) seen = seen || o == name;
    if (!seen) out.push_back(std::move(name));
  }
  return out;
}

std::string_view package_of(const std::string& name) {
  return std::string_view(name).substr(0, name.find('/'));
}

}  // namespace

std::vector<std::string> field_types(const std::string& text, std::string_view package) {
  return field_types_in(text, package);
}

MessageDefinitions::MessageDefinitions() : defs_(standard_definitions()) {}

void MessageDefinitions::add(const std::string& name, const std::string& text) {
  const size_t a = name.find("/msg/");
  if (a == std::string::npos || a == 0 || a + 5 >= name.size() || name.find('/', a + 5) != std::string::npos)
    throw std::invalid_argument("message type '" + name + "' is not of the form pkg/msg/Name");
  if (!defs_.emplace(name, text).second) throw std::invalid_argument("message type '" + name + "' defined twice");
}

std::vector<std::string> MessageDefinitions::names() const {
  std::vector<std::string> out;
  for (const auto& [name, text] : defs_) out.push_back(name);
  return out;
}

const std::string& MessageDefinitions::definition(const std::string& name) const {
  const auto it = defs_.find(name);
  if (it == defs_.end()) throw std::invalid_argument("message type '" + name + "' is not defined");
  return it->second;
}

std::string MessageDefinitions::schema(const std::string& name) const {
  // Depth-first over the field types: each dependency once, in order of first use.
  std::string out = definition(name);
  std::vector<std::string> done = {name};
  std::vector<std::string> todo = field_types_in(out, package_of(name));
  std::reverse(todo.begin(), todo.end());
  while (!todo.empty()) {
    const std::string dep = todo.back();
    todo.pop_back();
    if (std::find(done.begin(), done.end(), dep) != done.end()) continue;
    const auto it = defs_.find(dep);
    if (it == defs_.end())
      throw std::invalid_argument("message type '" + dep + "' (used by '" + name + "') is not defined");
    done.push_back(dep);
    if (!out.empty() && out.back() != '\n') out += '\n';
    out += std::string(80, '=') + "\nMSG: " + dep + "\n" + it->second;
    std::vector<std::string> sub = field_types_in(it->second, package_of(dep));
    for (auto s = sub.rbegin(); s != sub.rend(); ++s) todo.push_back(*s);
  }
  return out;
}

void write_time(CdrWriter& w, uint64_t t_ns) {
  w.write_i32(static_cast<int32_t>(t_ns / 1000000000u));
  w.write_u32(static_cast<uint32_t>(t_ns % 1000000000u));
}

void write_header(CdrWriter& w, uint64_t stamp_ns, std::string_view frame_id) {
  write_time(w, stamp_ns);
  w.write_string(frame_id);
}

void write_vector3(CdrWriter& w, const Vector3& v) {
  w.write_f64(v.x);
  w.write_f64(v.y);
  w.write_f64(v.z);
}

void write_point32(CdrWriter& w, float x, float y, float z) {
  w.write_f32(x);
  w.write_f32(y);
  w.write_f32(z);
}

void write_quaternion(CdrWriter& w, const Quaternion& q) {
  w.write_f64(q.x);
  w.write_f64(q.y);
  w.write_f64(q.z);
  w.write_f64(q.w);
}

void write_transform(CdrWriter& w, const Transform& t) {
  write_vector3(w, t.translation);
  write_quaternion(w, t.rotation);
}

void write_transform_stamped(CdrWriter& w, const TransformStamped& t) {
  write_header(w, t.stamp_ns, t.frame_id);
  w.write_string(t.child_frame_id);
  write_transform(w, t.transform);
}

void encode_string(CdrWriter& w, std::string_view data) {
  w.begin();
  w.write_string(data);
}

void encode_joy(CdrWriter& w, uint64_t stamp_ns, std::string_view frame_id, std::span<const float> axes,
                std::span<const int32_t> buttons) {
  w.begin();
  write_header(w, stamp_ns, frame_id);
  w.write_f32_sequence(axes);
  w.write_i32_sequence(buttons);
}

void encode_imu(CdrWriter& w, const Imu& imu) {
  w.begin();
  write_header(w, imu.stamp_ns, imu.frame_id);
  write_quaternion(w, imu.orientation);
  w.write_f64_array(imu.orientation_covariance);
  write_vector3(w, imu.angular_velocity);
  w.write_f64_array(imu.angular_velocity_covariance);
  write_vector3(w, imu.linear_acceleration);
  w.write_f64_array(imu.linear_acceleration_covariance);
}

void encode_joint_state(CdrWriter& w, uint64_t stamp_ns, std::string_view frame_id, std::span<const std::string> names,
                        std::span<const double> position, std::span<const double> velocity,
                        std::span<const double> effort) {
  for (size_t n : {position.size(), velocity.size(), effort.size()})
    if (n != 0 && n != names.size())
      throw std::invalid_argument("JointState: a value array's size differs from the names'");
  w.begin();
  write_header(w, stamp_ns, frame_id);
  w.write_count(names.size());
  for (const std::string& n : names) w.write_string(n);
  w.write_f64_sequence(position);
  w.write_f64_sequence(velocity);
  w.write_f64_sequence(effort);
}

void encode_tf_message(CdrWriter& w, std::span<const TransformStamped> transforms) {
  w.begin();
  w.write_count(transforms.size());
  for (const TransformStamped& t : transforms) write_transform_stamped(w, t);
}

void encode_float32_multi_array(CdrWriter& w, std::span<const float> data, std::string_view label) {
  w.begin();
  w.write_count(1);  // layout.dim
  w.write_string(label);
  w.write_u32(static_cast<uint32_t>(data.size()));  // size
  w.write_u32(static_cast<uint32_t>(data.size()));  // stride
  w.write_u32(0);                                   // layout.data_offset
  w.write_f32_sequence(data);
}

}  // namespace hyperdog::mcap
