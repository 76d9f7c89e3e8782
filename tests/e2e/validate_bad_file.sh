#!/usr/bin/env bash
# kestrel validate on a bad-input case whose aircraft has an unknown component: the aircraft and the
# script that names it each give that located error and a verdict of one error, and the exit code is 1.
set -uo pipefail
kestrel=$1 dir=$2
out=$("$kestrel" validate "$dir/aircraft.xml" "$dir/script.xml")
rc=$?
printf '%s\n' "$out"
[ "$rc" -eq 1 ] || { echo "exit code $rc, expected 1" >&2; exit 1; }
error="$dir/aircraft.xml:46: error: <aircraft name=\"bad-input baseline\">/<components>/<engine name=\"piston\">: unknown component <engine>;"
[ "$(grep -cF -- "$error" <<<"$out")" -eq 2 ] || { echo "expected the error twice: $error" >&2; exit 1; }
grep -qxF -- "$dir/aircraft.xml: 1 error" <<<"$out" || { echo "no verdict for the aircraft" >&2; exit 1; }
grep -qxF -- "$dir/script.xml: 1 error" <<<"$out" || { echo "no verdict for the script" >&2; exit 1; }
