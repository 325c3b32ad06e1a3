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
