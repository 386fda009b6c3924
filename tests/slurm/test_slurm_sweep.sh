#!/usr/bin/env bash
# The SLURM path of a sweep, for real: starts a private single-node SLURM cluster on this host
# (its own munge key and socket, slurm.conf, ports, state and log folders under a scratch
# folder; the host is addressed as 127.0.0.1, so its name need not resolve), expands SWEEP.yaml, submits the generated array script with sbatch, waits for the
# array, reduces the phase map and checks it (tests/slurm/check_phase_map.py). The daemons it
# started are stopped by their pids on exit, whatever happens. If SLURM cannot start, the test
# fails and says why; it is never skipped.
#   test_slurm_sweep.sh GYRIFY SWEEP.yaml CHECKER [WORKDIR]
set -uo pipefail

gyrify=$1
sweep=$2
checker=$3
work=${4:-/tmp/gyrify_slurm_$$}  # scratch folder (ctest passes one under build/tests)
mkdir -p "$work"
cluster="$work/cluster"
rm -rf "$cluster" && mkdir -p "$cluster/state" "$cluster/spool"
start=$(date +%s)

fail() {
  echo "test_slurm_sweep: FAILED: $*" >&2
  for log in munged.log slurmctld.log slurmd.log; do
    [ -f "$cluster/$log" ] && { echo "--- last lines of $log" >&2; tail -n 20 "$cluster/$log" >&2; }
  done
  exit 1
}

stop_daemons() {
  for name in slurmd slurmctld munged; do
    if [ -f "$cluster/$name.pid" ]; then
      pid=$(cat "$cluster/$name.pid")
      kill "$pid" 2>/dev/null
      for _ in $(seq 50); do
        [ -d "/proc/$pid" ] && [ "$(awk '{print $3}' "/proc/$pid/stat" 2>/dev/null)" != Z ] || break
        sleep 0.1
      done
      kill -9 "$pid" 2>/dev/null
    fi
  done
}
trap stop_daemons EXIT
trap 'exit 1' INT TERM  # so that the EXIT trap runs on a signal too

for cmd in munged slurmctld slurmd sbatch squeue sinfo scontrol; do
  command -v "$cmd" >/dev/null ||
    fail "$cmd not found: SLURM is not installed (tools/install-deps.sh installs slurmctld slurmd slurm-client munge)"
done

# munge: a key of our own, a socket of our own.
dd if=/dev/urandom of="$cluster/munge.key" bs=1024 count=1 status=none
chmod 400 "$cluster/munge.key"
munged --force --key-file="$cluster/munge.key" --socket="$cluster/munge.sock" \
  --pid-file="$cluster/munged.pid" --log-file="$cluster/munged.log" --seed-file="$cluster/munge.seed" ||
  fail "munged did not start"

host=$(hostname -s)
node=$(slurmd -C | head -n 1)  # NodeName=<host> CPUs=... as slurmd sees this machine
case "$node" in NodeName=*) ;; *) fail "slurmd -C gave no node line: $node" ;; esac
port=$((20000 + RANDOM % 20000))
cat >"$cluster/slurm.conf" <<CONF
ClusterName=gyrifytest
SlurmctldHost=$host(127.0.0.1)
SlurmUser=$(id -un)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$cluster/munge.sock
StateSaveLocation=$cluster/state
SlurmdSpoolDir=$cluster/spool
SlurmctldPidFile=$cluster/slurmctld.pid
SlurmdPidFile=$cluster/slurmd.pid
SlurmctldLogFile=$cluster/slurmctld.log
SlurmdLogFile=$cluster/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
MpiDefault=none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
ReturnToService=2
SlurmdTimeout=60
KillWait=30
$node NodeAddr=127.0.0.1 State=UNKNOWN
PartitionName=debug Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
# No cgroups are used (proctrack/linuxproc, task/none); naming the v1 plugin skips slurmd's
# detection of a cgroup file system, which a container or chroot may not have mounted.
cat >"$cluster/cgroup.conf" <<CONF
CgroupPlugin=cgroup/v1
CgroupMountpoint=$cluster/cgroup
CONF
mkdir -p "$cluster/cgroup"
export SLURM_CONF="$cluster/slurm.conf"

slurmctld -f "$SLURM_CONF" || fail "slurmctld did not start"
slurmd -f "$SLURM_CONF" || fail "slurmd did not start"
for _ in $(seq 60); do
  state=$(sinfo -h -n "$host" -o %T 2>/dev/null | head -n 1)
  [ "$state" = idle ] && break
  sleep 1
done
[ "$state" = idle ] || fail "the node did not become idle within 60 s (state: '${state:-none}')"
echo "test_slurm_sweep: cluster up in $(($(date +%s) - start)) s (node $host, port $port)"

cd "$work" || fail "cannot enter $work"
"$gyrify" sweep expand "$sweep" || fail "gyrify sweep expand failed"
output=$(sed -n 's/^output: *//p' "$sweep" | head -n 1)
script="$output/sweep.sbatch"
[ -f "$script" ] || fail "no array script $script"
submitted=$(date +%s)
job=$(sbatch --parsable --wait "$script")
status=$?
echo "test_slurm_sweep: array job $job ended with $status after $(($(date +%s) - submitted)) s"
[ "$status" -eq 0 ] || { sacct -j "$job" 2>/dev/null; squeue 2>/dev/null; fail "the array job failed (sbatch --wait returned $status)"; }

"$gyrify" sweep status "$sweep"
"$gyrify" sweep reduce "$sweep" -o "$output/phase_map.h5" || fail "gyrify sweep reduce failed"
/usr/bin/python3 "$checker" "$output/phase_map.h5" || fail "the phase map is not as expected"
echo "test_slurm_sweep: passed in $(($(date +%s) - start)) s"
