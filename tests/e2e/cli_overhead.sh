#!/usr/bin/env bash
# tools/bench/cli_overhead on 3 runs prints its table row (a smoke test: no time is asserted). It measures
# the wrapper's up-to-date path, so it wants build/ stamped up to date by tools/bootstrap (as tools/test
# leaves it); otherwise it reports itself skipped rather than build from inside the test suite, except
# under CI=true.
#   cli_overhead.sh SOURCE_DIR
set -euo pipefail
[ $# -eq 1 ] || { echo "usage: cli_overhead.sh SOURCE_DIR" >&2; exit 2; }
src=$(realpath "$1")
source "$src/tools/kestrel" # defines kestrel_build_is_fresh only
if ! kestrel_build_is_fresh "$src" "$src/build"; then
    why="$src/build is not stamped up to date (tools/bootstrap builds it and leaves the stamp)"
    [ "${CI:-}" != true ] || { echo "FAIL: $why"; exit 1; }
    echo "KESTREL-SKIP: $why"
    exit 0
fi
out=$("$src/tools/bench/cli_overhead" 3)
echo "$out"
ms='[0-9]+\.[0-9] ms'
grep -Eq "^\| tools/kestrel on an up-to-date build \| 3 \| $ms \| $ms \| -?$ms \| -?$ms \| 50 ms \|$" <<<"$out" ||
    { echo "FAIL: no row of figures in the output above"; exit 1; }
