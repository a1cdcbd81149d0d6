# A parameter set no bundled image is built with (tests/firmware/image_params_check.cmake).
gait: {trot_cycle_us: 900000}
