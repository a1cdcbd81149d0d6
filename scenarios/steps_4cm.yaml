# Stairs: three 4 cm steps with 30 cm treads, climbed with the short-swing trot and a 60 mm swing height.
# The stick is held for 16 s, time enough for a robot stubbing a paw on a riser to climb on;
# the 3 m landing is long enough for one that climbs without stalling to stay on it to the end
# (at 0.167 m/s it walks about 2.5 m). The eased swing (`gait.swing_ease`) lifts each paw before
# it moves forward and sets it down nearly vertically, so a paw that lifts off at a riser's foot
# or lands just past its edge does not strike it: the three steps are climbed without stalling,
# by 12 s (linear swings stub the front paws on the first riser and reach the top at 12.2-17 s
# or not at all).
name: steps_4cm
description: Short-swing trot up three 4 cm steps (30 cm run) onto a landing.
model: ../models/hyperdog.urdf
seed: 12
duration_s: 20.0
initial:
  drop_m: 0.002
terrain:
  pieces:
    - steps: {rise_m: 0.04, run_m: 0.3, count: 3, start_x_m: 0.35, width_m: 1.5, top_m: 3.0}
gamepad:
  events:
    - {t: 0.5, tap: start}
    - {t: 1.0, tap: y}
    - {t: 1.2, axis: dpad_y, value: 1}
    - {t: 1.25, axis: dpad_y, value: 0}
    - {t: 1.5, tap: back}
    - {t: 2.0, axis: right_y, ramp_to: 0.4, over: 0.5}
    - {t: 18.0, axis: right_y, ramp_to: 0.0, over: 0.5}
    - {t: 19.0, tap: back}
controller:
  params: {gait.swing_ease: 1.0}
expect:
  - no_fall: {}
  - signal: {signal: z_m, stat: final, min: 0.35, name: climbed_three_steps}  # +0.12 m
  - signal: {signal: z_m, stat: max, min: 0.35, to_s: 12.0, name: climbed_without_stalling}
  - distance: {min_m: 1.0, direction_deg: 0}
  - max_tilt: {max_deg: 14}
  - heading_change: {min_deg: -20, max_deg: 20}
