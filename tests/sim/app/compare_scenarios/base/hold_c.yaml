# Drop from 5 cm onto four paws and hold the standing pose, 1 s: the same in both suites of
# compare_test.
name: hold_c
model: ../../../../../models/hyperdog.urdf
seed: 1
duration_s: 1.0
initial:
  base_position_m: [0, 0, 0.285]
  joints_deg:
    "*_upper_joint": -45
    "*_lower_joint": 90
hold:
  kp: 100
  kd: 1.0
telemetry:
  rate_Hz: 100
expect:
  - {no_fall: {}}
  - {height: {min_m: 0.15, max_m: 0.30}}
