#!/bin/sh
# Table III of the paper on both hosts (validation/montgomery/table3.toml): sasim's own simulator on
# networks/montgomery.toml, and the SUMO host on the original network as published (internal
# lanes, SUMO's lane changing, jtrrouter's routes of the published flows) in three variants:
#   published    SUMO's defaults as moco_jtr.rou.xml and testmap.sumocfg give them (Krauss, sigma 0.5,
#                teleport after 300 s);
#   repository   as the source repository ran it: --lanechange.overtake-right true
#                --ignore-junction-blocker 10;
#   idm          the repository's options with deterministic drivers (IDM, no speed deviation), the
#                stock model nearest the repository's own IIDM, so that the twins differ only by advice.
# The variants run as parallel processes (libsumo holds one simulation per process).
# Writes every study folder into WORK and the side-by-side table into validation/montgomery/host-report.md.
#   BUILD (default build), SHARED (default ../shared), WORK (default a folder under /tmp), REPS (default 3)
set -eu
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../.." && pwd)
build=${BUILD:-$repo/build}
data=${SHARED:-$repo/../shared}/networks/montgomery
work=${WORK:-$(mktemp -d /tmp/sasim-table3.XXXXXX)}
reps=${REPS:-3}
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}
mkdir -p "$work"
echo "work folder: $work"
host="$build/validation/host/sasim_sumo_host"
net="$data/moco.sumo115.net.xml"
routes="$data/moco_jtr.rou.xml"
repo_opts="--sumo-arg=--lanechange.overtake-right --sumo-arg=true --sumo-arg=--ignore-junction-blocker --sumo-arg=10"

run() {  # name, extra options
  name=$1
  shift
  start=$(date +%s)
  "$host" study "$here/table3.toml" -r "$reps" -q --net "$net" --routes "$routes" --out "$work/sumo-$name" "$@" \
    > "$work/sumo-$name.log" 2>&1
  echo "$(( $(date +%s) - start ))" > "$work/sumo-$name.wall_s"
}
start=$(date +%s)
"$build/tools/sasim" study "$here/table3.toml" -r "$reps" --jobs 1 -q --out "$work/native" > "$work/native.log" 2>&1
echo "$(( $(date +%s) - start ))" > "$work/native.wall_s"
run published &
# shellcheck disable=SC2086
run repository $repo_opts &
# shellcheck disable=SC2086
run idm $repo_opts --sumo-arg=--default.carfollowmodel --sumo-arg=IDM --sumo-arg=--default.speeddev --sumo-arg=0 &
wait
python3 "$here/host_table3.py" "$work" "$here/table3.toml" "$here/host-report.md"
