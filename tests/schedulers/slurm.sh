#!/usr/bin/env bash
# A sweep run as a Slurm job array on a single-node cluster this script starts itself (Debian's
# slurmctld, slurmd and munge, as root): every array task runs its shard (SLURM_ARRAY_TASK_ID of
# SLURM_ARRAY_TASK_COUNT, no --shard), the shards are merged, and the merge is byte-identical to
# the unsharded sweep (runs.csv, summary.json, junit.xml, index.html, every variant's files).
# The cluster's configuration, keys, state, sockets and logs live in the test's own folder; the
# daemons are stopped by their pids on every exit (trap). Nothing outside the folder is touched.
# Usage: slurm.sh BIPED9 SWEEP_FILE [TASKS]. Exit 77 (ctest: skipped), with the reason, when not
# root or a package is missing.
set -euo pipefail
biped9=$(realpath "$1")
sweep=$(realpath "$2")
tasks=${3:-3}
export PATH="$PATH:/usr/sbin:/sbin"  # the daemons, for a root whose PATH lacks them

skip() {
  echo "SKIPPED: Slurm job array: $1"
  exit 77
}
[[ $(id -u) -eq 0 ]] || skip "not root (slurmd runs jobs as their user and must be root)"
for tool in munged mungekey slurmctld slurmd sbatch squeue scontrol sinfo; do
  command -v "$tool" >/dev/null || skip "$tool is not installed (Debian: munge, slurmctld, slurmd)"
done

work=$(mktemp -d "${TMPDIR:-/tmp}/biped9-slurm.XXXXXX")
chmod 0711 "$work"  # munge wants its socket reachable by every user
pids=()
stop_daemons() {
  local status=$?
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  for pid in "${pids[@]}"; do
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null || true
  done
  if ((status != 0 && status != 77)); then
    for log in "$work"/*.log "$work"/out/*; do [[ -f $log ]] && { echo "== $log"; tail -20 "$log"; }; done
  fi
  rm -rf "$work"
}
trap stop_daemons EXIT

# A free TCP port on the loopback, from a range keyed by this process.
free_port() {
  local port
  for ((port = 20000 + ($$ * 7 + $1) % 20000; ; port++)); do
    (exec 3<>"/dev/tcp/127.0.0.1/$port") 2>/dev/null || { echo "$port"; return; }
  done
}
# Waits up to 20 s for COMMAND to succeed while every daemon runs.
wait_for() {
  local what=$1 pid
  shift
  for _ in $(seq 200); do
    "$@" >/dev/null 2>&1 && return 0
    for pid in "${pids[@]}"; do
      kill -0 "$pid" 2>/dev/null || { echo "Slurm job array: a daemon ended before $what" >&2; return 1; }
    done
    sleep 0.1
  done
  echo "Slurm job array: $what did not happen within 20 s" >&2
  return 1
}

# munge: its own key, socket and files in the folder.
mkdir -m 0711 "$work/munge"
mungekey --create --keyfile="$work/munge/munge.key"
munged --foreground --socket="$work/munge/socket" --key-file="$work/munge/munge.key" \
  --pid-file="$work/munge/munged.pid" --log-file="$work/munge.log" --seed-file="$work/munge/seed" 2>"$work/munged.stderr" &
pids+=($!)
wait_for "munged's socket" test -S "$work/munge/socket"

# The cluster: this host as controller and its only node, with a processor per task at least
# (config_overrides: the tasks start together rather than in a second scheduling pass).
host=$(hostname -s)
cpus=$(nproc)
((cpus >= tasks)) || cpus=$tasks
mkdir -p "$work/state" "$work/spool" "$work/out"
export SLURM_CONF="$work/slurm.conf"
cat >"$SLURM_CONF" <<EOF
ClusterName=biped9test
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$(free_port 0)
SlurmdPort=$(free_port 1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$work/munge/socket
CredType=cred/munge
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/builtin
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
ReturnToService=2
SlurmdParameters=config_overrides
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=10 State=UP
EOF
slurmctld -D -i -f "$SLURM_CONF" 2>"$work/slurmctld.stderr" &
pids+=($!)
slurmd -D -f "$SLURM_CONF" 2>"$work/slurmd.stderr" &
pids+=($!)
wait_for "the node becoming idle" bash -c '[[ $(sinfo -h -n "$1" -o %t) == idle ]]' _ "$host"

# The sweep whole, then as a job array whose tasks take their shard from Slurm's variables.
export SOURCE_DATE_EPOCH=1700000000
"$biped9" sweep "$sweep" --quiet --jobs 2 --out "$work/whole" || [ $? -eq 1 ]
job=$(sbatch --parsable --array="1-$tasks" --cpus-per-task=1 --output="$work/out/%a.txt" \
  --chdir="$work" --wrap "'$biped9' sweep '$sweep' --quiet --jobs 1 \
  --out '$work'/shard\$SLURM_ARRAY_TASK_ID || [ \$? -eq 1 ]")
for _ in $(seq 1200); do
  [[ -z $(squeue -h -j "$job" -o %i 2>/dev/null) ]] && break
  sleep 0.1
done
states=$(scontrol -o show job "$job" | grep -o 'JobState=[A-Z_]*' | sort | uniq -c)
if [[ $(scontrol -o show job "$job" | grep -c 'JobState=COMPLETED') -ne $tasks ]]; then
  echo "Slurm job array: not every task completed: $states" >&2
  exit 1
fi
shards=()
for ((k = tasks; k >= 1; k--)); do shards+=("$work/shard$k"); done
"$biped9" merge "${shards[@]}" --quiet --out "$work/merged" || [ $? -eq 1 ]
diff -r "$work/whole" "$work/merged"
echo "Slurm job array: $tasks tasks (SLURM_ARRAY_TASK_ID of SLURM_ARRAY_TASK_COUNT) merged," \
  "byte-identical to the unsharded sweep"
