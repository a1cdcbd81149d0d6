# Short-swing trot up a 18 deg ramp at 30 % stick with the IMU levelling on (the climbing
# touchdowns land the swings matched once the ground climbs more than 12 deg). The speed bound
# is a fraction of the commanded 0.125 m/s (stick 0.3: 0.075 m stride over the 0.6 s stance)
# over [5, 13] s, the ramp's foot included.
name: slope_level_18_up_slow
description: Short-swing trot up an 18 deg ramp at 30 % stick with the IMU levelling on; at least 80 % of the commanded speed.
model: ../models/hyperdog.urdf
seed: 7
duration_s: 14.0
initial:
  drop_m: 0.002
terrain:
  pieces:
    - slope: {angle_deg: 18, start_x_m: 0.3, length_m: 2.0, width_m: 1.5, plateau_m: 1.0, name: ramp}
gamepad:
  events:
    - {t: 0.5, tap: start}
    - {t: 1.0, tap: y}
    - {t: 1.5, tap: back}
    - {t: 2.0, axis: right_y, ramp_to: 0.3, over: 0.5}
    - {t: 13.0, axis: right_y, ramp_to: 0.0, over: 0.5}
expect:
  - no_fall: {}
  - distance: {min_m: 0.8, direction_deg: 0, from_s: 5.0, to_s: 13.0, name: speed}  # 0.8 x 0.125 m/s x 8 s
  - signal: {signal: pitch_deg, stat: max, max: 18, from_s: 5.0, to_s: 13.0, name: levelled_max}
  - signal: {signal: pitch_deg, stat: min, min: -18, from_s: 5.0, to_s: 13.0, name: levelled_min}
  - heading_change: {min_deg: -15, max_deg: 15}
