#!/bin/sh
# Lane-change distribution check: runs each scenario of this folder with sasim (keyed random
# numbers) and with SUMO 1.15 (LC2013, the exported network without internal links) on seeds
# 1..SEEDS, then writes report.md next to this script. Exits 1 when a criterion fails.
#
# usage: validation/lane_changing/run.sh [SEEDS (default 40)] [WORK_DIR (default: a temporary folder)]
# SASIM=path/to/sasim overrides build/tools/sasim.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
sasim=${SASIM:-$root/build/tools/sasim}
seeds=${1:-40}
work=${2:-$(mktemp -d)}
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}
command -v sumo >/dev/null || { echo "sumo is not on PATH" >&2; exit 77; }

dirs=""
for scenario in "$here/three-lane-approach.toml" "$here/three-lane-approach-control.toml"; do
  base=$(basename "$scenario" .toml)
  w=$work/$base
  rm -rf "$w"
  "$sasim" export-sumo "$scenario" -o "$w/export" >/dev/null
  for s in $(seq 1 "$seeds"); do
    "$sasim" run "$scenario" --seed "$s" --fcd --out "$w/sasim/$s" >/dev/null
    mkdir -p "$w/sumo/$s"
    cp "$w/export/"* "$w/sumo/$s/"
    (cd "$w/sumo/$s" && sumo -c "$base.sumocfg" --seed "$s" --lanechange-output lanechanges.xml \
       --tripinfo-output tripinfo.xml --no-warnings >/dev/null && rm -f "$base.tripinfo.xml")
  done
  dirs="$dirs $w"
done
status=0
# shellcheck disable=SC2086
python3 "$here/compare.py" "$seeds" "validation/lane_changing/run.sh $seeds" $dirs >"$here/report.md.tmp" || status=$?
mv "$here/report.md.tmp" "$here/report.md"
echo "report: $here/report.md (work files in $work)"
exit $status
