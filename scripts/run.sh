#!/usr/bin/env bash
# Quick start, command 1: installs what biped9 needs, builds it and runs the main job.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup-deps.sh
bash scripts/build.sh
./build/src/cli/biped9 model --q 0,1.16,0,0,0,0,0,0,0 --qd 0,0,0,0,0,0,0,0,0
