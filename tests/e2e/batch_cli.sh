#!/usr/bin/env bash
# kestrel batch through the command line: the bundled C172 takeoff sweep on 2 threads; three of its
# flights flown again alone by kestrel run --set give the same CSV byte for byte; shards merge into the
# whole summary; a bad shard is a usage error; Ctrl-C stops with the summary of what finished.
#   batch_cli.sh KESTREL SOURCE_DIR
set -euo pipefail
kestrel=$1 src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
sweep="$src/scripts/batch/c172_takeoff_sweep.xml"
script="$src/scripts/c172/takeoff.xml"

fail() { echo "FAILED: $*" >&2; exit 1; }

status=0
"$kestrel" batch "$sweep" -j 2 --out whole >whole.log 2>&1 || status=$?
# One flight of the sweep (aft-loaded, flaps up) strikes its tail at rotation: exit 3, the rest ok.
[ "$status" = 3 ] || { cat whole.log; fail "the sweep exited $status, expected 3"; }
[ "$(wc -l <whole/summary.csv)" = 13 ] || fail "the summary does not hold 12 flights"
[ "$(grep -c ',ok,' whole/summary.csv)" = 11 ] || fail "not 11 flights ok"
grep -q '^3,.*,limit_exceeded,.*tail' whole/summary.csv || fail "flight 3 is not the tail strike"

# Flight 0 (flaps 0, no rear payload), 6 (0.3333, 120 kg), 11 (0.6667, 170 kg).
for f in "0 0 0" "6 0.3333 120" "11 0.6667 170"; do
    set -- $f
    "$kestrel" run "$script" --out "alone$1" --set "script/trim/set[signal=controls/flaps]@value=$2" \
        --set "aircraft/inputs/signal[payload/passengers]@initial=$3 kg" >/dev/null 2>&1 || fail "kestrel run of flight $1"
    cmp "alone$1/c172_takeoff.csv" "whole/flights/$(printf %04d "$1")/c172_takeoff.csv" ||
        fail "flight $1 of the batch differs from kestrel run --set"
done

for k in 1 2 3; do
    "$kestrel" batch "$sweep" -j 1 --quiet --out sharded --shard "$k/3" >/dev/null 2>&1 || [ $? = 3 ] || fail "shard $k/3"
done
"$kestrel" batch merge sharded/shard-1-of-3 sharded/shard-2-of-3 sharded/shard-3-of-3 -o merged.csv >/dev/null
cmp merged.csv whole/summary.csv || fail "the merged shards differ from the whole sweep"

# More shards than flights: the empty ones still write their (empty) summaries, and all 20 merge.
for k in $(seq 1 20); do
    "$kestrel" batch "$sweep" -j 1 --quiet --out many --shard "$k/20" >/dev/null 2>&1 || [ $? = 3 ] || fail "shard $k/20"
done
"$kestrel" batch merge $(seq -f 'many/shard-%g-of-20' 1 20) -o many.csv >/dev/null
cmp many.csv whole/summary.csv || fail "20 shards of 12 flights do not merge into the whole sweep"

for bad in 4/3 0/3 3 a/b; do
    status=0
    "$kestrel" batch "$sweep" --shard "$bad" >bad.log 2>&1 || status=$?
    [ "$status" = 2 ] && grep -q -- "--shard wants K/N" bad.log || fail "--shard $bad: exit $status: $(cat bad.log)"
done

# A second batch into a folder that a batch holds: refused at once, exit 1.
mkdir held && : >held/.kestrel.lock
flock held/.kestrel.lock sleep 30 &
holder=$!
sleep 0.2
status=0
"$kestrel" batch "$sweep" --out held >held.log 2>&1 || status=$?
kill "$holder"
[ "$status" = 1 ] && grep -q "another kestrel run is writing into this folder" held.log || fail "held folder: exit $status"

# Ctrl-C a little after the start: exit 130, every row that is there is a whole flight.
"$kestrel" batch "$sweep" -j 1 --out stopped >stopped.log 2>&1 &
pid=$!
sleep 0.4
kill -INT "$pid"
status=0
wait "$pid" || status=$?
[ "$status" = 130 ] || { cat stopped.log; fail "interrupted batch exited $status, expected 130"; }
grep -q "interrupted by SIGINT: the summary holds the" stopped.log || fail "no interrupt message"
rows=$(($(wc -l <stopped/summary.csv) - 1))
[ "$rows" -lt 12 ] || fail "the interrupt came too late to test (all 12 flights finished)"
if [ "$rows" -gt 0 ]; then
    # The rows are the first flights, and those that finished equal the whole sweep's.
    grep -v ',interrupted,' stopped/summary.csv | tail -n +2 >finished.csv || true
    head -n "$(($(wc -l <finished.csv) + 1))" whole/summary.csv | tail -n +2 | cmp - finished.csv ||
        fail "the finished flights of the interrupted batch differ from the whole sweep's"
fi
echo "kestrel batch: sweep, run --set, shards and merge, bad shards and Ctrl-C all as documented"
