# Short-swing trot from flat ground up a 20 deg ramp onto its plateau, levelling on: the body
# is levelled only as far as every leg still reaches its stance path (reach-aware levelling),
# and follows the slope for the rest.
name: slope_20_up
description: Short-swing trot from flat ground up a 20 deg ramp onto its plateau.
model: ../models/hyperdog.urdf
seed: 11
duration_s: 12.0
initial:
  drop_m: 0.002
terrain:
  pieces:
    - slope: {angle_deg: 20, start_x_m: 0.35, length_m: 1.2, width_m: 1.5, plateau_m: 1.5, name: ramp}
gamepad:
  events:
    - {t: 0.5, tap: start}
    - {t: 1.0, tap: y}
    - {t: 1.5, tap: back}
    - {t: 2.0, axis: right_y, ramp_to: 0.4, over: 0.5}
    - {t: 10.0, axis: right_y, ramp_to: 0.0, over: 0.5}
    - {t: 11.0, tap: back}
expect:
  - no_fall: {}
  - distance: {min_m: 0.7, direction_deg: 0}
  - signal: {signal: z_m, stat: final, min: 0.38, name: climbed}           # 0.14 m up the ramp
  - signal: {signal: pitch_deg, stat: min, min: -27, name: body_along_the_slope}
  - max_tilt: {max_deg: 25}
