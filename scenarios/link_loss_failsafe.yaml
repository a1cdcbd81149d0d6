# The gamepad link drops during a trot: after 0.5 s without messages the robot holds its pose
# (stops walking), after 2 s it lowers its body.
name: link_loss_failsafe
description: Trot forward; the radio link is lost at 4 s and never returns; the failsafe stops the walk and lowers the body.
model: ../models/hyperdog.urdf
seed: 9
duration_s: 10.0
initial:
  drop_m: 0.002
gamepad:
  events:
    - {t: 0.5, tap: start}
    - {t: 1.0, tap: y}
    - {t: 1.5, tap: back}
    - {t: 2.0, axis: right_y, ramp_to: 0.4, over: 0.5}
  link_loss:
    - {from_s: 4.0, to_s: 10.0}
expect:
  - no_fall: {}
  - event: {event: link_hold, within_s: 0.6, after: link_loss}
  - event: {event: stopped, within_s: 1.5, after: link_loss}
  - event: {event: link_lost, within_s: 2.2, after: link_loss}
  - distance: {max_m: 0.05, from_s: 5.5, name: stays_stopped}
  - height: {max_m: 0.16, from_s: 8.0, name: lowered}
  - max_tilt: {max_deg: 8}
