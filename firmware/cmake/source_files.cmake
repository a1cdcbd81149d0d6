# The one list of what counts as a firmware source: code, headers, linker scripts and build
# files of controller/ and firmware/, relative to the repository root, in byte order of the
# paths. Both the images' source list (source_hash.cmake, beside the cross-built images) and
# the twin's build info (cmake/build_info.cmake: firmware_source_sha256()) hash exactly these.
function(hyperdog_firmware_source_files root out_var)
  set(patterns)
  foreach(dir controller firmware)
    foreach(glob *.c *.cpp *.h *.hpp *.ld *.cmake CMakeLists.txt)
      list(APPEND patterns "${root}/${dir}/${glob}")
    endforeach()
  endforeach()
  file(GLOB_RECURSE files RELATIVE "${root}" LIST_DIRECTORIES false ${patterns})
  list(SORT files COMPARE STRING)
  set(${out_var} ${files} PARENT_SCOPE)
endfunction()

# "<sha256>  <path>\n" per file, sha256sum's format (`sha256sum -c` checks it from the root).
function(hyperdog_firmware_source_list root out_var)
  hyperdog_firmware_source_files("${root}" files)
  set(text "")
  foreach(f IN LISTS files)
    file(SHA256 "${root}/${f}" digest)
    string(APPEND text "${digest}  ${f}\n")
  endforeach()
  set(${out_var} "${text}" PARENT_SCOPE)
endfunction()
