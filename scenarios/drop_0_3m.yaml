# A 0.3 m drop onto the paws with the controller standing: the spring paws take the impact.
name: drop_0_3m
description: Robot released with its paws 0.3 m above the ground, the controller active and standing; it lands on its paws and stands.
model: ../models/hyperdog.urdf
seed: 10
duration_s: 4.0
initial:
  drop_m: 0.3
gamepad:
  events:
    - {t: 0.0, tap: start}
expect:
  - no_fall: {}
  - max_paw_compression: {max_m: 0.0105}
  - signal: {signal: link_z_m, link: FR_paw_link, stat: min, max: 0.03, name: lands_on_paws}
  - event: {event: standing, within_s: 1.5}
  - height: {min_m: 0.23, max_m: 0.25, from_s: 2}
  - max_tilt: {max_deg: 10}
