// CdrWriter and the standard message encoders against bytes computed by hand from the CDR
// rules (XCDR1 little-endian: header 00 01 00 00, alignment counted after the header).

#include "sim/mcap/cdr.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "sim/mcap/ros2_msgs.hpp"

namespace hyperdog::mcap {
namespace {

std::vector<uint8_t> bytes(const CdrWriter& w) {
  return {w.data(), w.data() + w.size()};
}

TEST(Cdr, HeaderAndAlignmentAfterIt) {
  CdrWriter w;
  w.begin();
  w.write_u8(1);
  w.write_u32(2);  // 3 bytes of padding: offset 4 after the header
  w.write_u8(3);
  w.write_f64(1.0);                                               // 7 bytes of padding: offset 16
  const std::vector<uint8_t> expected = {0x00, 0x01, 0x00, 0x00,  // encapsulation
                                         0x01, 0x00, 0x00, 0x00, 0x02, 0x00, 0x00, 0x00,   // u8, pad, u32
                                         0x03, 0,    0,    0,    0,    0,    0,    0,      // u8, pad
                                         0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xF0, 0x3F};  // 1.0
  EXPECT_EQ(bytes(w), expected);
}

TEST(Cdr, StringCountsItsNul) {
  CdrWriter w;
  w.begin();
  w.write_string("ab");
  w.write_string("");
  const std::vector<uint8_t> expected = {0x00, 0x01, 0x00, 0x00, 0x03, 0x00, 0x00, 0x00, 'a', 'b', 0x00,
                                         0x00,                           // pad to 4
                                         0x01, 0x00, 0x00, 0x00, 0x00};  // "" is 1 byte: NUL
  EXPECT_EQ(bytes(w), expected);
}

TEST(Cdr, SequencesHaveACountFixedArraysNone) {
  CdrWriter w;
  w.begin();
  const float f[] = {0.5f};
  const double d[] = {-2.0, 0.25};
  w.write_f32_sequence(f);
  w.write_f64_array(d);  // offset 8: already aligned
  const std::vector<uint8_t> expected = {0x00, 0x01, 0x00, 0x00, 0x01, 0x00, 0x00, 0x00, 0x00, 0x00,
                                         0x00, 0x3F, 0,    0,    0,    0,    0,    0,    0,    0xC0,  // -2.0
                                         0,    0,    0,    0,    0,    0,    0xD0, 0x3F};             // 0.25
  EXPECT_EQ(bytes(w), expected);
}

TEST(Cdr, BeginStartsOver) {
  CdrWriter w;
  w.begin();
  w.write_u64(7);
  w.begin();
  w.write_u8(9);
  EXPECT_EQ(bytes(w), (std::vector<uint8_t>{0, 1, 0, 0, 9}));
}

TEST(Cdr, StdMsgsString) {
  CdrWriter w;
  encode_string(w, "hi");
  EXPECT_EQ(bytes(w), (std::vector<uint8_t>{0, 1, 0, 0, 3, 0, 0, 0, 'h', 'i', 0}));
}

TEST(Cdr, JoyWithHeader) {
  // stamp 1.5 s: sec 1, nanosec 500000000 = 0x1DCD6500; frame "" (length 1); axes at 16.
  CdrWriter w;
  const float axes[] = {0.5f};
  const int32_t buttons[] = {7, -1};
  encode_joy(w, 1'500'000'000, "", axes, buttons);
  const std::vector<uint8_t> expected = {0, 1, 0, 0,                                                   //
                                         1, 0, 0, 0, 0x00, 0x65, 0xCD, 0x1D,                           // stamp
                                         1, 0, 0, 0, 0,    0,    0,    0,                              // "", pad
                                         1, 0, 0, 0, 0x00, 0x00, 0x00, 0x3F,                           // axes
                                         2, 0, 0, 0, 7,    0,    0,    0,    0xFF, 0xFF, 0xFF, 0xFF};  // buttons
  EXPECT_EQ(bytes(w), expected);
}

TEST(Cdr, Float32MultiArrayOneDimension) {
  CdrWriter w;
  const float data[] = {1.0f, -1.0f};
  encode_float32_multi_array(w, data, "x");
  const std::vector<uint8_t> expected = {0, 1, 0,    0,                      //
                                         1, 0, 0,    0,                      // layout.dim: 1
                                         2, 0, 0,    0,    'x', 0, 0,    0,  // label "x", pad
                                         2, 0, 0,    0,    2,   0, 0,    0,  // size, stride
                                         0, 0, 0,    0,                      // data_offset
                                         2, 0, 0,    0,                      // data: 2
                                         0, 0, 0x80, 0x3F, 0,   0, 0x80, 0xBF};
  EXPECT_EQ(bytes(w), expected);
}

TEST(Cdr, TfMessageAlignsTheTransformAfterTheFrameNames) {
  CdrWriter w;
  const TransformStamped t{2'000'000'001, std::string(1, 'w'), std::string(1, 'b'), {{1.0, 0.0, 0.0}, {}}};
  encode_tf_message(w, std::span<const TransformStamped>(&t, 1));
  std::vector<uint8_t> expected = {0, 1, 0, 0,                             //
                                   1, 0, 0, 0,                             // 1 transform
                                   2, 0, 0, 0, 1,   0, 0,    0,            // sec 2, nanosec 1
                                   2, 0, 0, 0, 'w', 0, 0,    0,            // frame_id, pad
                                   2, 0, 0, 0, 'b', 0,                     // child_frame_id
                                   0, 0, 0, 0, 0,   0,                     // pad: offset 32
                                   0, 0, 0, 0, 0,   0, 0xF0, 0x3F};        // x = 1
  for (int i = 0; i < 2 * 8; ++i) expected.push_back(0);                   // y, z
  for (int i = 0; i < 3 * 8; ++i) expected.push_back(0);                   // rotation x, y, z
  for (uint8_t b : {0, 0, 0, 0, 0, 0, 0xF0, 0x3F}) expected.push_back(b);  // w = 1
  EXPECT_EQ(bytes(w), expected);
}

TEST(Cdr, JointStateRefusesMismatchedArrays) {
  CdrWriter w;
  const std::string names[] = {"a", "b"};
  const double one[] = {1.0};
  EXPECT_THROW(encode_joint_state(w, 0, "", names, one, {}, {}), std::invalid_argument);
}

TEST(Cdr, ImuSizeIsTheFieldsWithTheirPadding) {
  // header (4 + 4 + 4 + 1 = 13, pad to 16), quaternion 32, 9 doubles 72, twice more 24 + 72.
  CdrWriter w;
  Imu imu;
  encode_imu(w, imu);
  EXPECT_EQ(w.size(), 4u + 16 + 32 + 72 + 2 * (24 + 72));
}

}  // namespace
}  // namespace hyperdog::mcap
