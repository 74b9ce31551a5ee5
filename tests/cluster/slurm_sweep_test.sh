#!/bin/bash
# The cluster path of docs/sweep.md, run for real: a one-node Slurm on this machine
# (Debian's munge, slurmctld and slurmd, started here with a slurm.conf and a munge key
# made here, in a temporary folder, on free ports), the sweep data/catamaran_sweep.yaml
# shortened with --set submitted by apps/slurm/nwt_sweep_submit.sh as the job array of
# apps/slurm/nwt_sweep.sbatch plus the collecting job, and then the checks:
#   - every array task and the collecting job completed with exit code 0;
#   - every case's CSV files (and ParaView snapshots) equal, byte for byte, those of a
#     local `nwt sweep` of the same file with the same --set;
#   - the manifest (json and csv) and the case records equal the local ones but for the
#     wall times and the status: `skipped` in the collected manifest (the array ran the
#     cases, the collecting job found them complete), `completed` locally;
#   - the comparison printout compare.txt that the collecting job wrote equals the local.
# Usage: slurm_sweep_test.sh NWT_EXE SOURCE_DIR. Exit 0 passed, 1 failed, 77 skipped
# (ctest's SKIP_RETURN_CODE), with the reason on stdout: not asked for (NWT_CLUSTER_TEST
# is not 1: the test starts root daemons), not root, a package missing, a daemon that
# does not start. Everything it starts it stops, also on a failure or a signal.
# NWT_CLUSTER_KEEP=1 keeps the temporary folder (daemon logs, both sweeps).
set -uo pipefail

nwt_exe=$(readlink -f "$1")
src=$(readlink -f "$2")
end_time=${NWT_CLUSTER_END_TIME:-2.0}  # s simulated per case (time.end)
sweep_file=$src/data/catamaran_sweep.yaml
t_start=$SECONDS

skip() {
  echo "SKIPPED: $*"
  exit 77
}
fail() {
  echo "FAILED: $*"
  exit 1
}

[[ "${NWT_CLUSTER_TEST:-0}" == 1 ]] ||
  skip "set NWT_CLUSTER_TEST=1 to run it (it starts munged, slurmctld and slurmd as root on this machine;" \
       ".ci/run does: NWT_CLUSTER_TEST=1 ctest --test-dir build -L cluster)"
[[ $(id -u) == 0 ]] || skip "not root (slurmd must run as root to start jobs)"
export PATH=$PATH:/usr/sbin:/sbin
for cmd in munged mungekey munge unmunge slurmctld slurmd sbatch squeue sinfo scontrol python3; do
  command -v "$cmd" > /dev/null ||
    skip "$cmd not found (apt-get install -y slurmctld slurmd slurm-client munge)"
done

# The temporary folder: munged wants the folder of its socket open to all (0755), and no
# folder on the way to its key writable by others.
work=$(mktemp -d "${TMPDIR:-/tmp}/nwt-slurm.XXXXXX") || fail "mktemp"
chmod 755 "$work"
mkdir -p "$work"/{munge,state,spool,log,submit}
chmod 755 "$work"/*  # munged refuses a key or socket in a folder that others may write
pids=()  # the daemons (munged, slurmctld, slurmd), stopped at the end
ctld_up=0
watchdog=
cleanup() {
  local rc=$?
  trap - EXIT INT TERM
  [[ -n $watchdog ]] && kill "$watchdog" 2> /dev/null
  if ((ctld_up)); then
    # Jobs outlive slurmd (their slurmstepd is a daemon of its own): cancel what is left
    # (this controller is the test's own: its jobs are the test's).
    if [[ -n $(squeue -h -o %i 2> /dev/null) ]]; then
      timeout 10 scancel --user="$(id -un)" > /dev/null 2>&1
      for _ in $(seq 50); do [[ -z $(squeue -h -o %i 2> /dev/null) ]] && break; sleep 0.2; done
    fi
    timeout 10 scontrol shutdown > /dev/null 2>&1
  fi
  # slurmd and slurmctld end on the shutdown (else, after 5 s, on SIGTERM), then munged.
  for ((i = ${#pids[@]} - 1; i >= 0; --i)); do
    p=${pids[i]}
    for _ in $(seq 50); do ((i == 0)) || ! kill -0 "$p" 2> /dev/null && break; sleep 0.1; done
    kill "$p" 2> /dev/null
    wait "$p" 2> /dev/null
  done
  if ((rc == 0 || rc == 77)) && [[ "${NWT_CLUSTER_KEEP:-0}" != 1 ]]; then
    rm -rf "$work"
  else
    echo "kept: $work (daemon logs in log/, sweeps in local/ and cluster/)"
  fi
  exit "$rc"
}
trap cleanup EXIT
trap 'exit 143' TERM
trap 'exit 130' INT
# If this script is killed outright (SIGKILL, e.g. ctest's timeout), a watchdog stops
# the daemons it started.
watch_daemons() {
  local parent=$1
  while kill -0 "$parent" 2> /dev/null; do sleep 2; done
  for p in "${pids[@]}"; do kill "$p" 2> /dev/null; done
}
log_tail() {
  for f in "$@"; do [[ -f $f ]] && { echo "--- $f"; tail -n 15 "$f"; }; done
}

# munge: a key of its own, its own socket.
sock=$work/munge/munge.socket
mungekey --create --keyfile="$work/munge/munge.key" || skip "mungekey could not create a key"
munged -F --key-file="$work/munge/munge.key" --socket="$sock" --pid-file="$work/munge/munged.pid" \
  --log-file="$work/log/munged.log" --seed-file="$work/munge/munged.seed" > "$work/log/munged.out" 2>&1 &
pids+=($!)
for _ in $(seq 100); do [[ -S $sock ]] && break; sleep 0.1; done
munge -n -S "$sock" 2> /dev/null | unmunge -S "$sock" > /dev/null 2>&1 ||
  skip "munged did not start: $(log_tail "$work/log/munged.out")"

# slurm.conf: one node, this host, its CPUs; no cgroups, no accounting daemon.
host=$(hostname -s)
read -r port_ctld port_d < <(python3 -c '
import socket
s = [socket.socket() for _ in range(2)]
for x in s: x.bind(("127.0.0.1", 0))
print(*[x.getsockname()[1] for x in s])')
cat > "$work/slurm.conf" << EOF
ClusterName=nwt-test
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$port_ctld
SlurmdPort=$port_d
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$sock
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/log/slurmctld.log
SlurmdLogFile=$work/log/slurmd.log
MailProg=/bin/true
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
MpiDefault=none
ReturnToService=2
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=nwt Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF=$work/slurm.conf
slurmctld -D -f "$SLURM_CONF" > "$work/log/slurmctld.out" 2>&1 &
pids+=($!)
ctld_up=1
slurmd -D -f "$SLURM_CONF" -N "$host" > "$work/log/slurmd.out" 2>&1 &
pids+=($!)
watch_daemons $$ > /dev/null 2>&1 &
watchdog=$!
state=
for _ in $(seq 60); do
  state=$(sinfo -h -n "$host" -o %T 2> /dev/null)
  [[ $state == idle ]] && break
  kill -0 "${pids[1]}" 2> /dev/null && kill -0 "${pids[2]}" 2> /dev/null || break  # a daemon ended
  sleep 0.5
done
[[ $state == idle ]] ||
  skip "Slurm did not start (node state '${state}' after $((SECONDS - t_start)) s): $(log_tail "$work"/log/slurm*.out)"
echo "Slurm up in $((SECONDS - t_start)) s: node $host, $(nproc) CPUs, ports $port_ctld $port_d, in $work"

# The local sweep (the reference): the cases on this machine's cores.
t0=$SECONDS
"$nwt_exe" sweep "$sweep_file" --out "$work/local" --quiet --set time.end="$end_time" ||
  fail "the local sweep exited with $?: $(log_tail "$work"/local/logs/*.log)"
echo "local sweep: $((SECONDS - t0)) s"

# The cluster sweep: the submit script of docs/sweep.md, nwt found on PATH as on a cluster.
t0=$SECONDS
cd "$work/submit" || fail "cd"
ids=$(PATH=$(dirname "$nwt_exe"):$PATH bash "$src/apps/slurm/nwt_sweep_submit.sh" \
        "$sweep_file" "$work/cluster" --set time.end="$end_time") || fail "nwt_sweep_submit.sh exited with $?"
read -r array collect <<< "$ids"
echo "submitted: array job $array, collecting job $collect"
while [[ -n $(squeue -h -j "$array,$collect" -o %i 2> /dev/null) ]]; do
  ((SECONDS - t_start < 170)) ||
    fail "the jobs have not ended after $((SECONDS - t_start)) s: $(squeue -j "$array,$collect"; log_tail "$work"/log/slurm*.log)"
  sleep 1
done
echo "cluster sweep: $((SECONDS - t0)) s"

# Every task and the collector: COMPLETED, exit code 0 (the controller keeps ended jobs
# for MinJobAge = 300 s).
n=$("$nwt_exe" sweep "$sweep_file" --list | wc -l)
jobs=$(scontrol show job -o "$array"; scontrol show job -o "$collect")
echo "$jobs" | grep -o 'JobId=[0-9]* \(ArrayJobId=[0-9]* ArrayTaskId=[0-9]* \)\?\|JobState=[A-Z_]*\|ExitCode=[0-9:]*\|StartTime=[^ ]*\|EndTime=[^ ]*' |
  paste -d ' ' - - - - - | sed 's/^/  /'
[[ $(grep -c ' JobState=COMPLETED .* ExitCode=0:0 ' <<< "$jobs") == $((n + 1)) ]] ||
  fail "not every job completed with exit code 0 (expected $n array tasks and the collecting job):" \
       "$(cat "$work"/submit/slurm-*.out)"

# The same results: every case's CSVs and snapshots byte for byte, the manifests but
# for wall times and status, the records but for wall times, the comparison printout.
python3 "$src/tests/cluster/compare_sweeps.py" "$work/local" "$work/cluster" ||
  fail "the cluster's results differ from the local sweep's"
echo "passed in $((SECONDS - t_start)) s (time.end = $end_time s per case)"
