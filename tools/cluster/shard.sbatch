#!/usr/bin/env bash
# One task of the array submitted by tools/cluster/study-slurm: slice SLURM_ARRAY_TASK_ID of
# SASIM_SHARDS of the study, written to SASIM_OUT/shards/<task>.
set -euo pipefail
: "${SLURM_ARRAY_TASK_ID:?submit with tools/cluster/study-slurm (an sbatch --array job)}"
reps=()
[[ -n "${SASIM_REPLICATIONS:-}" ]] && reps=(-r "$SASIM_REPLICATIONS")
exec "$SASIM" study "$SASIM_STUDY" --shard "$SLURM_ARRAY_TASK_ID/$SASIM_SHARDS" --jobs "${SLURM_CPUS_PER_TASK:-1}" -q \
  "${reps[@]}" --out "$SASIM_OUT/shards/$SLURM_ARRAY_TASK_ID"
