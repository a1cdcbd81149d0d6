# sim/mcap/: the MCAP file writer (README.md): records, chunks (zstd optional), indexes, summary.
# Generic and below everything: may depend on the standard library and zstd only.
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET GLOBAL libzstd)  # GLOBAL: its tests read zstd too
add_library(hyperdog_mcap STATIC
  crc32.cpp
  mcap_writer.cpp
)
target_include_directories(hyperdog_mcap PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hyperdog_mcap PRIVATE PkgConfig::ZSTD)
