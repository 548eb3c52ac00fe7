#!/usr/bin/env bash
# biped9 --version: the built executable prints the project's version and the commit of the
# header it was built with (HEADER, report/version.hpp); version.cmake writes there the source
# tree's HEAD commit, and "unknown" for a source tree outside git (a tarball) or a folder inside
# another repository. (The executable against HEAD itself would fail after a commit not built.)
# usage: version.sh BIPED9 SOURCE_DIR VERSION HEADER
set -euo pipefail
exe=$1 source=$2 version=$3 header=$4
fail() { echo "version.sh: $*" >&2; exit 1; }

commit=$(sed -n 's/.*kGitCommit = "\([0-9a-f]*\)";/\1/p' "$header")
[[ $commit =~ ^[0-9a-f]{12}$ ]] || fail "no commit in $header"
out=$("$exe" --version)
[[ $out == "biped9 $version (commit $commit)" ]] || fail "got '$out', want commit $commit"
commit=$(git -C "$source" rev-parse --short=12 HEAD)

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
