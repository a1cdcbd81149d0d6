// Zero heap allocations per step: every step() runs under the allocation guard.
#include <gtest/gtest.h>

#include <cmath>

#include "hyperdog/controller/controller.hpp"
#include "test_params.hpp"
#include "tests/common/alloc_guard.hpp"

namespace hyperdog::controller {
namespace {

// Every kind of step: inactive, trot, walk, give hand, failsafes, rejected inputs.
TEST(Alloc, StepAllocatesNothing) {
  const ControllerParams p = test::model_params();
  ControllerState s;
  init(p, s);
  ControllerInput in;
  ControllerOutput out;
  in.sensors.imu.valid = true;
  long steps = 0;
  hyperdog::test::LimitMalloc guard;  // over every step below
  const auto run = [&](int ms, bool messages) {
    for (int i = 0; i < ms; ++i) {
      in.gamepad_message = messages && in.time_us % 20000 == 0;
      step(p, s, in, out);
      in.time_us += 1000;
      ++steps;
    }
  };
  const auto tap = [&](int b) {
    in.gamepad.buttons[b] = 1;
    run(20, true);
    in.gamepad.buttons[b] = 0;
    run(400, true);
  };
  run(100, true);
  tap(kButtonStart);
  in.gamepad.axes[kAxisRightY] = 0.5f;
  in.gamepad.axes[kAxisLeftX] = 0.2f;
  for (int gait : {kButtonB, kButtonX, kButtonY, kButtonA}) {
    tap(gait);
    tap(kButtonBack);
    run(3000, true);
    tap(kButtonBack);
    run(1000, true);
  }
  tap(kButtonBack);
  run(3000, false);                     // link hold, then link lost
  in.sensors.servo_current_A[1] = NAN;  // rejected sensors
  in.gamepad.axes[0] = INFINITY;        // rejected gamepad
  run(500, true);
  in.sensors.imu.roll_rad = 1.3f;  // a fall
  run(1000, true);
  EXPECT_GT(steps, 20000);
}

}  // namespace
}  // namespace hyperdog::controller
