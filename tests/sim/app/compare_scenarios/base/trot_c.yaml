# Stand up and trot forward at 40 % stick for about a second: the baseline of compare_test.
name: trot_c
model: ../../../../../models/hyperdog.urdf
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
expect:
  - {no_fall: {}}
  - {distance: {min_m: 0.05, direction_deg: 0}}
  - {max_tilt: {max_deg: 10}}
