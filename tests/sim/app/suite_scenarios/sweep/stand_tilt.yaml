# Standing up on the controller, 1 s: the IMU's noise turns the body by a few hundredths of a
# degree, one way or the other with the seed. Seeds 1 and 3 end turned less than 0.05 deg left
# (pass: +0.032 deg and right), seed 2 further (+0.090 deg, fails): a seed sweep's pass rate
# below 1 (tests/sim/app/suite_test.cpp, SeedSweep).
name: stand_tilt
model: ../../../../../models/hyperdog.urdf
seed: 1
duration_s: 1.0
initial:
  drop_m: 0.02
gamepad:
  events:
    - {t: 0.2, tap: start}
expect:
  - {max_tilt: {max_deg: 30}}
  - {signal: {signal: yaw_deg, stat: final, max: 0.05}}
telemetry:
  rate_Hz: 50
