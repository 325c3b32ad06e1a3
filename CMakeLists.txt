cmake_minimum_required(VERSION 3.16)
project(holdwatch VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(HOLDWATCH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HOLDWATCH_BUILD_TESTS "Build the GoogleTest suite" ON)
option(HOLDWATCH_BUILD_BENCH "Build the Google Benchmark programs" ON)

include(cmake/ProjectWarnings.cmake)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)

# One-way dependencies: sim_core <- scene <- nodes (apps, transports) <- cli
add_subdirectory(sim_core)
add_subdirectory(scene)
foreach(dir msgs nodes)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
add_subdirectory(cli)

if(HOLDWATCH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(HOLDWATCH_BUILD_BENCH)
  add_subdirectory(bench)
endif()
