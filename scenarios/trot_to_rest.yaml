# Short-swing trot forward, then the stick centred while it trots on: trotting in place takes
# over mid-stride (gait.rest_touchdowns), with swings already in the air.
name: trot_to_rest
description: Short-swing trot forward at 40 % stick for 4 s, then the stick centred and 5 s of trotting in place (gait.rest_touchdowns); the swings in the air at the switch land as they began.
model: ../models/hyperdog.urdf
seed: 1
duration_s: 12
initial:
  drop_m: 0.002
gamepad:
  events:
    - {t: 0.5, tap: start}
    - {t: 1.0, tap: y}
    - {t: 1.5, tap: back}
    - {t: 2.0, axis: right_y, ramp_to: 0.4, over: 0.5}
    - {t: 6.0, axis: right_y, ramp_to: 0.0, over: 0.5}
    - {t: 11.5, tap: back}
controller:
  params: {gait.rest_touchdowns: true}
expect:
  - no_fall: {}
  - max_tilt: {max_deg: 8}
  - max_servo_current: {max_A: 9.0}   # seeds 1..20: 7.4-8.0 A; restarting the swings in the air: 10.0-10.7 A
  - max_stance_slip: {max_m: 0.045}   # seeds 1..20: 31-39 mm; restarted swings: 44-56 mm
  - distance: {name: creep, max_m: 0.02, from_s: 7.5, to_s: 11.5}   # 5 mm/s; seeds 1..20: 2.8-8.5 mm
