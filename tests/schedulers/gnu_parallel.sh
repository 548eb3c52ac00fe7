#!/usr/bin/env bash
# A sweep run as 3 shards by GNU parallel (Debian's `parallel`), merged, is byte-identical to
# the unsharded sweep (runs.csv, summary.json, junit.xml, index.html, every variant's files).
# Usage: gnu_parallel.sh BIPED9 SWEEP_FILE. Exit 77 (ctest: skipped) without GNU parallel.
set -euo pipefail
biped9=$1
sweep=$2
command -v parallel >/dev/null || { echo "GNU parallel is not installed"; exit 77; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export SOURCE_DATE_EPOCH=1700000000
status() { "$@" || [ $? -eq 1 ]; }  # exit 1: some variant failed, the folder is written
status "$biped9" sweep "$sweep" --quiet --jobs 2 --out "$work/whole"
status parallel --will-cite --halt now,fail=1 \
  "'$biped9' sweep '$sweep' --quiet --jobs 1 --shard {}/3 --out '$work/shard{}' || [ \$? -eq 1 ]" ::: 1 2 3
status "$biped9" merge "$work"/shard3 "$work"/shard1 "$work"/shard2 --quiet --out "$work/merged"
diff -r "$work/whole" "$work/merged"
echo "GNU parallel: 3 shards merged, byte-identical to the unsharded sweep"
