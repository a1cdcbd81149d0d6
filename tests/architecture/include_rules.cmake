# The folder dependency rules, checked on the sources' #include lines (CTest
# architecture.include_rules). Each rule: files under FOLDER may not include a header whose
# path matches PATTERN. Also run on a fixture tree that breaks every rule, which must fail
# (architecture.include_rules_catch_violations).
# Input: -DROOT=<tree to check>
if(NOT DEFINED ROOT)
  message(FATAL_ERROR "include_rules: ROOT not set")
endif()

# folder ~ forbidden include (regex on the quoted or angled path) ~ ... ~ why
set(rules
  "controller~^(sim|render|firmware|host)/~^hyperdog/firmware/~controller/ depends on nothing of ours"
  "firmware~^(sim|render)/~firmware/ depends on controller/ only"
  "render~^(sim|firmware|host)/~^hyperdog/~render/ depends on nothing of ours"
  "sim/model~^sim/(terrain|yaml|expect|physics|actuators|sensors|scenario|twin|run|app)/~plain data: the model sits below everything in sim/"
  "sim/terrain~^sim/(model|yaml|expect|physics|actuators|sensors|scenario|twin|run|app)/~^(bt|Bullet)~plain data: terrain geometry is Bullet-free and depends on no other sim/ folder"
  "sim/yaml~^sim/(model|terrain|expect|physics|actuators|sensors|scenario|twin|run|app)/~^(bt|Bullet)~plain data: the YAML reader depends on no other sim/ folder"
  "sim/expect~^sim/(model|terrain|physics|actuators|sensors|scenario|twin|run|app)/~^(bt|Bullet)~expectation kinds see the run through a plain Observation: no physics, no run"
  "sim/scenario~^sim/(physics|actuators|sensors|twin|run|app)/~^(bt|Bullet)~the scenario format never includes the physics or the run"
  "sim/physics~^sim/(scenario|twin|run|app)/~the physics knows the model and the terrain only"
  "sim/actuators~^sim/(physics|scenario|twin|run|app)/~actuator models are physics-free"
  "sim/sensors~^sim/(physics|scenario|twin|run|app)/~sensor models are physics-free"
  "sim/twin~^sim/(scenario|run|app)/~the twin binds models to a Robot"
  "sim/mujoco~^sim/(terrain|yaml|expect|physics|sensors|scenario|twin|run|app)/~^(bt|Bullet)~^(render|firmware|host)/~the MJCF writer and MuJoCo loader know the model and the actuator parameters only"
  "sim/run~^sim/app/~^render/~^hyperdog/firmware/~^host/~the run never includes render/ or the firmware: only sim/app does"
  "sim/mcap~^sim/(model|terrain|yaml|expect|physics|actuators|sensors|scenario|twin|run|app)/~^(controller|render|firmware|host|hyperdog)/~^(bt|Bullet|Eigen|yaml-cpp|nlohmann|urdf|assimp|tinyxml2|CLI)~the MCAP writer depends on the standard library and zstd only")

set(violations 0)
foreach(rule ${rules})
  string(REPLACE "~" ";" parts "${rule}")
  list(GET parts 0 folder)
  list(LENGTH parts n)
  math(EXPR last "${n} - 1")
  list(GET parts ${last} why)
  math(EXPR last_pattern "${n} - 2")
  file(GLOB_RECURSE files ${ROOT}/${folder}/*.cpp ${ROOT}/${folder}/*.hpp ${ROOT}/${folder}/*.h ${ROOT}/${folder}/*.c)
  foreach(f ${files})
    file(STRINGS ${f} lines REGEX "^[ \t]*#[ \t]*include[ \t]*[\"<]")
    foreach(line ${lines})
      string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]*[\"<]([^\">]+)[\">].*" "\\1" header "${line}")
      foreach(i RANGE 1 ${last_pattern})
        list(GET parts ${i} pattern)
        if(header MATCHES "${pattern}")
          file(RELATIVE_PATH rel ${ROOT} ${f})
          message(SEND_ERROR "${rel}: includes \"${header}\": ${why}")
          math(EXPR violations "${violations} + 1")
        endif()
      endforeach()
    endforeach()
  endforeach()
endforeach()
if(violations GREATER 0)
  message(FATAL_ERROR "include rules: ${violations} violation(s)")
endif()
message(STATUS "include rules: all folders keep their dependency rules")
