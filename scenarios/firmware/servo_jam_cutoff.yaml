# A knee servo jams while the robot stands, then the body is raised: the jammed servo's motor
# stalls at its stall current until the firmware's thermal protection cuts the channel off.
# Firmware in the loop only (scenarios/README.md, "Firmware in the loop (firmware/)").
name: servo_jam_cutoff
description: Stand, the front-right knee servo jams at 2 s, the d-pad raises the body at 2.5 s; the stalled servo is cut off by the firmware's thermal model within its stall time and draws nothing after.
model: ../../models/hyperdog.urdf
seed: 1
duration_s: 16.0
initial:
  drop_m: 0.002
gamepad:
  events:
    - {t: 0.5, tap: start}
    - {t: 2.5, axis: dpad_y, value: 1}      # +5 mm per message
    - {t: 2.8, axis: dpad_y, value: 0}
disturbances:
  - servo_fault: {t: 2.0, servo: FR_lower_joint, mode: stuck}
expect:
  - no_fall: {}
  - max_servo_current: {max_A: 2.5, from_s: 13.0, name: stall_cut_off}
