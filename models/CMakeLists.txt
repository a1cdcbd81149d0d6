# models/: the robot description (data) and the tools that generate files from it.

# Visual mesh generator (std only): hyperdog_mesh_gen <out_dir> writes models/meshes/*.obj.
add_executable(hyperdog_mesh_gen tools/mesh_gen.cpp)

# Regenerate the committed meshes in the source tree (run after changing mesh_gen.cpp).
add_custom_target(hyperdog_meshes_update
  COMMAND hyperdog_mesh_gen ${CMAKE_CURRENT_SOURCE_DIR}/meshes
  COMMENT "Regenerating models/meshes/*.obj"
  VERBATIM)

# The committed meshes must equal a fresh run of the generator (written into the build tree).
add_test(NAME model.meshes_up_to_date
  COMMAND ${CMAKE_COMMAND}
    -DGENERATOR=$<TARGET_FILE:hyperdog_mesh_gen>
    -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/meshes
    -DCOMMITTED_DIR=${CMAKE_CURRENT_SOURCE_DIR}/meshes
    -P ${CMAKE_CURRENT_SOURCE_DIR}/tools/compare_meshes.cmake)

# The bundled third-party model's meshes (std only): minidog_mesh_gen <out_dir> writes
# models/minidog/meshes/*.dae and *.stl; the same update target and up-to-date test.
add_executable(minidog_mesh_gen tools/minidog_mesh_gen.cpp)
add_custom_target(minidog_meshes_update
  COMMAND minidog_mesh_gen ${CMAKE_CURRENT_SOURCE_DIR}/minidog/meshes
  COMMENT "Regenerating models/minidog/meshes/*.dae, *.stl"
  VERBATIM)
add_test(NAME model.minidog_meshes_up_to_date
  COMMAND ${CMAKE_COMMAND}
    -DGENERATOR=$<TARGET_FILE:minidog_mesh_gen>
    -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/minidog_meshes
    -DCOMMITTED_DIR=${CMAKE_CURRENT_SOURCE_DIR}/minidog/meshes
    "-DPATTERNS=*.dae;*.stl"
    -DUPDATE_TARGET=minidog_meshes_update
    -P ${CMAKE_CURRENT_SOURCE_DIR}/tools/compare_meshes.cmake)
