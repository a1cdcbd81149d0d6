# Short-swing trot in place (stick centred) for 7 s: no creep (under 5 mm/s), heading held.
name: trot_in_place_no_creep
description: Short-swing trot with the stick centred for 7 s, velocity loop and touchdown matching on; the body stays in place (creep under 5 mm/s over 6 s) and holds its heading.
model: ../models/hyperdog.urdf
seed: 22
duration_s: 10.0
initial:
  drop_m: 0.002
gamepad:
  events:
    - {t: 0.5, tap: start}
    - {t: 1.0, tap: y}
    - {t: 1.5, tap: back}
controller:
  params: {velocity.enabled: true, gait.touchdown_matching: true}
expect:
  - no_fall: {}
  - distance: {name: creep, max_m: 0.03, from_s: 3.0, to_s: 9.0}
  - heading_drift: {max_deg: 4, from_s: 2.0, to_s: 9.0}
  - max_tilt: {max_deg: 6}
