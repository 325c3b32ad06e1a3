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
