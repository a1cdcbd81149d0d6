#pragma once
// Test files for the MCAP writer: CDR built by hand (ROS 2's little-endian CDR: the 4-byte
// encapsulation header 00 01 00 00, then each field aligned to its size counted from after the
// header; a string is its uint32 length with the NUL, the bytes and the NUL; a sequence its
// uint32 count then the elements), ros2msg schemas, a sample recording over several channels,
// and a walk over a file's records.

#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "sim/mcap/mcap_writer.hpp"

namespace hyperdog::mcap::test {

class Cdr {
 public:
  Cdr() : bytes_("\x00\x01\x00\x00", 4) {}
  template <class T>
  Cdr& put(T v) {
    align(sizeof(T));
    char raw[sizeof(T)];
    std::memcpy(raw, &v, sizeof(T));
    bytes_.append(raw, sizeof(T));
    return *this;
  }
  Cdr& str(const std::string& s) {
    put<uint32_t>(static_cast<uint32_t>(s.size() + 1));
    bytes_.append(s);
    bytes_.push_back('\0');
    return *this;
  }
  const std::string& bytes() const { return bytes_; }

 private:
  void align(size_t n) {
    while ((bytes_.size() - 4) % n != 0) bytes_.push_back('\0');
  }
  std::string bytes_;
};

inline constexpr char kStringSchema[] = "string data\n";
inline constexpr char kJointStateSchema[] = R"(std_msgs/Header header
string[] name
float64[] position
float64[] velocity
float64[] effort
================================================================================
MSG: std_msgs/Header
builtin_interfaces/Time stamp
string frame_id
================================================================================
MSG: builtin_interfaces/Time
int32 sec
uint32 nanosec
)";
// Every alignment: a byte, a fixed float array, an int16, a float64, a bool sequence.
inline constexpr char kMixedSchema[] = "uint8 flag\nfloat32[3] xyz\nint16 level\nfloat64 value\nbool[] bits\n";

// The sample recording's values at step I (1 ms apart).
inline std::string chatter_text(int i) {
  return "hello " + std::to_string(i);
}
inline double joint_position(int i, int joint) {
  return joint == 0 ? 0.001 * i : -0.002 * i;
}
inline float mixed_x(int i) {
  return 0.5f * static_cast<float>(i);
}

inline std::string chatter_cdr(int i) {
  return Cdr().str(chatter_text(i)).bytes();
}
inline std::string joint_state_cdr(int i) {
  Cdr c;
  c.put<int32_t>(i / 1000).put<uint32_t>(static_cast<uint32_t>(i % 1000) * 1000000u).str("base_link");
  c.put<uint32_t>(2).str("FR_hip").str("FR_knee");
  c.put<uint32_t>(2).put(joint_position(i, 0)).put(joint_position(i, 1));
  c.put<uint32_t>(2).put(1.0 * i).put(2.0 * i);
  c.put<uint32_t>(0);  // no efforts
  return c.bytes();
}
inline std::string mixed_cdr(int i) {
  Cdr c;
  c.put<uint8_t>(static_cast<uint8_t>(i % 256)).put(mixed_x(i)).put(-1.25f).put(3.0f);
  c.put<int16_t>(static_cast<int16_t>(-i)).put(1e-3 * i);
  c.put<uint32_t>(3).put<uint8_t>(i % 2 == 0).put<uint8_t>(1).put<uint8_t>(0);
  return c.bytes();
}

inline constexpr uint64_t kStepNs = 1000000;    // log times: step * 1 ms
inline constexpr uint64_t kPublishDelayNs = 7;  // publish time: log time + 7 ns
inline constexpr char kUrdfText[] = "<robot name=\"r\"/>";

/// Messages per channel of write_sample(STEPS).
struct SampleCounts {
  int chatter, joint_states, mixed, robot_description, unused;
};
inline SampleCounts sample_counts(int steps) {
  return {steps, steps, (steps + 1) / 2, 1, 0};
}

/// A recording over five channels (three schemas, one channel without messages) and one
/// metadata record: /chatter and /joint_states every step, /mixed every second step,
/// /robot_description once. FLUSH_EVERY > 0: flush() after every that many steps. Leaves the
/// writer open (the caller closes it, or not).
inline void write_sample_steps(McapWriter& w, int steps, int flush_every = 0) {
  const uint16_t string_schema = w.add_schema("std_msgs/msg/String", "ros2msg", kStringSchema);
  const uint16_t joint_schema = w.add_schema("sensor_msgs/msg/JointState", "ros2msg", kJointStateSchema);
  const uint16_t mixed_schema = w.add_schema("hyperdog_test_msgs/msg/Mixed", "ros2msg", kMixedSchema);
  const uint16_t chatter = w.add_channel(string_schema, "/chatter", "cdr");
  const uint16_t joints =
      w.add_channel(joint_schema, "/joint_states", "cdr", {{"offered_qos_profiles", "- depth: 10"}});
  const uint16_t mixed = w.add_channel(mixed_schema, "/mixed", "cdr");
  const uint16_t description = w.add_channel(string_schema, "/robot_description", "cdr");
  w.add_channel(string_schema, "/unused", "cdr");
  w.write_metadata("hyperdog", {{"scenario", "sample"}, {"seed", "7"}});

  const std::string urdf = Cdr().str(kUrdfText).bytes();
  w.write_message(description, 0, 0, kPublishDelayNs, urdf.data(), urdf.size());
  for (int i = 0; i < steps; ++i) {
    const uint64_t t = kStepNs * static_cast<uint64_t>(i);
    const auto seq = static_cast<uint32_t>(i);
    const std::string a = chatter_cdr(i), b = joint_state_cdr(i);
    w.write_message(chatter, seq, t, t + kPublishDelayNs, a.data(), a.size());
    w.write_message(joints, seq, t, t + kPublishDelayNs, b.data(), b.size());
    if (i % 2 == 0) {
      const std::string c = mixed_cdr(i);
      w.write_message(mixed, seq / 2, t, t + kPublishDelayNs, c.data(), c.size());
    }
    if (flush_every > 0 && (i + 1) % flush_every == 0) w.flush();
  }
}

inline void write_sample(const std::string& path, const WriterOptions& options, int steps) {
  McapWriter w;
  w.open(path, options);
  write_sample_steps(w, steps);
  w.close();
}

inline std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}
inline void write_file(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}

inline uint64_t get_u64(std::string_view b, size_t at) {
  uint64_t v = 0;
  for (int i = 7; i >= 0; --i) v = v << 8 | static_cast<unsigned char>(b[at + i]);
  return v;
}
inline uint32_t get_u32(std::string_view b, size_t at) {
  uint32_t v = 0;
  for (int i = 3; i >= 0; --i) v = v << 8 | static_cast<unsigned char>(b[at + i]);
  return v;
}
inline uint16_t get_u16(std::string_view b, size_t at) {
  return static_cast<uint16_t>(static_cast<unsigned char>(b[at]) | static_cast<unsigned char>(b[at + 1]) << 8);
}
inline void set_u64(std::string& b, size_t at, uint64_t v) {
  for (int i = 0; i < 8; ++i) b[at + i] = static_cast<char>(v >> (8 * i));
}
inline void set_u32(std::string& b, size_t at, uint32_t v) {
  for (int i = 0; i < 4; ++i) b[at + i] = static_cast<char>(v >> (8 * i));
}

/// One record of a file: opcode, its offset, its content's offset and length.
struct Record {
  uint8_t opcode;
  size_t offset, content, length;
};
/// The records in [START, END) of BYTES, in order.
inline std::vector<Record> walk_records(std::string_view bytes, size_t start, size_t end) {
  std::vector<Record> records;
  for (size_t at = start; at + 9 <= end;) {
    const Record r{static_cast<uint8_t>(bytes[at]), at, at + 9, static_cast<size_t>(get_u64(bytes, at + 1))};
    records.push_back(r);
    at = r.content + r.length;
  }
  return records;
}

}  // namespace hyperdog::mcap::test
