# Stairs: three 4 cm steps with 30 cm treads, climbed with the short-swing trot and a 60 mm swing height.
name: steps_4cm
description: Short-swing trot up three 4 cm steps (30 cm run) onto a landing.
model: ../models/hyperdog.urdf
seed: 12
duration_s: 12.0
initial:
  drop_m: 0.002
terrain:
  pieces:
    - steps: {rise_m: 0.04, run_m: 0.3, count: 3, start_x_m: 0.35, width_m: 1.5, top_m: 1.5}
gamepad:
  events:
    - {t: 0.5, tap: start}
    - {t: 1.0, tap: y}
    - {t: 1.2, axis: dpad_y, value: 1}
    - {t: 1.25, axis: dpad_y, value: 0}
    - {t: 1.5, tap: back}
    - {t: 2.0, axis: right_y, ramp_to: 0.4, over: 0.5}
    - {t: 10.0, axis: right_y, ramp_to: 0.0, over: 0.5}
    - {t: 11.0, tap: back}
