# trot_forward, shortened: Start, Y (short-swing trot), Back (walk on), right stick 40 %, 2 s.
name: trot_short
description: Stand up, short-swing trot forward at 40 % stick for about a second.
model: ../../../../models/hyperdog.urdf
seed: 1
duration_s: 2.0
initial:
  drop_m: 0.002
gamepad:
  rate_Hz: 20
  events:
    - {t: 0.2, tap: start}
    - {t: 0.5, tap: y}
    - {t: 0.8, tap: back}
    - {t: 1.0, axis: right_y, ramp_to: 0.4, over: 0.5}
telemetry:
  rate_Hz: 100
