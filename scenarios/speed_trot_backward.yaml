# Short-swing trot backward at 60 % stick: speed within 10 % of the command, heading held by the
# velocity loop and the yaw hold (its integral at 5/s with gyro damping; controller/README.md, "Yaw hold").
# The trot lands matched with the centre of mass over the stance diagonal (controller/README.md,
# "Short-swing-trot touchdowns"); on its linear touchdowns the paws slip and the heading wanders.
name: speed_trot_backward
description: Short-swing trot backward at 60 % stick (0.25 m/s commanded) for 6 s; speed and heading held by the velocity loop and the yaw hold.
model: ../models/hyperdog.urdf
seed: 12
duration_s: 11.5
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
  params: {gait.short_trot_matching: true, velocity.enabled: true, yaw_hold.enabled: true, yaw_hold.all_gaits: true, yaw_hold.ki_per_s: 5, yaw_hold.kd_s: 0.02}
expect:
  - no_fall: {}
  - speed_ratio: {min: 0.9, max: 1.1, from_s: 4.5, to_s: 8.5}
  - heading_drift: {max_deg: 4, from_s: 2.0, to_s: 9.0}
  - max_tilt: {max_deg: 10}
  - event: {event: stopped, within_s: 1.5, after: 9.5}
