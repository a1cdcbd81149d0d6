# A file whose scenario name is not its stem (the suite sorts and names by `name:`); another seed.
name: drop_seed2
description: Drop from 2 cm onto four paws, the controller's start-up stance, 1 s.
model: ../../../../models/hyperdog.urdf
seed: 2
duration_s: 1.0
initial:
  drop_m: 0.02
gamepad:
  events:
    - {t: 0.2, tap: start}
telemetry:
  rate_Hz: 50
