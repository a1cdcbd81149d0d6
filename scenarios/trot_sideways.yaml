# Short-swing trot sideways to the left (side-walk linear mode) at 60 % stick for 5 s, then stop.
name: trot_sideways
description: Short-swing trot sideways to the left (side-walk linear mode) at 60 % stick for 5 s, then stop.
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
    - {t: 2.0, axis: right_x, ramp_to: -0.6, over: 0.5}
    - {t: 7.5, axis: right_x, ramp_to: 0.0, over: 0.5}
    - {t: 8.5, tap: back}
expect:
  - no_fall: {}
  - distance: {min_m: 0.45, direction_deg: 90}
  - distance: {max_m: 0.4, direction_deg: 0, name: little_forward}
  - max_tilt: {max_deg: 8}
  - max_stance_slip: {max_m: 0.065}   # per controller stance, touchdown to lift-off
  - event: {event: stopped, within_s: 1.5, after: 8.5}
