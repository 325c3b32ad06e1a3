# Warnings as errors for project code only (generated middleware code gets its own flags).
function(holdwatch_project_target target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                         -Wno-sign-conversion -Werror)
  if(HOLDWATCH_SANITIZE)
    # GCC 12 reports false maybe-uninitialized warnings in libstdc++ under ASan instrumentation.
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer
                           -fno-sanitize-recover=undefined -Wno-maybe-uninitialized)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
  if(HOLDWATCH_FUZZ)
    # Coverage for libFuzzer on every project target; fuzz_<name> executables add -fsanitize=fuzzer.
    # The GCC builds hold the code to -Werror; clang's own extra diagnostics are shown here but
    # do not stop the fuzz build.
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link,address,undefined
                           -fno-omit-frame-pointer -fno-sanitize-recover=undefined -g -Wno-error)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()

# Sources that include lcm-cpp (lcm/lcm-cpp.hpp) are built without UBSan's vptr check: with it,
# GCC 12 breaks lcm-cpp 1.3.1's subscription callbacks (the handler gets a wrong user-data
# pointer and dereferences null; reproduced with a 20-line program using only lcm-cpp and
# -fsanitize=vptr). Every other check still runs on them. Call from the directory that builds
# the target (source file properties are per directory).
function(holdwatch_lcm_cpp_sources)
  if(HOLDWATCH_SANITIZE)
    set_source_files_properties(${ARGN} PROPERTIES COMPILE_OPTIONS -fno-sanitize=vptr)
  endif()
endfunction()
