#!/usr/bin/env bash
# The README's test command: installs what is missing, builds, runs the whole test suite
# (including the real-transport integration tests, which start and stop their own servers).
#   bash scripts/test.sh              build/ (Release), the whole suite
#   bash scripts/test.sh --sanitize   build-sanitize/ (AddressSanitizer + UndefinedBehaviorSanitizer),
#                                     the whole suite (no_allocation_test left out: ASan owns new)
#   bash scripts/test.sh --fuzz       build-fuzz/ (clang, libFuzzer): every fuzz target for a
#                                     bounded time from its committed corpus (scripts/fuzz.sh: longer)
# Further arguments go to ctest (e.g. -R bag).
set -euo pipefail
cd "$(dirname "$0")/.."
mode=normal
case "${1:-}" in
  --sanitize) mode=sanitize; shift ;;
  --fuzz) mode=fuzz; shift ;;
esac
jobs=$(nproc 2>/dev/null || echo 2)
case $mode in
  normal)
    bash scripts/build.sh
    ctest --test-dir build --output-on-failure -j"$jobs" "$@"
    ;;
  sanitize)
    bash scripts/install_deps.sh
    cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=Release -DHOLDWATCH_SANITIZE=ON \
      -DHOLDWATCH_BUILD_BENCH=OFF >build-sanitize.configure.log 2>&1 || { cat build-sanitize.configure.log; exit 1; }
    cmake --build build-sanitize -j"$jobs"
    # Every finding fails its test (UBSan: -fno-sanitize-recover). Leak reports from the
    # middleware libraries' own allocations are suppressed (tests/sanitize/lsan.supp says which).
    # new_delete_type_mismatch=0: Fast DDS 2.9 deletes its StatisticsReaderImpl through a base
    # of another size inside libfastrtps itself (every DDS endpoint's destruction reports it).
    export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1:new_delete_type_mismatch=0"
    export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
    export LSAN_OPTIONS="suppressions=$PWD/tests/sanitize/lsan.supp:print_suppressions=0"
    ctest --test-dir build-sanitize --output-on-failure -j"$jobs" "$@"
    ;;
  fuzz)
    bash scripts/install_deps.sh
    bash scripts/fuzz.sh --build
    ctest --test-dir build-fuzz --output-on-failure -j"$jobs" "$@"
    ;;
esac
