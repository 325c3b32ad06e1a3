#!/usr/bin/env bash
# The README's main command: installs what is missing, builds, and runs the main job, writing
# its report under out/demo/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
out=${1:-out/demo}
./build/cli/holdwatch run launch_configs/scenes/v1_sway_1024.yaml --out "$out" \
  --set time.duration_s=20 --set time.snapshot_interval_s=10
echo "report: $out/timeseries.csv, $out/plot.png, $out/snapshots/"
