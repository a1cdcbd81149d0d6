# Short-swing trot backward at 40 % stick for 5 s, then stop.
name: trot_backward
description: Short-swing trot backward at 40 % stick for 5 s, then stop.
model: ../models/hyperdog.urdf
seed: 4
duration_s: 10.5
initial:
  drop_m: 0.002
gamepad:
  events:
    - {t: 0.5, tap: start}
    - {t: 1.0, tap: y}
    - {t: 1.5, tap: back}
    - {t: 2.0, axis: right_y, ramp_to: -0.4, over: 0.5}
    - {t: 7.5, axis: right_y, ramp_to: 0.0, over: 0.5}
    - {t: 8.5, tap: back}
expect:
  - no_fall: {}
  - distance: {min_m: 0.5, max_m: 1.1, direction_deg: 180}
  - heading_change: {min_deg: -10, max_deg: 10}
  - max_tilt: {max_deg: 8}
  - max_stance_slip: {max_m: 0.07}   # per controller stance (linear swings): seeds 1..20 reach 0.061
  - event: {event: stopped, within_s: 1.5, after: 8.5}
