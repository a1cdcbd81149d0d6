# The IMU freezes while the robot stands: every output keeps its last value. The controller's
# plausibility check finds the readings bit-identical (a real IMU always carries noise),
# stops levelling on them and lets the correction leak back: the body stays level.
name: imu_stuck_stand_30s
description: Standing 30 s on flat ground with the IMU stuck from 2 s; the plausibility check keeps the tilt under 5 deg.
model: ../models/hyperdog.urdf
seed: 21
duration_s: 30.0
initial:
  drop_m: 0.002
gamepad:
  events:
    - {t: 0.5, tap: start}
disturbances:
  - imu_fault: {t: 2.0, mode: stuck}
expect:
  - no_fall: {}
  - event: {event: imu_fault, within_s: 0.3, after: 2.0, name: frozen_imu_found}
  - max_tilt: {max_deg: 5}
  - height: {min_m: 0.18, from_s: 2.0, name: still_standing}
