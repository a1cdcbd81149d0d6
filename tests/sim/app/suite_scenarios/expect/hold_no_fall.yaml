# Standing for 1 s: it must not fall (passes).
name: hold_no_fall
model: ../../../../../models/hyperdog.urdf
seed: 1
duration_s: 1.0
initial:
  base_position_m: [0, 0, 0.285]
  joints_deg:
    "*_upper_joint": -45
    "*_lower_joint": 90
expect:
  - {no_fall: {}}
