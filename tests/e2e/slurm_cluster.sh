# A one-node Slurm cluster for a test, on 127.0.0.1 (sourced, not run): the tests of job arrays need a
# real slurmctld and slurmd, and Debian's slurm-wlm and munge start no services. The facts behind it are
# in ../shared/design/slurm-notes.md.
#   slurm_up DIR          writes DIR/slurm.conf, starts munged, slurmctld and slurmd, waits for the node
#                         to be idle; exports SLURM_CONF. On failure returns 1 with the reason in
#                         SLURM_UP_ERROR (and stops what it started).
#   slurm_down            stops what slurm_up started, by PID (slurmd, slurmctld, munged); slurm_up
#                         also runs it on exit, so no daemon outlives the test.
#   slurm_wait_job JOBID [SECONDS]   waits until squeue no longer lists the job (all its array tasks).
#   slurm_unavailable REASON         prints KESTREL-SKIP and exits 0, or under CI=true fails with the
#                                    reason and the daemons' log tails.
#   slurm_run_array N SCRIPT LOGDIR  submits SCRIPT as tasks 1..N, waits, fails unless all completed.
# Everything but /etc/munge/munge.key is private to DIR: its own munged socket, state, spool and pid
# files, logs (DIR/log/DAEMON.out), and free ports, so neither a stale cluster nor a system munged can
# collide with it; with its socket in DIR, munged needs no /run/munge, and none is made. Needs root (the
# daemons run as root, munged as the munge user through setpriv).
set -euo pipefail

SLURM_DIR="" SLURM_UP_ERROR="" SLURM_NODE=""
SLURM_PIDS=() # munged, slurmctld, slurmd, in the order they started

# A free TCP port in 20000-59999 on 127.0.0.1 and the one after it: nothing listens on either.
slurm_free_ports() {
    local p
    for _ in $(seq 1 50); do
        p=$((20000 + (RANDOM * 32768 + RANDOM) % 39999))
        if [ -z "$(ss -Hltn "( sport = :$p or sport = :$((p + 1)) )" 2>/dev/null)" ]; then
            echo "$p"
            return 0
        fi
    done
    return 1
}

# Waits up to SECONDS for COMMAND to succeed while the daemons started so far are alive.
slurm_wait_for() {
    local seconds=$1 pid deadline
    shift
    deadline=$((SECONDS + seconds))
    while ! "$@" >/dev/null 2>&1; do
        for pid in "${SLURM_PIDS[@]}"; do
            kill -0 "$pid" 2>/dev/null || return 1
        done
        [ "$SECONDS" -lt "$deadline" ] || return 1
        sleep 0.1
    done
}

slurm_node_idle() { [ "$(sinfo -h -n "$SLURM_NODE" -o %T 2>/dev/null)" = idle ]; }

# Fails slurm_up with REASON and the last line of the daemon's LOG, having stopped what it started.
slurm_fail_up() {
    local last=""
    [ ! -s "$2" ] || last=$(tail -n 1 "$2")
    SLURM_UP_ERROR="$1${last:+ ($last)}"
    slurm_down
    return 1
}

slurm_up() {
    SLURM_DIR=$1 SLURM_UP_ERROR=""
    local cmd port prev
    case ":$PATH:" in *:/usr/sbin:*) ;; *) PATH=$PATH:/usr/sbin ;; esac
    for cmd in munged slurmctld slurmd sbatch squeue sinfo scontrol setpriv ss; do
        command -v "$cmd" >/dev/null || { SLURM_UP_ERROR="$cmd is not installed"; return 1; }
    done
    [ "$(id -u)" -eq 0 ] || { SLURM_UP_ERROR="the daemons need root (this is uid $(id -u))"; return 1; }
    id munge >/dev/null 2>&1 || { SLURM_UP_ERROR="there is no munge user"; return 1; }
    [ -r /etc/munge/munge.key ] || { SLURM_UP_ERROR="there is no /etc/munge/munge.key"; return 1; }
    port=$(slurm_free_ports) || { SLURM_UP_ERROR="found no free pair of ports"; return 1; }
    SLURM_NODE=$(hostname -s)

    # On exit (a failure, a signal), stop the daemons before whatever the caller set to run then.
    prev=$(trap -p EXIT)
    prev=${prev#"trap -- '"} prev=${prev%"' EXIT"}
    # shellcheck disable=SC2064 # the caller's command is fixed now, on purpose
    trap "slurm_down; $prev" EXIT
    trap 'exit 130' INT
    trap 'exit 143' TERM

    mkdir -p "$SLURM_DIR"/{state,spool,log}
    chmod 755 "$SLURM_DIR"
    # munged checks its socket's folder: owned by munge, searchable by all (the clients run as root).
    mkdir -m 711 "$SLURM_DIR/munge"
    chown munge:munge "$SLURM_DIR/munge"
    setpriv --reuid=munge --regid=munge --init-groups test -x "$SLURM_DIR/munge" || {
        SLURM_UP_ERROR="the munge user cannot reach $SLURM_DIR (a folder above it is not searchable)"
        return 1
    }
    cat >"$SLURM_DIR/slurm.conf" <<EOF
# A one-node test cluster on loopback (tests/e2e/slurm_cluster.sh).
ClusterName=kestrel
SlurmctldHost=$SLURM_NODE(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$SLURM_DIR/munge/munge.socket
StateSaveLocation=$SLURM_DIR/state
SlurmdSpoolDir=$SLURM_DIR/spool
SlurmctldPidFile=$SLURM_DIR/slurmctld.pid
SlurmdPidFile=$SLURM_DIR/slurmd.pid
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
MailProg=/bin/true
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerParameters=sched_min_interval=0,batch_sched_delay=0
ReturnToService=2
NodeName=$SLURM_NODE NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=$SLURM_NODE Default=YES MaxTime=INFINITE State=UP
EOF
    export SLURM_CONF="$SLURM_DIR/slurm.conf"

    # setpriv execs munged itself (runuser would fork), so $! is munged's PID.
    local m="$SLURM_DIR/munge" log="$SLURM_DIR/log"
    setpriv --reuid=munge --regid=munge --init-groups munged -F --socket="$m/munge.socket" \
        --pid-file="$m/munged.pid" --log-file="$m/munged.log" --seed-file="$m/munged.seed" \
        >"$log/munged.out" 2>&1 &
    SLURM_PIDS+=($!)
    slurm_wait_for 10 test -S "$m/munge.socket" || slurm_fail_up "munged did not start" "$log/munged.out" ||
        return 1

    slurmctld -D -f "$SLURM_CONF" >"$log/slurmctld.out" 2>&1 &
    SLURM_PIDS+=($!)
    slurm_wait_for 15 scontrol ping || slurm_fail_up "slurmctld did not start" "$log/slurmctld.out" || return 1
    slurmd -D -f "$SLURM_CONF" >"$log/slurmd.out" 2>&1 &
    SLURM_PIDS+=($!)
    slurm_wait_for 20 slurm_node_idle || slurm_fail_up "the node did not come up idle" "$log/slurmd.out" ||
        return 1
}

# The PIDs of processes whose environment names this cluster's slurm.conf: the daemons, the job steps
# (slurmstepd leaves slurmd's process tree) and the jobs' tasks.
slurm_own_processes() {
    local f pid
    for f in $(grep -lzxF "SLURM_CONF=$SLURM_CONF" /proc/[0-9]*/environ 2>/dev/null); do
        pid=${f#/proc/} pid=${pid%/environ}
        [ "$pid" = "$$" ] || [ "$pid" = "$BASHPID" ] || echo "$pid"
    done
}

# TERMs PID and waits for it up to SECONDS, then KILLs it.
slurm_stop_pid() {
    local pid=$1 seconds=$2 deadline
    kill -TERM "$pid" 2>/dev/null || return 0
    deadline=$((SECONDS + seconds))
    while kill -0 "$pid" 2>/dev/null && [ "$SECONDS" -lt "$deadline" ]; do sleep 0.1; done
    kill -KILL "$pid" 2>/dev/null || true
    wait "$pid" 2>/dev/null || true
}

slurm_down() {
    local i pid left
    # Jobs still there (a test that failed or timed out) are cancelled while the controller is up.
    if [ ${#SLURM_PIDS[@]} -ge 2 ] && [ -n "$(squeue -h 2>/dev/null)" ]; then
        scancel --full --user="$(id -un)" 2>/dev/null || true
        for i in $(seq 1 50); do
            [ -n "$(squeue -h 2>/dev/null)" ] || break
            sleep 0.2
        done
    fi
    # Newest first: slurmd, then slurmctld, then munged.
    for ((i = ${#SLURM_PIDS[@]} - 1; i >= 0; i--)); do
        slurm_stop_pid "${SLURM_PIDS[i]}" 10
    done
    SLURM_PIDS=()
    [ -n "${SLURM_CONF:-}" ] || return 0
    # A finished task's slurmstepd lingers for a second or two; give them five, then stop them.
    for i in $(seq 1 50); do
        left=$(slurm_own_processes)
        [ -n "$left" ] || return 0
        sleep 0.1
    done
    for pid in $left; do
        echo "slurm_down: stopping leftover process $pid: $(tr '\0' ' ' 2>/dev/null <"/proc/$pid/cmdline")" >&2
        kill -TERM "$pid" 2>/dev/null || true
    done
    for i in $(seq 1 30); do
        left=$(slurm_own_processes)
        [ -n "$left" ] || return 0
        sleep 0.1
    done
    for pid in $left; do kill -KILL "$pid" 2>/dev/null || true; done
    return 0
}

slurm_wait_job() {
    local job=$1 seconds=${2:-120} deadline out
    deadline=$((SECONDS + seconds))
    while :; do
        # A job Slurm no longer knows (purged) is done as well as one it lists no more.
        if out=$(squeue -h -j "$job" 2>&1); then
            [ -n "$out" ] || return 0
        elif [[ "$out" == *"Invalid job id"* ]]; then
            return 0
        fi
        if [ "$SECONDS" -ge "$deadline" ]; then
            echo "slurm_wait_job: job $job still queued after ${seconds}s:" >&2
            echo "$out" >&2
            return 1
        fi
        sleep 0.2
    done
}

# The last lines of each daemon's log, for a failure's message.
slurm_log_tails() {
    local f
    [ -n "$SLURM_DIR" ] || return 0
    for f in "$SLURM_DIR"/log/*.out; do
        [ -s "$f" ] || continue
        echo "--- ${f#"$SLURM_DIR"/} (last 15 lines)"
        tail -n 15 "$f"
    done
}

slurm_unavailable() {
    if [ "${CI:-}" = true ]; then
        echo "FAIL: no Slurm cluster: $1 (under CI=true this test must run)" >&2
        slurm_log_tails >&2
        exit 1
    fi
    echo "KESTREL-SKIP: no Slurm cluster: $1 (tools/bootstrap --test-tools installs slurm-wlm and munge)"
    exit 0
}

# Submits SCRIPT as an array of tasks 1..N (logs in LOGDIR/task-K.log), waits for it, and fails unless
# every task completed, printing the logs of the others.
slurm_run_array() {
    local n=$1 script=$2 logs=$3 job states completed k
    mkdir -p "$logs"
    job=$(sbatch --parsable --array="1-$n" --job-name=kestrel-test --chdir="$logs" \
        --output="$logs/task-%a.log" "$script") || { echo "FAIL: sbatch refused the array" >&2; return 1; }
    job=${job%%;*}
    slurm_wait_job "$job" || return 1
    states=$(scontrol show job -o "$job" 2>&1) || true
    completed=$(grep -c 'JobState=COMPLETED ' <<<"$states" || true)
    if [ "$completed" -ne "$n" ]; then
        echo "FAIL: $completed of the $n tasks of array job $job completed:" >&2
        sed -E 's/.*ArrayTaskId=([0-9]+).* JobState=([A-Z_]+).* ExitCode=([0-9:]+).*/task \1: \2, exit \3/' \
            <<<"$states" | sort -n -k2 >&2
        for k in $(seq 1 "$n"); do
            echo "--- task $k's log" >&2
            cat "$logs/task-$k.log" >&2 2>/dev/null || echo "(none)" >&2
        done
        return 1
    fi
}
