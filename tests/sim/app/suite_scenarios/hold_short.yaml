# stand_hold, shortened: a 5 cm drop onto four paws, joints held by the servo models, 1 s.
name: hold_short
description: Drop from 5 cm onto four paws and hold the standing pose, 1 s.
model: ../../../../models/hyperdog.urdf
seed: 1
duration_s: 1.0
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
