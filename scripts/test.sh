#!/usr/bin/env bash
# Quick start, command 2 (and CI): installs the build and test dependencies, builds with
# warnings as errors and runs the whole test suite.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup-deps.sh --test
bash scripts/build.sh -DBIPED9_WERROR=ON -DBIPED9_BUILD_TESTS=ON
ctest --test-dir build --output-on-failure --parallel "$(nproc)"
