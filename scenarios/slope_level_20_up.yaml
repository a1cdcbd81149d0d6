# Short-swing trot up a 20 deg ramp with the IMU levelling on. The reach-aware levelling keeps
# the legs' stride within reach; the speed bound is a fraction of the commanded 0.167 m/s
# (stick 0.4: 0.1 m stride over the 0.6 s stance) over [4, 11] s on the ramp.
# The climbing touchdowns (gait.climb_matching, on by default) land the swings matched on the ramp, the
# climbing swings (gait.climb_ease) ease the linear ones at the ramp's foot, below the 12 deg switch;
# The velocity loop trims the stride up to 45 % over the stick's where the ramp slows the body,
# yielding to the levelling's reach (velocity.yield_reach) and not to the slope itself
# (velocity.slope_yield_up off; controller/README.md, "Velocity loop"): seeds 1..20 0.82-0.87
# (without the loop 0.70-0.83, slowest at the ramp's foot).
name: slope_level_20_up
description: Short-swing trot up a 20 deg ramp with the IMU levelling on and the velocity loop; at least 80 % of the commanded speed on the ramp.
model: ../models/hyperdog.urdf
seed: 11
duration_s: 12.0
initial:
  drop_m: 0.002
terrain:
  pieces:
    - slope: {angle_deg: 20, start_x_m: 0.3, length_m: 2.0, width_m: 1.5, plateau_m: 1.0, name: ramp}
gamepad:
  events:
    - {t: 0.5, tap: start}
    - {t: 1.0, tap: y}
    - {t: 1.5, tap: back}
    - {t: 2.0, axis: right_y, ramp_to: 0.4, over: 0.5}
    - {t: 11.0, axis: right_y, ramp_to: 0.0, over: 0.5}
controller:
  params: {velocity.enabled: true, velocity.yield_reach: true, velocity.slope_yield_up: false, velocity.max_trim_ratio: 0.45}
expect:
  - no_fall: {}
  - distance: {min_m: 0.933, direction_deg: 0, from_s: 4.0, to_s: 11.0, name: speed}  # 0.8 x 0.1667 m/s x 7 s
  - signal: {signal: pitch_deg, stat: max, max: 20, from_s: 4.0, to_s: 11.0, name: levelled_max}
  - signal: {signal: pitch_deg, stat: min, min: -20, from_s: 4.0, to_s: 11.0, name: levelled_min}
  - heading_change: {min_deg: -15, max_deg: 15}
