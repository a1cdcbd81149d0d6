# Short-swing trot turning on the spot (right-stick click: rotation mode) at 60 % stick for 5 s, then stop.
name: trot_turn_on_spot
description: "Short-swing trot turning on the spot (right-stick click: rotation mode) at 60 % stick for 5 s, then stop."
model: ../models/hyperdog.urdf
seed: 4
duration_s: 10.5
initial:
  drop_m: 0.002
gamepad:
  events:
    - {t: 0.5, tap: start}
    - {t: 1.0, tap: y}
    - {t: 1.2, tap: right_stick}        # side-walk mode: rotation
    - {t: 1.5, tap: back}
    - {t: 2.0, axis: right_x, ramp_to: -0.6, over: 0.5}
    - {t: 7.5, axis: right_x, ramp_to: 0.0, over: 0.5}
    - {t: 8.5, tap: back}
expect:
  - no_fall: {}
  - heading_change: {min_deg: 130, max_deg: 190}
  - distance: {max_m: 0.15, name: stays_on_the_spot}
  - max_tilt: {max_deg: 8}
  - max_stance_slip: {max_m: 0.065}   # per controller stance (linear swings): seeds 1..20 reach 0.055
  - event: {event: stopped, within_s: 1.5, after: 8.5}
