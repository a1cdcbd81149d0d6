# The gamepad link drops while the robot trots up a 10 deg ramp: after 2 s without messages
# the body is lowered and levelled to gravity (not left pitched with the slope), at the
# lowest height from failsafe.link_lost_height_m up at which every leg reaches its paw.
name: link_loss_slope_10
description: Short-swing trot up a 10 deg ramp; the link is lost at 5 s; the body settles level to gravity, lowered.
model: ../models/hyperdog.urdf
seed: 25
duration_s: 12.0
initial:
  drop_m: 0.002
terrain:
  pieces:
    - slope: {angle_deg: 10, start_x_m: 0.3, length_m: 2.0, width_m: 1.5, plateau_m: 1.0, name: ramp}
gamepad:
  events:
    - {t: 0.5, tap: start}
    - {t: 1.0, tap: y}
    - {t: 1.5, tap: back}
    - {t: 2.0, axis: right_y, ramp_to: 0.4, over: 0.5}
  link_loss:
    - {from_s: 5.0, to_s: 12.0}
expect:
  - no_fall: {}
  - event: {event: link_lost, within_s: 2.2, after: link_loss}
  - signal: {signal: pitch_deg, stat: mean, min: -2, max: 2, from_s: 10.0, name: level_to_gravity}
  - signal: {signal: roll_deg, stat: mean, min: -2, max: 2, from_s: 10.0, name: level_roll}
  - max_tilt: {max_deg: 12}
