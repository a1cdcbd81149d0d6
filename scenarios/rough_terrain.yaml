# Procedural rough ground (value noise, +-15 mm) under a short-swing trot.
name: rough_terrain
description: Short-swing trot forward over seeded rough ground with 15 mm amplitude and 0.3 m wavelength.
model: ../models/hyperdog.urdf
seed: 13
duration_s: 10.0
initial:
  drop_m: 0.005
terrain:
  pieces:
    - rough: {amplitude_m: 0.015, wavelength_m: 0.3, cell_m: 0.04, size_m: [4, 2], origin_m: [-1, -1, 0], seed: 7}
gamepad:
  events:
    - {t: 0.5, tap: start}
    - {t: 1.0, tap: y}
    - {t: 1.5, tap: back}
    - {t: 2.0, axis: right_y, ramp_to: 0.4, over: 0.5}
    - {t: 8.0, axis: right_y, ramp_to: 0.0, over: 0.5}
    - {t: 9.0, tap: back}
expect:
  - no_fall: {}
  - distance: {min_m: 0.8, direction_deg: 0}
  - max_tilt: {max_deg: 8}
  - height: {min_m: 0.2, max_m: 0.28, name: body_height_above_the_ground}
  - heading_change: {min_deg: -10, max_deg: 10}
