# Scene YAML loading and validation (yaml-cpp) -> sim_core definitions.
file(GLOB_RECURSE SCENE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(holdwatch_scene STATIC ${SCENE_SOURCES})
target_include_directories(holdwatch_scene PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(holdwatch_scene PUBLIC holdwatch_sim_core yaml-cpp)
holdwatch_project_target(holdwatch_scene)
