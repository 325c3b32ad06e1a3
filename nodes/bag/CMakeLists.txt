# Bags: recording voyages and reading them back (nodes/bag/).
#   holdwatch_bag  RecordingTransport (a Transport decorator), RosBagWriter / RosBagReader
#                  (rosbag C++ API, no master), LcmLogWriter / LcmLogReader (when LCM is built),
#                  openRecording(). Needs the ROS messages (holdwatch_msgs_ros) and rosbag.
# Public headers include no middleware headers (pimpl), like the transports.
if(NOT TARGET holdwatch_msgs_ros)
  message(STATUS "holdwatch_bag: left out (no ROS messages in this build)")
  return()
endif()
# rosbag_storage's CMake config drags in pluginlib's ament (ROS 2) machinery, which fails here;
# the library and its headers are plain files in /usr, so they are found directly.
find_library(HOLDWATCH_ROSBAG_STORAGE_LIB rosbag_storage REQUIRED)
find_library(HOLDWATCH_CONSOLE_BRIDGE_LIB console_bridge REQUIRED)
find_library(HOLDWATCH_ROSLZ4_LIB roslz4 REQUIRED)  # rosbag_check.cpp decompresses chunks itself
find_library(HOLDWATCH_BZ2_LIB bz2 REQUIRED)
find_path(HOLDWATCH_ROSBAG_INCLUDE rosbag/bag.h REQUIRED)
# rosbag/bag.h includes pluginlib, which Debian ships in the ROS 2 layout: each package's headers
# one level down (/usr/include/<pkg>/<pkg>/...). Those directories are added as SYSTEM includes.
set(HOLDWATCH_ROSBAG_INCLUDE_DIRS ${HOLDWATCH_ROSBAG_INCLUDE})
foreach(probe pluginlib/class_loader.hpp class_loader/multi_library_class_loader.hpp
              rcpputils/shared_library.hpp rcutils/shared_library.h
              ament_index_cpp/get_package_prefix.hpp)
  string(REGEX REPLACE "/.*" "" pkg ${probe})
  string(TOUPPER ${pkg} PKG)
  find_path(HOLDWATCH_${PKG}_INCLUDE ${probe} PATH_SUFFIXES ${pkg} REQUIRED)
  list(APPEND HOLDWATCH_ROSBAG_INCLUDE_DIRS ${HOLDWATCH_${PKG}_INCLUDE})
endforeach()
set(HOLDWATCH_ROSBAG_INCLUDE_DIRS ${HOLDWATCH_ROSBAG_INCLUDE_DIRS} CACHE INTERNAL
    "rosbag storage include directories")
set(HOLDWATCH_ROSBAG_LIBRARIES ${HOLDWATCH_ROSBAG_STORAGE_LIB} ${HOLDWATCH_CONSOLE_BRIDGE_LIB}
    ${HOLDWATCH_ROSLZ4_LIB} ${HOLDWATCH_BZ2_LIB}
    CACHE INTERNAL "rosbag storage libraries")

set(bag_sources bag_message.cpp bag_sink.cpp bag_reader.cpp recording_transport.cpp
                rosbag_writer.cpp rosbag_reader.cpp rosbag_check.cpp)
if(TARGET holdwatch_msgs_lcm)
  list(APPEND bag_sources lcm_log.cpp)
  holdwatch_lcm_cpp_sources(lcm_log.cpp)
endif()
add_library(holdwatch_bag STATIC ${bag_sources})
target_include_directories(holdwatch_bag PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(holdwatch_bag SYSTEM PRIVATE ${HOLDWATCH_ROSBAG_INCLUDE_DIRS})
target_link_libraries(holdwatch_bag PUBLIC holdwatch_transport holdwatch_wire_check
                      PRIVATE holdwatch_msgs_ros ${HOLDWATCH_ROSBAG_LIBRARIES})
if(TARGET holdwatch_msgs_lcm)
  target_link_libraries(holdwatch_bag PRIVATE holdwatch_msgs_lcm)
  target_compile_definitions(holdwatch_bag PUBLIC HOLDWATCH_BAG_HAVE_LCM=1)
endif()
holdwatch_project_target(holdwatch_bag)


# holdwatch_bag_apps: the node apps over bags: recordVoyage() (SimulatorApp -> bag) and
# replayRecording() (bag -> PredictorApp, deterministic).
add_library(holdwatch_bag_apps STATIC record.cpp replay.cpp)
target_link_libraries(holdwatch_bag_apps PUBLIC holdwatch_bag holdwatch_nodes)
if(TARGET holdwatch_msgs_lcm)
  target_compile_definitions(holdwatch_bag_apps PRIVATE HOLDWATCH_BAG_HAVE_LCM=1)
endif()
holdwatch_project_target(holdwatch_bag_apps)
