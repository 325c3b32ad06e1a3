# Runs the checksum program of the normal build (A) and of the baseline-only build (B) and
# fails unless they print the same lines.
foreach(which A B)
  execute_process(COMMAND ${${which}} RESULT_VARIABLE rc OUTPUT_VARIABLE out_${which}
                  ERROR_VARIABLE err_${which})
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${${which}} exited with ${rc}: ${err_${which}}")
  endif()
endforeach()
message(STATUS "normal build (${err_A}):\n${out_A}")
message(STATUS "baseline build:\n${out_B}")
if(NOT out_A STREQUAL out_B)
  message(FATAL_ERROR "the CPU-specific versions give other bits than the baseline")
endif()
if(NOT out_A MATCHES "liquefaction [0-9a-f]+ [0-9a-f]+ [0-9a-f]+ radius updates [1-9]")
  message(FATAL_ERROR "the liquefaction run wrote no radius: it would not test the refresh")
endif()
