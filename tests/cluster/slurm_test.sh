#!/usr/bin/env bash
# ctest cluster.slurm: scripts/slurm/ on a real one-node Slurm. Starts
# munged, slurmctld and slurmd itself on localhost (generated config and
# key in a temporary folder, ports picked free), runs a 3-task find-bench
# array with its dependent merge job and a per-start training array with its
# dependent merge-policies job, checks the results against unsharded runs,
# and stops every process it started by its pid, also on failure.
# Exit 77 (skipped) only when Debian's slurm-wlm or munge is missing.
# usage: slurm_test.sh FORESIGHT_BINARY SOURCE_DIR
set -euo pipefail
foresight=$(readlink -f "$1")
source_dir=$(readlink -f "$2")
PATH=$PATH:/usr/sbin:/sbin
for tool in munged slurmctld slurmd sbatch squeue sinfo; do
  if ! command -v "$tool" > /dev/null; then
    echo "cluster.slurm: skipped: $tool not found (scripts/install-deps.sh installs slurm-wlm and munge)"
    exit 77
  fi
done

work=$(mktemp -d /tmp/foresight-slurm.XXXXXX)
chmod 700 "$work"
pids=()
stop_all() {
  local pid
  for pid in "${pids[@]}"; do kill "$pid" 2> /dev/null || true; done
  for _ in $(seq 50); do
    local alive=0
    for pid in "${pids[@]}"; do kill -0 "$pid" 2> /dev/null && alive=1; done
    [ $alive -eq 0 ] && break
    sleep 0.2
  done
  for pid in "${pids[@]}"; do kill -9 "$pid" 2> /dev/null || true; done
}
on_exit() {
  local rc=$?
  stop_all
  if [ $rc -ne 0 ] && [ $rc -ne 77 ]; then
    for log in "$work"/*.log "$work"/jobs/*.log "$work"/*.out; do
      [ -f "$log" ] && { echo "--- $log"; tail -n 15 "$log"; }
    done
  fi
  rm -rf "$work"
}
trap on_exit EXIT

# A free TCP port on loopback (the kernel picks it; Slurm binds it a moment later).
free_port() { "${PYTHON:-/usr/bin/python3}" -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'; }

host=$(hostname -s)
mkdir -p "$work/munge" "$work/state" "$work/spool" "$work/jobs"
chmod 700 "$work/munge"
head -c 1024 /dev/urandom > "$work/munge/munge.key"
chmod 400 "$work/munge/munge.key"
munged --foreground --force --socket="$work/munge/munge.socket" --key-file="$work/munge/munge.key" \
  --pid-file="$work/munge/munged.pid" --seed-file="$work/munge/munged.seed" \
  --log-file="$work/munged.log" > "$work/munged.out" 2>&1 &
pids+=($!)

cat > "$work/slurm.conf" << CONF
ClusterName=foresighttest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$(free_port)
SlurmdPort=$(free_port)
AuthType=auth/munge
AuthInfo=socket=$work/munge/munge.socket
CredType=cred/munge
SlurmUser=$(id -un)
SlurmdUser=$(id -un)
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
SwitchType=switch/none
ReturnToService=2
SlurmdParameters=config_overrides
NodeName=$host NodeAddr=127.0.0.1 CPUs=2 RealMemory=500 State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$work/slurm.conf
for _ in $(seq 50); do [ -S "$work/munge/munge.socket" ] && break; sleep 0.2; done
slurmctld -D -i -f "$SLURM_CONF" > "$work/slurmctld.out" 2>&1 &
pids+=($!)
slurmd -D -f "$SLURM_CONF" -N "$host" > "$work/slurmd.out" 2>&1 &
pids+=($!)
ready=0
for _ in $(seq 120); do
  state=$(sinfo -h -o %T 2> /dev/null || true)
  if [ "$state" = "idle" ]; then ready=1; break; fi
  sleep 0.5
done
[ $ready -eq 1 ] || { echo "cluster.slurm: the node did not come up (state '${state:-}')"; exit 1; }

# Waits for job $1 to leave the queue (at most $2 seconds) and checks it ended well.
wait_job() {
  for _ in $(seq $(( $2 * 2 ))); do
    [ -z "$(squeue -h -j "$1" 2> /dev/null)" ] && return 0
    if squeue -h -j "$1" -o %r 2> /dev/null | grep -q DependencyNeverSatisfied; then
      echo "cluster.slurm: job $1 will never run: a job it depends on failed"
      exit 1
    fi
    sleep 0.5
  done
  echo "cluster.slurm: job $1 still queued after $2 s"
  squeue
  exit 1
}

"$foresight" compile "$source_dir/data/find1/scenario.yaml" -o "$work/find1.fsm" --quiet
bench=(find-bench "$work/find1.fsm" --name find1 --runs 6 --seed 4 --max-time 900)
"$foresight" "${bench[@]}" --quiet --json > "$work/whole.json"
cd "$work/jobs"
array=$(sbatch --parsable --array=1-3 "$source_dir/scripts/slurm/bench-array.sbatch" "$work/parts" "$foresight" "${bench[@]}")
merge=$(sbatch --parsable --dependency=afterok:"$array" "$source_dir/scripts/slurm/merge.sbatch" "$foresight" "$work/parts" "$work/merged.json")
wait_job "$merge" 240
cmp "$work/whole.json" "$work/merged.json" || { echo "cluster.slurm: merged bench differs from the unsharded run"; exit 1; }
echo "cluster.slurm: 3-task array + merge job == unsharded find-bench"

train=(follow-train "$work/find1.fsm" --episodes 20 --particles 30 --seed 3)
"$foresight" "${train[@]}" --quiet -o "$work/whole.fsq"
starts=$("$foresight" "${train[@]}" --quiet --json -o "$work/probe.fsq" | "${PYTHON:-/usr/bin/python3}" -c 'import json,sys; print(" ".join(t["start"] for t in json.load(sys.stdin)["tables"]))')
count=$(wc -w <<< "$starts")
array=$(sbatch --parsable --array=1-"$count" "$source_dir/scripts/slurm/train-array.sbatch" "$work/policy-parts" "$starts" "$foresight" "${train[@]}")
merge=$(sbatch --parsable --dependency=afterok:"$array" "$source_dir/scripts/slurm/merge-policies.sbatch" "$foresight" "$work/policy-parts" "$work/merged.fsq")
wait_job "$merge" 240
cmp "$work/whole.fsq" "$work/merged.fsq" || { echo "cluster.slurm: merged policy differs from one follow-train run"; exit 1; }
echo "cluster.slurm: $count-task training array + merge-policies == one follow-train run"
