# Paws that stay put: the short-swing trot (Y) backward, slip per stance and swing clearance.
name: slip_trot_backward
description: Short-swing trot (0.8 s cycle, 0.2 s swings) backward at 40 % stick on friction 1.0 for 6 s; slip per controller stance (touchdown to lift-off) and the swing paws' clearance.
model: ../models/hyperdog.urdf
seed: 13
duration_s: 10.0
initial:
  drop_m: 0.002
gamepad:
  events:
    - {t: 0.5, tap: start}
    - {t: 1.0, tap: y}
    - {t: 1.5, tap: back}
    - {t: 2.0, axis: right_y, ramp_to: -0.4, over: 0.5}
    - {t: 8.0, axis: right_y, ramp_to: 0.0, over: 0.5}
    - {t: 9.0, tap: back}
controller:
  params: {gait: {touchdown_matching: true, trot_balance_shift: 1.0}}
expect:
  - no_fall: {}
  - distance: {min_m: 0.6, direction_deg: 180}
  - mean_stance_slip: {max_m: 0.003, to_s: 8.5}
  - max_stance_slip: {max_m: 0.008, to_s: 8.5}
  - min_swing_clearance: {min_m: 0.010, edge_s: 0.09}
