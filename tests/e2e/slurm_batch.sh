#!/usr/bin/env bash
# A sweep run as a 4-task Slurm job array, a shard a task, then merged, gives the summary that one
# `kestrel batch` of the whole sweep gives, byte for byte: what the README's cluster example promises.
# Brings up the one-node cluster of slurm_cluster.sh; reports itself skipped when the daemons cannot
# start, except under CI=true.
#   slurm_batch.sh KESTREL_BIN SOURCE_DIR [BATCH_XML]
# BATCH_XML defaults to SOURCE_DIR/scripts/batch/c172_takeoff_sweep.xml.
set -euo pipefail
[ $# -ge 2 ] && [ $# -le 3 ] || { echo "usage: slurm_batch.sh KESTREL_BIN SOURCE_DIR [BATCH_XML]" >&2; exit 2; }
kestrel=$(realpath "$1") src=$(realpath "$2")
batch=${3:-$src/scripts/batch/c172_takeoff_sweep.xml}
[ -f "$batch" ] || { echo "FAIL: no batch file $batch" >&2; exit 1; }
batch=$(realpath "$batch")
source "$(dirname "${BASH_SOURCE[0]}")/slurm_cluster.sh"

tmp=$(mktemp -d /tmp/kestrel-slurm.XXXXXX)
trap 'rm -rf "$tmp"' EXIT
chmod 711 "$tmp" # the munge user reaches its socket's folder through it
slurm_up "$tmp/cluster" || slurm_unavailable "$SLURM_UP_ERROR"

out="$tmp/out"
mkdir "$out"
# Exit 3 is a shard whose flights all flew, some not ok (the bundled sweep has a tail strike): the task did
# its work. Anything else fails the task.
printf '#!/usr/bin/env bash\nset -uo pipefail\n%q batch %q --shard "$SLURM_ARRAY_TASK_ID/4" --out %q --quiet\nrc=$?\n[ $rc = 0 ] || [ $rc = 3 ]\n' \
    "$kestrel" "$batch" "$out" >"$tmp/job.sh"
slurm_run_array 4 "$tmp/job.sh" "$tmp/logs"

"$kestrel" batch merge "$out"/shard-{1,2,3,4}-of-4 -o "$out/merged.csv"
rc=0
"$kestrel" batch "$batch" --out "$out/single" -j 2 --quiet || rc=$?
[ "$rc" = 0 ] || [ "$rc" = 3 ] || { echo "FAIL: kestrel batch of the whole sweep exited $rc" >&2; exit 1; }
if ! cmp "$out/merged.csv" "$out/single/summary.csv"; then
    echo "FAIL: the merged shards' summary differs from one batch's:" >&2
    diff "$out/merged.csv" "$out/single/summary.csv" | head -n 20 >&2
    exit 1
fi
rows=$(($(wc -l <"$out/merged.csv") - 1))
echo "4 array tasks' shards of $(basename "$batch") merge to one batch's summary ($rows rows after the header)"
