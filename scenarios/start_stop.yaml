# Transitions: start, walk on with the stick centred (stepping in place), walk forward, stop, walk off, stand down.
name: start_stop
description: Start (stand up), trot in place, forward, stop walking, start again, stop, and deactivate (Start again).
model: ../models/hyperdog.urdf
seed: 8
duration_s: 12.0
initial:
  drop_m: 0.002
gamepad:
  events:
    - {t: 0.5, tap: start}
    - {t: 1.0, tap: y}
    - {t: 1.5, tap: back}                  # walking in place
    - {t: 3.0, axis: right_y, ramp_to: 0.4, over: 0.3}
    - {t: 5.0, axis: right_y, ramp_to: 0.0, over: 0.3}
    - {t: 5.5, tap: back}                  # stop
    - {t: 7.0, tap: back}                  # again
    - {t: 7.5, axis: right_y, ramp_to: 0.4, over: 0.3}
    - {t: 9.0, axis: right_y, ramp_to: 0.0, over: 0.3}
    - {t: 9.3, tap: back}
    - {t: 11.0, tap: start}                # inactive
expect:
  - no_fall: {}
  - event: {event: walking, within_s: 0.5, after: 1.5, name: starts_walking}
  - event: {event: stopped, within_s: 1.5, after: 5.5, name: stops}
  - distance: {max_m: 0.01, from_s: 6.5, to_s: 7.0, name: stands_still}
  - distance: {min_m: 0.45, max_m: 0.8, direction_deg: 0}
  - event: {event: not_walking, within_s: 1.0, after: 9.3, name: walk_off}
  - event: {event: stopped, within_s: 1.5, after: 9.3, name: stops_again}
  - max_tilt: {max_deg: 8}
