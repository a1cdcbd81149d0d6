// Drives the controller alone at 1 kHz from simulated time: gamepad messages at 50 Hz,
// sensors echoing the last command (ideal servos, flat ground, IMU = commanded attitude).
#pragma once

#include <cstdint>
#include <functional>

#include "hyperdog/controller/controller.hpp"
#include "test_params.hpp"

namespace hyperdog::controller::test {

class Driver {
 public:
  explicit Driver(const ControllerParams& p = model_params(), uint64_t t0_us = 0) : params(p), t_us(t0_us) {
    msg_origin_us = t0_us;
    init(params, state);
    out = state.last;
  }

  // One controller step at t_us, then time advances by period_us.
  void step_once() {
    in.time_us = t_us;
    in.gamepad_message = link && (t_us - msg_origin_us) % message_period_us == 0;
    in.gamepad = pad;
    if (echo_sensors) {
      in.sensors.servo_angle_rad = out.servo_angle_rad;
      in.sensors.imu.valid = true;
      in.sensors.imu.roll_rad = out.body_pose.roll_rad;
      in.sensors.imu.pitch_rad = out.body_pose.pitch_rad;
      in.sensors.imu.yaw_rad = out.body_pose.yaw_rad;
    }
    step(params, state, in, out);
    t_us += period_us;
  }

  // Run for `ms` steps; `each` sees every output.
  void run_ms(int ms, const std::function<void(const ControllerOutput&)>& each = {}) {
    for (int i = 0; i < ms; ++i) {
      step_once();
      if (each) each(out);
    }
  }

  // Hold a button over exactly one gamepad message, then release it (and wait out the
  // toggle debounce).
  void tap(int button) {
    pad.buttons[button] = 1;
    do {
      step_once();
    } while (!in.gamepad_message);
    pad.buttons[button] = 0;
    run_ms(350);
  }

  // Start + Back: active and walking with gait button `gait_button`.
  void start_walking(int gait_button) {
    tap(kButtonStart);
    tap(gait_button);
    tap(kButtonBack);
  }

  ControllerParams params;
  ControllerState state{};
  ControllerInput in{};
  ControllerOutput out{};
  Gamepad pad{};
  uint64_t t_us = 0;
  uint64_t period_us = 1000;
  uint64_t message_period_us = 20000;
  uint64_t msg_origin_us = 0;
  bool link = true;
  bool echo_sensors = true;
};

}  // namespace hyperdog::controller::test
