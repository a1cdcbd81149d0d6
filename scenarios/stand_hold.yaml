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
