# The IMU's attitude estimate drifts (3 deg/s in roll) during a trot; the plausibility check
# finds the attitude disagreeing with the accelerometer's gravity direction, and the trot goes
# on with the body level over its paws instead of tilted by the drift.
name: imu_drift_trot
description: Short-swing trot forward while the IMU's roll estimate drifts at 3 deg/s from 3 s; the body is not levelled on it.
model: ../models/hyperdog.urdf
seed: 24
duration_s: 12.0
initial:
  drop_m: 0.002
gamepad:
  events:
    - {t: 0.5, tap: start}
    - {t: 1.0, tap: y}
    - {t: 1.5, tap: back}
    - {t: 2.0, axis: right_y, ramp_to: 0.4, over: 0.5}
    - {t: 11.0, axis: right_y, ramp_to: 0.0, over: 0.5}
disturbances:
  - imu_fault: {t: 3.0, mode: drift, roll_rate_dps: 3}
expect:
  - no_fall: {}
  - event: {event: imu_fault, within_s: 6.0, after: 3.0, name: drifting_imu_found}
  - max_tilt: {max_deg: 15}
  - signal: {signal: roll_deg, stat: final, min: -4, max: 4, name: level_at_the_end}
  - distance: {min_m: 1.0, direction_deg: 0}
