# Trot (gait 1) forward at full stick after 2.5 s of trotting in place, with the roll foot
# placement on: the swings land sideways against the body's roll rate, so the diagonal pairs
# do not rock into the slow mode (controller/README.md, "Roll foot placement"); the yaw hold keeps
# the heading ("Yaw hold").
name: speed_trot_full_stick_late
description: Trot gait type 1 in place for 2.5 s, then forward at full stick (0.625 m/s commanded) for 7 s; speed and heading held by the velocity loop, the body's roll caught by the roll foot placement, the heading by the yaw hold.
model: ../models/hyperdog.urdf
seed: 3
duration_s: 14
initial:
  drop_m: 0.002
gamepad:
  events:
    - {t: 0.5, tap: start}
    - {t: 1.0, tap: b}
    - {t: 1.5, tap: back}
    - {t: 4.0, axis: right_y, ramp_to: 1.0, over: 0.5}
    - {t: 11.0, axis: right_y, ramp_to: 0.0, over: 0.5}
    - {t: 12.0, tap: back}
controller:
  params: {velocity.enabled: true, velocity.speed_ref_filtered: true, placement.enabled: true, yaw_hold.enabled: true}
expect:
  - no_fall: {}
  - speed_ratio: {min: 0.85, max: 1.2, from_s: 6.5, to_s: 11.0}
  - heading_drift: {max_deg: 5, from_s: 4.0, to_s: 11.5}
  - max_tilt: {max_deg: 15}
  - event: {event: stopped, within_s: 1.5, after: 12.0}
