#!/usr/bin/env bash
# Side-by-side speed of holdwatch's DEM and LAMMPS on the V1 sway scene (docs/performance.md).
#
#   scripts/bench_dem_vs_lammps.sh [TSIM] [REPEATS] [SIZES]
#     TSIM     simulated seconds of sway per run (default 5)
#     REPEATS  interleaved repetitions; the table shows the best of each (default 1)
#     SIZES    disk counts (default "256 1024 2844")
#   Environment: BUILD_DIR (default build), LAMMPS_DIR (default ../shared/bench/lammps),
#                LAMMPS_WORK (default ${TMPDIR:-/tmp}/holdwatch-lammps), CORE (default 0),
#                HOLDWATCH_INIT=0 to start holdwatch from its own lattice fill instead of
#                LAMMPS's initial positions.
#
# Builds Release if needed. For each size and model, runs LAMMPS (run.sh, pinned to CORE) and then
# holdwatch_bench pinned to the same core, so both figures come from the same minute. Both
# settle 3 s from the same random insertion (LAMMPS's init_N.csv) outside the timed region; only
# the sway phase is timed. Throughput = particles x steps / wall seconds of the stepping.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
TSIM=${1:-5}; REPEATS=${2:-1}; SIZES=${3:-"256 1024 2844"}
DT=1e-4
BUILD_DIR=${BUILD_DIR:-$here/build}
LAMMPS_DIR=${LAMMPS_DIR:-$here/../shared/bench/lammps}
export LAMMPS_WORK=${LAMMPS_WORK:-${TMPDIR:-/tmp}/holdwatch-lammps}
CORE=${CORE:-0}
HOLDWATCH_INIT=${HOLDWATCH_INIT:-1}

[ -x "$LAMMPS_DIR/run.sh" ] || { echo "no LAMMPS runner at $LAMMPS_DIR/run.sh" >&2; exit 2; }
if [ ! -x "$BUILD_DIR/bench/holdwatch_bench" ]; then
  cmake -S "$here" -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release >/dev/null
fi
build_type=$(awk -F= '/^CMAKE_BUILD_TYPE:/{print $2}' "$BUILD_DIR/CMakeCache.txt")
[ "$build_type" = Release ] || { echo "$BUILD_DIR is a '$build_type' build; use a Release one" >&2; exit 2; }
cmake --build "$BUILD_DIR" --target holdwatch_bench -j 2 >/dev/null
pin=""; command -v taskset >/dev/null 2>&1 && pin="taskset -c $CORE"
mkdir -p "$LAMMPS_WORK"

# The scene of the LAMMPS scripts (in.common): kn = 1e5 N/m for a pair of equal disks (PFC
# k_n = 2 rbar t E*/L = t E* with E* = 1e5 Pa, t = 1 m), ks = kn/2, mu 0.8, mu_r 0.6, normal
# damping ratio 0.2, no shear dashpot, full linear dashpot (tension allowed, as LAMMPS).
hw_args=(--friction 0.8 --rolling-friction 0.6 --settle 3
         --set cargo.contact.damping_shear=0 --set cargo.contact.dashpot_mode=0)

results=$(mktemp); trap 'rm -f "$results"' EXIT
for rep in $(seq 1 "$REPEATS"); do
  for n in $SIZES; do
    for pair in "hooke linear" "roll rolling"; do
      set -- $pair; lmodel=$1; hmodel=$2
      lout=$(LAMMPS_WORK=$LAMMPS_WORK "$LAMMPS_DIR/run.sh" "$lmodel" "$n" "$DT" "$TSIM")
      lps=$(sed -n 's/.*particle_steps_per_s=\([^ ]*\).*/\1/p' <<<"$lout")
      init=(); [ "$HOLDWATCH_INIT" = 1 ] && init=(--init "$LAMMPS_WORK/init_$n.csv")
      hout=$($pin "$BUILD_DIR/bench/holdwatch_bench" "$here/launch_configs/scenes/v1_sway_$n.yaml" \
               --model "$hmodel" --duration "$TSIM" "${hw_args[@]}" "${init[@]}")
      hps=$(sed -n 's/.*particle_steps_per_s=\([^ ]*\).*/\1/p' <<<"$hout")
      hlist=$(sed -n 's/.*list_entries_per_disk=\([^ ]*\).*/\1/p' <<<"$hout")
      llist=$(awk '/^Ave neighs\/atom/{print $4}' "$LAMMPS_WORK/shake_${lmodel}_${n}_${DT}.log")
      echo "rep $rep: $lmodel N=$n lammps=$lps holdwatch=$hps" >&2
      echo "$lmodel $n $lps $hps $llist $hlist" >>"$results"
    done
  done
done

echo
echo "V1 sway scene, dt $DT s, $TSIM s simulated per run, best of $REPEATS, one core (taskset -c $CORE)"
echo "$(date -u '+%Y-%m-%d %H:%M UTC'), $(lscpu 2>/dev/null | sed -n 's/^Model name: *//p' | head -1)"
printf '%-34s %6s %14s %14s %7s %13s\n' "model (LAMMPS vs holdwatch)" N "LAMMPS p-st/s" "holdwatch" ratio "list/disk L|h"
for lmodel in hooke roll; do
  for n in $SIZES; do
    awk -v m="$lmodel" -v n="$n" '$1==m && $2==n {if ($3>l) l=$3; if ($4>h) h=$4; ll=$5; hl=$6}
      END {name = (m=="hooke") ? "hooke/history vs linear" : "granular+rolling sds vs rolling_res";
           printf "%-34s %6d %14.4g %14.4g %6.2fx %6.2f|%-6.2f\n", name, n, l, h, h/l, ll, hl}' "$results"
  done
done
cat <<'EOF'

Differences between the two scenes (same box, sway, disks, kn, ks = kn/2, mu, mu_r, normal damping):
  * wall stiffness: LAMMPS uses the pair kn for the walls; holdwatch the PFC convention
    k_n = 2 rbar t E*/L with L = r at a wall, i.e. twice the pair kn (2e5 N/m).
  * tangential dashpot: LAMMPS has none; holdwatch runs here with damping_shear = 0 too
    (its default scenes use 0.2), and dashpot_mode 0 (tension allowed, as LAMMPS).
  * rolling resistance: LAMMPS sds spring k_roll = kt on a rolling displacement, limit mu_r Fn;
    holdwatch PFC kr = ks rbar^2 on the relative rotation, limit mu_r rbar Fn.
  * integration frame: LAMMPS moves the walls (fix wall/gran wiggle); holdwatch integrates in the
    hold frame (walls fixed, fictitious forces), same motion x = A (1 - cos(2 pi f t)).
  * neighbour lists: LAMMPS skin = r (rebuild check every step); holdwatch skin = r/2, hold frame.
  * start: both settle 3 s from LAMMPS's init_N.csv (unless HOLDWATCH_INIT=0), each with its own
    contact law, so the beds (and list sizes, column "list/disk") are similar, not identical.
EOF
