# Short-swing trot at 40 % stick; the FR hip (abduction) servo loses its power at 4 s. Without
# the monitor only the fall detector reacts, once the body has rolled over.
name: servo_dead_hip_trot
description: Trot forward; the FR hip servo (channel 0) goes dead at 4 s; the monitor reports it within 0.3 s and the robot sits down before it rolls over.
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
  - servo_fault: {t: 4.0, servo: FR_hip_joint, mode: dead}
telemetry:
  rate_Hz: 100
expect:
  - no_fall: {}
  - event: {event: servo_fault, servo: 0, fault: dead, within_s: 0.3, after: 4.0, name: fault_detected}
  - event: {event: stopped, within_s: 1.5, after: 4.0, name: stopped}
  - max_tilt: {max_deg: 20}
  - height: {max_m: 0.16, from_s: 6.5, name: lowered}
