#!/usr/bin/env bash
# tools/kestrel runs bootstrap exactly when the build may be out of date: on a fake source tree (a copy of
# the wrapper, a bootstrap and a kestrel that only log their calls, a few sources) with a stamp, it skips
# bootstrap while nothing changed and runs it after a source is touched, added, deleted, renamed or
# copied in with its old time, after the top CMakeLists.txt or tools/bootstrap change, and when the
# binary or the stamp is missing; never for a file that is no input of the build.
#   kestrel_wrapper.sh SOURCE_DIR
set -euo pipefail
[ $# -eq 1 ] || { echo "usage: kestrel_wrapper.sh SOURCE_DIR" >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fake="$tmp/tree" calls="$tmp/calls"

mkdir -p "$fake"/{engine/sim,tools/cli,tests/unit,scripts,build/bin}
cp "$1/tools/kestrel" "$fake/tools/kestrel"
echo "project(fake)" >"$fake/CMakeLists.txt"
for f in engine/sim/simulation.cpp engine/sim/simulation.h engine/CMakeLists.txt tools/cli/main.cpp \
    tests/unit/a_test.cpp tests/unit/b_test.cpp scripts/takeoff.xml README.md; do
    echo "// $f" >"$fake/$f"
done
cat >"$fake/tools/bootstrap" <<'BOOT'
#!/usr/bin/env bash
set -euo pipefail
build="$(dirname "$0")/../build"
echo bootstrap >>"$CALLS"
mkdir -p "$build/bin"
printf '#!/bin/sh\n{ printf "kestrel"; printf " [%%s]" "$@"; echo; } >>"$CALLS"\nexit 3\n' >"$build/bin/kestrel"
chmod +x "$build/bin/kestrel"
touch "$build/.kestrel-stamp"
BOOT
chmod +x "$fake/tools/bootstrap"
export CALLS=$calls
stamp="$fake/build/.kestrel-stamp"

# Waits until a change made now is newer than the stamp (timestamps come in clock ticks).
settle() {
    until [ -n "$(find "$tmp/probe" -cnewer "$stamp" 2>/dev/null)" ]; do
        sleep 0.005
        : >"$tmp/probe"
    done
}
# Runs the wrapper with an argument holding a space and checks what it called and its exit code.
fails=0
expect() {
    local want=$1 what=$2 got rc=0
    : >"$calls"
    "$fake/tools/kestrel" run "a b" || rc=$?
    got=$(tr '\n' ',' <"$calls")
    if [ "$want" = rebuild ]; then want="bootstrap,kestrel [run] [a b],"; else want="kestrel [run] [a b],"; fi
    if [ "$got" != "$want" ] || [ "$rc" -ne 3 ]; then
        echo "FAIL: $what: called '$got' (exit code $rc), expected '$want' (exit code 3)"
        fails=$((fails + 1))
    else
        echo "ok: $what: ${got%,}"
    fi
    settle
}

expect rebuild "no stamp, no binary"
expect direct "nothing changed"
expect direct "nothing changed, again"
touch "$fake/engine/sim/simulation.cpp"; expect rebuild "a source touched"
echo "// edited" >>"$fake/engine/sim/simulation.h"; expect rebuild "a header edited"
echo "// new" >"$fake/engine/sim/wind.cpp"; expect rebuild "a source added"
rm "$fake/tests/unit/b_test.cpp"; expect rebuild "a test source deleted"
mv "$fake/tools/cli/main.cpp" "$fake/tools/cli/cli_main.cpp"; expect rebuild "a source renamed"
echo "// older" >"$tmp/older.cpp"; touch -d '2001-01-01' "$tmp/older.cpp"
cp -p "$tmp/older.cpp" "$fake/engine/sim/simulation.cpp"; expect rebuild "a source overwritten keeping an old time (cp -p)"
mkdir "$fake/engine/earth"; expect rebuild "a folder added"
touch "$fake/engine/CMakeLists.txt"; expect rebuild "engine/CMakeLists.txt touched"
touch "$fake/CMakeLists.txt"; expect rebuild "the top CMakeLists.txt touched"
touch "$fake/tools/bootstrap"; expect rebuild "tools/bootstrap touched"
rm "$fake/build/bin/kestrel"; expect rebuild "the binary missing"
rm "$stamp"; expect rebuild "the stamp missing"
touch "$fake/scripts/takeoff.xml" "$fake/README.md"; expect direct "only a script and the README touched (no inputs of the build)"

# The decision alone, as tools/bench/cli_overhead uses it: the wrapper sourced defines it and runs nothing.
: >"$calls"
(source "$fake/tools/kestrel" && kestrel_build_is_fresh "$fake" "$fake/build") ||
    { echo "FAIL: kestrel_build_is_fresh says a fresh build is stale"; fails=$((fails + 1)); }
touch "$fake/tests/unit/a_test.cpp"
(source "$fake/tools/kestrel" && ! kestrel_build_is_fresh "$fake" "$fake/build") ||
    { echo "FAIL: kestrel_build_is_fresh says a stale build is fresh"; fails=$((fails + 1)); }
[ ! -s "$calls" ] || { echo "FAIL: sourcing tools/kestrel ran: $(cat "$calls")"; fails=$((fails + 1)); }
[ "$fails" -eq 0 ] || { echo "$fails checks failed"; exit 1; }
echo "all checks passed"
