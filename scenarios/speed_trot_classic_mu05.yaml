# Trot (gait 1, 50 % duty) forward at 40 % stick on friction 0.5: speed within 10 % of the command, heading within 5 deg (velocity loop and yaw hold).
name: speed_trot_classic_mu05
description: Trot gait type 1 (50 % duty) forward at 40 % stick (0.25 m/s commanded) on friction 0.5 for 6 s; speed and heading held by the velocity loop, the heading within 5 deg with the yaw hold.
model:
  file: ../models/hyperdog.urdf
  ground_friction: 0.5
seed: 21
duration_s: 10.5
initial:
  drop_m: 0.002
gamepad:
  events:
    - {t: 0.5, tap: start}
    - {t: 1.0, tap: b}
    - {t: 1.5, tap: back}
    - {t: 2.0, axis: right_y, ramp_to: 0.4, over: 0.5}
    - {t: 8.5, axis: right_y, ramp_to: 0.0, over: 0.5}
    - {t: 9.5, tap: back}
controller:
  params: {velocity.enabled: true, yaw_hold.enabled: true}
expect:
  - no_fall: {}
  - speed_ratio: {min: 0.9, max: 1.1, from_s: 4.5, to_s: 8.5}
  - heading_drift: {max_deg: 5, from_s: 2.0, to_s: 9.0}
  - max_tilt: {max_deg: 12}
