#!/usr/bin/env bash
# The Debian package, as a user gets it: built by CPack's DEB generator from an existing release
# build (nothing rebuilt), installed with apt-get (its dependencies resolved), its `biped9 report`
# run from a folder outside the source tree into a temporary folder and required to pass, the
# installed robot file required to give the built-in robot's terms; then the package removed.
# usage: deb.sh BUILD_DIR. Exit 77 (skipped, saying why) when not root or without apt-get, and
# when a biped9 package is installed already (it is not this script's to replace or remove).
set -euo pipefail
build=$(realpath "$1")
skip() { echo "deb.sh: SKIPPED: $*"; exit 77; }
fail() { echo "deb.sh: FAILED: $*" >&2; exit 1; }
[[ $(id -u) -eq 0 ]] || skip "not root (apt-get installs the package)"
command -v apt-get >/dev/null || skip "no apt-get"
dpkg-query -W -f='${Status}' biped9 2>/dev/null | grep -q "install ok installed" &&
  skip "a biped9 package is installed already"

tmp=$(mktemp -d)
installed=false
cleanup() {
  if $installed; then apt-get remove -y -q biped9 >/dev/null; fi
  rm -rf "$tmp"
}
trap cleanup EXIT

(cd "$build" && cpack -G DEB -B "$tmp/deb" >"$tmp/cpack.log") || { cat "$tmp/cpack.log"; fail "cpack"; }
deb=$(echo "$tmp"/deb/biped9_*.deb)
[[ -f $deb ]] || fail "no package in $tmp/deb"
DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "$deb" >"$tmp/apt.log" ||
  { cat "$tmp/apt.log"; fail "apt-get install $deb"; }
installed=true
[[ $(command -v biped9) == /usr/bin/biped9 ]] || fail "biped9 is not /usr/bin/biped9"
for f in robots/table2.json scenarios/walk.json sweeps/walk-robustness.json; do
  [[ -f /usr/share/biped9/$f ]] || fail "/usr/share/biped9/$f not installed"
done

cd "$tmp"  # nothing of the source or build tree at hand
/usr/bin/biped9 --version
q=0.1,1.1,0.05,0.2,-0.4,0.1,-0.3,-0.2,0.15
cmp <(/usr/bin/biped9 model --q $q) \
  <(/usr/bin/biped9 model --q $q --robot /usr/share/biped9/robots/table2.json) ||
  fail "the installed robot file is not the built-in robot"
/usr/bin/biped9 report --out "$tmp/report" --width 320 --height 180 --fps 10 >"$tmp/report.log" ||
  { tail -20 "$tmp/report.log"; fail "the installed biped9 report (status $?)"; }
grep -q '^  "verdict": "pass",$' "$tmp/report/summary.json" || fail "summary.json's verdict is not pass"
apt-get remove -y -q biped9 >/dev/null
installed=false
[[ ! -e /usr/bin/biped9 ]] || fail "/usr/bin/biped9 left after removal"
echo "deb.sh: passed ($(basename "$deb"))"
