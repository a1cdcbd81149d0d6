#include "hyperdog/firmware/report.hpp"

#include <cmath>

namespace hyperdog::firmware {

TextBuffer& TextBuffer::str(const char* s) {
  while (*s != '\0' && len_ + 1 < cap_) buf_[len_++] = *s++;
  buf_[len_] = '\0';
  return *this;
}

TextBuffer& TextBuffer::u32(uint32_t v) {
  char tmp[11];
  int n = 0;
  do {
    tmp[n++] = static_cast<char>('0' + v % 10);
    v /= 10;
  } while (v != 0);
  char out[12];
  for (int i = 0; i < n; ++i) out[i] = tmp[n - 1 - i];
  out[n] = '\0';
  return str(out);
}

TextBuffer& TextBuffer::i32(int32_t v) {
  if (v < 0) {
    str("-");
    return u32(static_cast<uint32_t>(-(v + 1)) + 1u);
  }
  return u32(static_cast<uint32_t>(v));
}

TextBuffer& TextBuffer::hex(uint32_t v, int digits) {
  char out[9];
  if (digits > 8) digits = 8;
  for (int i = 0; i < digits; ++i) out[i] = "0123456789abcdef"[(v >> (4 * (digits - 1 - i))) & 0xF];
  out[digits] = '\0';
  return str("0x").str(out);
}

void format_report(const Firmware& fw, TextBuffer& t) {
  const FirmwareStatus& s = fw.status();
  const controller::ControllerOutput& o = fw.output();
  t.str("hyperdog-fw: status ticks=").u32(s.ticks).str(" frames_ok=").u32(s.link.frames_ok);
  t.str(" crc_errors=").u32(s.link.crc_errors).str(" format_errors=").u32(s.link.format_errors);
  t.str(" replayed=").u32(s.link.replayed).str(" armed=").u32(s.armed).str(" outputs=").u32(s.outputs_on);
  t.str(" faults=").hex(s.current_faults, 3).str("\n");
  t.str("hyperdog-fw: controller active=").u32(o.active).str(" walking=").u32(o.walking);
  t.str(" failsafe=").u32(static_cast<uint32_t>(o.failsafe)).str(" servos_enabled=").u32(o.servos_enabled);
  t.str(" rejected=").u32(s.rejected_commands).str("\n");
  t.str("hyperdog-fw: pulse_us");
  for (float p : o.pulse_us) t.str(" ").i32(std::isfinite(p) ? static_cast<int32_t>(std::lround(p)) : -1);
  t.str("\nhyperdog-fw: pwm_counts");
  for (uint16_t c : fw.pwm_counts()) t.str(" ").u32(c);
  const uint64_t mean = s.ticks > 0 ? s.step_cycles_total / s.ticks : 0;
  t.str("\nhyperdog-fw: step_cycles last=").u32(s.step_cycles_last).str(" max=").u32(s.step_cycles_max);
  t.str(" mean=").u32(static_cast<uint32_t>(mean)).str("\n");
}

}  // namespace hyperdog::firmware
