#!/usr/bin/env bash
# Configures and builds biped9 (Release) into build/; extra arguments go to cmake's configure.
# Unity batches (CMAKE_UNITY_BUILD: the sources of a target compiled a few at a time as one
# translation unit) halve the CPU time of a whole build; -DCMAKE_UNITY_BUILD=OFF undoes it.
set -euo pipefail
cd "$(dirname "$0")/.."
generator=()
command -v ninja >/dev/null && generator=(-G Ninja)
if [[ ! -f build/CMakeCache.txt ]]; then
  cmake -S . -B build "${generator[@]}" -DCMAKE_BUILD_TYPE=Release -DCMAKE_UNITY_BUILD=ON "$@"
else
  cmake -S . -B build "$@" >/dev/null
fi
cmake --build build --parallel "$(nproc)"
