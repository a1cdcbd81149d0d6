# The classic trot (B): diagonal pairs swing for half the cycle, no four-leg stance; the yaw hold keeps its heading.
name: trot_classic_forward
description: Trot gait type 1 (0.8 s cycle, 0.4 s swings) forward at 40 % stick for 6 s, then stop.
model: ../models/hyperdog.urdf
seed: 6
duration_s: 11
initial:
  drop_m: 0.002
gamepad:
  events:
    - {t: 0.5, tap: start}
    - {t: 1.0, tap: b}
    - {t: 1.5, tap: back}
    - {t: 2.0, axis: right_y, ramp_to: 0.4, over: 0.5}
    - {t: 8.0, axis: right_y, ramp_to: 0.0, over: 0.5}
    - {t: 9.0, tap: back}
controller:
  params: {yaw_hold.enabled: true}
expect:
  - no_fall: {}
  - distance: {min_m: 0.6, max_m: 1.7, direction_deg: 0}
  - heading_change: {min_deg: -8, max_deg: 8}
  - max_tilt: {max_deg: 12}
  - event: {event: stopped, within_s: 1.5, after: 9.0}
