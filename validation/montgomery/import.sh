#!/bin/sh
# Regenerates networks/montgomery.toml from the shared Montgomery County data. Run from anywhere;
# SASIM (default: build/tools/sasim) and SHARED (default: ../shared next to the repository) can be set.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../.." && pwd)
sasim=${SASIM:-$repo/build/tools/sasim}
data=${SHARED:-$repo/../shared}/networks/montgomery
"$sasim" import-sumo "$data/moco.sumo115.net.xml" \
  --flows "$data/moco.flows.xml" --turns "$data/moco.turn.xml" \
  --signals "$data/actuated_signals_cfg.xml" --depart-lane free \
  --name montgomery --duration 4500 --seed 42 \
  --header "$here/montgomery.header" \
  -o "$repo/networks/montgomery.toml"
