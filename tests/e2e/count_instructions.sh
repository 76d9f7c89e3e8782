#!/usr/bin/env bash
# tools/bench/count_instructions on 20 steps: a row per case with its figure and budget. A case over its
# budget makes the counter exit 1; here that is a figure, not a failure.
#   count_instructions.sh SOURCE_DIR PROBE
set -uo pipefail
if ! command -v valgrind >/dev/null; then
    echo "KESTREL-SKIP: valgrind is not installed (apt-get install valgrind)"
    exit 0
fi
out=$("$1/tools/bench/count_instructions" --steps 20 --probe "$2")
rc=$?
echo "$out"
[ "$rc" -le 1 ] || exit 1
rows=$(echo "$out" | grep -cE '^(sphere|c172|uh60|csv) +[0-9]+ +[0-9]+  per (RK4 step|CSV value), (within|OVER)$')
[ "$rows" -eq 4 ] || { echo "expected a row for each of sphere, c172, uh60 and csv, found $rows"; exit 1; }
