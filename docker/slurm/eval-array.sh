#!/usr/bin/env bash
# Sharded evaluation as a Slurm job array, one shard per task, on a shared file system,
# submitted from a checkout (the jobs run in the submission directory):
#   sbatch --array=0-7 docker/slurm/eval-array.sh ROUTES OUT [EVAL FLAGS...]
#   sbatch --dependency=afterok:<jobid> --wrap "scripts/tat-sumo merge OUT/shard-* --out OUT/merged"
# e.g. `... eval-array.sh routes/town05_short.xml out/town05 --agent tat-ct --model models/tat-ct`.
# The flags after OUT go to `tat-sumo eval` as they are (--agent, --model, --route,
# --no-traffic, --seed, --jobs, ...; its defaults apply to those not given, so the agent
# is `tat` unless --agent says otherwise); this script adds --shard, --resume and --out
# OUT/shard-I, so those three are not to be given. SEED, when set, adds --seed "$SEED".
# TAT_SUMO is the tat-sumo to run (default scripts/tat-sumo, which sets itself up and
# builds on first use; a built binary such as target/release/tat-sumo skips that).
# The limits below suit one SUMO instance (--jobs 1); sbatch's own flags override them.
#SBATCH --job-name=tat-sumo-eval
#SBATCH --cpus-per-task=2
#SBATCH --mem=2G
#SBATCH --time=24:00:00
set -euo pipefail
routes=${1:?usage: eval-array.sh ROUTES OUT [EVAL FLAGS...]}
out=${2:?usage: eval-array.sh ROUTES OUT [EVAL FLAGS...]}
shift 2
shards=${SLURM_ARRAY_TASK_COUNT:?run as a job array (sbatch --array=0-N)}
index=${SLURM_ARRAY_TASK_ID:?run as a job array (sbatch --array=0-N)}
exec "${TAT_SUMO:-scripts/tat-sumo}" eval --routes "$routes" ${SEED:+--seed "$SEED"} \
  --shard "$index/$shards" --resume --out "$out/shard-$index" "$@"
