#!/usr/bin/env bash
# analysis/voyage_picture.py on a hand-written run directory (tests/analysis/voyage_picture_run/:
# hold 2 monitored, two forecasts, an alarm silenced, sounding again and rectified, cyclic
# repeats): the picture is a PNG of a non-trivial size; the repeats merge into one bar per state
# interval; a missing or malformed CSV exits 1 naming the file, the column and the reason, and
# draws nothing.
# Usage: tests/analysis/voyage_picture_test.sh [path/to/voyage_picture.py]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
script=${1:-$here/../../analysis/voyage_picture.py}
fixture=$here/voyage_picture_run
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
min_png_bytes=40000  # a blank figure of this size is under 15 kB

fail() { echo "FAIL: $*" >&2; exit 1; }

copy() { mkdir "$tmp/$1" && cp "$fixture"/*.csv "$tmp/$1/"; }

# The picture, under another name (replay's).
copy good
/usr/bin/python3 "$script" --name replay.png --title fixture "$tmp/good" >"$tmp/good.out" 2>&1 \
  || fail "the fixture was refused: $(cat "$tmp/good.out")"
png=$tmp/good/replay.png
[[ -f $png ]] || fail "$png was not written"
[[ $(head -c 4 "$png" | od -An -c | tr -d ' ') == 211PNG ]] || fail "$png is not a PNG"
size=$(stat -c %s "$png")
(( size >= min_png_bytes )) || fail "$png is only $size bytes"

# The state intervals: repeats merged, a state holds until the alert's next change, "normal" is
# not drawn, and a standing alert runs to the end of the run (100 s).
intervals=$(cd "$(dirname "$script")" && /usr/bin/python3 -c '
import sys, voyage_picture as v
run = v.load_run(sys.argv[1])
for key, alert in sorted(run["alerts"].items()):
    for i in v.state_intervals(alert["rows"], run["end"]):
        print(*key, *i)
' "$tmp/good")
expected="9101 2 15.0 100.0 caution active-acknowledged
9102 2 30.0 45.0 warning active-unacknowledged
9102 2 45.0 80.0 warning active-acknowledged
9104 0 60.0 65.0 alarm active-unacknowledged
9104 0 65.0 85.0 alarm active-silenced
9104 0 85.0 88.0 alarm active-unacknowledged
9104 0 88.0 95.0 alarm rectified-unacknowledged"
[[ $intervals == "$expected" ]] || fail "state intervals:
$intervals
expected:
$expected"

# expect_refusal NAME PATTERN: the script exits 1, says PATTERN on stderr and draws nothing.
expect_refusal() {
  local rc=0
  /usr/bin/python3 "$script" "$tmp/$1" >/dev/null 2>"$tmp/$1.err" || rc=$?
  (( rc == 1 )) || fail "$1: exit status $rc, expected 1"
  grep -q -- "$2" "$tmp/$1.err" || fail "$1: expected a message matching '$2', got: $(cat "$tmp/$1.err")"
  ! compgen -G "$tmp/$1/*.png" >/dev/null || fail "$1: a picture drawn from refused files"
}

copy missing
rm "$tmp/missing/forecast.csv"
expect_refusal missing "forecast.csv: missing"
copy fraction
sed -i '4s/,0.06,/,1.4,/' "$tmp/fraction/nowcast.csv"
expect_refusal fraction "nowcast.csv: line 4: column liquefied_fraction: 1.4 is outside 0..1"
copy state
sed -i '4s/active-unacknowledged/acknowledged/' "$tmp/state/warnings.csv"
expect_refusal state "warnings.csv: line 4: column state: 'acknowledged' is not one of normal"
copy header
sed -i '1s/hold2_liquefied_fraction/hold_2_liquefied_fraction/' "$tmp/header/truth.csv"
expect_refusal header "truth.csv: the header lacks column(s) hold2_liquefied_fraction"
copy order
sed -i '3s/,0.12,0.18,0.25,/,0.2,0.18,0.25,/' "$tmp/order/forecast.csv"
expect_refusal order "forecast.csv: line 3: columns liquefied_p10/p50/p90: 0.2, 0.18, 0.25 are not in rising order"
copy fields
echo "110,2,0.8" >>"$tmp/fields/nowcast.csv"
expect_refusal fields "nowcast.csv: line 13: 3 fields, the header has 7"
# One bad directory of several: nothing is drawn in either.
copy first
expect_refusal_pair() {
  local rc=0
  /usr/bin/python3 "$script" "$tmp/first" "$tmp/state" >/dev/null 2>"$tmp/pair.err" || rc=$?
  (( rc == 1 )) || fail "two directories, one bad: exit status $rc, expected 1"
  ! compgen -G "$tmp/first/*.png" >/dev/null || fail "a picture drawn while another directory was refused"
}
expect_refusal_pair
echo "voyage_picture ok"
