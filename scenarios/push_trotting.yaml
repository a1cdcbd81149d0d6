# A sideways impulse during a forward trot.
name: push_trotting
description: Short-swing trot forward, pushed sideways with a 3 N s impulse at 5 s; it keeps trotting.
model: ../models/hyperdog.urdf
seed: 15
duration_s: 11
initial:
  drop_m: 0.002
gamepad:
  events:
    - {t: 0.5, tap: start}
    - {t: 1.0, tap: y}
    - {t: 1.5, tap: back}
    - {t: 2.0, axis: right_y, ramp_to: 0.4, over: 0.5}
    - {t: 8.0, axis: right_y, ramp_to: 0.0, over: 0.5}
    - {t: 9.0, tap: back}
disturbances:
  - push: {t: 5.0, impulse_Ns: [0, 3, 0]}
expect:
  - no_fall: {}
  - distance: {min_m: 0.8, direction_deg: 0}
  - max_tilt: {max_deg: 15}
  - event: {event: stopped, within_s: 1.5, after: 9.0}
