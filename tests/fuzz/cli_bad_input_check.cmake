# The findings of the fuzzers that need the whole `hyperdog` command, replayed: each input must
# end in exit code 2 with a message naming the file, never a crash (SIGSEGV, SIGABRT).
#   cmake -DHYPERDOG=<bin> -DWORK_DIR=<dir> -DMODEL=<models/hyperdog.urdf> -P cli_bad_input_check.cmake
cmake_minimum_required(VERSION 3.25)
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR}/scenarios ${WORK_DIR}/meshes)
string(REPEAT "a" 300 long)  # one path component longer than NAME_MAX (255)

set(inertial [[<inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>]])
file(WRITE ${WORK_DIR}/printf.urdf "<robot name=\"r\">\n<link name=\"base\"><inertial><mass value=\"%s%s%n\"/>"
  "<inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial></link>\n</robot>\n")
file(WRITE ${WORK_DIR}/long_package_mesh.urdf "<robot name=\"r\">\n<link name=\"base\">${inertial}"
  "<visual><geometry><mesh filename=\"package://x/${long}.stl\"/></geometry></visual></link>\n</robot>\n")
file(WRITE ${WORK_DIR}/long_mesh.urdf "<robot name=\"r\">\n<link name=\"base\">${inertial}"
  "<visual><geometry><mesh filename=\"meshes/${long}.stl\"/></geometry></visual></link>\n</robot>\n")
file(WRITE ${WORK_DIR}/scenarios/long_model.yaml "model: ${long}.urdf\nduration_s: 1\n")
file(WRITE ${WORK_DIR}/scenarios/long_heightfield.yaml "model: ${MODEL}\nduration_s: 1\nterrain:\n  pieces:\n"
  "    - heightfield: {file: ${long}.csv, cell_m: 0.1}\n")
file(WRITE ${WORK_DIR}/scenarios/printf_model.yaml "model: ../printf.urdf\nduration_s: 0.01\n")
file(MAKE_DIRECTORY ${WORK_DIR}/suite ${WORK_DIR}/shard)
# A number nlohmann-json cannot hold (found by the suite_json fuzzer).
file(COPY ${CMAKE_CURRENT_LIST_DIR}/regressions/suite_json/number_overflow.json DESTINATION ${WORK_DIR}/shard)
file(RENAME ${WORK_DIR}/shard/number_overflow.json ${WORK_DIR}/shard/suite.json)
file(WRITE ${WORK_DIR}/suite/long_name.yaml "name: ${long}\nmodel: ${MODEL}\nduration_s: 0.01\n")

# check(<expected text> <command...>): exit code 2 and the text on stderr or stdout.
function(check expected)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  string(FIND "${out}${err}" "${expected}" at)
  if(NOT code STREQUAL "2" OR at EQUAL -1)
    message(FATAL_ERROR "${ARGN}\n  exit ${code}, expected 2 and '${expected}'\n  stdout: ${out}\n  stderr: ${err}")
  endif()
  message(STATUS "exit 2: ${expected}")
endfunction()

check("printf.urdf:2: <mass> attribute 'value' must be a number" ${HYPERDOG} model-info ${WORK_DIR}/printf.urdf)
check("long_package_mesh.urdf:2: link 'base' visual: mesh file 'package://x/"
  ${HYPERDOG} model-info ${WORK_DIR}/long_package_mesh.urdf)
check("long_mesh.urdf:2: link 'base' visual: mesh file 'meshes/" ${HYPERDOG} model-info ${WORK_DIR}/long_mesh.urdf)
check("long_model.yaml:1: key 'model'" ${HYPERDOG} run ${WORK_DIR}/scenarios/long_model.yaml --out ${WORK_DIR}/out)
check("long_heightfield.yaml:5" ${HYPERDOG} run ${WORK_DIR}/scenarios/long_heightfield.yaml --out ${WORK_DIR}/out)
check("printf.urdf:2: <mass>" ${HYPERDOG} run ${WORK_DIR}/scenarios/printf_model.yaml --out ${WORK_DIR}/out)
# In a suite the same inputs are error rows (the child exits 2, no signal), and a scenario
# named longer than a folder name can be is an error row too.
check("printf.urdf:2: <mass>" ${HYPERDOG} suite ${WORK_DIR}/scenarios --jobs 1 --out ${WORK_DIR}/suite_out)
check("cannot create the output folder" ${HYPERDOG} suite ${WORK_DIR}/suite --jobs 1 --force --out ${WORK_DIR}/suite_out)
check("cannot create the output folder" ${HYPERDOG} suite ${WORK_DIR}/suite --jobs 1 --out ${WORK_DIR}/${long})
check("${long}" ${HYPERDOG} merge ${WORK_DIR}/${long} ${WORK_DIR}/${long}/x)
check("shard/suite.json: malformed JSON" ${HYPERDOG} merge ${WORK_DIR}/shard)
