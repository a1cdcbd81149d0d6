# The walk (wave) gait: one leg at a time, the body leaning away from each swing pair.
name: walk_forward
description: Walk gait (X) forward at 40 % stick for 10 s, then stop; the balance shift keeps the centre of mass over the support triangle.
model: ../models/hyperdog.urdf
seed: 5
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
expect:
  - no_fall: {}
  - distance: {min_m: 0.4, max_m: 0.7, direction_deg: 0}
  - heading_change: {min_deg: -8, max_deg: 8}
  - max_tilt: {max_deg: 4}
  - signal: {signal: y_m, stat: max, min: 0.035, name: leans_left}
  - signal: {signal: y_m, stat: min, max: -0.035, name: leans_right}
  - max_stance_slip: {max_m: 0.032}   # per controller stance: seeds 1..20 reach 0.0262 (in the loop 0.0278); the old walk 0.039
