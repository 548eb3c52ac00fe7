#!/usr/bin/env bash
# Quick start, command 2 (and CI): installs the build and test dependencies, then, in order:
# checks the format of src/ and tests/; builds in release (gcc) with warnings as errors and runs
# the whole test suite; runs a sweep as a Slurm job array on a cluster of one node it starts
# (tests/schedulers/slurm.sh); builds, installs, runs and removes the Debian package
# (tests/package/deb.sh); builds with clang under ASan + UBSan (preset asan, build-asan/, the
# libFuzzer targets included) and runs the suite again; runs the libFuzzer targets at once for
# BIPED9_FUZZ_SECONDS (default 20) s (scripts/fuzz.sh). Each stage prints its wall time.
set -euo pipefail
cd "$(dirname "$0")/.."
stage_start=${SECONDS}
stage_done() {
  echo "test.sh: $1: $((SECONDS - stage_start)) s"
  stage_start=${SECONDS}
}
bash scripts/setup-deps.sh --test
find src tests \( -name '*.cpp' -o -name '*.hpp' \) -print0 | sort -z |
  xargs -0 clang-format --dry-run --Werror
stage_done "dependencies and format"
bash scripts/build.sh -DBIPED9_WERROR=ON -DBIPED9_BUILD_TESTS=ON
ctest --test-dir build --output-on-failure --parallel "$(nproc)" -E '^sweep_slurm$'
stage_done "release build and tests"
# A Slurm cluster of one node started here (as root), the sweep run as its job array; it says
# SKIPPED and why where it cannot run (not root, no Slurm), which fails the stage in CI (CI=true:
# root, and the packages were just installed).
bash tests/schedulers/slurm.sh build/src/cli/biped9 tests/schedulers/steps.json ||
  { status=$?; [[ $status -eq 77 && "${CI:-}" != true ]] || exit "$status"; }
stage_done "slurm job array"
# The Debian package of the release build (CPack, nothing rebuilt) installed, its report run and
# passed, the package removed (tests/package/deb.sh); skipped as the Slurm stage is.
bash tests/package/deb.sh build ||
  { status=$?; [[ $status -eq 77 && "${CI:-}" != true ]] || exit "$status"; }
stage_done "debian package"
cmake --preset asan >/dev/null
cmake --build --preset asan --parallel "$(nproc)"
ctest --preset asan --parallel "$(nproc)" -E '^sweep_slurm$'
stage_done "asan build and tests"
bash scripts/fuzz.sh "${BIPED9_FUZZ_SECONDS:-20}"
stage_done "fuzz runs"
