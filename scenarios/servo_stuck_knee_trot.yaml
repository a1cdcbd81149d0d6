# Short-swing trot at 40 % stick; the FR knee servo's gear train jams at 4 s. The stalled
# motor draws near stall current while the knee stays where it jammed.
name: servo_stuck_knee_trot
description: Trot forward; the FR knee servo (channel 2) jams at 4 s; the monitor reports it stuck within 0.3 s, the robot stops and sits down.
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
  - servo_fault: {t: 4.0, servo: FR_lower_joint, mode: stuck}
telemetry:
  rate_Hz: 100
expect:
  - no_fall: {}
  - event: {event: servo_fault, servo: 2, fault: stuck, within_s: 0.3, after: 4.0, name: fault_detected}
  - event: {event: stopped, within_s: 1.5, after: 4.0}
  - max_tilt: {max_deg: 25}
  - height: {max_m: 0.18, from_s: 6.5, name: lowered}  # the jammed knee cannot fold
