# Short-swing trot backward at 60 % stick: speed within 10 % of the command, heading held.
name: speed_trot_backward
description: Short-swing trot backward at 60 % stick (0.25 m/s commanded) for 6 s; speed and heading held by the velocity loop.
model: ../models/hyperdog.urdf
seed: 12
duration_s: 10.5
initial:
  drop_m: 0.002
gamepad:
  events:
    - {t: 0.5, tap: start}
    - {t: 1.0, tap: y}
    - {t: 1.5, tap: back}
    - {t: 2.0, axis: right_y, ramp_to: -0.6, over: 0.5}
    - {t: 8.5, axis: right_y, ramp_to: 0.0, over: 0.5}
    - {t: 9.5, tap: back}
controller:
  params: {velocity.enabled: true}
expect:
  - no_fall: {}
  - speed_ratio: {min: 0.9, max: 1.1, from_s: 4.5, to_s: 8.5}
  - heading_drift: {max_deg: 13, from_s: 2.0, to_s: 9.0}
  - max_tilt: {max_deg: 10}
  - event: {event: stopped, within_s: 1.5, after: 9.5}
