#!/usr/bin/env bash
# biped9 --version: the built executable prints the project's version and the source tree's
# HEAD commit; version.cmake, run on a source tree outside git (a tarball) or on a folder inside
# another repository, writes "unknown" and the executable then says it was built outside git.
# usage: version.sh BIPED9 SOURCE_DIR VERSION
set -euo pipefail
exe=$1 source=$2 version=$3
fail() { echo "version.sh: $*" >&2; exit 1; }

commit=$(git -C "$source" rev-parse --short=12 HEAD)
out=$("$exe" --version)
[[ $out == "biped9 $version (commit $commit)" ]] || fail "got '$out', want commit $commit"

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
header_of() {  # the header version.cmake writes for source tree $1
  cmake -DSOURCE_DIR="$1" -DTEMPLATE="$source/src/report/version.hpp.in" -DOUT="$tmp/version.hpp" \
    -DBIPED9_VERSION="$version" -P "$source/src/report/version.cmake"
  cat "$tmp/version.hpp"
}
want="kGitCommit = \"unknown\";"
mkdir "$tmp/tarball"
[[ $(header_of "$tmp/tarball") == *"$want"* ]] || fail "a tree outside git: not 'unknown'"
git init -q "$tmp/other"
git -C "$tmp/other" -c user.name=t -c user.email=t@t commit -q --allow-empty -m other
mkdir "$tmp/other/extracted"
[[ $(header_of "$tmp/other/extracted") == *"$want"* ]] || fail "inside another repository"
[[ $(header_of "$source") == *"kGitCommit = \"$commit\";"* ]] || fail "the source tree's commit"
[[ $(header_of "$source") == *"kVersion = \"$version\";"* ]] || fail "the version"
echo "version.sh: passed"
