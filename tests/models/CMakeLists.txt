# tests/models/: checks models/hyperdog.urdf against models/README.md and the spec, with
# urdfdom (the parser the twin uses), assimp (meshes), tinyxml2 (the <twin> element) and
# Eigen (principal moments). Independent of any project code.
find_package(urdfdom CONFIG REQUIRED)
find_package(assimp CONFIG REQUIRED)
find_package(tinyxml2 CONFIG REQUIRED)
find_package(Eigen3 3.4 CONFIG REQUIRED)

add_executable(hyperdog_urdf_test hyperdog_urdf_test.cpp)
target_compile_definitions(hyperdog_urdf_test PRIVATE HYPERDOG_MODEL_DIR="${HYPERDOG_MODEL_DIR}")
target_link_libraries(hyperdog_urdf_test PRIVATE
  urdfdom::urdfdom_model assimp::assimp tinyxml2::tinyxml2 Eigen3::Eigen GTest::gtest_main)

# Test names start with "model." so `ctest -R model` selects them.
gtest_discover_tests(hyperdog_urdf_test TEST_PREFIX "model.")

# models/minidog/minidog.urdf, the bundled third-party model: masses and inertias against its
# collision primitives, meshes (Collada, STL) placed with their transforms against them.
add_executable(minidog_urdf_test minidog_urdf_test.cpp)
target_compile_definitions(minidog_urdf_test PRIVATE HYPERDOG_MODEL_DIR="${HYPERDOG_MODEL_DIR}")
target_link_libraries(minidog_urdf_test PRIVATE
  urdfdom::urdfdom_model assimp::assimp tinyxml2::tinyxml2 Eigen3::Eigen GTest::gtest_main)
gtest_discover_tests(minidog_urdf_test TEST_PREFIX "model.")
