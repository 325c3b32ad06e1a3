# Fuzz targets (one LLVMFuzzerTestOneInput per file) and their committed corpora
# (corpus/<target>/: seeds, and the inputs of crashes found and fixed, kept as regressions).
#   HOLDWATCH_FUZZ=ON (clang, build-fuzz/): fuzz_<target> libFuzzer executables; the test
#     fuzz_run_<target> fuzzes each for a bounded time (HOLDWATCH_FUZZ_SECONDS) from its corpus.
#   otherwise (the test suite, plain or sanitizer build): fuzz_replay_<target> runs the target
#     once on every corpus file (test fuzz_corpus_<target>).
# scripts/fuzz.sh runs one target for longer.
set(HOLDWATCH_FUZZ_SECONDS 10 CACHE STRING "Seconds each fuzz_run_<target> test fuzzes")
set(corpus_dir ${CMAKE_CURRENT_SOURCE_DIR}/corpus)

function(holdwatch_fuzz_target name)
  set(src ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_${name}.cpp)
  if(HOLDWATCH_FUZZ)
    add_executable(fuzz_${name} ${src})
    target_link_libraries(fuzz_${name} PRIVATE ${ARGN})
    holdwatch_project_target(fuzz_${name})
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    add_dependencies(holdwatch_fuzz_targets fuzz_${name})
    add_test(NAME fuzz_run_${name}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.sh $<TARGET_FILE:fuzz_${name}>
                     ${corpus_dir}/${name} ${HOLDWATCH_FUZZ_SECONDS} ${CMAKE_CURRENT_BINARY_DIR}/artifacts)
    set_tests_properties(fuzz_run_${name} PROPERTIES LABELS fuzz TIMEOUT 600)
  else()
    add_executable(fuzz_replay_${name} ${src} ${CMAKE_CURRENT_SOURCE_DIR}/replay_main.cpp)
    target_link_libraries(fuzz_replay_${name} PRIVATE ${ARGN})
    holdwatch_project_target(fuzz_replay_${name})
    add_test(NAME fuzz_corpus_${name} COMMAND fuzz_replay_${name} ${corpus_dir}/${name})
    set_tests_properties(fuzz_corpus_${name} PROPERTIES LABELS fuzz TIMEOUT 300)
  endif()
endfunction()

if(HOLDWATCH_FUZZ)
  add_custom_target(holdwatch_fuzz_targets)
endif()
holdwatch_fuzz_target(scene holdwatch_scene)
holdwatch_fuzz_target(nmea holdwatch_bridge)
holdwatch_fuzz_target(signalk holdwatch_bridge)
holdwatch_fuzz_target(http holdwatch_bridge)
if(TARGET holdwatch_bag)
  holdwatch_fuzz_target(bag_reader holdwatch_bag)
endif()
if(TARGET holdwatch_bag AND TARGET holdwatch_transport_ros)
  holdwatch_fuzz_target(ros_messages holdwatch_bag holdwatch_transport_ros holdwatch_msgs_ros)
endif()
if(TARGET holdwatch_bag AND TARGET holdwatch_transport_lcm)
  holdwatch_fuzz_target(lcm_messages holdwatch_bag holdwatch_transport_lcm holdwatch_msgs_lcm)
endif()
if(TARGET holdwatch_transport_dds)
  holdwatch_fuzz_target(dds_messages holdwatch_transport_dds holdwatch_msgs_dds)
endif()

# The seed writer (fuzz_make_seeds <corpus dir>), for refreshing the committed seeds.
if(NOT HOLDWATCH_FUZZ AND TARGET holdwatch_bag AND TARGET holdwatch_bridge AND TARGET holdwatch_transport_ros
   AND TARGET holdwatch_transport_lcm AND TARGET holdwatch_transport_dds AND TARGET holdwatch_test_support)
  add_executable(fuzz_make_seeds EXCLUDE_FROM_ALL make_seeds.cpp)
  target_link_libraries(fuzz_make_seeds PRIVATE holdwatch_bag holdwatch_bridge holdwatch_transport
                        holdwatch_transport_ros holdwatch_transport_lcm holdwatch_transport_dds
                        holdwatch_msgs_ros holdwatch_msgs_lcm holdwatch_msgs_dds holdwatch_test_support)
  holdwatch_project_target(fuzz_make_seeds)
endif()
