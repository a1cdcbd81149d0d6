# The classic trot (B) forward at 60 % stick with the controller's defaults: speed, heading and
# tilt held by the classic-trot touchdowns alone (controller/README.md, "Classic-trot
# touchdowns"; gait.trot_matching off, its linear touchdowns sway the body over).
name: speed_trot_classic_60
description: Trot gait type 1 (50 % duty) forward at 60 % stick (0.375 m/s commanded) for 6 s with the controller's defaults; speed, heading and tilt held.
model: ../models/hyperdog.urdf
seed: 7
duration_s: 11.5
initial:
  drop_m: 0.002
gamepad:
  events:
    - {t: 0.5, tap: start}
    - {t: 1.0, tap: b}
    - {t: 1.5, tap: back}
    - {t: 2.0, axis: right_y, ramp_to: 0.6, over: 0.5}
    - {t: 8.5, axis: right_y, ramp_to: 0.0, over: 0.5}
    - {t: 9.5, tap: back}
expect:
  - no_fall: {}
  - speed_ratio: {min: 0.85, max: 1.2, from_s: 4.5, to_s: 8.5}
  - heading_drift: {max_deg: 4, from_s: 2.0, to_s: 9.0}
  - max_tilt: {max_deg: 12}
  - event: {event: stopped, within_s: 1.5, after: 9.5}
