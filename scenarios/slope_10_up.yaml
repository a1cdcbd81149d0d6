# Short-swing trot from flat ground up a 10 deg ramp onto its plateau.
name: slope_10_up
description: Short-swing trot from flat ground up a 10 deg ramp onto its plateau.
model: ../models/hyperdog.urdf
seed: 11
duration_s: 12.0
initial:
  drop_m: 0.002
terrain:
  pieces:
    - slope: {angle_deg: 10, start_x_m: 0.35, length_m: 1.2, width_m: 1.5, plateau_m: 1.5, name: ramp}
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
  - distance: {min_m: 1.0, direction_deg: 0}
  - signal: {signal: z_m, stat: final, min: 0.36, name: climbed}           # 0.12 m up the ramp
  - signal: {signal: pitch_deg, stat: min, min: -5, name: body_kept_level}  # the attitude feedback levels the body
  - signal: {signal: pitch_deg, stat: max, max: 5, name: body_kept_level_max}
  - max_tilt: {max_deg: 7}
  - heading_change: {min_deg: -10, max_deg: 10}
