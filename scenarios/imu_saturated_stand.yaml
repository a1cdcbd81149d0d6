# The IMU saturates while the robot stands: gyro and accelerometer rail at their full scale
# (1000 deg/s, 8 g) and the board's attitude estimate runs away with the railed gyro. The
# plausibility check flags it within milliseconds: no levelling on it and no false fall
# (which would switch the servos off and drop the body).
name: imu_saturated_stand
description: Standing on flat ground with the IMU railed at full scale from 2 s; no levelling or fall detection on it.
model: ../models/hyperdog.urdf
seed: 22
duration_s: 10.0
initial:
  drop_m: 0.002
gamepad:
  events:
    - {t: 0.5, tap: start}
disturbances:
  - imu_fault: {t: 2.0, mode: saturated}
expect:
  - no_fall: {}
  - event: {event: imu_fault, within_s: 0.1, after: 2.0, name: saturated_imu_found}
  - max_tilt: {max_deg: 5}
  - height: {min_m: 0.18, from_s: 2.0, name: still_standing}
