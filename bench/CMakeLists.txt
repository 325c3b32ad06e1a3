find_package(benchmark REQUIRED)
file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(src ${BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE holdwatch_scene benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE HOLDWATCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  holdwatch_project_target(${name})
endforeach()

# Plain executable (not Google Benchmark): times one scene's stepping for the LAMMPS comparison.
add_executable(holdwatch_bench scene_timer.cpp)
target_link_libraries(holdwatch_bench PRIVATE holdwatch_scene)
holdwatch_project_target(holdwatch_bench)

# Plain executable: node latency per transport and the predictor's CPU use (needs the test
# support for servers and child processes).
if(TARGET holdwatch_test_support AND TARGET holdwatch_predictor_node)
  add_executable(holdwatch_nodes_bench nodes_latency.cpp)
  target_link_libraries(holdwatch_nodes_bench PRIVATE holdwatch_nodes holdwatch_test_support)
  target_compile_definitions(holdwatch_nodes_bench PRIVATE HOLDWATCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    HOLDWATCH_PREDICTOR_NODE="$<TARGET_FILE:holdwatch_predictor_node>")
  holdwatch_project_target(holdwatch_nodes_bench)
endif()
