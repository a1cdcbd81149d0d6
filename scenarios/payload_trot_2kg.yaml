# A 2 kg payload strapped on the body, 3 cm behind the centre and 6 cm up.
name: payload_trot_2kg
description: Short-swing trot forward with a 2 kg payload on the body; the servos carry 40 % more weight.
model: ../models/hyperdog.urdf
seed: 16
duration_s: 10.0
initial:
  drop_m: 0.002
gamepad:
  events:
    - {t: 0.5, tap: start}
    - {t: 1.0, tap: y}
    - {t: 1.5, tap: back}
    - {t: 2.0, axis: right_y, ramp_to: 0.4, over: 0.5}
    - {t: 8.0, axis: right_y, ramp_to: 0.0, over: 0.5}
    - {t: 9.0, tap: back}
disturbances:
  - payload: {mass_kg: 2.0, offset_m: [-0.03, 0.0, 0.06]}
expect:
  - no_fall: {}
  - distance: {min_m: 0.8, direction_deg: 0}
  - height: {min_m: 0.2, max_m: 0.25}
  - max_tilt: {max_deg: 8}
  - max_servo_current: {max_A: 10.0}
