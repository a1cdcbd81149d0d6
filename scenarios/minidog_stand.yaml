# The bundled third-party model (models/minidog/minidog.urdf: no <twin> element, so the generic
# path): dropped from 3 cm onto its four sphere feet, its twelve joints held by the joint-space
# PD. The feet are the default rule's (links named *foot*: FR_foot, FL_foot, RR_foot, RL_foot),
# not the imu_link and the shoulder cylinders that also end the link tree with collision geometry.
name: minidog_stand
description: The minidog (a generic URDF without <twin>) drops 3 cm onto its sphere feet and holds its stance with the joint-space PD.
model: ../models/minidog/minidog.urdf
seed: 1
duration_s: 5.0
initial:
  drop_m: 0.03
  joints_deg:
    "*_thigh_joint": 45
    "*_calf_joint": -85
hold:
  kp: 100
  kd: 0.5
telemetry:
  rate_Hz: 100
expect:
  - no_fall: {}
  - event: {event: standing, within_s: 1.0}
  - height: {min_m: 0.22, max_m: 0.228, from_s: 1}
  - distance: {max_m: 0.005, from_s: 1}
  - max_tilt: {max_deg: 2.5}
  - max_tracking_error: {max_deg: 2, from_s: 1}
  - max_stance_slip: {max_m: 0.002}
  - signal: {signal: link_z_m, link: FR_foot, stat: max, max: 0.02, from_s: 1, name: front_right_foot_down}
