#include "hyperdog/firmware/link_protocol.hpp"

#include <cmath>
#include <cstring>

namespace hyperdog::firmware {
namespace {

uint16_t get_u16(const uint8_t* p) {
  return static_cast<uint16_t>(p[0] | (p[1] << 8));
}

void put_u16(uint8_t* p, uint16_t v) {
  p[0] = static_cast<uint8_t>(v & 0xFF);
  p[1] = static_cast<uint8_t>(v >> 8);
}

int16_t axis_code(float axis) {
  if (!std::isfinite(axis)) return 0;
  if (axis > 1.0f) axis = 1.0f;
  if (axis < -1.0f) axis = -1.0f;
  return static_cast<int16_t>(std::lround(axis * kAxisScale));
}

}  // namespace

uint16_t crc16_ccitt(const uint8_t* data, size_t len, uint16_t crc) {
  for (size_t i = 0; i < len; ++i) {
    crc = static_cast<uint16_t>(crc ^ (data[i] << 8));
    for (int b = 0; b < 8; ++b)
      crc = (crc & 0x8000) ? static_cast<uint16_t>((crc << 1) ^ 0x1021) : static_cast<uint16_t>(crc << 1);
  }
  return crc;
}

void encode_gamepad_frame(const GamepadFrame& frame, uint8_t* out) {
  out[0] = kFrameSync0;
  out[1] = kFrameSync1;
  out[2] = kFrameTypeGamepad;
  out[3] = kFramePayloadLen;
  put_u16(&out[4], frame.sequence);
  for (int a = 0; a < kFrameNumAxes; ++a) put_u16(&out[6 + 2 * a], static_cast<uint16_t>(axis_code(frame.pad.axes[a])));
  uint16_t buttons = 0;
  for (int b = 0; b < kFrameNumButtons; ++b)
    if (frame.pad.buttons[b]) buttons = static_cast<uint16_t>(buttons | (1u << b));
  put_u16(&out[22], buttons);
  put_u16(&out[24], crc16_ccitt(&out[2], kFrameLen - 4));
}

void FrameDecoder::drop(size_t n) {
  std::memmove(buf_.data(), buf_.data() + n, len_ - n);
  len_ -= n;
}

bool FrameDecoder::push(uint8_t byte, uint64_t now_us) {
  buf_[len_++] = byte;
  return scan(now_us);
}

bool FrameDecoder::scan(uint64_t now_us) {
  while (len_ > 0) {
    // Hunt for the sync pair; a lone 0xA5 at the end may still start a frame.
    if (buf_[0] != kFrameSync0 || (len_ >= 2 && buf_[1] != kFrameSync1)) {
      ++stats_.bytes_dropped;
      drop(1);
      continue;
    }
    // Header checks as soon as the bytes are in: a bad type or length resyncs at once.
    if ((len_ >= 3 && buf_[2] != kFrameTypeGamepad) || (len_ >= 4 && buf_[3] != kFramePayloadLen)) {
      ++stats_.format_errors;
      drop(1);
      continue;
    }
    if (len_ < kFrameLen) return false;  // wait for the rest
    if (get_u16(&buf_[24]) != crc16_ccitt(&buf_[2], kFrameLen - 4)) {
      // Corrupt or truncated-and-overrun frame: a real frame may start inside it.
      ++stats_.crc_errors;
      drop(1);
      continue;
    }
    const bool ok = accept(now_us);
    len_ = 0;
    return ok;
  }
  return false;
}

bool FrameDecoder::accept(uint64_t now_us) {
  const uint16_t buttons = get_u16(&buf_[22]);
  if (buttons >> kFrameNumButtons) {
    ++stats_.format_errors;
    return false;
  }
  // Replay protection: the sequence number must move forward. After a silence the window
  // reopens, but only on two consecutive numbers (a repeated stale frame never passes).
  const uint16_t seq = get_u16(&buf_[4]);
  if (have_sequence_ && now_us - last_ok_us_ > kLinkReplayReset_us) {
    have_sequence_ = false;
    resync_pending_ = false;
  }
  if (have_sequence_) {
    const uint16_t ahead = static_cast<uint16_t>(seq - last_sequence_);
    if (ahead == 0 || ahead >= 0x8000) {
      ++stats_.replayed;
      return false;
    }
  } else if (stats_.frames_ok > 0) {
    if (!resync_pending_ || seq != static_cast<uint16_t>(resync_sequence_ + 1)) {
      resync_pending_ = true;
      resync_sequence_ = seq;
      ++stats_.replayed;
      return false;
    }
  }
  resync_pending_ = false;
  GamepadFrame f;
  f.sequence = seq;
  for (int a = 0; a < kFrameNumAxes; ++a) {
    const float v = static_cast<float>(static_cast<int16_t>(get_u16(&buf_[6 + 2 * a]))) / kAxisScale;
    f.pad.axes[a] = v < -1.0f ? -1.0f : v;
  }
  for (int b = 0; b < kFrameNumButtons; ++b) f.pad.buttons[b] = static_cast<uint8_t>((buttons >> b) & 1u);
  frame_ = f;
  have_sequence_ = true;
  last_sequence_ = seq;
  last_ok_us_ = now_us;
  ++stats_.frames_ok;
  return true;
}

}  // namespace hyperdog::firmware
