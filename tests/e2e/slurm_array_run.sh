#!/usr/bin/env bash
# A 4-task Slurm job array flies the same script four times, identically: proves the one-node cluster
# of slurm_cluster.sh (daemons up, an array scheduled, waited for, every task's output there) on its own,
# apart from any sweep. Reports itself skipped when the daemons cannot start, except under CI=true.
#   slurm_array_run.sh KESTREL_BIN SOURCE_DIR
set -euo pipefail
[ $# -eq 2 ] || { echo "usage: slurm_array_run.sh KESTREL_BIN SOURCE_DIR" >&2; exit 2; }
kestrel=$(realpath "$1") src=$(realpath "$2")
script="$src/scripts/nasa/atmos_01.xml"
source "$(dirname "${BASH_SOURCE[0]}")/slurm_cluster.sh"

tmp=$(mktemp -d /tmp/kestrel-slurm.XXXXXX)
trap 'rm -rf "$tmp"' EXIT
chmod 711 "$tmp" # the munge user reaches its socket's folder through it
slurm_up "$tmp/cluster" || slurm_unavailable "$SLURM_UP_ERROR"

out="$tmp/out"
mkdir "$out"
printf '#!/usr/bin/env bash\nset -euo pipefail\nexec %q run %q --out %q/task-"$SLURM_ARRAY_TASK_ID"\n' \
    "$kestrel" "$script" "$out" >"$tmp/job.sh"
slurm_run_array 4 "$tmp/job.sh" "$tmp/logs"

for k in 1 2 3 4; do
    [ -n "$(ls -A "$out/task-$k" 2>/dev/null)" ] || { echo "FAIL: task $k wrote nothing in $out/task-$k" >&2; exit 1; }
done
for k in 2 3 4; do
    diff -r "$out/task-1" "$out/task-$k" >&2 || { echo "FAIL: task $k's output differs from task 1's" >&2; exit 1; }
done
echo "4 array tasks flew $(basename "$script") to the same output: $(cd "$out/task-1" && ls | tr '\n' ' ')"
