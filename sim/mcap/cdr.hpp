#pragma once
// A CDR serializer (XCDR1, little-endian: what ROS 2's rmw layers put on the wire and `ros2
// bag` stores): the 4-byte encapsulation header 00 01 00 00, then the fields in order, each
// primitive aligned to its own size counted from the end of the header; a string is a uint32
// length (the NUL included), the bytes and a NUL; a sequence a uint32 count and its elements;
// a fixed array only its elements. Generic: no message types here (ros2_msgs.hpp has them).

#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <string_view>
#include <vector>

namespace hyperdog::mcap {

static_assert(std::endian::native == std::endian::little, "CdrWriter copies host bytes as little-endian");

/// One message's bytes; the buffer is kept between messages, so writing allocates only while
/// the largest message so far grows.
class CdrWriter {
 public:
  /// Starts a new message: clears the bytes and writes the encapsulation header.
  void begin();

  void write_bool(bool v) { write_u8(v ? 1 : 0); }
  void write_u8(uint8_t v) { buf_.push_back(v); }
  void write_i32(int32_t v) { put(v); }
  void write_u32(uint32_t v) { put(v); }
  void write_i64(int64_t v) { put(v); }
  void write_u64(uint64_t v) { put(v); }
  void write_f32(float v) { put(v); }
  void write_f64(double v) { put(v); }
  /// uint32 length including the terminating NUL, the bytes, the NUL.
  void write_string(std::string_view s);
  /// A sequence's element count (uint32); the caller writes the elements.
  void write_count(size_t n);

  /// Sequences of primitives: count, then the elements.
  void write_f32_sequence(std::span<const float> v);
  void write_f64_sequence(std::span<const double> v);
  void write_i32_sequence(std::span<const int32_t> v);
  /// A fixed array of float64 (no count).
  void write_f64_array(std::span<const double> v);

  const uint8_t* data() const { return buf_.data(); }
  size_t size() const { return buf_.size(); }
  std::span<const uint8_t> bytes() const { return buf_; }

 private:
  static constexpr size_t kHeaderBytes = 4;

  // Pads with zeros to a multiple of `n` bytes after the header.
  void align(size_t n) {
    const size_t pad = (n - (buf_.size() - kHeaderBytes) % n) % n;
    buf_.insert(buf_.end(), pad, 0);
  }
  template <typename T>
  void put(T v) {
    align(sizeof(T));
    const size_t at = buf_.size();
    buf_.resize(at + sizeof(T));
    std::memcpy(buf_.data() + at, &v, sizeof(T));
  }

  std::vector<uint8_t> buf_;
};

}  // namespace hyperdog::mcap
