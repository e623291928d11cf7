#!/usr/bin/env bash
# Sharded evaluation as a Slurm job array, one shard per task, on a shared file system,
# from a checkout (scripts/tat-sumo sets itself up on first use):
#   sbatch --array=0-7 docker/slurm/eval-array.sh routes/town05_short.xml out/town05
#   sbatch --dependency=afterok:<jobid> --wrap "scripts/tat-sumo merge out/town05/shard-* --out out/town05/merged"
#SBATCH --job-name=tat-sumo-eval
#SBATCH --cpus-per-task=2
#SBATCH --mem=2G
#SBATCH --time=24:00:00
set -euo pipefail
routes=${1:?route file}
out=${2:?output directory}
shards=${SLURM_ARRAY_TASK_COUNT:?run as a job array}
index=${SLURM_ARRAY_TASK_ID:?run as a job array}
exec scripts/tat-sumo eval --routes "$routes" --agent expert --jobs 1 --seed "${SEED:-0}" \
  --shard "$index/$shards" --resume --out "$out/shard-$index"
