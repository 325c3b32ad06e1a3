# tests/nodes/bag mirrors nodes/bag/: bag and LCM log writing and reading, damaged and foreign
# recordings, the recording transport.
if(NOT TARGET holdwatch_bag)
  return()
endif()

set(bag_test_sources rosbag_io_test.cpp rosbag_errors_test.cpp foreign_bag_test.cpp
                     recording_transport_test.cpp wire_check_test.cpp)
if(TARGET holdwatch_msgs_lcm)
  list(APPEND bag_test_sources lcm_log_test.cpp)
  holdwatch_lcm_cpp_sources(lcm_log_test.cpp wire_check_test.cpp)
endif()
add_library(holdwatch_test_foreign_bag STATIC foreign_bag.cpp)
target_include_directories(holdwatch_test_foreign_bag PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(holdwatch_test_foreign_bag SYSTEM PUBLIC ${HOLDWATCH_ROSBAG_INCLUDE_DIRS})
target_link_libraries(holdwatch_test_foreign_bag PUBLIC holdwatch_msgs_ros ${HOLDWATCH_ROSBAG_LIBRARIES})
holdwatch_project_target(holdwatch_test_foreign_bag)

holdwatch_nodes_test(test_nodes_bag SOURCES ${bag_test_sources}
  LIBS holdwatch_bag holdwatch_test_foreign_bag holdwatch_transport GTest::gmock)
if(TARGET holdwatch_msgs_lcm)
  target_link_libraries(test_nodes_bag PRIVATE holdwatch_msgs_lcm)
endif()

# Recording and replaying voyages (the node apps, the replay command).
holdwatch_nodes_test(test_nodes_bag_replay SOURCES replay_test.cpp bags_regression_test.cpp
  LIBS holdwatch_bag_apps holdwatch_cli_lib holdwatch_test_foreign_bag GTest::gmock)

# rosbag play into a live roscore with the ROS predictor node (needs the ROS transport).
if(TARGET holdwatch_transport_ros)
  holdwatch_nodes_test(test_nodes_bag_ros SOURCES rosbag_play_test.cpp
    LIBS holdwatch_bag_apps holdwatch_transport)
  target_compile_definitions(test_nodes_bag_ros PRIVATE
    HOLDWATCH_PREDICTOR_NODE="$<TARGET_FILE:holdwatch_predictor_node>")
  add_dependencies(test_nodes_bag_ros holdwatch_predictor_node)
endif()
