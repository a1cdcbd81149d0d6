# Trot (gait 1) forward at full stick: the commanded 0.625 m/s (250 mm stride over 0.4 s stance).
# The speed error is taken against the command low-passed like the odometry, so the 0.5 s stick
# ramp does not wind the stride up to its reach bound (controller/README.md, "Velocity loop"); the
# yaw hold keeps the heading, and with it the trot out of its slow, rolling mode ("Yaw hold").
name: speed_trot_full_stick
description: Trot gait type 1 forward at full stick (0.625 m/s commanded) for 7 s; speed held by the velocity loop, heading by the yaw hold.
model: ../models/hyperdog.urdf
seed: 11
duration_s: 12
initial:
  drop_m: 0.002
gamepad:
  events:
    - {t: 0.5, tap: start}
    - {t: 1.0, tap: b}
    - {t: 1.5, tap: back}
    - {t: 2.0, axis: right_y, ramp_to: 1.0, over: 0.5}
    - {t: 9.0, axis: right_y, ramp_to: 0.0, over: 0.5}
    - {t: 10.0, tap: back}
controller:
  params: {velocity.enabled: true, velocity.speed_ref_filtered: true, yaw_hold.enabled: true}
expect:
  - no_fall: {}
  - speed_ratio: {min: 0.85, max: 1.2, from_s: 4.5, to_s: 9.0}
  - heading_drift: {max_deg: 5, from_s: 2.0, to_s: 9.5}
  - max_tilt: {max_deg: 15}
  - event: {event: stopped, within_s: 1.5, after: 10.0}
