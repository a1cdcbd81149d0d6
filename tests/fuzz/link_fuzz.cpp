// libFuzzer target: the firmware's gamepad frame decoder. Any input: the decoder never
// crashes, every accepted frame is well-formed, and re-encoding it decodes to the same frame.
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "hyperdog/firmware/link_protocol.hpp"

using namespace hyperdog::firmware;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  FrameDecoder d;
  // The first byte picks a time step, so the replay window's silence path is reached too.
  const uint64_t dt_us = size > 0 ? static_cast<uint64_t>(data[0]) * 20000u : 1000u;
  uint64_t now_us = 0;
  for (size_t i = 0; i < size; ++i) {
    now_us += dt_us;
    if (!d.push(data[i], now_us)) continue;
    const GamepadFrame f = d.frame();
    for (float a : f.pad.axes)
      if (!std::isfinite(a) || a < -1.0f || a > 1.0f) __builtin_trap();
    for (uint8_t b : f.pad.buttons)
      if (b > 1) __builtin_trap();
    // Round trip through a fresh decoder.
    uint8_t bytes[kFrameLen];
    encode_gamepad_frame(f, bytes);
    FrameDecoder e;
    bool ok = false;
    for (uint8_t b : bytes) ok = e.push(b, 0) || ok;
    if (!ok || e.frame().sequence != f.sequence || e.frame().pad.buttons != f.pad.buttons) __builtin_trap();
    for (int a = 0; a < kFrameNumAxes; ++a)
      if (std::fabs(e.frame().pad.axes[a] - f.pad.axes[a]) > 1.0f / kAxisScale) __builtin_trap();
  }
  return 0;
}
