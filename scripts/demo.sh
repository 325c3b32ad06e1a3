#!/usr/bin/env bash
# The README's main command: installs what is missing, builds, and runs the main job, writing
# its report under out/demo/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
out=${1:-out/demo}
# The simulated S1 voyage (Supramax, nickel ore, hold 3 above its TML, Hs 5 m beam seas) with the
# predictor in-process: its warnings print as they come, then the report is written to $out.
./build/cli/holdwatch voyage launch_configs/scenes/s1_supramax_liquefaction.yaml --out "$out" \
  --duration "${HOLDWATCH_DEMO_DURATION:-240}"
