// Host step time of the controller while trotting with moving sticks (not a ctest).
#include <benchmark/benchmark.h>

#include "hyperdog/controller/controller.hpp"
#include "test_params.hpp"

namespace hyperdog::controller {
namespace {

void BM_ControllerStep(benchmark::State& bench) {
  const ControllerParams p = test::model_params();
  ControllerState s;
  init(p, s);
  ControllerInput in;
  ControllerOutput out;
  in.sensors.imu.valid = true;
  // Active, trot, walking.
  for (int b : {kButtonStart, kButtonB, kButtonBack}) {
    in.gamepad.buttons[b] = 1;
    for (int i = 0; i < 400; ++i) {
      in.gamepad_message = in.time_us % 20000 == 0;
      step(p, s, in, out);
      in.time_us += 1000;
      in.gamepad.buttons[b] = 0;
    }
  }
  uint64_t n = 0;
  for (auto _ : bench) {
    in.gamepad_message = in.time_us % 20000 == 0;
    in.gamepad.axes[kAxisRightY] = 0.5f * static_cast<float>((n / 1000) % 3) - 0.5f;
    in.gamepad.axes[kAxisLeftX] = 0.3f * static_cast<float>((n / 700) % 3) - 0.3f;
    in.sensors.servo_angle_rad = out.servo_angle_rad;
    step(p, s, in, out);
    benchmark::DoNotOptimize(out);
    in.time_us += 1000;
    ++n;
  }
}
BENCHMARK(BM_ControllerStep);

}  // namespace
}  // namespace hyperdog::controller

BENCHMARK_MAIN();
