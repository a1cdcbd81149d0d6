// Plain-text status report (no printf: the firmware links no stdio). The STM32/QEMU build
// prints it over the console USART; the host reference run prints the same lines, so the
// QEMU test can compare the two.
#pragma once

#include <cstddef>
#include <cstdint>

#include "hyperdog/firmware/firmware.hpp"

namespace hyperdog::firmware {

/// Appends text into a fixed buffer, always zero-terminated; excess is cut.
class TextBuffer {
 public:
  TextBuffer(char* buf, size_t cap) : buf_(buf), cap_(cap) { buf_[0] = '\0'; }
  TextBuffer& str(const char* s);
  TextBuffer& u32(uint32_t v);
  TextBuffer& i32(int32_t v);
  TextBuffer& hex(uint32_t v, int digits);
  const char* c_str() const { return buf_; }
  size_t size() const { return len_; }

 private:
  char* buf_;
  size_t cap_;
  size_t len_ = 0;
};

/// The report lines after a run (each starts "hyperdog-fw: " and ends "\n"):
///   status ticks=.. frames_ok=.. crc_errors=.. format_errors=.. replayed=.. armed=.. outputs=.. faults=0x...
///   controller active=.. walking=.. failsafe=.. servos_enabled=.. rejected=..
///   pulse_us <12 controller pulses, rounded to whole us>
///   pwm_counts <12 counts last written to the PCA9685>
///   step_cycles last=.. max=.. mean=..
void format_report(const Firmware& fw, TextBuffer& out);

}  // namespace hyperdog::firmware
