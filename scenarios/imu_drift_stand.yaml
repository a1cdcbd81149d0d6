# The IMU's attitude estimate drifts (2 deg/s in pitch) while gyro and accelerometer stay
# true: the attitude no longer matches gravity's direction in the accelerometer nor the
# integrated gyro. The plausibility check flags it and the correction leaks back.
name: imu_drift_stand
description: Standing on flat ground while the IMU's pitch estimate drifts at 2 deg/s from 2 s; the body stays near level.
model: ../models/hyperdog.urdf
seed: 23
duration_s: 20.0
initial:
  drop_m: 0.002
gamepad:
  events:
    - {t: 0.5, tap: start}
disturbances:
  - imu_fault: {t: 2.0, mode: drift, pitch_rate_dps: 2}
expect:
  - no_fall: {}
  - event: {event: imu_fault, within_s: 6.0, after: 2.0, name: drifting_imu_found}
  - max_tilt: {max_deg: 8}
  - signal: {signal: pitch_deg, stat: final, min: -3, max: 3, name: level_at_the_end}
