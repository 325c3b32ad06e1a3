# Node side: plain messages (messages.hpp), transports (transport/), and the node apps.
#   holdwatch_nodes: the apps (nodes/*.cpp) + every transport through the factory. While there
#   are no app sources yet it is an INTERFACE library carrying the same dependencies.
add_subdirectory(transport)
add_subdirectory(bridge)  # bridge alert integration: IEC 61162 sentences, Signal K
add_subdirectory(bag)  # bag record/replay (nodes/bag/CMakeLists.txt)

file(GLOB NODES_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(NODES_SOURCES)
  add_library(holdwatch_nodes STATIC ${NODES_SOURCES})
  target_include_directories(holdwatch_nodes PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(holdwatch_nodes PUBLIC holdwatch_scene holdwatch_transport)
  holdwatch_project_target(holdwatch_nodes)
else()
  add_library(holdwatch_nodes INTERFACE)
  target_include_directories(holdwatch_nodes INTERFACE ${PROJECT_SOURCE_DIR})
  target_link_libraries(holdwatch_nodes INTERFACE holdwatch_scene holdwatch_transport)
endif()
