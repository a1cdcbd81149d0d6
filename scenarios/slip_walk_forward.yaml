# Paws that stay put: the walk (X) forward, slip per stance and swing clearance, with the walk's
# default matched touchdowns and compliance compensation and its lean limited to 0.15 m/s
# (controller/README.md, "Walk touchdowns").
name: slip_walk_forward
description: Walk gait (X) forward at 40 % stick on friction 1.0 for 10 s, the lean limited to 0.15 m/s; slip per controller stance (touchdown to lift-off) and the swing paws' clearance.
model: ../models/hyperdog.urdf
seed: 14
duration_s: 15.0
initial:
  drop_m: 0.002
gamepad:
  events:
    - {t: 0.5, tap: start}
    - {t: 1.0, tap: x}
    - {t: 1.5, tap: back}
    - {t: 2.0, axis: right_y, ramp_to: 0.4, over: 0.5}
    - {t: 12.0, axis: right_y, ramp_to: 0.0, over: 0.5}
    - {t: 13.0, tap: back}
controller:
  params: {gait: {walk_lean_rate_mps: 0.15}}
expect:
  - no_fall: {}
  - distance: {min_m: 0.3, direction_deg: 0}
  - mean_stance_slip: {max_m: 0.0099, to_s: 12.5}
  - max_stance_slip: {max_m: 0.018, to_s: 12.5}
  - min_swing_clearance: {min_m: 0.010, edge_s: 0.09, from_s: 3.0}   # the first swings of the stick ramp come within 1 mm
