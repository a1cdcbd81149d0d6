#include "emulated_pca9685.hpp"

#include <cmath>

namespace hyperdog::firmware::emulated {
namespace {

constexpr uint8_t kMode1 = 0x00, kLed0 = 0x06, kLastLed = 0x45, kAllLedOnL = 0xFA, kAllLedOffH = 0xFD;
constexpr uint8_t kPrescale = 0xFE;
constexpr uint8_t kSleep = 0x10, kAi = 0x20, kRestart = 0x80, kFull = 0x10;

}  // namespace

void EmulatedPca9685::reset() {
  regs_ = {};
  regs_[kMode1] = 0x11;
  regs_[0x01] = 0x04;
  regs_[kPrescale] = 0x1E;
  for (int ch = 0; ch < kChannels; ++ch) regs_[kLed0 + 4 * ch + 3] = kFull;
  pointer_ = 0;
  bytes_written_ = led_bytes_written_ = 0;
}

void EmulatedPca9685::write_byte(uint8_t value) {
  const uint8_t r = pointer_;
  ++bytes_written_;
  if (r == kMode1) {
    // RESTART is cleared by writing 1; it is never set by a write.
    const uint8_t restart = (value & kRestart) ? 0 : (regs_[kMode1] & kRestart);
    regs_[kMode1] = static_cast<uint8_t>((value & ~kRestart) | restart);
  } else if (r == kPrescale) {
    if (regs_[kMode1] & kSleep) regs_[kPrescale] = value;  // ignored while running
  } else if (r >= kAllLedOnL && r <= kAllLedOffH) {
    // Broadcast into every channel's matching byte.
    ++led_bytes_written_;
    for (int ch = 0; ch < kChannels; ++ch) regs_[kLed0 + 4 * ch + (r - kAllLedOnL)] = value;
  } else if (r >= kLed0 && r <= kLastLed) {
    ++led_bytes_written_;
    regs_[r] = value;
  } else if (r <= kLastLed) {
    regs_[r] = value;  // MODE2, subaddresses, all-call address
  }
  // Auto-increment runs over 0x00..0x45 and wraps; ALL_LED / PRE_SCALE are single registers.
  if (regs_[kMode1] & kAi) pointer_ = (r == kLastLed) ? 0 : static_cast<uint8_t>(r + 1);
}

bool EmulatedPca9685::on_write(const uint8_t* data, size_t len) {
  if (len == 0) return true;
  pointer_ = data[0];
  for (size_t i = 1; i < len; ++i) write_byte(data[i]);
  return true;
}

bool EmulatedPca9685::on_read(uint8_t* data, size_t len) {
  for (size_t i = 0; i < len; ++i) {
    const uint8_t r = pointer_;
    data[i] = (r >= kAllLedOnL && r <= kAllLedOffH) ? 0 : regs_[r];
    if (regs_[kMode1] & kAi) pointer_ = (r == kLastLed) ? 0 : static_cast<uint8_t>(r + 1);
  }
  return true;
}

float EmulatedPca9685::period_us() const {
  return (static_cast<float>(regs_[kPrescale]) + 1.0f) * 4096.0f / oscillator_Hz_ * 1.0e6f;
}

int EmulatedPca9685::width_counts(int ch) const {
  if (ch < 0 || ch >= kChannels || sleeping()) return 0;
  const uint8_t* r = &regs_[kLed0 + 4 * ch];
  if (r[3] & kFull) return 0;     // full-off wins
  if (r[1] & kFull) return 4096;  // full-on
  const int on = ((r[1] & 0x0F) << 8) | r[0];
  const int off = ((r[3] & 0x0F) << 8) | r[2];
  return (off - on + 4096) % 4096;  // the pulse may wrap around the period end
}

float EmulatedPca9685::pulse_us(int ch) const {
  return static_cast<float>(width_counts(ch)) * period_us() / 4096.0f;
}

void format_pca_pulses(const EmulatedPca9685& pca, TextBuffer& out) {
  out.str("hyperdog-fw: pca_pulse_us");
  for (int ch = 0; ch < 12; ++ch) out.str(" ").u32(static_cast<uint32_t>(std::lround(pca.pulse_us(ch))));
  out.str("\n");
}

}  // namespace hyperdog::firmware::emulated
