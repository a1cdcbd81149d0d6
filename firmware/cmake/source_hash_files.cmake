# The files whose contents make the firmware build's source hash (firmware_source_sha256()):
# the firmware's and the controller's sources, relative to the repository root. The model
# parameters header the host build generates is hashed with them (as
# generated/hyperdog/model/model_params.hpp). The one list: the twin's build info and any
# check of a cross-built image take it from here.
set(HYPERDOG_FIRMWARE_HASH_GLOBS
  controller/include/*.hpp
  controller/src/*.cpp
  controller/src/*.hpp
  firmware/include/*.hpp
  firmware/src/*.cpp
  firmware/src/*.hpp
  firmware/hal/*.cpp
  firmware/hal/*.hpp
  firmware/hal/*.ld)
