# The short-swing trot of trot_forward.yaml on a robot and ground that differ per seed: the
# randomize section draws friction, a payload, the link masses, the servos' strength and
# deadband, the sensor noise and the start heading from the run's seed (`hyperdog suite
# scenarios --seeds 5`: five different robots). No PWM phase range: the firmware in the loop
# sets its own phase, and this scenario runs there too (`suite --firmware`).
name: trot_randomized
description: Short-swing trot forward at 40 % stick for 6 s, then stop, with friction, payload, link masses, servo strength and deadband, sensor noise and start yaw drawn per seed.
model: ../models/hyperdog.urdf
seed: 1
duration_s: 11
initial:
  drop_m: 0.002
randomize:
  ground_friction: [0.6, 1.0]
  robot_friction: [0.8, 1.2]
  payload_mass_kg: [0.2, 1.0]
  payload_offset_m: [[-0.03, 0.03], [-0.02, 0.02], [0.03, 0.06]]
  link_mass_scale: [0.95, 1.05]
  servo_torque_scale: [0.85, 1.15]
  servo_deadband_deg: [0.2, 0.5]
  sensor_noise_scale: [0.5, 2.0]
  yaw_deg: [-20, 20]
gamepad:
  rate_Hz: 20
  events:
    - {t: 0.5, tap: start}
    - {t: 1.0, tap: y}
    - {t: 1.5, tap: back}
    - {t: 2.0, axis: right_y, ramp_to: 0.4, over: 0.5}
    - {t: 8.0, axis: right_y, ramp_to: 0.0, over: 0.5}
    - {t: 9.0, tap: back}
telemetry:
  rate_Hz: 100
expect:
  - no_fall: {}
  - distance: {min_m: 0.75, max_m: 1.25}   # horizontal: the start heading is drawn
  - heading_change: {min_deg: -12, max_deg: 12}
  - max_tilt: {max_deg: 10}
  - height: {min_m: 0.21, max_m: 0.25}
  - max_stance_slip: {max_m: 0.065}   # per controller stance: trot_forward 0.05; seeds 1..20 reach 0.055
  - max_tracking_error: {max_deg: 25}
  - event: {event: stopped, within_s: 1.5, after: 9.0}
