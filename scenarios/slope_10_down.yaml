# Short-swing trot from a plateau down a 10 deg ramp onto flat ground. The stick is held to 11 s:
# at the commanded 0.167 m/s the body reaches the flat by then (a descent with linear landings
# slides down faster than commanded; with the descending touchdowns it keeps to the command).
name: slope_10_down
description: Short-swing trot from a plateau down a 10 deg ramp onto flat ground.
model: ../models/hyperdog.urdf
seed: 11
duration_s: 13.0
initial:
  drop_m: 0.002
terrain:
  pieces:
    - slope: {angle_deg: 10, start_x_m: 0.35, length_m: 1.2, width_m: 1.5, plateau_m: 1.0, down: true, name: ramp}
gamepad:
  events:
    - {t: 0.5, tap: start}
    - {t: 1.0, tap: y}
    - {t: 1.5, tap: back}
    - {t: 2.0, axis: right_y, ramp_to: 0.4, over: 0.5}
    - {t: 11.0, axis: right_y, ramp_to: 0.0, over: 0.5}
    - {t: 12.0, tap: back}
expect:
  - no_fall: {}
  - distance: {min_m: 1.4, direction_deg: 0}
  - signal: {signal: z_m, stat: final, max: 0.26, name: reached_the_bottom}
  - signal: {signal: pitch_deg, stat: max, max: 6, name: body_kept_level}
  - signal: {signal: pitch_deg, stat: min, min: -6, name: body_kept_level_min}
  - max_tilt: {max_deg: 8}
