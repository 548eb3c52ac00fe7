#!/usr/bin/env bash
# Runs each libFuzzer target for SECONDS (default 20) from its seed corpus
# tests/fuzz/corpus/<target>/. The targets are built by preset asan (clang, ASan + UBSan,
# coverage-instrumented), which this script configures and builds if needed. New inputs go to a
# scratch directory, so the committed corpus stays as it is; a crash is written to
# build-asan/fuzz-artifacts/<target>-crash-… and fails the script.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-20}"
targets=(robot_file scenario csv)
cmake --preset asan >/dev/null
cmake --build --preset asan --parallel "$(nproc)" --target "${targets[@]/#/biped9_fuzz_}"
artifacts=build-asan/fuzz-artifacts
mkdir -p "${artifacts}"
for target in "${targets[@]}"; do
  scratch="$(mktemp -d)"
  echo "fuzz ${target}: ${seconds} s"
  status=0
  build-asan/tests/fuzz/biped9_fuzz_${target} -max_total_time="${seconds}" -timeout=10 \
    -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="${artifacts}/${target}-" \
    "${scratch}" "tests/fuzz/corpus/${target}" 2>"${artifacts}/${target}.log" || status=$?
  rm -rf "${scratch}"
  grep -E "^stat::number_of_executed_units|^Done" "${artifacts}/${target}.log" || true
  if ((status != 0)); then
    tail -n 40 "${artifacts}/${target}.log"
    exit "${status}"
  fi
done
