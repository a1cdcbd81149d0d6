# The classic trot (B) forward for 10 s with the yaw hold on: the heading held within 10 deg.
# Distance: the command's 2.56 m (0.25 m/s from the ramp's middle to the stop's) plus 10 %.
name: yaw_hold_trot_classic
description: Trot gait type 1 (0.8 s cycle, 0.4 s swings) forward at 40 % stick for 10 s with the yaw hold on (body yawed over its paws against the IMU heading error, the correction handed over to the strides), then stop; the heading stays within 10 deg.
model: ../models/hyperdog.urdf
seed: 18
duration_s: 15
initial:
  drop_m: 0.002
gamepad:
  events:
    - {t: 0.5, tap: start}
    - {t: 1.0, tap: b}
    - {t: 1.5, tap: back}
    - {t: 2.0, axis: right_y, ramp_to: 0.4, over: 0.5}
    - {t: 12.0, axis: right_y, ramp_to: 0.0, over: 0.5}
    - {t: 13.0, tap: back}
controller:
  params: {yaw_hold.enabled: true}
expect:
  - no_fall: {}
  - distance: {min_m: 1.0, max_m: 2.8, direction_deg: 0}
  - heading_drift: {max_deg: 10, from_s: 2.0, to_s: 15.0}
  - max_tilt: {max_deg: 14}
  - event: {event: stopped, within_s: 1.5, after: 13.0}
