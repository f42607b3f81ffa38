#!/usr/bin/env bash
# The job that tools/cluster/study-slurm makes depend on the whole array: merges the shard
# folders SASIM_OUT/shards/0..SASIM_SHARDS-1 into the study's outputs in SASIM_OUT.
set -euo pipefail
dirs=()
for ((k = 0; k < SASIM_SHARDS; k++)); do dirs+=("$SASIM_OUT/shards/$k"); done
exec "$SASIM" study merge "${dirs[@]}" --out "$SASIM_OUT"
