#!/usr/bin/env bash
# The cluster engines' files on a real engine: docker/slurm/eval-array.sh on a one-node
# Slurm cluster started here, and docker/k8s/*.yaml against Kubernetes' schemas.
#   scripts/slurm-test.sh [TAT_SUMO_BINARY]      # default target/release/tat-sumo
#
# Slurm: installs slurm-wlm and munge from Debian when missing, starts munged, slurmctld
# and slurmd (root, this host as the only node, loopback only, free ports, state and logs
# in a temporary folder, no accounting, no cgroups), submits 4 shards of a few
# routes of routes/town05_short.xml as a job array and the merge job after it
# (--dependency=afterok), waits for both, then runs the same routes unsharded with the
# same flags and checks that the merged results.json is the unsharded one, wall-clock
# times (duration_system) aside. The agent is passed as a flag like any other
# (EVAL_ARGS below), as a user would pass --agent/--model.
# Kubernetes: kubernetes-validate (PyPI; the schemas ship in the package, no cluster or
# network needed) checks the manifests strictly, and each manifest's command line is run
# by /bin/sh with a stub tat-sumo to check what AGENT, MODEL and EVAL_ARGS make of it.
# Skipped with a note when the validator cannot be installed.
#
# Exits non-zero on any failure, after printing the daemons' logs and the jobs' output.
# KEEP=1 leaves the temporary folder for a look.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
bin=$(realpath "${1:-target/release/tat-sumo}")
[[ -x $bin ]] || { echo "slurm-test: no tat-sumo binary at $bin" >&2; exit 2; }
routes=routes/town05_short.xml
agent=expert # not tat-sumo's default (tat), so that the shards show the flag reached them
EVAL_ARGS=(--agent "$agent" --route 0 --route 1 --route 2 --route 3)
shards=4
job_deadline_s=${JOB_DEADLINE_S:-900}

t0=$SECONDS
say() { printf 'slurm-test [%3ds]: %s\n' $((SECONDS - t0)) "$*"; }
fail() { say "FAILED: $*"; exit 1; }

# --- install -----------------------------------------------------------------------
if command -v slurmctld >/dev/null && command -v slurmd >/dev/null \
  && command -v sbatch >/dev/null && command -v munged >/dev/null; then
  say "slurm-wlm and munge present"
else
  say "installing slurm-wlm and munge (apt)"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq >/dev/null
  apt-get install -y -qq --no-install-recommends slurm-wlm munge >/dev/null
fi
say "$(slurmctld -V)"

# --- cluster -----------------------------------------------------------------------
tmp=$(mktemp -d /tmp/tat-sumo-slurm.XXXXXX)
chmod 755 "$tmp" # munged wants the socket's folders open to all
mkdir -p "$tmp/munge" "$tmp/run" "$tmp/state" "$tmp/spool" "$tmp/log" "$tmp/out"
chmod 700 "$tmp/munge"
ctld_pid="" slurmd_pid="" munged_pid=""
failed=1

show_logs() {
  local f
  for f in "$tmp"/log/*; do
    [[ -f $f ]] || continue
    # a daemon's stderr repeats its log file, which is there once it got that far
    [[ $f == *d.out && -f ${f%.out}.log ]] && continue
    echo "----- ${f#"$tmp"/} (last 40 lines)"
    tail -n 40 "$f"
  done
}

cleanup() {
  set +e
  if (( failed )); then show_logs; fi
  if [[ -n $ctld_pid ]]; then
    scontrol shutdown >/dev/null 2>&1
    for _ in $(seq 50); do
      kill -0 "$ctld_pid" 2>/dev/null || kill -0 "$slurmd_pid" 2>/dev/null || break
      sleep 0.2
    done
  fi
  local p
  for p in $slurmd_pid $ctld_pid $munged_pid; do
    kill "$p" 2>/dev/null && wait "$p" 2>/dev/null
  done
  if [[ ${KEEP:-0} == 1 ]]; then say "kept $tmp"; else rm -rf "$tmp"; fi
}
trap cleanup EXIT

mungekey --create --keyfile="$tmp/munge/munge.key" >/dev/null 2>&1 \
  || dd if=/dev/urandom of="$tmp/munge/munge.key" bs=1024 count=1 status=none
chmod 600 "$tmp/munge/munge.key"
munged --foreground --key-file="$tmp/munge/munge.key" --socket="$tmp/run/munge.sock" \
  --pid-file="$tmp/run/munged.pid" --log-file="$tmp/log/munged.log" \
  --seed-file="$tmp/munge/seed" >>"$tmp/log/munged.out" 2>&1 &
munged_pid=$!
for _ in $(seq 50); do [[ -S $tmp/run/munge.sock ]] && break; sleep 0.1; done
munge -S "$tmp/run/munge.sock" -n | unmunge -S "$tmp/run/munge.sock" >/dev/null \
  || fail "munged does not answer"
say "munged up (pid $munged_pid)"

read -r ctld_port slurmd_port < <(python3 - <<'EOF'
import socket
s = [socket.socket() for _ in range(2)]
for x in s:
    x.bind(("127.0.0.1", 0))
print(*(x.getsockname()[1] for x in s))
EOF
)
node=$(hostname -s)
mem_mb=$(awk '/^MemTotal:/ { print int($2 / 1024 * 0.9) }' /proc/meminfo)
export SLURM_CONF=$tmp/slurm.conf
cat >"$SLURM_CONF" <<EOF
ClusterName=tatsumo
SlurmctldHost=$node(127.0.0.1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$tmp/run/munge.sock
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/run/slurmctld.pid
SlurmdPidFile=$tmp/run/slurmd.pid
SlurmctldLogFile=$tmp/log/slurmctld.log
SlurmdLogFile=$tmp/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
ReturnToService=2
MinJobAge=3600
DependencyParameters=kill_invalid_depend
NodeName=$node NodeAddr=127.0.0.1 CPUs=$(nproc) RealMemory=$mem_mb State=UNKNOWN
PartitionName=main Nodes=$node Default=YES MaxTime=INFINITE State=UP
EOF
slurmctld -D >>"$tmp/log/slurmctld.out" 2>&1 &
ctld_pid=$!
slurmd -D -N "$node" >>"$tmp/log/slurmd.out" 2>&1 &
slurmd_pid=$!
for _ in $(seq 150); do
  kill -0 "$ctld_pid" 2>/dev/null || fail "slurmctld exited"
  kill -0 "$slurmd_pid" 2>/dev/null || fail "slurmd exited"
  [[ $(sinfo -h -n "$node" -o %t 2>/dev/null) == idle ]] && break
  sleep 0.2
done
[[ $(sinfo -h -n "$node" -o %t 2>/dev/null) == idle ]] || fail "node $node not idle: $(sinfo 2>&1)"
say "cluster up: node $node idle, $(nproc) CPUs (slurmctld pid $ctld_pid, slurmd pid $slurmd_pid)"

# --- jobs --------------------------------------------------------------------------
out=$tmp/out/sharded
export TAT_SUMO=$bin
# One CPU a task (the script asks for 2, for a SUMO beside the agent) so that two run
# at once on a 2-core machine.
array=$(sbatch --parsable --array=0-$((shards - 1)) --cpus-per-task=1 --chdir="$root" \
  --output="$tmp/log/eval-%A_%a.out" \
  docker/slurm/eval-array.sh "$routes" "$out" "${EVAL_ARGS[@]}")
array=${array%%;*}
merge=$(sbatch --parsable --dependency=afterok:"$array" --job-name=tat-sumo-merge \
  --cpus-per-task=1 --chdir="$root" --output="$tmp/log/merge-%j.out" \
  --wrap "\"\$TAT_SUMO\" merge $out/shard-* --out $out/merged")
merge=${merge%%;*}
say "submitted: eval array job $array (tasks 0-$((shards - 1)): eval-array.sh $routes ${EVAL_ARGS[*]}), merge job $merge (afterok:$array)"

# One line per job record: "<id> <state> <exit code>"; an array's pending tasks can be
# one record (e.g. 12_[2-3]).
records() {
  scontrol show job -o "$1" 2>/dev/null | while read -r line; do
    field() { grep -o " $1=[^ ]*" <<<" $line" | head -n1 | cut -d= -f2-; }
    local id
    id=$(field JobId)
    [[ -n $(field ArrayJobId) ]] && id="$(field ArrayJobId)_$(field ArrayTaskId)"
    echo "$id $(field JobState) $(field ExitCode)"
  done
}
active() { [[ $1 =~ ^(PENDING|RUNNING|CONFIGURING|COMPLETING|SUSPENDED|REQUEUED|REQUEUE_FED|REQUEUE_HOLD|RESIZING|SIGNALING|STAGE_OUT)$ ]]; }

last=""
deadline=$((SECONDS + job_deadline_s))
while :; do
  now=$( { records "$array"; records "$merge"; } | sort)
  [[ -n $now ]] || fail "scontrol knows neither job $array nor $merge"
  if [[ $now != "$last" ]]; then
    say "jobs: $(tr '\n' ',' <<<"$now" | sed 's/,$//; s/,/, /g')"
    last=$now
  fi
  busy=0
  while read -r _ state _; do active "$state" && busy=1; done <<<"$now"
  (( busy )) || break
  if (( SECONDS > deadline )); then
    scancel "$array" "$merge"
    fail "jobs not done after ${job_deadline_s}s"
  fi
  sleep 2
done
bad=0 done_tasks=0
while read -r id state code; do
  if [[ $state == COMPLETED && $code == 0:0 ]]; then
    [[ $id == "${array}_"* ]] && done_tasks=$((done_tasks + 1))
  else
    say "job $id ended $state, exit code $code"
    bad=1
  fi
done <<<"$now"
(( !bad && done_tasks == shards )) || fail "eval array: $done_tasks of $shards tasks completed; see the jobs' output below"
say "completed: $shards eval tasks of job $array, exit code 0:0 each"
for f in "$tmp"/log/eval-"$array"_*.out; do
  say "  ${f##*/}: $(grep -E '^[0-9]+ routes?:' "$f" | tail -n1)"
done
[[ -f $out/merged/results.json ]] || fail "merge job $merge left no $out/merged/results.json"
say "merged: job $merge wrote $out/merged/results.json from $(ls -d "$out"/shard-* | wc -l) shards"

# --- the same unsharded ------------------------------------------------------------
say "unsharded: tat-sumo eval --routes $routes ${EVAL_ARGS[*]} --jobs 2"
"$bin" eval --routes "$routes" --jobs 2 --out "$tmp/out/unsharded" "${EVAL_ARGS[@]}" \
  >"$tmp/log/unsharded.out" 2>&1 || fail "the unsharded eval failed"
say "unsharded: $(grep -E '^[0-9]+ routes?:' "$tmp/log/unsharded.out" | tail -n1)"
python3 - "$out/merged/results.json" "$tmp/out/unsharded/results.json" "$agent" "$out"/shard-*/provenance.json <<'EOF' || fail "merged results.json differs from the unsharded one"
import json, sys

def strip(x):
    """The results without wall-clock times."""
    if isinstance(x, dict):
        return {k: strip(v) for k, v in x.items() if k != "duration_system"}
    if isinstance(x, list):
        return [strip(v) for v in x]
    return x

def diff(a, b, path="$"):
    if type(a) is not type(b):
        return f"{path}: {a!r} vs {b!r}"
    if isinstance(a, dict):
        for k in sorted(set(a) | set(b)):
            if k not in a or k not in b:
                return f"{path}.{k}: only in {'unsharded' if k not in a else 'merged'}"
            d = diff(a[k], b[k], f"{path}.{k}")
            if d:
                return d
        return None
    if isinstance(a, list):
        if len(a) != len(b):
            return f"{path}: {len(a)} items vs {len(b)}"
        for i, (x, y) in enumerate(zip(a, b)):
            d = diff(x, y, f"{path}[{i}]")
            if d:
                return d
        return None
    return None if a == b else f"{path}: merged {a!r}, unsharded {b!r}"

merged, whole = (strip(json.load(open(p))) for p in sys.argv[1:3])
# The flags reached every shard.
agent = sys.argv[3]
agents = {json.load(open(p))["agent"] for p in sys.argv[4:]}
if agents != {agent}:
    sys.exit(f"the shards' provenance.json name the agents {agents}, not just {agent}")
records = merged["_checkpoint"]["records"]
if not records:
    sys.exit("no route in the merged results")
d = diff(merged, whole)
if d:
    sys.exit(f"first difference at {d}")
ids = ", ".join(r["route_id"] for r in records)
print(f"slurm-test: equal: merged results.json == unsharded ({len(records)} routes: {ids}; "
      f"DS {merged['values'][0]}; agent {agent} in all {len(sys.argv) - 4} shards), "
      "duration_system aside")
EOF

# --- Kubernetes manifests ----------------------------------------------------------
kv=$tmp/kv
if python3 -m venv "$kv" >/dev/null 2>&1 \
  && "$kv/bin/pip" install -q --disable-pip-version-check kubernetes-validate==1.37.0 >"$tmp/log/pip.out" 2>&1; then
  "$kv/bin/kubernetes-validate" --strict docker/k8s/*.yaml \
    || fail "docker/k8s manifests do not validate"
  mkdir -p "$tmp/stub"
  cat >"$tmp/stub/tat-sumo" <<'EOF'
#!/bin/sh
printf '%s\n' "$@" >"$STUB_ARGS"
EOF
  chmod +x "$tmp/stub/tat-sumo"
  PATH=$tmp/stub:$PATH STUB_ARGS=$tmp/stub/args "$kv/bin/python" - docker/k8s/*.yaml <<'EOF' \
    || fail "docker/k8s command lines"
import os, subprocess, sys, yaml

def run(container, env):
    """argv the container's command gives tat-sumo, with `env` over the manifest's."""
    e = {v["name"]: v.get("value", "") for v in container.get("env", [])}
    e.update(env)
    subprocess.run(container["command"] + container.get("args", []), check=True,
                   env={**os.environ, **e})
    return open(os.environ["STUB_ARGS"]).read().split("\n")[:-1]

def check(got, want, what):
    if got != want:
        sys.exit(f"{what}: tat-sumo got {got}, wanted {want}")

for path in sys.argv[1:]:
    doc = yaml.safe_load(open(path))
    c = doc["spec"]["template"]["spec"]["containers"][0]
    if doc["spec"].get("completionMode") == "Indexed":
        shards = doc["spec"]["completions"]
        if str(shards) != next(v["value"] for v in c["env"] if v["name"] == "SHARDS"):
            sys.exit(f"{path}: completions {shards} is not env SHARDS")
        base = ["eval", "--routes", "routes/town05_short.xml"]
        tail = ["--jobs", "1", "--seed", "0", "--shard", f"3/{shards}", "--resume",
                "--out", "/results/shard-3"]
        got = run(c, {"JOB_COMPLETION_INDEX": "3", "AGENT": "tat-ct", "MODEL": "/m/my model"})
        check(got, base + ["--agent", "tat-ct", "--model", "/m/my model"] + tail, path)
        got = run(c, {"JOB_COMPLETION_INDEX": "3", "AGENT": "gru", "MODEL": "",
                      "EVAL_ARGS": "--no-traffic --route 2"})
        check(got, base + ["--agent", "gru"] + tail + ["--no-traffic", "--route", "2"], path)
        default = run(c, {"JOB_COMPLETION_INDEX": "3"})
        print(f"k8s: {path}: AGENT/MODEL/EVAL_ARGS reach tat-sumo; as shipped: tat-sumo {' '.join(default)}")
    else:
        got = run(c, {})
        if got[:1] != ["merge"]:
            sys.exit(f"{path}: tat-sumo got {got}, wanted merge ...")
        print(f"k8s: {path}: tat-sumo {' '.join(got)}")
EOF
  say "k8s: docker/k8s/*.yaml valid (kubernetes-validate --strict, Kubernetes $("$kv/bin/kubernetes-validate" --version | awk '{print $NF}') schemas)"
else
  say "k8s: NOTE kubernetes-validate could not be installed from PyPI; manifests not checked (skipped)"
fi

failed=0
say "PASSED: slurm array of $shards shards + merge == unsharded eval"
