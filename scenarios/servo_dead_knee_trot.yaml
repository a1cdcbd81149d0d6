# Short-swing trot at 40 % stick; the FR knee servo loses its power at 4 s. The controller's
# servo fault monitor finds it (no current, the knee far from its command), stops the gait
# and lowers the body level on the remaining legs.
name: servo_dead_knee_trot
description: Trot forward; the FR knee servo (channel 2) goes dead at 4 s; the monitor reports it within 0.3 s, the robot stops and sits down level without falling.
model: ../models/hyperdog.urdf
seed: 1
duration_s: 9.0
initial:
  drop_m: 0.002
gamepad:
  rate_Hz: 20
  events:
    - {t: 0.5, tap: start}
    - {t: 1.0, tap: y}
    - {t: 1.5, tap: back}
    - {t: 2.0, axis: right_y, ramp_to: 0.4, over: 0.5}
disturbances:
  - servo_fault: {t: 4.0, servo: FR_lower_joint, mode: dead}
telemetry:
  rate_Hz: 100
expect:
  - no_fall: {}
  - event: {event: servo_fault, servo: 2, fault: dead, within_s: 0.3, after: 4.0, name: fault_detected}
  - event: {event: stopped, within_s: 1.5, after: 4.0}
  - max_tilt: {max_deg: 25}
  - height: {max_m: 0.16, from_s: 6.5, name: lowered}
