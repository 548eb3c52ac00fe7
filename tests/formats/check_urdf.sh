#!/usr/bin/env bash
# The exported URDF passes urdfdom's check_urdf (liburdfdom-tools), and the tree it reads is
# biped9's: the root base, the planar chain x_slider → y_slider → torso, two legs of three links
# each ending in a toe link, 13 links in all. The MJCF is checked by MuJoCo (test_mjcf_mujoco).
# usage: check_urdf.sh BIPED9 ROBOT_FILE
set -euo pipefail
exe=$1 robot=$2
fail() { echo "check_urdf.sh: $*" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$exe" export --format urdf --robot "$robot" --out "$tmp/robot.urdf"
check_urdf "$tmp/robot.urdf" >"$tmp/check.txt" || { cat "$tmp/check.txt"; fail "check_urdf refuses it"; }
grep -q "^root Link: base has 1 child(ren)$" "$tmp/check.txt" || fail "the root is not base"
tree=$(grep -o "child([0-9]*):  *[a-z_0-9]*" "$tmp/check.txt" | awk '{print $2}' | tr '\n' ' ')
want="x_slider y_slider torso thigh1 shank1 foot1 toe1 thigh2 shank2 foot2 toe2 "
[[ $tree == "$want" ]] || { cat "$tmp/check.txt"; fail "the tree is '$tree', not '$want'"; }
echo "check_urdf.sh: passed"
