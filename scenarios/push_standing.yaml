# A sideways shove on the standing robot: 60 N for 0.1 s (6 N·s) at the body centre.
name: push_standing
description: Standing robot pushed sideways with 6 N s; it stays on its paws and returns to level.
model: ../models/hyperdog.urdf
seed: 14
duration_s: 6.0
initial:
  drop_m: 0.002
gamepad:
  events:
    - {t: 0.5, tap: start}
disturbances:
  - push: {t: 2.0, force_N: [0, 60, 0], duration_s: 0.1}
expect:
  - no_fall: {}
  - signal: {signal: vy_mps, stat: max, min: 0.2, from_s: 2.0, to_s: 2.3, name: is_pushed}
  - max_tilt: {max_deg: 20}
  - event: {event: standing, within_s: 2.0, after: push}
  - height: {min_m: 0.23, max_m: 0.25, from_s: 4.5}
