# Pure C++17 + Eigen. Every .cpp under sim_core/ belongs to the library.
file(GLOB_RECURSE SIM_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(holdwatch_sim_core STATIC ${SIM_CORE_SOURCES})
target_include_directories(holdwatch_sim_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(holdwatch_sim_core PUBLIC Eigen3::Eigen)
holdwatch_project_target(holdwatch_sim_core)
