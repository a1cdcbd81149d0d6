# Roll, pitch and yaw of the body with the paws on the ground, from the left stick and the triggers.
name: attitude_sweep
description: Standing, roll to +-22 deg (left stick x), pitch to +-20 deg (left stick y), yaw to +-25 deg (LT, RT), each held 1 s.
model: ../models/hyperdog.urdf
seed: 3
duration_s: 12.0
initial:
  drop_m: 0.002
gamepad:
  events:
    - {t: 0.5, tap: start}
    - {t: 1.5, axis: left_x, ramp_to: -0.5, over: 0.5}    # roll = -axis x 45 deg -> +22.5
    - {t: 2.5, axis: left_x, ramp_to: 0.5, over: 1.0}     # -22.5
    - {t: 4.0, axis: left_x, ramp_to: 0.0, over: 0.5}
    - {t: 4.5, axis: left_y, ramp_to: 0.5, over: 0.5}     # pitch = axis x 40 deg -> +20
    - {t: 5.5, axis: left_y, ramp_to: -0.5, over: 1.0}    # -20
    - {t: 7.0, axis: left_y, ramp_to: 0.0, over: 0.5}
    - {t: 7.5, axis: rt, ramp_to: 0.0, over: 0.5}         # yaw = (lt - rt) / 2 x 50 deg -> +25
    - {t: 8.5, axis: rt, ramp_to: 1.0, over: 0.5}
    - {t: 9.0, axis: lt, ramp_to: 0.0, over: 0.5}         # -25
    - {t: 10.0, axis: lt, ramp_to: 1.0, over: 0.5}
expect:
  - no_fall: {}
  - signal: {signal: roll_deg, stat: max, min: 20, max: 25, name: rolls_left}
  - signal: {signal: roll_deg, stat: min, min: -25, max: -20, name: rolls_right}
  - signal: {signal: pitch_deg, stat: max, min: 18, max: 23, from_s: 4.5, to_s: 7.5, name: pitches_down}
  - signal: {signal: pitch_deg, stat: min, min: -23, max: -18, from_s: 4.5, to_s: 7.5, name: pitches_up}
  - signal: {signal: yaw_deg, stat: max, min: 22, max: 30, name: yaws_left}
  - signal: {signal: yaw_deg, stat: min, min: -30, max: -22, name: yaws_right}
  - distance: {max_m: 0.05, name: paws_stay}
  - max_stance_slip: {max_m: 0.25}   # no swing: the whole run is one stance, every sweep's travel of the contact points
