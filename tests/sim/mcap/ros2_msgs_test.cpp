// Schema texts: every message type's schema parses into its definition and one section per
// dependency (each exactly once, every field type present); unknown types are named.

#include "sim/mcap/ros2_msgs.hpp"

#include <gtest/gtest.h>

#include <map>

#include "sim/run/mcap_recording.hpp"

namespace hyperdog::mcap {
namespace {

const std::string kSeparator = std::string(80, '=');

// The schema split into (name, definition) sections: the main one first, then "MSG: " ones.
std::vector<std::pair<std::string, std::string>> sections(const std::string& main, const std::string& schema) {
  std::vector<std::pair<std::string, std::string>> out;
  size_t pos = 0, next = 0;
  std::string name = main;
  while (true) {
    next = schema.find("\n" + kSeparator + "\n", pos);
    out.emplace_back(name, schema.substr(pos, next == std::string::npos ? std::string::npos : next + 1 - pos));
    if (next == std::string::npos) break;
    pos = next + kSeparator.size() + 2;
    const size_t eol = schema.find('\n', pos);
    const std::string line = schema.substr(pos, eol - pos);
    EXPECT_EQ(line.rfind("MSG: ", 0), 0u) << main << ": a section starts with '" << line << "'";
    name = line.substr(5);
    pos = eol + 1;
  }
  return out;
}

void expect_well_formed(const MessageDefinitions& defs, const std::string& type) {
  const std::string schema = defs.schema(type);
  const auto parts = sections(type, schema);
  std::map<std::string, int> count;
  for (const auto& [name, text] : parts) {
    ++count[name];
    EXPECT_EQ(text, defs.definition(name)) << type << ": section " << name;
  }
  for (const auto& [name, n] : count) EXPECT_EQ(n, 1) << type << ": " << name << " appears " << n << " times";
  for (const auto& [name, text] : parts)
    for (const std::string& dep : field_types(text, name.substr(0, name.find('/'))))
      EXPECT_EQ(count.count(dep), 1u) << type << ": " << name << " uses " << dep << ", which has no section";
}

TEST(Ros2Msgs, EveryStandardSchemaIsWellFormed) {
  const MessageDefinitions defs;
  EXPECT_GE(defs.names().size(), 17u);
  for (const std::string& type : defs.names()) expect_well_formed(defs, type);
}

TEST(Ros2Msgs, EveryHyperdogSchemaIsWellFormed) {
  const MessageDefinitions defs = sim::hyperdog_message_definitions();
  for (const std::string& type : defs.names()) expect_well_formed(defs, type);
}

TEST(Ros2Msgs, ImuSchemaDependenciesDepthFirst) {
  // Header, then what Header uses (Time), then Quaternion and Vector3 in order of first use.
  const std::string expected =
      "std_msgs/msg/Header header\n"
      "geometry_msgs/msg/Quaternion orientation\nfloat64[9] orientation_covariance\n"
      "geometry_msgs/msg/Vector3 angular_velocity\nfloat64[9] angular_velocity_covariance\n"
      "geometry_msgs/msg/Vector3 linear_acceleration\nfloat64[9] linear_acceleration_covariance\n" +
      kSeparator + "\nMSG: std_msgs/msg/Header\nbuiltin_interfaces/msg/Time stamp\nstring frame_id\n" + kSeparator +
      "\nMSG: builtin_interfaces/msg/Time\nint32 sec\nuint32 nanosec\n" + kSeparator +
      "\nMSG: geometry_msgs/msg/Quaternion\nfloat64 x 0\nfloat64 y 0\nfloat64 z 0\nfloat64 w 1\n" + kSeparator +
      "\nMSG: geometry_msgs/msg/Vector3\nfloat64 x\nfloat64 y\nfloat64 z\n";
  EXPECT_EQ(MessageDefinitions().schema("sensor_msgs/msg/Imu"), expected);
}

TEST(Ros2Msgs, TfDependenciesOncePerType) {
  // TFMessage, then TransformStamped -> Header -> Time, Transform -> Vector3, Quaternion.
  const std::string s = MessageDefinitions().schema("tf2_msgs/msg/TFMessage");
  std::vector<std::string> names;
  for (const auto& [name, text] : sections("tf2_msgs/msg/TFMessage", s)) names.push_back(name);
  EXPECT_EQ(names, (std::vector<std::string>{"tf2_msgs/msg/TFMessage", "geometry_msgs/msg/TransformStamped",
                                             "std_msgs/msg/Header", "builtin_interfaces/msg/Time",
                                             "geometry_msgs/msg/Transform", "geometry_msgs/msg/Vector3",
                                             "geometry_msgs/msg/Quaternion"}));
}

TEST(Ros2Msgs, FieldTypes) {
  EXPECT_EQ(field_types("# c\n  std_msgs/Header header # x\nfloat64[9] a\nPoint[] p\nstring<=5 s\nuint8 K=3\n",
                        "geometry_msgs"),
            (std::vector<std::string>{"std_msgs/msg/Header", "geometry_msgs/msg/Point"}));
}

TEST(Ros2Msgs, UnknownAndDuplicateTypesAreNamed) {
  MessageDefinitions defs;
  defs.add("my_msgs/msg/A", "my_msgs/msg/B b\n");
  try {
    defs.schema("my_msgs/msg/A");
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'my_msgs/msg/B' (used by 'my_msgs/msg/A')"), std::string::npos) << e.what();
  }
  EXPECT_THROW(defs.add("my_msgs/msg/A", "int32 x\n"), std::invalid_argument);
  EXPECT_THROW(defs.add("my_msgs/msg/A", "int32 x\n"), std::invalid_argument);
  EXPECT_THROW(defs.definition("nope/msg/X"), std::invalid_argument);
}

}  // namespace
}  // namespace hyperdog::mcap
