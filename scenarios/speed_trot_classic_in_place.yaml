# Trot (gait 1, 50 % duty) in place (stick centred) for 7 s: no creep (under 2 cm over 6 s, 3.3 mm/s), heading held.
name: speed_trot_classic_in_place
description: Trot gait type 1 (50 % duty) with the stick centred for 7 s; the velocity loop holds the body in place (creep under 2 cm over 6 s) and its heading.
model: ../models/hyperdog.urdf
seed: 23
duration_s: 10.0
initial:
  drop_m: 0.002
gamepad:
  events:
    - {t: 0.5, tap: start}
    - {t: 1.0, tap: b}
    - {t: 1.5, tap: back}
controller:
  params: {velocity.enabled: true, gait.rest_touchdowns: true}
expect:
  - no_fall: {}
  - distance: {name: creep, max_m: 0.02, from_s: 3.0, to_s: 9.0}
  - heading_drift: {max_deg: 5, from_s: 2.0, to_s: 9.0}
  - max_tilt: {max_deg: 12}
