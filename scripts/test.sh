#!/usr/bin/env bash
# Quick start, command 2 (and CI): installs the build and test dependencies, checks the format
# of src/ and tests/, builds with warnings as errors and runs the whole test suite.
# With --sanitizers it then runs the suite again under ASan + UBSan (preset asan, build-asan/)
# and each fuzz target for BIPED9_FUZZ_SECONDS (default 20) s (scripts/fuzz.sh, preset fuzz).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup-deps.sh --test
find src tests \( -name '*.cpp' -o -name '*.hpp' \) -print0 | sort -z |
  xargs -0 clang-format --dry-run --Werror
bash scripts/build.sh -DBIPED9_WERROR=ON -DBIPED9_BUILD_TESTS=ON
ctest --test-dir build --output-on-failure --parallel "$(nproc)"
if [[ "${1:-}" == "--sanitizers" ]]; then
  cmake --preset asan >/dev/null
  cmake --build --preset asan --parallel "$(nproc)"
  ctest --preset asan --parallel "$(nproc)"
  bash scripts/fuzz.sh "${BIPED9_FUZZ_SECONDS:-20}"
fi
