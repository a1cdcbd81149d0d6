# slope_20_down with the servos' PWM frame at a phase its seed draws (the robot's PCA9685 runs
# from its own oscillator, so the frame's phase to the gait is arbitrary; seed 2 draws 14 ms)
# and the gait frame hold: each 20 ms frame carries the same held gait output whatever the
# phase. Without the hold this phase samples the swings elsewhere and the body rolls past the
# tilt bound at the ramp's foot (11.8 deg).
name: slope_20_down_any_pwm_phase
description: Short-swing trot down a 20 deg ramp at a drawn PWM frame phase, with the gait frame hold.
model: ../../models/hyperdog.urdf
seed: 2
duration_s: 12.0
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
    - {t: 10.0, axis: right_y, ramp_to: 0.0, over: 0.5}
    - {t: 11.0, tap: back}
randomize:
  pwm_phase_ms: [0, 19]
controller:
  params: {feedback.level_ground_enabled: true, gait.frame_hold_us: 20000}
expect:
  - no_fall: {}
  - distance: {min_m: 1.4, direction_deg: 0}
  - signal: {signal: z_m, stat: final, max: 0.28, name: reached_the_bottom}
  - signal: {signal: pitch_deg, stat: max, max: 8, name: body_kept_level}
  - max_tilt: {max_deg: 10}
