# sim/model/: model-file parsers (generic URDF, the <twin> element) and the model loaded once.
# All report ModelError. May depend on: controller/'s robot layout header, urdfdom, tinyxml2,
# assimp, Eigen.
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
find_package(tinyxml2 REQUIRED)
find_package(assimp REQUIRED)

# <twin> extension element (tinyxml2) -> TwinSpec: servo, paw, battery, sensor, leg, gait data.
add_library(hyperdog_twin_spec STATIC twin_spec.cpp)
target_include_directories(hyperdog_twin_spec PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hyperdog_twin_spec PUBLIC hyperdog_controller PRIVATE tinyxml2::tinyxml2)

# URDF -> ModelSpec (urdfdom + tinyxml2) and mesh files (assimp).
add_library(hyperdog_urdf STATIC urdf_model.cpp mesh.cpp)
target_include_directories(hyperdog_urdf PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hyperdog_urdf PUBLIC Eigen3::Eigen PRIVATE PkgConfig::URDFDOM tinyxml2::tinyxml2 assimp::assimp)

# The model file read once: ModelSpec + TwinSpec from the same text; the feet rules over both.
add_library(hyperdog_model STATIC loaded_model.cpp feet.cpp)
target_link_libraries(hyperdog_model PUBLIC hyperdog_urdf hyperdog_twin_spec hyperdog_sha256)

# SHA-256 of text and files (provenance: model file, parameter set, firmware build).
add_library(hyperdog_sha256 STATIC sha256.cpp)
target_include_directories(hyperdog_sha256 PUBLIC ${PROJECT_SOURCE_DIR})
