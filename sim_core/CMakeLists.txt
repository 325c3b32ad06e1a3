# Pure C++17 + Eigen. Every .cpp under sim_core/ belongs to the library.
file(GLOB_RECURSE SIM_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(holdwatch_sim_core STATIC ${SIM_CORE_SOURCES})
target_include_directories(holdwatch_sim_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(holdwatch_sim_core PUBLIC Eigen3::Eigen)
holdwatch_project_target(holdwatch_sim_core)
# The liquefaction's vector loops are also compiled for AVX2 and AVX-512 and picked at load
# time (sim_core/common/vector_clones.hpp). For AVX-512 GCC would
# otherwise fuse a * b + c into one FMA, rounded once, and a run's results would depend on the
# CPU it runs on: with contraction off every version gives the same bits.
target_compile_options(holdwatch_sim_core PRIVATE -ffp-contract=off)
# The liquefaction update's first pass over the particles and the neighbour lists' skin test
# vectorise only when sqrt need not set errno (its arguments are sums of squares) and the
# compiler may evaluate the guarded division and comparisons unconditionally (no FP traps are
# enabled). Results are unchanged.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/liquefaction/cargo_liquefaction.cpp
                            ${CMAKE_CURRENT_SOURCE_DIR}/dem/neighbour_skin.cpp
                            PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math")
# The pair-constant refresh (cargo_model.cpp) vectorises its square root likewise.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/dem/cargo_model.cpp
                            PROPERTIES COMPILE_OPTIONS "-fno-math-errno")

# The same sources with only the baseline versions of the CPU-specific loops
# (HOLDWATCH_BASELINE_ONLY, common/vector_clones.hpp), for the test that both builds give the
# same bits (tests/sim_core/cpu_versions/). Built with the tests only.
if(HOLDWATCH_BUILD_TESTS)
  add_library(holdwatch_sim_core_baseline STATIC EXCLUDE_FROM_ALL ${SIM_CORE_SOURCES})
  target_include_directories(holdwatch_sim_core_baseline PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(holdwatch_sim_core_baseline PUBLIC Eigen3::Eigen)
  target_compile_definitions(holdwatch_sim_core_baseline PUBLIC HOLDWATCH_BASELINE_ONLY)
  holdwatch_project_target(holdwatch_sim_core_baseline)
  target_compile_options(holdwatch_sim_core_baseline PRIVATE -ffp-contract=off)
endif()
