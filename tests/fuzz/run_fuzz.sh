#!/usr/bin/env bash
# Fuzzes one target for a bounded time from its committed corpus:
#   run_fuzz.sh <fuzz executable> <corpus dir> <seconds> <artifact dir>
# libFuzzer first runs every corpus file (the seeds and the regressions), then mutates for
# <seconds>; new inputs go to a scratch directory, so the committed corpus is never modified.
# A crash leaves its input in <artifact dir> and fails the run.
set -euo pipefail
exe=$1 corpus=$2 seconds=$3 artifacts=$4
name=$(basename "$exe")
mkdir -p "$artifacts"
work=$(mktemp -d "${TMPDIR:-/tmp}/holdwatch_fuzz.XXXXXX")
trap 'rm -rf "$work"' EXIT
# libFuzzer's defaults, written out: 2 GiB RSS and a 2 GiB single allocation are findings.
opts=(-rss_limit_mb=2048 -malloc_limit_mb=2048 -timeout=20 -print_final_stats=1
      "-artifact_prefix=$artifacts/$name-")
"$exe" "${opts[@]}" -max_total_time="$seconds" "$work" "$corpus"
