# Paws that stay put: the classic trot (B) forward, slip per stance, at the controller's defaults
# (matched touchdowns, 0.75 of the balance shift, 30 mm swings: controller/README.md,
# "Classic-trot touchdowns").
name: slip_trot_classic_forward
description: Classic trot (0.8 s cycle, 0.4 s swings, 50 % duty) forward at 40 % stick on friction 1.0 for 6 s at the controller's defaults; slip per controller stance (touchdown to lift-off).
model: ../models/hyperdog.urdf
seed: 12
duration_s: 10.0
initial:
  drop_m: 0.002
gamepad:
  events:
    - {t: 0.5, tap: start}
    - {t: 1.0, tap: b}
    - {t: 1.5, tap: back}
    - {t: 2.0, axis: right_y, ramp_to: 0.4, over: 0.5}
    - {t: 8.0, axis: right_y, ramp_to: 0.0, over: 0.5}
    - {t: 9.0, tap: back}
# The swing clearance is not judged: the rear swing paws touch down 120-170 ms before their
# swings end (controller/README.md, "Classic trot").
expect:
  - no_fall: {}
  - distance: {min_m: 0.6, direction_deg: 0}
  - mean_stance_slip: {max_m: 0.004, to_s: 8.5}
  - max_stance_slip: {max_m: 0.016, to_s: 8.5}
