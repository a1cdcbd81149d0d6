# Trot forward from the gamepad: Start, Y (short-swing trot), Back (walk on), right stick 40 %.
name: trot_forward
description: Short-swing trot (0.8 s cycle, 0.2 s swings, four-leg stance between) forward at 40 % stick (100 mm steps) for 6 s, then stop.
model: ../models/hyperdog.urdf
seed: 1
duration_s: 11
initial:
  drop_m: 0.002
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
  - distance: {min_m: 0.85, max_m: 1.2, direction_deg: 0}
  - heading_change: {min_deg: -10, max_deg: 10}
  - max_tilt: {max_deg: 8}
  - height: {min_m: 0.22, max_m: 0.25}
  - max_stance_slip: {max_m: 0.05}   # per controller stance (linear swings): seeds 1..20 reach 0.040
  - max_tracking_error: {max_deg: 25}
  - max_servo_current: {max_A: 10.0}   # above stall (5.8 A) only while back-driven
  - event: {event: stopped, within_s: 1.5, after: 9.0}
