#!/usr/bin/env bash
# Runs the libFuzzer targets at once, each for SECONDS (default 20) s of wall time from its seed
# corpus tests/fuzz/corpus/<target>/. The targets are part of the sanitized build (preset asan,
# build-asan/: clang, ASan + UBSan, the input parsers and the gait planner coverage-instrumented);
# this script configures it and builds them (build preset fuzz: the fuzz targets and what they
# link) if needed. New inputs go to a scratch directory, so the committed corpus stays as it is;
# a crash is written to build-asan/fuzz-artifacts/<target>-crash-… and fails the script.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-20}"
targets=(robot_file scenario csv mjcf urdf)
cmake --preset asan >/dev/null
cmake --build --preset fuzz --parallel "$(nproc)"
artifacts=build-asan/fuzz-artifacts
mkdir -p "${artifacts}"
scratch="$(mktemp -d)"
trap 'rm -rf "${scratch}"' EXIT

# One target's run; its log in the artifacts folder.
fuzz() {
  local target=$1
  mkdir -p "${scratch}/${target}"
  build-asan/tests/fuzz/biped9_fuzz_${target} -max_total_time="${seconds}" -timeout=10 \
    -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="${artifacts}/${target}-" \
    "${scratch}/${target}" "tests/fuzz/corpus/${target}" 2>"${artifacts}/${target}.log"
}

declare -A pid
for target in "${targets[@]}"; do
  echo "fuzz ${target}: ${seconds} s"
  fuzz "${target}" &
  pid[${target}]=$!
done
failed=0
for target in "${targets[@]}"; do
  status=0
  wait "${pid[${target}]}" || status=$?
  echo "fuzz ${target}: $(grep -E '^stat::number_of_executed_units' "${artifacts}/${target}.log" ||
    echo 'no stats')"
  if ((status != 0)); then
    tail -n 40 "${artifacts}/${target}.log"
    failed=${status}
  fi
done
exit "${failed}"
