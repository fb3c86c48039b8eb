#!/usr/bin/env bash
# Brings up a real single-node Slurm cluster (munged, slurmctld, slurmd on localhost, with its
# own configuration, key and state in a temporary directory), submits the tiny bench as a
# 4-task job array through scripts/slurm/bench.sbatch, merges the slices and checks that the
# rows equal an unsharded run's (deterministic metrics equal, timings present). Stops every
# daemon it started on exit.
#   slurm_array_test.sh C3TO_EXE SOURCE_DIR
set -euo pipefail
C3TO=$1
SRC=$2
for tool in munged slurmctld slurmd sbatch sinfo; do
  command -v "$tool" >/dev/null || { echo "missing $tool: scripts/install-deps.sh installs slurm-wlm and munge" >&2; exit 1; }
done

T=$(mktemp -d /tmp/c3to_slurm_test.XXXXXX)
chmod 700 "$T"
mkdir -p "$T/munge" "$T/log" "$T/state" "$T/spool" "$T/out"
chmod 700 "$T/munge"
cleanup() {
  for pid_file in "$T/slurmd.pid" "$T/slurmctld.pid" "$T/munge/munged.pid"; do
    if [ -s "$pid_file" ]; then kill "$(cat "$pid_file")" 2>/dev/null || true; fi
  done
  sleep 1
  if [ "${KEEP:-0}" = 0 ]; then rm -rf "$T"; else echo "kept $T" >&2; fi
}
trap cleanup EXIT

dd if=/dev/urandom of="$T/munge/munge.key" bs=1024 count=1 2>/dev/null
chmod 400 "$T/munge/munge.key"
munged --force --key-file="$T/munge/munge.key" --socket="$T/munge/munge.socket" --log-file="$T/log/munged.log" \
  --pid-file="$T/munge/munged.pid" --seed-file="$T/munge/munged.seed"

# Ports of our own, so that a cluster already on this machine is not disturbed.
PORT=$((20000 + ($$ % 10000) * 2))
cat > "$T/slurm.conf" <<CONF
ClusterName=c3totest
SlurmctldHost=localhost
SlurmUser=$(id -un)
SlurmdUser=$(id -un)
SlurmctldPort=$PORT
SlurmdPort=$((PORT + 1))
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$T/munge/munge.socket
StateSaveLocation=$T/state
SlurmdSpoolDir=$T/spool
SlurmctldPidFile=$T/slurmctld.pid
SlurmdPidFile=$T/slurmd.pid
SlurmctldLogFile=$T/log/slurmctld.log
SlurmdLogFile=$T/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/builtin
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
ReturnToService=2
NodeName=localhost NodeAddr=127.0.0.1 CPUs=2 State=UNKNOWN
PartitionName=debug Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$T/slurm.conf"
slurmctld -f "$SLURM_CONF"
slurmd -f "$SLURM_CONF" -N localhost

for _ in $(seq 1 60); do
  if sinfo -h -o %T 2>/dev/null | grep -q idle; then break; fi
  sleep 1
done
sinfo -h -o %T | grep -q idle || { echo "the node did not come up:" >&2; tail -20 "$T/log/"*.log >&2; exit 1; }

BENCH="$SRC/tests/bench/data/tiny.yaml"
cd "$T"
BENCH="$BENCH" OUT="$T/out" C3TO="$C3TO" timeout 300 sbatch --wait --array=1-4 -o "$T/log/task_%a.out" \
  "$SRC/scripts/slurm/bench.sbatch" || { echo "the array job failed:" >&2; cat "$T/log/task_"*.out >&2; exit 1; }
for k in 1 2 3 4; do
  [ -s "$T/out/shard_$k/results.json" ] || { echo "task $k wrote no results" >&2; cat "$T/log/task_$k.out" >&2; exit 1; }
  grep -q "\"shard\": \"$k/4\"" "$T/out/shard_$k/results.json" || { echo "task $k did not run slice $k/4" >&2; exit 1; }
done
"$C3TO" bench merge "$T"/out/shard_1 "$T"/out/shard_2 "$T"/out/shard_3 "$T"/out/shard_4 --no-plots --out "$T/out/merged"
"$C3TO" bench "$BENCH" --no-plots --out "$T/out/unsharded"

/usr/bin/python3 - "$T/out/merged/results.json" "$T/out/unsharded/results.json" <<'PY'
import json, math, sys
merged, single = (json.load(open(p))["rows"] for p in sys.argv[1:3])
assert len(merged) == len(single) == 16, (len(merged), len(single))
for a, b in zip(merged, single):
    for key in ("index", "configuration", "scenario", "seed", "status", "success", "trajectory"):
        assert a[key] == b[key], (a["index"], key, a[key], b[key])
    for name, value in b["metrics"].items():
        if not name.endswith("_ms"):
            assert a["metrics"][name] == value, (a["index"], name, a["metrics"][name], value)
    assert len(a["loop_times_ms"]) == len(b["loop_times_ms"])
    if b["success"]:
        assert math.isfinite(a["metrics"]["loop_median_ms"]), a["index"]
print("slurm array: 16 merged rows equal the unsharded run's")
PY
