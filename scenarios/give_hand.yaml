# "Give hand" (A): the body shifts back and left, the front-right paw lifts and follows the right stick.
name: give_hand
description: Give-hand gait; the front-right paw lifts, moves with the right stick up and to the side, and comes back down.
model: ../models/hyperdog.urdf
seed: 7
duration_s: 9.0
initial:
  drop_m: 0.002
gamepad:
  events:
    - {t: 0.5, tap: start}
    - {t: 1.0, tap: a}
    - {t: 1.5, tap: back}                  # the paw lifts
    - {t: 3.0, axis: right_y, ramp_to: 0.6, over: 0.5}
    - {t: 4.0, axis: right_x, ramp_to: -0.6, over: 0.5}
    - {t: 5.5, axis: right_y, ramp_to: 0.0, over: 0.5}
    - {t: 5.5, axis: right_x, ramp_to: 0.0, over: 0.5}
    - {t: 6.5, tap: back}                  # the paw comes down
expect:
  - no_fall: {}
  - signal: {signal: link_z_m, link: FR_paw_link, stat: max, min: 0.07, name: paw_lifted}
  - signal: {signal: link_z_m, link: FR_paw_link, stat: final, max: 0.03, name: paw_back_down}
  - signal: {signal: link_z_m, link: BL_paw_link, stat: max, max: 0.03, name: other_paws_down}
  - distance: {max_m: 0.03, from_s: 8}
  - max_tilt: {max_deg: 6}
