# Seed of the scenario fuzzer: tests/sim/scenario/data/terrain/terrain_demo.yaml (every terrain
# piece once) with its paths relative to scenarios/, where the fuzzer anchors its input, and a
# CSV heightfield.
name: terrain_demo
description: The robot stands for 2 s among a ramp, stairs, a curb, a heightfield and rough ground.
model: ../models/hyperdog.urdf
duration_s: 2.0
initial:
  drop_m: 0.002
  joints_deg:
    "*_upper_joint": -45
    "*_lower_joint": 90
hold:
  kp: 100
  kd: 1.0
terrain:
  ground: {friction: 0.9}
  pieces:
    - slope: {angle_deg: 10, start_x_m: 0.5, length_m: 1.0, width_m: 0.8, plateau_m: 0.6, name: ramp}
    - steps: {rise_m: 0.04, run_m: 0.25, count: 3, start_x_m: 0.4, center_y_m: -1.0, width_m: 0.8, top_m: 0.6}
    - box: {size_m: [0.08, 0.6, 0.03], position_m: [0.3, 0.9, 0.015], name: curb}
    - heightfield: {file: ../tests/sim/scenario/data/terrain/asym8.png, cell_m: 0.2, height_m: 0.1, origin_m: [-0.9, 0.7, 0]}
    - heightfield: {file: ../tests/sim/scenario/data/terrain/heights.csv, cell_m: 0.1, origin_m: [2.0, 2.0, 0], name: csv}
    - rough: {amplitude_m: 0.03, cell_m: 0.04, size_m: [1.2, 1.0], origin_m: [-1.8, -0.5, 0], wavelength_m: 0.25, edge_m: 0.1, seed: 3}
