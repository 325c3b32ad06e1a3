#!/usr/bin/env bash
# libFuzzer runs of the fuzz targets (tests/fuzz/), built with clang into build-fuzz/.
#   bash scripts/fuzz.sh --build              configure and build every target
#   bash scripts/fuzz.sh --list               the targets
#   bash scripts/fuzz.sh <target> [seconds] [libFuzzer options...]
#                                             fuzz one target (default 600 s; "all": each in turn)
# A run starts from the committed corpus (tests/fuzz/corpus/<target>/) and keeps what it finds in
# build-fuzz/corpus/<target>/ for the next run. A crash writes its input to
# build-fuzz/artifacts/<target>-crash-*; once the bug is fixed, copy the input to
# tests/fuzz/corpus/<target>/crash-<what> so that the test suite replays it.
set -euo pipefail
cd "$(dirname "$0")/.."
targets=(scene nmea signalk http bag_reader ros_messages lcm_messages dds_messages)
jobs=$(nproc 2>/dev/null || echo 2)

build() {
  if [ ! -f build-fuzz/CMakeCache.txt ]; then
    CC=clang CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=Release -DHOLDWATCH_FUZZ=ON \
      -DHOLDWATCH_BUILD_TESTS=OFF -DHOLDWATCH_BUILD_BENCH=OFF \
      >build-fuzz.configure.log 2>&1 || { cat build-fuzz.configure.log; exit 1; }
  fi
  cmake --build build-fuzz -j"$jobs" --target "$@"
}

case "${1:-}" in
  --build) build holdwatch_fuzz_targets; exit 0 ;;
  --list) printf '%s\n' "${targets[@]}"; exit 0 ;;
  ""|-h|--help) sed -n '2,10p' "$0"; exit 2 ;;
esac
target=$1
seconds=${2:-600}
shift $(($# < 2 ? $# : 2))
if [ "$target" = all ]; then
  for t in "${targets[@]}"; do bash "$0" "$t" "$seconds" "$@"; done
  exit 0
fi
printf '%s\n' "${targets[@]}" | grep -qx "$target" || { echo "unknown target '$target' (--list)"; exit 2; }
build "fuzz_$target"
mkdir -p "build-fuzz/corpus/$target" build-fuzz/artifacts
exec "build-fuzz/tests/fuzz/fuzz_$target" -rss_limit_mb=2048 -malloc_limit_mb=2048 -timeout=20 \
  -print_final_stats=1 -max_total_time="$seconds" "-artifact_prefix=build-fuzz/artifacts/$target-" "$@" \
  "build-fuzz/corpus/$target" "tests/fuzz/corpus/$target"
