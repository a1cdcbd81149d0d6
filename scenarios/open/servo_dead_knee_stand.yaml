# Standing (teleop active, not walking); the FR knee servo loses its power at 3 s: the leg
# folds under the load. The monitor finds it and the robot sits down level on three legs.
name: servo_dead_knee_stand
description: Stand; the FR knee servo (channel 2) goes dead at 3 s; the monitor reports it within 0.3 s and the robot sits down without falling.
model: ../../models/hyperdog.urdf
seed: 1
duration_s: 9.0
initial:
  drop_m: 0.002
gamepad:
  rate_Hz: 20
  events:
    - {t: 0.5, tap: start}
disturbances:
  - servo_fault: {t: 3.0, servo: FR_lower_joint, mode: dead}
telemetry:
  rate_Hz: 100
expect:
  - no_fall: {}
  - event: {event: servo_fault, servo: 2, fault: dead, within_s: 0.3, after: 3.0, name: fault_detected}
  - event: {event: stopped, within_s: 1.5, after: 3.0}
  - max_tilt: {max_deg: 25}
  - height: {max_m: 0.16, from_s: 5.5, name: lowered}
