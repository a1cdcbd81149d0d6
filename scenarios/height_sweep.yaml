# Body height from the d-pad: up to the top of the range, down to the bottom, back to 220 mm.
name: height_sweep
description: Stand up, raise the body to the 250 mm command limit, lower it to the 90 mm limit (the legs reach about 130 mm), return to 220 mm.
model: ../models/hyperdog.urdf
seed: 2
duration_s: 10.0
initial:
  drop_m: 0.002
gamepad:
  events:
    - {t: 0.5, tap: start}
    - {t: 1.0, axis: dpad_y, value: 1}      # +5 mm per message
    - {t: 2.0, axis: dpad_y, value: 0}
    - {t: 3.0, axis: dpad_y, value: -1}     # -5 mm per message
    - {t: 5.5, axis: dpad_y, value: 0}
    - {t: 7.0, axis: dpad_y, value: 1}
    - {t: 8.3, axis: dpad_y, value: 0}
expect:
  - no_fall: {}
  - signal: {signal: height_m, stat: max, min: 0.265, name: raised_to_top}
  - signal: {signal: height_m, stat: min, max: 0.15, name: lowered_to_bottom}
  - height: {min_m: 0.232, max_m: 0.245, from_s: 9.0, name: back_at_default}
  - max_tilt: {max_deg: 8}
  - distance: {max_m: 0.03}
