#!/usr/bin/env bash
# What kestrel run does to its output folder when something else is there or goes wrong (issue 19): a
# folder another run holds, two runs started together, links planted in the folder, an output that
# would overwrite an input, a full disk, SIGINT/SIGTERM/SIGHUP mid-run, a full stdout; and the load-time
# checks of the step, of clashing outputs and of late event delays.
#   run_outputs.sh KESTREL SOURCE_DIR
set -euo pipefail
kestrel=$1 src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
takeoff="$src/scripts/c172/takeoff.xml"
sphere="$src/scripts/nasa/atmos_01.xml"
fail() { echo "FAILED: $*" >&2; exit 1; }
# Every line of a CSV has the header's number of fields and the file ends with a line break.
whole_rows() {
    [ -s "$1" ] && [ "$(tail -c 1 "$1" | od -An -c | tr -d ' ')" = '\n' ] &&
        awk -F, 'NR == 1 { n = NF } NF != n { exit 1 }' "$1"
}

# A folder whose lock another process holds: refused at once.
mkdir held && : >held/.kestrel.lock
flock held/.kestrel.lock sleep 30 &
holder=$!
sleep 0.2
start=$(date +%s%N)
status=0
"$kestrel" run "$sphere" --out held >held.log 2>&1 || status=$?
took=$((($(date +%s%N) - start) / 1000000))
kill "$holder"
[ "$status" = 3 ] && grep -q "another kestrel run is writing into this folder" held.log || fail "held folder: exit $status: $(cat held.log)"
[ "$took" -lt 2000 ] || fail "held folder: took $took ms to refuse"
[ -z "$(find held -name '*.csv')" ] || fail "held folder: a CSV was written"

# Two runs into one folder, started together: each one that succeeds leaves its own bytes.
"$kestrel" run "$takeoff" --out alone >/dev/null 2>&1
"$kestrel" run "$takeoff" --out both >both1.log 2>&1 & a=$!
"$kestrel" run "$takeoff" --out both >both2.log 2>&1 & b=$!
sa=0 sb=0
wait "$a" || sa=$?
wait "$b" || sb=$?
for r in "$sa:both1.log" "$sb:both2.log"; do
    code=${r%%:*} log=${r#*:}
    [ "$code" = 0 ] || { [ "$code" = 3 ] && grep -q "another kestrel run" "$log"; } || fail "two runs: exit $code: $(cat "$log")"
done
[ "$sa" = 0 ] || [ "$sb" = 0 ] || fail "two runs: neither succeeded"
cmp both/c172_takeoff.csv alone/c172_takeoff.csv || fail "two runs: the output is not one run's own bytes"

# A link planted where the partial file goes is replaced, its target left alone.
mkdir planted && echo "precious" >precious.txt
ln -s "$work/precious.txt" planted/atmos_01.partial.csv
"$kestrel" run "$sphere" --out planted >/dev/null 2>&1 || fail "planted link: the run failed"
[ "$(cat precious.txt)" = precious ] || fail "planted link: its target was written"
[ -f planted/atmos_01.csv ] && [ ! -L planted/atmos_01.csv ] || fail "planted link: no output of its own"

# A linked folder inside --out: refused, nothing written through it.
sed 's|file="atmos_01.csv"|file="sub/atmos_01.csv"|; s|"../../aircraft/|"'"$src"'/aircraft/|' "$sphere" >sub.xml
mkdir linked elsewhere && ln -s "$work/elsewhere" linked/sub
status=0
"$kestrel" run sub.xml --out linked >linked.log 2>&1 || status=$?
[ "$status" = 3 ] && grep -q "is a symbolic link" linked.log || fail "linked folder: exit $status: $(cat linked.log)"
[ -z "$(ls -A elsewhere)" ] || fail "linked folder: an output escaped through the link"

# An output that would overwrite an input: the script itself, named like its output.
mkdir self
sed 's|"../../aircraft/|"'"$src"'/aircraft/|' "$sphere" >self/atmos_01.csv
status=0
"$kestrel" run self/atmos_01.csv --out self >self.log 2>&1 || status=$?
[ "$status" = 3 ] && grep -q "would overwrite the input" self.log || fail "output over input: exit $status: $(cat self.log)"
grep -q '<script' self/atmos_01.csv || fail "output over input: the script was overwritten"

# A full disk (a 64 KiB file-size limit): exit 3, the partial output whole up to its last row.
status=0
(ulimit -f 64 && "$kestrel" run "$takeoff" --out full) >full.log 2>&1 || status=$?
[ "$status" = 3 ] && grep -q "kept up to its last whole row" full.log || fail "full disk: exit $status: $(cat full.log)"
whole_rows full/c172_takeoff.partial.csv || fail "full disk: the partial output ends in half a row"
[ ! -e full/c172_takeoff.csv ] || fail "full disk: a complete-looking output was left"

# Signals mid-run: a message, exit 128 + the signal, whole rows kept.
for sig in INT TERM HUP; do
    "$kestrel" run "$src/scripts/c172/cruise.xml" --set "script/run@end=20000 s" --out "sig$sig" >"sig$sig.log" 2>&1 &
    pid=$!
    sleep 1
    kill -"$sig" "$pid"
    status=0
    wait "$pid" || status=$?
    want=$((128 + $(kill -l "$sig")))
    [ "$status" = "$want" ] || fail "SIG$sig: exit $status, expected $want: $(cat "sig$sig.log")"
    grep -q "interrupted by SIG$sig at t = .* every row written is whole" "sig$sig.log" || fail "SIG$sig: no message"
    whole_rows "sig$sig"/c172_cruise.partial.csv || fail "SIG$sig: the partial output ends in half a row"
done

# A long run on a terminal shows how far it has got (under script(1), which gives it one).
script -qec "timeout -s INT 4 $kestrel run $src/scripts/c172/cruise.xml --set 'script/run@end=20000 s' --out tty" tty.log >/dev/null 2>&1 || true
grep -aq "t = [0-9.]* s of 20000.000 s (" tty.log || fail "no progress line on a terminal: $(tr '\r' '\n' <tty.log | tail -3)"

# A resumed checkpoint is an input: an output named like it is refused.
"$kestrel" run "$sphere" --out ck --save-at 1 ck/atmos_01.csv >/dev/null 2>&1 && fail "a checkpoint over an output was accepted" || true
"$kestrel" run "$sphere" --out ck --save-at 1 ck.kcp >/dev/null 2>&1 || fail "the checkpoint run failed"
cp ck.kcp ck/atmos_01.csv
status=0
"$kestrel" run --resume ck/atmos_01.csv --out ck >ck.log 2>&1 || status=$?
[ "$status" = 2 ] && grep -q "is the checkpoint being resumed" ck.log || fail "output over the resumed checkpoint: exit $status: $(cat ck.log)"

# A full stdout is a failure, not exit 0.
status=0
"$kestrel" run "$sphere" --out stdout >/dev/full 2>stdout.log || status=$?
[ "$status" = 3 ] && grep -q "cannot write the summary" stdout.log || fail "full stdout: exit $status"

# Usage: a missing value, an empty --out, -h.
status=0; "$kestrel" run "$sphere" --out >u.log 2>&1 || status=$?
[ "$status" = 2 ] && grep -q -- "--out needs a value" u.log || fail "missing value: exit $status: $(cat u.log)"
status=0; "$kestrel" run "$sphere" --out "" >u.log 2>&1 || status=$?
[ "$status" = 2 ] && grep -q -- "--out needs a folder" u.log || fail "empty --out: exit $status: $(cat u.log)"
"$kestrel" run -h | grep -q "usage: kestrel run" || fail "run -h"

# At load: a step far past the stable bound; outputs that clash as a file and a folder; a late delay.
status=0; "$kestrel" run "$takeoff" --set "script/run@step=10 s" --out big >big.log 2>&1 || status=$?
[ "$status" = 1 ] && grep -q "takeoff.xml:[0-9]*: error: .*/<run>: the step, 10 s, is more than 4 times" big.log ||
    fail "huge step: exit $status: $(cat big.log)"
sed 's|<output file="atmos_01.csv" rate="10 Hz">|<output file="a.csv/b.csv" rate="10 Hz"><column signal="time"/></output><output file="a.csv" rate="10 Hz">|; s|"../../aircraft/|"'"$src"'/aircraft/|' "$sphere" >clash.xml
status=0; "$kestrel" run clash.xml --out clash >clash.log 2>&1 || status=$?
[ "$status" = 1 ] && grep -q "clash: one would be a folder holding the other" clash.log || fail "clash: exit $status: $(cat clash.log)"
sed 's|<run step="0.005 s" end="30 s"/>|<run step="0.005 s" end="30 s"/><event name="late" time="20 s" delay="15 s"><notify message="never"/></event>|; s|"../../aircraft/|"'"$src"'/aircraft/|' "$sphere" >late.xml
"$kestrel" run late.xml --out late >late.log 2>&1 || fail "late delay: the run failed: $(cat late.log)"
grep -q "warning: .*<event name=\"late\">: its actions come 15 s after its trigger.*they never happen" late.log ||
    fail "late delay: no warning: $(cat late.log)"
echo "outputs: held folder, two runs, planted links, input as output, full disk, signals, full stdout, usage and load checks as documented"
