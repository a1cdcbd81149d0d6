# Trot forward from the gamepad: Start, Y (short-swing trot), Back (walk on), right stick 40 %.
name: trot_forward
description: Short-swing trot (0.8 s cycle, 0.2 s swings, four-leg stance between) forward at 40 % stick (100 mm steps) for 6 s, then stop.
model: ../models/hyperdog.urdf
seed: 1
duration_s: 10.0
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
