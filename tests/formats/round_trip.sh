#!/usr/bin/env bash
# A robot file exported as MJCF and as URDF and given back to --robot runs as the JSON does: the
# same bytes of every built-in scenario's run (simulate's CSV and exit status) and of the Box2D
# comparison of the walk, for Table II and for a robot whose every parameter is its own.
# usage: round_trip.sh BIPED9 TABLE2_JSON
set -euo pipefail
exe=$1 table2=$2
fail() { echo "round_trip.sh: $*" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cat >"$tmp/own.json" <<'JSON'
{
  "gravity": 9.79,
  "torso": {"length": 0.45, "mass": 51.5, "inertia": 3.61, "com": [0.012, 0.195]},
  "leg1": {
    "thigh": {"length": 0.57, "mass": 9.7, "inertia": 0.301, "com_fraction": 0.45},
    "shank": {"length": 0.59, "mass": 7.2, "inertia": 0.213, "com_fraction": 0.43},
    "foot": {"length": 0.28, "mass": 1.45, "inertia": 0.0121, "com_fraction": 0.37}
  },
  "leg2": {
    "thigh": {"length": 0.575, "mass": 9.6, "inertia": 0.295, "com_fraction": 0.46},
    "shank": {"length": 0.585, "mass": 7.4, "inertia": 0.221, "com_fraction": 0.44},
    "foot": {"length": 0.29, "mass": 1.55, "inertia": 0.0118, "com_fraction": 0.41}
  }
}
JSON
# run SCENARIO ROBOT OUT: the run's CSV and then its exit status, into $tmp/OUT.
run() {
  local status=0
  "$exe" simulate --scenario "$1" --robot "$2" --csv "$tmp/$3" --quiet 2>/dev/null || status=$?
  echo "status $status" >>"$tmp/$3"
}
scenarios="flight step walk jump run slope stairs"  # every built-in that takes a robot
for robot in "$table2" "$tmp/own.json"; do
  "$exe" export --format mjcf --robot "$robot" --out "$tmp/robot.xml"
  "$exe" export --format urdf --robot "$robot" --out "$tmp/robot.urdf"
  for s in $scenarios; do
    run "$s" "$robot" json.out
    for copy in robot.xml robot.urdf; do
      run "$s" "$tmp/$copy" copy.out
      cmp "$tmp/json.out" "$tmp/copy.out" || fail "$s with $(basename "$robot") as $copy differs"
      rm "$tmp/copy.out"
    done
    tail -1 "$tmp/json.out" | sed "s/^/$s $(basename "$robot"): /"
    rm "$tmp/json.out"
  done
  "$exe" compare --scenario walk --robot "$robot" --json "$tmp/compare.json" --csv "$tmp/c.csv"
  for copy in robot.xml robot.urdf; do
    "$exe" compare --scenario walk --robot "$tmp/$copy" --json "$tmp/compare2.json" --csv "$tmp/c2.csv"
    cmp "$tmp/c.csv" "$tmp/c2.csv" || fail "compare's CSV with $(basename "$robot") as $copy differs"
    cmp "$tmp/compare.json" "$tmp/compare2.json" ||
      fail "compare's JSON with $(basename "$robot") as $copy differs"
  done
done
echo "round_trip.sh: passed"
