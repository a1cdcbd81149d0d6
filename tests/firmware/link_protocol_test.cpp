// Gamepad frame protocol: CRC check value, byte layout, round trip, and a decoder that
// survives corrupted, truncated, replayed frames and arbitrary byte streams.
#include "hyperdog/firmware/link_protocol.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

namespace hyperdog::firmware {
namespace {

std::vector<uint8_t> frame_bytes(uint16_t seq, float axis0 = 0.5f, uint16_t buttons = 0x0081) {
  GamepadFrame f;
  f.sequence = seq;
  f.pad.axes = {axis0, -0.25f, -1.0f, 0.0f, 1.0f, 0.75f, 0.0f, -0.5f};
  for (int b = 0; b < kFrameNumButtons; ++b) f.pad.buttons[b] = (buttons >> b) & 1u;
  std::vector<uint8_t> out(kFrameLen);
  encode_gamepad_frame(f, out.data());
  return out;
}

// Feeds bytes; returns the sequence numbers of accepted frames.
std::vector<uint16_t> feed(FrameDecoder& d, const std::vector<uint8_t>& bytes, uint64_t now_us = 1000) {
  std::vector<uint16_t> seqs;
  for (uint8_t b : bytes)
    if (d.push(b, now_us)) seqs.push_back(d.frame().sequence);
  return seqs;
}

TEST(LinkCrc, CcittFalseCheckValue) {
  const char* s = "123456789";
  EXPECT_EQ(crc16_ccitt(reinterpret_cast<const uint8_t*>(s), 9), 0x29B1);
  EXPECT_EQ(crc16_ccitt(nullptr, 0), 0xFFFF);
}

TEST(LinkFrame, ByteLayoutMatchesTheSpec) {
  const std::vector<uint8_t> f = frame_bytes(0x1234);
  ASSERT_EQ(f.size(), 26u);
  EXPECT_EQ(f[0], 0xA5);
  EXPECT_EQ(f[1], 0x5A);
  EXPECT_EQ(f[2], 0x01);
  EXPECT_EQ(f[3], 18);
  EXPECT_EQ(f[4], 0x34);  // sequence, little-endian
  EXPECT_EQ(f[5], 0x12);
  // axis0 = 0.5 -> round(16383.5) = 16384 = 0x4000; axis2 = -1 -> -32767 = 0x8001.
  EXPECT_EQ(f[6], 0x00);
  EXPECT_EQ(f[7], 0x40);
  EXPECT_EQ(f[10], 0x01);
  EXPECT_EQ(f[11], 0x80);
  EXPECT_EQ(f[22], 0x81);  // buttons A (bit 0) and Start (bit 7)
  EXPECT_EQ(f[23], 0x00);
  const uint16_t crc = crc16_ccitt(&f[2], 22);
  EXPECT_EQ(f[24], crc & 0xFF);
  EXPECT_EQ(f[25], crc >> 8);
}

TEST(LinkFrame, RoundTrip) {
  FrameDecoder d;
  ASSERT_EQ(feed(d, frame_bytes(7)), std::vector<uint16_t>{7});
  const controller::Gamepad& p = d.frame().pad;
  const float expect[8] = {0.5f, -0.25f, -1.0f, 0.0f, 1.0f, 0.75f, 0.0f, -0.5f};
  for (int a = 0; a < 8; ++a) EXPECT_NEAR(p.axes[a], expect[a], 1.0f / 32767) << a;
  EXPECT_EQ(p.buttons[0], 1);
  EXPECT_EQ(p.buttons[7], 1);
  EXPECT_EQ(p.buttons[1], 0);
  EXPECT_EQ(d.stats().frames_ok, 1u);
}

TEST(LinkFrame, EncoderClampsAndZeroesNonFiniteAxes) {
  GamepadFrame f;
  f.pad.axes = {5.0f, -5.0f, NAN, INFINITY, 0, 0, 0, 0};
  uint8_t bytes[kFrameLen];
  encode_gamepad_frame(f, bytes);
  FrameDecoder d;
  bool ok = false;
  for (uint8_t b : bytes) ok = d.push(b, 0) || ok;
  ASSERT_TRUE(ok);
  EXPECT_EQ(d.frame().pad.axes[0], 1.0f);
  EXPECT_EQ(d.frame().pad.axes[1], -1.0f);
  EXPECT_EQ(d.frame().pad.axes[2], 0.0f);
  EXPECT_EQ(d.frame().pad.axes[3], 0.0f);
}

TEST(LinkDecoder, EverySingleBitFlipIsRejectedAndTheNextFrameIsTaken) {
  for (size_t byte = 0; byte < kFrameLen; ++byte) {
    for (int bit = 0; bit < 8; ++bit) {
      FrameDecoder d;
      std::vector<uint8_t> bad = frame_bytes(10);
      bad[byte] ^= static_cast<uint8_t>(1u << bit);
      std::vector<uint8_t> stream = bad;
      const std::vector<uint8_t> good = frame_bytes(11);
      stream.insert(stream.end(), good.begin(), good.end());
      EXPECT_EQ(feed(d, stream), std::vector<uint16_t>{11}) << "byte " << byte << " bit " << bit;
    }
  }
}

TEST(LinkDecoder, TruncatedFrameThenAFullOneResyncs) {
  FrameDecoder d;
  std::vector<uint8_t> stream;
  for (size_t cut : {1u, 2u, 5u, 13u, 25u}) {
    const std::vector<uint8_t> partial = frame_bytes(static_cast<uint16_t>(100 + cut));
    stream.insert(stream.end(), partial.begin(), partial.begin() + static_cast<long>(cut));
    const std::vector<uint8_t> full = frame_bytes(static_cast<uint16_t>(200 + cut));
    stream.insert(stream.end(), full.begin(), full.end());
  }
  EXPECT_EQ(feed(d, stream), (std::vector<uint16_t>{201, 202, 205, 213, 225}));
  EXPECT_GT(d.stats().crc_errors + d.stats().bytes_dropped + d.stats().format_errors, 0u);
}

TEST(LinkDecoder, ReplayedAndOldFramesAreRejected) {
  FrameDecoder d;
  EXPECT_EQ(feed(d, frame_bytes(500), 1000).size(), 1u);
  EXPECT_EQ(feed(d, frame_bytes(500), 2000).size(), 0u);           // exact replay
  EXPECT_EQ(feed(d, frame_bytes(499), 3000).size(), 0u);           // older
  EXPECT_EQ(feed(d, frame_bytes(500 + 0x8000), 4000).size(), 0u);  // half the space ahead: old
  EXPECT_EQ(feed(d, frame_bytes(501), 5000).size(), 1u);
  EXPECT_EQ(d.stats().replayed, 3u);
  EXPECT_EQ(d.stats().frames_ok, 2u);
}

TEST(LinkDecoder, SequenceWrapsAndSilenceReopensTheWindow) {
  FrameDecoder d;
  EXPECT_EQ(feed(d, frame_bytes(65535), 0).size(), 1u);
  EXPECT_EQ(feed(d, frame_bytes(0), 20000).size(), 1u);  // wrap: 0 is newer than 65535
  EXPECT_EQ(feed(d, frame_bytes(30000), 40000).size(), 1u);
  EXPECT_EQ(feed(d, frame_bytes(3), 60000).size(), 0u);  // a restarted host: old
  // After 2 s without an accepted frame the window reopens on two consecutive numbers:
  // a stale frame repeated never gets in, a restarted host does with its second frame.
  const uint64_t later = 40000 + kLinkReplayReset_us + 1;
  for (int k = 0; k < 5; ++k) EXPECT_EQ(feed(d, frame_bytes(3), later + k * 20000u).size(), 0u);
  EXPECT_EQ(feed(d, frame_bytes(4), later + 200000).size(), 1u);
  EXPECT_EQ(feed(d, frame_bytes(5), later + 220000).size(), 1u);
  EXPECT_EQ(feed(d, frame_bytes(4), later + 240000).size(), 0u);
}

TEST(LinkDecoder, ReservedButtonBitsAreAFormatError) {
  FrameDecoder d;
  std::vector<uint8_t> f = frame_bytes(1);
  f[23] |= 0x08;  // button bit 11
  const uint16_t crc = crc16_ccitt(&f[2], 22);
  f[24] = crc & 0xFF;
  f[25] = crc >> 8;
  EXPECT_EQ(feed(d, f).size(), 0u);
  EXPECT_EQ(d.stats().format_errors, 1u);
  EXPECT_EQ(d.stats().crc_errors, 0u);
}

TEST(LinkDecoder, FramesSplitAcrossArbitraryChunksAndGarbage) {
  std::mt19937 rng(1234);
  FrameDecoder d;
  std::vector<uint16_t> expect, got;
  for (uint16_t seq = 1; seq <= 300; ++seq) {
    // Garbage (including sync bytes) between frames.
    const int junk = static_cast<int>(rng() % 40);
    for (int i = 0; i < junk; ++i) {
      const uint8_t b = (rng() % 4 == 0) ? (rng() % 2 ? 0xA5 : 0x5A) : static_cast<uint8_t>(rng());
      if (d.push(b, seq * 1000u)) got.push_back(d.frame().sequence);
    }
    for (uint8_t b : frame_bytes(seq, static_cast<float>(rng() % 200) / 100.0f - 1.0f))
      if (d.push(b, seq * 1000u)) got.push_back(d.frame().sequence);
    expect.push_back(seq);
  }
  EXPECT_EQ(got, expect);
}

// Fuzz: 10^6 seeded random bytes, with valid frames spliced in; nothing crashes, every
// accepted frame is well-formed, and every spliced frame is found.
TEST(LinkDecoder, SurvivesAMillionRandomBytes) {
  std::mt19937_64 rng(0xD06F00D);
  FrameDecoder d;
  size_t spliced = 0, spliced_found = 0;
  uint16_t seq = 1;
  constexpr size_t kBytes = 1000000;
  for (size_t i = 0; i < kBytes; ++i) {
    if (rng() % 5000 == 0) {
      const std::vector<uint8_t> f = frame_bytes(seq);
      ++spliced;
      bool found = false;
      for (uint8_t b : f)
        if (d.push(b, i)) found = found || d.frame().sequence == seq;
      spliced_found += found;
      seq = static_cast<uint16_t>(seq + 1);
      continue;
    }
    if (d.push(static_cast<uint8_t>(rng()), i)) {
      const controller::Gamepad& p = d.frame().pad;
      for (float a : p.axes) ASSERT_TRUE(std::isfinite(a) && a >= -1.0f && a <= 1.0f);
      for (uint8_t b : p.buttons) ASSERT_LE(b, 1);
    }
  }
  EXPECT_GT(spliced, 100u);
  EXPECT_EQ(spliced_found, spliced);
  EXPECT_GT(d.stats().bytes_dropped, kBytes / 2);
}

}  // namespace
}  // namespace hyperdog::firmware
