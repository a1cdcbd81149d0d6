// The host side of the QEMU test, two modes:
//   firmware_qemu_reference send [--seconds S] [--walk]   gamepad frames on stdout at 50 Hz,
//       paced in real time (the link stream piped into QEMU's USART3; stops at S seconds or
//       when the pipe closes); --walk sends a trot instead of the fixed input (measurements)
//   firmware_qemu_reference report [--ticks N]   the same firmware on the host HAL (no IMU,
//       currents at 0 A, as in the QEMU build), one frame every 20 ticks, and the report the
//       QEMU image prints after N ticks
// The fixed input: Start held, left stick at (0.5, -0.25): active, roll -22.5 deg, pitch -10 deg.
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <thread>

#include "emulated/emulated_pca9685.hpp"
#include "host/host_hal.hpp"
#include "hyperdog/firmware/report.hpp"
#include "hyperdog/model/model_params.hpp"

using namespace hyperdog::firmware;

namespace {

constexpr uint32_t kFramePeriod_ms = 20;

void make_frame(uint16_t seq, uint8_t* out) {
  GamepadFrame f;
  f.sequence = seq;
  f.pad.axes[hyperdog::controller::kAxisLeftX] = 0.5f;
  f.pad.axes[hyperdog::controller::kAxisLeftY] = -0.25f;
  f.pad.buttons[hyperdog::controller::kButtonStart] = 1;
  encode_gamepad_frame(f, out);
}

// The walking input (measurements only): Start, then Back (walk on), then right stick
// forward at 0.5 (trot, 125 mm strides).
void make_walk_frame(uint16_t seq, uint8_t* out) {
  using namespace hyperdog::controller;
  GamepadFrame f;
  f.sequence = seq;
  if (seq <= 10) f.pad.buttons[kButtonStart] = 1;
  if (seq > 25 && seq <= 35) f.pad.buttons[kButtonBack] = 1;
  if (seq > 35) f.pad.axes[kAxisRightY] = 0.5f;
  encode_gamepad_frame(f, out);
}

int send(double seconds, bool walk) {
  const auto t0 = std::chrono::steady_clock::now();
  for (uint16_t seq = 1;; ++seq) {
    const auto due = t0 + std::chrono::milliseconds(kFramePeriod_ms * (seq - 1u));
    if (std::chrono::duration<double>(due - t0).count() > seconds) return 0;
    std::this_thread::sleep_until(due);
    uint8_t frame[kFrameLen];
    if (walk)
      make_walk_frame(seq, frame);
    else
      make_frame(seq, frame);
    if (std::fwrite(frame, 1, kFrameLen, stdout) != kFrameLen || std::fflush(stdout) != 0) return 0;  // QEMU is gone
  }
}

int report(uint32_t ticks) {
  static host::HostBoard board(false);
  static const FirmwareConfig config = default_firmware_config(hyperdog::model::controller_params());
  static Firmware fw(board.hal, config);
  board.clock.set_us(0);
  fw.init();
  uint16_t seq = 1;
  for (uint32_t k = 1; k <= ticks; ++k) {
    if (k % kFramePeriod_ms == 1) {
      uint8_t frame[kFrameLen];
      make_frame(seq++, frame);
      board.link.push_rx(frame, kFrameLen);
    }
    board.clock.set_us(1000ull * k);
    fw.tick();
  }
  static char text[2048];
  TextBuffer t(text, sizeof text);
  format_report(fw, t);
  emulated::format_pca_pulses(board.pca, t);
  std::fputs(t.c_str(), stdout);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "";
  double seconds = 10.0;
  uint32_t ticks = 1000;
  bool walk = false;
  for (int i = 2; i < argc; ++i)
    if (std::strcmp(argv[i], "--walk") == 0) walk = true;
  for (int i = 2; i + 1 < argc; i += 2) {
    if (std::strcmp(argv[i], "--seconds") == 0)
      seconds = std::stod(argv[i + 1]);
    else if (std::strcmp(argv[i], "--ticks") == 0)
      ticks = static_cast<uint32_t>(std::stoul(argv[i + 1]));
  }
  if (mode == "send") return send(seconds, walk);
  if (mode == "report") return report(ticks);
  std::fprintf(stderr, "usage: firmware_qemu_reference send [--seconds S] [--walk] | report [--ticks N]\n");
  return 2;
}
