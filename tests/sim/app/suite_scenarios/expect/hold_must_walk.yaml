# Standing for 1 s: it must not fall (passes) and must move 1 m (fails: it stands).
name: hold_must_walk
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
  - {distance: {min_m: 1.0}}
