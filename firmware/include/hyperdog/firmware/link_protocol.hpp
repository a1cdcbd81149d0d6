// The gamepad link: a framed binary protocol from the host (teleop PC, or the twin) to the
// firmware over a UART, 115200 8N1. Byte by byte (all multi-byte fields little-endian):
//
//   offset size field
//   0      1    sync 0 = 0xA5
//   1      1    sync 1 = 0x5A
//   2      1    type   = 0x01 (gamepad state)
//   3      1    length = 18 (payload bytes that follow the sequence number)
//   4      2    sequence number, uint16, +1 per frame (modulo 2^16)
//   6      16   8 axes, int16 each, value / 32767 = axis in [-1, 1] (-32768 reads as -1)
//   22     2    buttons, uint16 bit mask, bit i = button i (0..10), bits 11..15 zero
//   24     2    CRC-16/CCITT-FALSE over bytes 2..23 (type .. buttons):
//               poly 0x1021, init 0xFFFF, no reflection, no final xor ("123456789" -> 0x29B1)
//
// A frame is accepted only if sync, type, length and CRC match, bits 11..15 are zero and the
// sequence number is newer than the last accepted one (0 < seq - last < 32768, modulo 2^16);
// everything else is dropped and counted, and the controller sees it as silence. The first
// frame after boot is taken with any sequence number. After `kLinkReplayReset_us` without an
// accepted frame (the controller's link-lost time) the window reopens, but only on two
// consecutive sequence numbers n, n+1 (the second is accepted): a restarted host is back
// after two frames, a stale frame repeated forever never is.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "hyperdog/controller/teleop.hpp"

namespace hyperdog::firmware {

inline constexpr uint8_t kFrameSync0 = 0xA5;
inline constexpr uint8_t kFrameSync1 = 0x5A;
inline constexpr uint8_t kFrameTypeGamepad = 0x01;
inline constexpr uint8_t kFramePayloadLen = 18;                              // axes + buttons
inline constexpr size_t kFrameHeaderLen = 6;                                 // sync x2, type, length, sequence
inline constexpr size_t kFrameLen = kFrameHeaderLen + kFramePayloadLen + 2;  // 26 bytes
inline constexpr int kFrameNumAxes = 8;
inline constexpr int kFrameNumButtons = 11;
inline constexpr float kAxisScale = 32767.0f;             // int16 per unit axis
inline constexpr uint64_t kLinkReplayReset_us = 2000000;  // = controller link_lost_us

/// CRC-16/CCITT-FALSE (poly 0x1021, init 0xFFFF) of `len` bytes, continuing from `crc`.
uint16_t crc16_ccitt(const uint8_t* data, size_t len, uint16_t crc = 0xFFFF);

/// One decoded gamepad frame.
struct GamepadFrame {
  uint16_t sequence = 0;
  controller::Gamepad pad{};  // axes in [-1, 1], buttons 0/1
};

/// Encodes `frame` into `out` (kFrameLen bytes). Axes are clamped to [-1, 1]; a non-finite
/// axis encodes as 0. Used by hosts and tests; the firmware only decodes.
void encode_gamepad_frame(const GamepadFrame& frame, uint8_t* out);

/// Decoder counters (monotonic since boot).
struct LinkStats {
  uint32_t frames_ok = 0;      // accepted
  uint32_t crc_errors = 0;     // complete frame, CRC mismatch
  uint32_t format_errors = 0;  // bad type, length or reserved button bits
  uint32_t replayed = 0;       // valid CRC, sequence number not newer (or not yet resynced)
  uint32_t bytes_dropped = 0;  // bytes skipped while hunting for a frame start
};

/// Streaming frame decoder: feed bytes in any chunks; survives any byte stream (resyncs on
/// the next sync pair after garbage, a truncated frame or a bad CRC). Fixed size, no heap.
class FrameDecoder {
 public:
  /// Pushes one byte. Returns true when it completed an accepted frame (then `frame()` holds it).
  bool push(uint8_t byte, uint64_t now_us);

  /// The last accepted frame.
  const GamepadFrame& frame() const { return frame_; }
  const LinkStats& stats() const { return stats_; }
  /// Time of the last accepted frame [us]; valid once stats().frames_ok > 0.
  uint64_t last_ok_us() const { return last_ok_us_; }

 private:
  // Tries to take a frame from the start of buf_; drops bytes that cannot start one.
  bool scan(uint64_t now_us);
  bool accept(uint64_t now_us);
  void drop(size_t n);

  std::array<uint8_t, kFrameLen> buf_{};
  size_t len_ = 0;
  GamepadFrame frame_{};
  LinkStats stats_{};
  bool have_sequence_ = false;
  uint16_t last_sequence_ = 0;
  bool resync_pending_ = false;  // after a silence: waiting for resync_sequence_ + 1
  uint16_t resync_sequence_ = 0;
  uint64_t last_ok_us_ = 0;
};

}  // namespace hyperdog::firmware
