# Pure C++17 + Eigen. Every .cpp under sim_core/ belongs to the library; while there is none
# (headers only) the library is an INTERFACE target so that the tree still configures.
file(GLOB_RECURSE SIM_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(SIM_CORE_SOURCES)
  add_library(holdwatch_sim_core STATIC ${SIM_CORE_SOURCES})
  target_include_directories(holdwatch_sim_core PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(holdwatch_sim_core PUBLIC Eigen3::Eigen)
  holdwatch_project_target(holdwatch_sim_core)
else()
  add_library(holdwatch_sim_core INTERFACE)
  target_include_directories(holdwatch_sim_core INTERFACE ${PROJECT_SOURCE_DIR})
  target_link_libraries(holdwatch_sim_core INTERFACE Eigen3::Eigen)
endif()
