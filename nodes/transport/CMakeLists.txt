# Transport abstraction (transport.hpp) and its backends, one library each:
#   holdwatch_transport_inprocess  no middleware (always built)
#   holdwatch_transport_ros        roscpp       (if msgs/ built holdwatch_msgs_ros)
#   holdwatch_transport_lcm        LCM tcpq/memq (if holdwatch_msgs_lcm)
#   holdwatch_transport_dds        Fast DDS     (if holdwatch_msgs_dds)
#   holdwatch_transport            makeTransport(name): links every backend that was built
# Each backend owns its converter file (<transport>_converters.cpp; ROS and LCM instantiate the
# shared mapping of message_converter.hpp). Backend headers include no middleware headers
# (pimpl), so users of the factory need only this directory.
add_library(holdwatch_transport_inprocess STATIC transport.cpp inprocess_transport.cpp parameters.cpp)
target_include_directories(holdwatch_transport_inprocess PUBLIC ${PROJECT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(holdwatch_transport_inprocess PUBLIC Threads::Threads)
holdwatch_project_target(holdwatch_transport_inprocess)

# holdwatch_wire_check: bounds checks of ROS 1 and LCM encodings by their definitions, before
# roscpp or lcm-gen size arrays from them (live subscribers and the bag readers). No middleware.
# wire_check.cpp walks LCM encodings by the .lcm sources themselves: compiled in as one string.
add_library(holdwatch_wire_check STATIC wire_check.cpp)
target_include_directories(holdwatch_wire_check PUBLIC ${PROJECT_SOURCE_DIR})
holdwatch_project_target(holdwatch_wire_check)
file(GLOB lcm_defs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/msgs/lcm/*.lcm)
set(lcm_text "")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${lcm_defs})
foreach(f ${lcm_defs})
  file(READ ${f} content)
  string(APPEND lcm_text "${content}\n")
endforeach()
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/gen/lcm_definitions.inc
     CONTENT "constexpr char kLcmDefinitions[] = R\"lcmdefs(${lcm_text})lcmdefs\";\n" @ONLY)
target_include_directories(holdwatch_wire_check PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/gen)

add_library(holdwatch_transport STATIC transport_factory.cpp)
target_link_libraries(holdwatch_transport PUBLIC holdwatch_transport_inprocess)
holdwatch_project_target(holdwatch_transport)

holdwatch_lcm_cpp_sources(lcm_transport.cpp)
foreach(backend ros lcm dds)
  if(TARGET holdwatch_msgs_${backend})
    set(lib holdwatch_transport_${backend})
    add_library(${lib} STATIC ${backend}_transport.cpp ${backend}_converters.cpp)
    target_link_libraries(${lib} PUBLIC holdwatch_transport_inprocess
                          PRIVATE holdwatch_msgs_${backend} holdwatch_wire_check)
    holdwatch_project_target(${lib})
    string(TOUPPER ${backend} BACKEND)
    target_link_libraries(holdwatch_transport PUBLIC ${lib})
    target_compile_definitions(holdwatch_transport PRIVATE HOLDWATCH_HAVE_${BACKEND}=1)
  endif()
endforeach()

# The LCM TCP hub with TCP_NODELAY and one write per frame (nodes/mains/holdwatch_lcm_hub.cpp);
# no LCM library needed, only its wire protocol.
if(TARGET holdwatch_transport_lcm)
  add_executable(holdwatch_lcm_hub ${PROJECT_SOURCE_DIR}/nodes/mains/holdwatch_lcm_hub.cpp)
  holdwatch_project_target(holdwatch_lcm_hub)
endif()
