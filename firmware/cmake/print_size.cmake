# Prints an image's flash and RAM use from `size -A` (run after each link).
# Inputs: -DSIZE=<arm-none-eabi-size> -DELF=<image>
execute_process(COMMAND ${SIZE} -A ${ELF} OUTPUT_VARIABLE out RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "size failed on ${ELF}")
endif()
set(flash 0)
set(sram 0)
set(ccm 0)
string(REPLACE "\n" ";" lines "${out}")
foreach(line ${lines})
  if(line MATCHES "^([.A-Za-z_0-9]+)[ \t]+([0-9]+)[ \t]+([0-9]+)")
    set(sec ${CMAKE_MATCH_1})
    set(bytes ${CMAKE_MATCH_2})
    set(addr ${CMAKE_MATCH_3})
    if(addr GREATER_EQUAL 134217728 AND addr LESS 135266304)        # 0x08000000.. flash
      math(EXPR flash "${flash} + ${bytes}")
    elseif(sec STREQUAL ".stack")                                   # CCM (QEMU image: top of its SRAM)
      math(EXPR ccm "${ccm} + ${bytes}")
    elseif(addr GREATER_EQUAL 536870912 AND addr LESS 537001984)    # 0x20000000.. SRAM
      math(EXPR sram "${sram} + ${bytes}")
      if(sec STREQUAL ".data")
        math(EXPR flash "${flash} + ${bytes}")                      # its load image
      endif()
    elseif(addr GREATER_EQUAL 268435456 AND addr LESS 268500992)    # 0x10000000.. CCM
      math(EXPR ccm "${ccm} + ${bytes}")
    endif()
  endif()
endforeach()
math(EXPR flash_pct "${flash} * 1000 / 1048576")
math(EXPR sram_pct "${sram} * 1000 / 131072")
math(EXPR ccm_pct "${ccm} * 1000 / 65536")
get_filename_component(name ${ELF} NAME)
message("${name}: flash ${flash} B of 1048576 (${flash_pct} permille), SRAM ${sram} B of 131072 (${sram_pct} permille), CCM ${ccm} B of 65536 (${ccm_pct} permille, stack)")
