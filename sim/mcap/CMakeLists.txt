# sim/mcap/: MCAP files of ROS 2 messages: the CDR serializer and the standard message
# definitions and encoders. Generic (no robot knowledge); depends on the standard library only.
add_library(hyperdog_mcap STATIC cdr.cpp ros2_msgs.cpp)
target_include_directories(hyperdog_mcap PUBLIC ${PROJECT_SOURCE_DIR})
