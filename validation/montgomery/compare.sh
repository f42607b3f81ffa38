#!/bin/sh
# SUMO 1.15 against sasim on the Montgomery County network, with the same vehicles
# (jtrrouter's moco_jtr.rou.xml: 4094 routed vehicles, departSpeed "max") in two set-ups:
#   fixed     the published fixed-time programs: SUMO runs its own, sasim the imported ones;
#   actuated  the time-gap control of networks/montgomery.toml: in SUMO sasim's controllers
#             switch the original network's lights (sumo_drive.cpp), in sasim the same scenario.
# SUMO runs the original network (internal lanes, lane changing, teleport after 300 s as in the
# published configuration). Writes everything into WORK (default: a folder under /tmp) and the
# comparison into validation/montgomery/report-data.md; report.md discusses it.
# BUILD (default: build) is the CMake build folder whose sasim and libraries are used; ALT_BUILD, if
# set, a second build whose sasim runs the same scenarios (reported as ALT_LABEL).
set -eu
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../.." && pwd)
build=${BUILD:-$repo/build}
data=${SHARED:-$repo/../shared}/networks/montgomery
work=${WORK:-$(mktemp -d /tmp/sasim-montgomery.XXXXXX)}
end=${END:-7200}
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}
mkdir -p "$work"
echo "work folder: $work"

# The driver: sasim's controllers in SUMO through libsumo.
g++ -std=c++20 -O2 -ffp-contract=off -I"$repo/sim/include" "$here/sumo_drive.cpp" -o "$work/sumo_drive" \
  -L"$build/sim" -lsasim_sim_io -lsasim_sim $(pkg-config --libs tomlplusplus) -lpugixml -lsumocpp

common="$data/moco.sumo115.net.xml --routes $data/moco_jtr.rou.xml --duration $end --seed 42"
"$build/tools/sasim" import-sumo $common --name moco-fixed -o "$work/fixed.toml" 2> "$work/fixed.import.log"
"$build/tools/sasim" import-sumo $common --signals "$data/actuated_signals_cfg.xml" --name moco-actuated \
  -o "$work/actuated.toml" 2> "$work/actuated.import.log"

for setup in fixed actuated; do
  "$build/tools/sasim" run "$work/$setup.toml" --out "$work/sasim-$setup" --tripinfo > "$work/sasim-$setup.log"
  # A second sasim build (e.g. with a simulator change under test) runs the same scenarios.
  if [ -n "${ALT_BUILD:-}" ]; then
    "$ALT_BUILD/tools/sasim" run "$work/$setup.toml" --out "$work/alt-$setup" --tripinfo > "$work/alt-$setup.log"
  fi
done

# SUMO's own fixed-time programs; the switch times give its greens.
cat > "$work/switches.add.xml" <<XML
<additional>
XML
for tl in $(grep -o '<tlLogic id="[^"]*"' "$data/moco.sumo115.net.xml" | sed 's/<tlLogic id="//; s/"//'); do
  echo "  <timedEvent type=\"SaveTLSSwitchStates\" source=\"$tl\" dest=\"$work/sumo-fixed/states.xml\"/>" >> "$work/switches.add.xml"
done
echo "</additional>" >> "$work/switches.add.xml"
mkdir -p "$work/sumo-fixed"
sumo -n "$data/moco.sumo115.net.xml" -r "$data/moco_jtr.rou.xml" -a "$work/switches.add.xml" --end "$end" --seed 42 \
  --time-to-teleport 300 --no-step-log true --device.emissions.probability 1 \
  --tripinfo-output "$work/sumo-fixed/tripinfo.xml" --tripinfo-output.write-unfinished true \
  --statistic-output "$work/sumo-fixed/statistics.xml" > "$work/sumo-fixed.log" 2>&1
"$work/sumo_drive" "$work/actuated.toml" "$data/moco.sumo115.net.xml" "$data/moco_jtr.rou.xml" "$work/sumo-actuated" "$end" 42 \
  > "$work/sumo-actuated.log" 2>&1

python3 "$here/compare.py" "$work" "$here/report-data.md" "${ALT_LABEL:-}"
