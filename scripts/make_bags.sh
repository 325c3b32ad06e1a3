#!/bin/sh
# Makes the voyages of bags/ with the project's own simulator (fixed seeds in bags/scenes/*.yaml)
# and writes what the predictor says on each (bags/expected/<name>.csv: every change of an alert,
# i.e. the first message of each (alert id, instance, state)). The same build makes the same
# bytes: recordings leave the simulator's wall-clock measurements out.
#   scripts/make_bags.sh [build-dir]      (default: build; needs build/cli/holdwatch)
# Run it after a change to the simulator or the predictor that is meant to change the bags or
# their expectations, and review the difference of bags/expected/ (bags/README.md lists them).
set -eu
cd "$(dirname "$0")/.."
BUILD=${1:-build}
HW="$BUILD/cli/holdwatch"
[ -x "$HW" ] || { echo "make_bags.sh: $HW not built" >&2; exit 1; }
mkdir -p bags/expected
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
for name in calm_dry building_liquefaction rapid_liquefaction_heel; do
  "$HW" simulate "bags/scenes/$name.yaml" --record "bags/$name.bag"
  "$HW" replay "bags/$name.bag" --out "$TMP/$name" --quiet --no-plot
  # t_s,priority,state,alert_id,instance of each alert state change (the cyclic repeats left out).
  awk -F, 'NR == 1 { print "t_s,priority,state,alert_id,instance"; next }
           !seen[$4 "/" $5 "/" $3]++ { print $1 "," $2 "," $3 "," $4 "," $5 }' \
      "$TMP/$name/warnings.csv" > "bags/expected/$name.csv"
  echo "bags/$name.bag: $(wc -c < "bags/$name.bag") bytes; $(($(wc -l < "bags/expected/$name.csv") - 1)) alert changes"
done
