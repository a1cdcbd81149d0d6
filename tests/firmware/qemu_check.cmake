# QEMU boot test (CTest firmware_qemu_boot): boots the QEMU image on netduinoplus2 with the
# link frames on USART3 (stdin) and the console USART1 in a file, under -icount shift=0
# (1 instruction = 1 ns of virtual time, so SysTick-measured cycles count instructions),
# and passes only if the boot, init and report lines appear and the controller's output,
# the PWM counts and the pulses decoded from the PCA9685 registers match the host run.
# Inputs: -DQEMU= -DELF= -DREFERENCE= -DWORK_DIR= [-DTICKS=1000, the image's HYPERDOG_FW_QEMU_TICKS]
foreach(var QEMU ELF REFERENCE WORK_DIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "qemu_check: ${var} not set")
  endif()
endforeach()
if(NOT EXISTS ${ELF})
  message(FATAL_ERROR "qemu_check: ${ELF} missing (the host build cross-builds it into firmware-arm/)")
endif()
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
set(console ${WORK_DIR}/console.txt)
if(NOT DEFINED TICKS)
  set(TICKS 1000)
endif()

# The host reference: the expected report.
execute_process(COMMAND ${REFERENCE} report --ticks ${TICKS} OUTPUT_VARIABLE reference RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "qemu_check: reference run failed (${rc})")
endif()

# QEMU: serial0 = USART1 (console) to a file, serial1 = USART2 unused, serial2 = USART3 (link)
# on stdin, fed by the paced frame sender (bytes before USART3 is enabled are dropped by
# QEMU, like a real UART that is off).
execute_process(
  COMMAND ${REFERENCE} send --seconds 15
  COMMAND ${QEMU} -M netduinoplus2 -display none -monitor none -icount shift=0
    -serial file:${console} -serial null -serial stdio
    -semihosting-config enable=on,target=native -kernel ${ELF}
  OUTPUT_VARIABLE qemu_out ERROR_VARIABLE qemu_err
  RESULTS_VARIABLE rcs TIMEOUT 20)
list(GET rcs -1 rc)
if(EXISTS ${console})
  file(READ ${console} text)
else()
  set(text "")
endif()
message("---- QEMU console (USART1) ----\n${text}-------------------------------")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "qemu_check: QEMU exited with '${rc}' (stderr: ${qemu_err})")
endif()

# Required lines.
foreach(pattern
    "hyperdog-fw: boot core_hz=168000000 pll=1 rcc_stub=1"
    "hyperdog-fw: params sha256="
    "hyperdog-fw: init ok pca9685=1 prescale=121"
    "hyperdog-fw: status ticks=${TICKS} "
    "armed=1 outputs=1 faults=0x000"
    "hyperdog-fw: controller active=1 walking=0 failsafe=0 servos_enabled=1"
    "hyperdog-fw: done")
  string(FIND "${text}" "${pattern}" at)
  if(at LESS 0)
    message(FATAL_ERROR "qemu_check: missing '${pattern}'")
  endif()
endforeach()

# One report line's numbers as a list.
function(numbers_of out_var source key)
  if(NOT "${source}" MATCHES "hyperdog-fw: ${key}(( -?[0-9]+)+)")
    message(FATAL_ERROR "qemu_check: no '${key}' line")
  endif()
  string(STRIP "${CMAKE_MATCH_1}" nums)
  string(REPLACE " " ";" nums "${nums}")
  set(${out_var} ${nums} PARENT_SCOPE)
endfunction()

# QEMU against the host reference, value by value (float rounding may differ by one unit:
# newlib and glibc libm, fused multiply-add on the M4).
foreach(pair "pulse_us;1" "pwm_counts;1" "pca_pulse_us;5")
  list(GET pair 0 key)
  list(GET pair 1 tol)
  numbers_of(got "${text}" ${key})
  numbers_of(want "${reference}" ${key})
  list(LENGTH got n)
  list(LENGTH want m)
  if(NOT n EQUAL 12 OR NOT m EQUAL 12)
    message(FATAL_ERROR "qemu_check: ${key}: expected 12 values, got ${n} (reference ${m})")
  endif()
  foreach(i RANGE 11)
    list(GET got ${i} g)
    list(GET want ${i} w)
    math(EXPR d "${g} - ${w}")
    if(d LESS -${tol} OR d GREATER ${tol})
      message(FATAL_ERROR "qemu_check: ${key}[${i}] = ${g}, host reference ${w}")
    endif()
  endforeach()
  message("${key}: QEMU ${got} matches the host reference (+-${tol})")
endforeach()

# The controller step's cost: SysTick counts 168 per us; under -icount shift=0 one
# instruction takes 1 ns, so instructions = counts / 0.168.
if("${text}" MATCHES "step_cycles last=([0-9]+) max=([0-9]+)")
  math(EXPR last_insn "${CMAKE_MATCH_1} * 1000 / 168")
  math(EXPR max_insn "${CMAKE_MATCH_2} * 1000 / 168")
  message("controller::step on the Cortex-M4 image: about ${last_insn} instructions (last tick), ${max_insn} (max over the run)")
endif()
