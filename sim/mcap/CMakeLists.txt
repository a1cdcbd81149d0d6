# sim/mcap/: MCAP files of ROS 2 messages (README.md): the file writer (records, chunks with
# optional zstd, indexes, summary), the CDR serializer and the standard ROS 2 message
# definitions and encoders. Generic and below everything: may depend on the standard library
# and zstd only.
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET GLOBAL libzstd)  # GLOBAL: its tests read zstd too
add_library(hyperdog_mcap STATIC
  crc32.cpp
  mcap_writer.cpp
  cdr.cpp
  ros2_msgs.cpp
)
target_include_directories(hyperdog_mcap PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hyperdog_mcap PRIVATE PkgConfig::ZSTD)
