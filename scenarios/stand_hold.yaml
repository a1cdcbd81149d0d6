# The robot dropped from 5 cm above its standing pose, joints held by a joint-space PD.
name: stand_hold
description: Drop from 5 cm onto four paws, hold the standing pose for 5 s.
model: ../models/hyperdog.urdf
seed: 1
duration_s: 6.0
initial:
  base_position_m: [0, 0, 0.285]
  base_rpy_deg: [0, 0, 0]
  joints_deg:
    "*_upper_joint": -45
    "*_lower_joint": 90
hold:
  kp: 100
  kd: 1.0
telemetry:
  rate_Hz: 100
expect:
  - no_fall: {}
  - distance: {max_m: 0.005, from_s: 1}
  - height: {min_m: 0.225, max_m: 0.24, from_s: 1}
  - max_tilt: {max_deg: 1}
  - max_tracking_error: {max_deg: 3, from_s: 1}
  - max_servo_current: {max_A: 1.0, from_s: 1}
  - event: {event: standing, within_s: 1.0}
