# Short-swing trot from a plateau down a 20 deg ramp onto flat ground, with the ground-following
# levelling: the correction follows the slope under the paws and is handed back to the IMU
# integrator as the slope ends at the ramp's foot (without it the correction still holds the
# ramp's pose there: the front knees stall and the body rolls past the tilt bound). The stick is
# held to 11 s: at the commanded 0.167 m/s, the descending touchdowns' pace, the body reaches
# the flat by then (linear landings slid down at 155 % of the command).
name: slope_20_down
description: Short-swing trot from a plateau down a 20 deg ramp onto flat ground.
model: ../models/hyperdog.urdf
seed: 2
duration_s: 13.0
initial:
  drop_m: 0.002
terrain:
  pieces:
    - slope: {angle_deg: 20, start_x_m: 0.35, length_m: 1.2, width_m: 1.5, plateau_m: 1.0, down: true, name: ramp}
gamepad:
  events:
    - {t: 0.5, tap: start}
    - {t: 1.0, tap: y}
    - {t: 1.5, tap: back}
    - {t: 2.0, axis: right_y, ramp_to: 0.4, over: 0.5}
    - {t: 11.0, axis: right_y, ramp_to: 0.0, over: 0.5}
    - {t: 12.0, tap: back}
controller:
  params: {feedback.level_ground_enabled: true}
expect:
  - no_fall: {}
  - distance: {min_m: 1.4, direction_deg: 0}
  - signal: {signal: z_m, stat: final, max: 0.28, name: reached_the_bottom}
  - signal: {signal: pitch_deg, stat: max, max: 8, name: body_kept_level}
  - max_tilt: {max_deg: 10}
