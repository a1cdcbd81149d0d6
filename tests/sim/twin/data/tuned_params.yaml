# A parameter file for generated_params_test: one value of each type, a servo channel and a
# model-derived value changed.
control_period_us: 2000
gait:
  trot_cycle_us: 900000
  balance_shift_x_m: 0.01
feedback:
  attitude_enabled: false
  attitude_gain_per_s: 1.5
servo:
  BL_knee: {center_us: 1490, direction: -1}
