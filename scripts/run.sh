#!/usr/bin/env bash
# Quick start, command 1: installs what biped9 needs, builds it and runs the main job, the
# validation report of every built-in scenario (reports/default/, open index.html in a
# browser). Extra arguments go to `biped9 report`. Exit status: the report's (0 all checks
# passed, 1 a check failed, 2 bad input).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup-deps.sh
bash scripts/build.sh -DBIPED9_BUILD_TESTS=OFF  # only what the report needs
status=0
./build/src/cli/biped9 report "$@" || status=$?
if ((status <= 1 && $# == 0)); then
  echo "Open $(pwd)/reports/default/index.html in a browser (summary.json and junit.xml beside it)."
fi
exit "$status"
