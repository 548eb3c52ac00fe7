#!/usr/bin/env bash
# Builds the libFuzzer targets (preset fuzz: clang, ASan + UBSan) and runs each for SECONDS
# (default 20) from its seed corpus tests/fuzz/corpus/<target>/. New inputs go to a scratch
# directory, so the committed corpus stays as it is; a crash is written to
# build-fuzz/artifacts/<target>-crash-… and fails the script.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-20}"
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz --parallel "$(nproc)"
mkdir -p build-fuzz/artifacts
for target in robot_file scenario csv; do
  scratch="$(mktemp -d)"
  echo "fuzz ${target}: ${seconds} s"
  status=0
  build-fuzz/tests/fuzz/biped9_fuzz_${target} -max_total_time="${seconds}" -timeout=10 \
    -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="build-fuzz/artifacts/${target}-" \
    "${scratch}" "tests/fuzz/corpus/${target}" 2>"build-fuzz/artifacts/${target}.log" || status=$?
  rm -rf "${scratch}"
  grep -E "^stat::number_of_executed_units|^Done" "build-fuzz/artifacts/${target}.log" || true
  if ((status != 0)); then
    tail -n 40 "build-fuzz/artifacts/${target}.log"
    exit "${status}"
  fi
done
