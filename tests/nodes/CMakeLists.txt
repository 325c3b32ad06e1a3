# tests/nodes mirrors nodes/: plain messages, transports (converters + real-middleware pub/sub),
# and the consistency of msgs/. One GoogleTest binary per transport; the real-transport tests
# start their own servers (roscore, LCM hub) on free ports on 127.0.0.1 and stop them by PID.

# Helpers reusable by later integration tests: processes/servers by PID, sample messages.
add_library(holdwatch_test_support STATIC support/process.cpp support/servers.cpp
            support/sample_messages.cpp)
target_include_directories(holdwatch_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(holdwatch_test_support PUBLIC holdwatch_transport_inprocess)
holdwatch_project_target(holdwatch_test_support)
if(TARGET holdwatch_lcm_hub)
  target_compile_definitions(holdwatch_test_support PRIVATE HOLDWATCH_LCM_HUB="$<TARGET_FILE:holdwatch_lcm_hub>")
  add_dependencies(holdwatch_test_support holdwatch_lcm_hub)
endif()

add_executable(holdwatch_transport_peer support/transport_peer.cpp)
target_link_libraries(holdwatch_transport_peer PRIVATE holdwatch_transport holdwatch_test_support)
holdwatch_project_target(holdwatch_transport_peer)

add_library(holdwatch_test_pubsub STATIC support/pubsub_check.cpp)
target_link_libraries(holdwatch_test_pubsub PUBLIC holdwatch_test_support GTest::gtest)
target_compile_definitions(holdwatch_test_pubsub PRIVATE
  HOLDWATCH_TRANSPORT_PEER="$<TARGET_FILE:holdwatch_transport_peer>")
add_dependencies(holdwatch_test_pubsub holdwatch_transport_peer)
holdwatch_project_target(holdwatch_test_pubsub)

# The middleware (server, observer, node options) of the tests that run node processes.
add_library(holdwatch_test_node_middleware STATIC support/node_middleware.cpp)
target_link_libraries(holdwatch_test_node_middleware PUBLIC holdwatch_test_support holdwatch_transport)
target_compile_definitions(holdwatch_test_node_middleware PRIVATE HOLDWATCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
holdwatch_project_target(holdwatch_test_node_middleware)

function(holdwatch_nodes_test name)
  cmake_parse_arguments(T "SERIAL" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} holdwatch_test_pubsub GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE HOLDWATCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  holdwatch_project_target(${name})
  if(T_SERIAL)
    # Separate processes exchanging 100 Hz data over real middleware: run alone, so that the
    # rest of the suite's load cannot starve them (timing is not what these tests check).
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 LABELS nodes RUN_SERIAL TRUE)
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120 LABELS nodes)
  endif()
endfunction()

holdwatch_nodes_test(test_nodes
  SOURCES messages_test.cpp inprocess_transport_test.cpp
  LIBS holdwatch_transport)
if(TARGET holdwatch_transport_ros)
  holdwatch_nodes_test(test_nodes_ros SOURCES ros_transport_test.cpp
    LIBS holdwatch_transport_ros holdwatch_msgs_ros)
endif()
if(TARGET holdwatch_transport_lcm)
  holdwatch_lcm_cpp_sources(lcm_transport_test.cpp)
  holdwatch_nodes_test(test_nodes_lcm SOURCES lcm_transport_test.cpp
    LIBS holdwatch_transport_lcm holdwatch_msgs_lcm)
endif()
if(TARGET holdwatch_transport_dds)
  holdwatch_nodes_test(test_nodes_dds SOURCES dds_transport_test.cpp
    LIBS holdwatch_transport_dds holdwatch_msgs_dds)
  holdwatch_nodes_test(test_nodes_dds_security SOURCES dds_security_test.cpp LIBS holdwatch_transport_dds)
endif()

# The three definition sets in msgs/ carry the same fields, types, constants and unit tags.
set(consistency ${CMAKE_CURRENT_SOURCE_DIR}/msgs_consistency_test.py)
add_test(NAME msgs_consistency COMMAND /usr/bin/python3 ${consistency} ${PROJECT_SOURCE_DIR}/msgs)
add_test(NAME msgs_consistency_detects_mismatches
         COMMAND /usr/bin/python3 ${consistency} --self-test ${PROJECT_SOURCE_DIR}/msgs)
set_tests_properties(msgs_consistency msgs_consistency_detects_mismatches PROPERTIES LABELS nodes)

# Bridge alert integration (IEC 61162-1/-450 sentences, Signal K): tests/nodes/bridge/.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bridge/CMakeLists.txt)
  add_subdirectory(bridge)
endif()
# The node apps in-process (voyage, conversions, bad input) and the node processes over each
# real transport (tests/nodes/node_processes_test.cpp, compiled once per transport).
holdwatch_nodes_test(test_nodes_apps SOURCES apps_test.cpp member_threads_test.cpp LIBS holdwatch_nodes)
# Floods of sensor input into the predictor node (10 s of wall time for the live case).
holdwatch_nodes_test(test_nodes_load SOURCES load_test.cpp LIBS holdwatch_nodes)
# A test of the node executables over one transport (HOLDWATCH_TEST_TRANSPORT; "dds_secure" is
# Fast DDS with DDS Security).
function(holdwatch_node_processes_test name transport source)
  holdwatch_nodes_test(${name} SERIAL SOURCES ${source} LIBS holdwatch_nodes holdwatch_test_node_middleware)
  target_compile_definitions(${name} PRIVATE
    HOLDWATCH_TEST_TRANSPORT="${transport}"
    HOLDWATCH_SIMULATOR_NODE="$<TARGET_FILE:holdwatch_simulator_node>"
    HOLDWATCH_PREDICTOR_NODE="$<TARGET_FILE:holdwatch_predictor_node>")
  add_dependencies(${name} holdwatch_simulator_node holdwatch_predictor_node)
endfunction()
foreach(backend ros lcm dds)
  if(TARGET holdwatch_transport_${backend})
    holdwatch_node_processes_test(test_nodes_processes_${backend} ${backend} node_processes_test.cpp)
    # The middleware going away and coming back during a run (tests/nodes/transport_faults_test.cpp).
    holdwatch_node_processes_test(test_nodes_faults_${backend} ${backend} transport_faults_test.cpp)
  endif()
endforeach()
# The same voyage over DDS with DDS Security: the nodes under their roles' grants.
if(TARGET holdwatch_transport_dds)
  holdwatch_node_processes_test(test_nodes_processes_dds_secure dds_secure node_processes_test.cpp)
endif()
# The nodes' settings from the parameter server: the rules, then rosparam and node processes on a
# private roscore (tests/nodes/node_parameters_test.cpp).
if(TARGET holdwatch_transport_ros)
  holdwatch_nodes_test(test_nodes_parameters SERIAL SOURCES node_parameters_test.cpp
    LIBS holdwatch_nodes holdwatch_test_node_middleware)
  target_compile_definitions(test_nodes_parameters PRIVATE
    HOLDWATCH_SIMULATOR_NODE="$<TARGET_FILE:holdwatch_simulator_node>"
    HOLDWATCH_PREDICTOR_NODE="$<TARGET_FILE:holdwatch_predictor_node>"
    HOLDWATCH_BRIDGE_NODE="$<TARGET_FILE:holdwatch_bridge_node>")
  add_dependencies(test_nodes_parameters holdwatch_simulator_node holdwatch_predictor_node holdwatch_bridge_node)
endif()

# roslaunch of both ROS nodes against a private roscore (run alone: separate processes).
if(TARGET holdwatch_transport_ros AND TARGET holdwatch_predictor_node)
  add_test(NAME roslaunch_voyage
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/roslaunch_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  set_tests_properties(roslaunch_voyage PROPERTIES LABELS nodes RUN_SERIAL TRUE TIMEOUT 300)
  # rostopic, rosparam and rosbag's Python API on a live voyage, through <build>/ros/setup.bash.
  add_test(NAME ros_tools
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/ros_tools_test.py ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  set_tests_properties(ros_tools PROPERTIES LABELS nodes RUN_SERIAL TRUE TIMEOUT 300)
endif()

add_subdirectory(bag)  # bag record/replay tests (tests/nodes/bag/)
