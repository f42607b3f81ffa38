#!/bin/sh
# Table III of the paper on both hosts: sasim's own simulator on networks/montgomery.toml, and the
# SUMO host on the original network as published (internal lanes, SUMO's lane changing,
# jtrrouter's routes of the published flows) in variants. A variant is a name or names joined by
# '+', each adding to the published set-up:
#   native       sasim's own simulator (no SUMO);
#   published    SUMO's defaults as moco_jtr.rou.xml and testmap.sumocfg give them (Krauss, sigma 0.5,
#                teleport after 300 s, departLane="free");
#   repository   as the source repository ran it: --lanechange.overtake-right true
#                --ignore-junction-blocker 10;
#   idm          the repository's options with deterministic drivers (IDM, no speed deviation), the
#                stock model nearest the repository's own IIDM, so that the twins differ only by advice;
#   best         departLane="best" (moco_jtr_best.rou.xml: jtrrouter's same routes with --departlane best);
#   demandNN     the published routes thinned evenly within each flow to NN % (scale_routes.py); with
#                native, the scenario's flows scaled to NN % (scale_flows.py);
# e.g. VARIANTS="published repository best demand60 repository+best native+demand60".
# Environment: STUDY (default table3.toml; table3-quick.toml is its fixed-acceleration 100 % cell,
# table3-predictors.toml that cell with A, B0.8, B0.1 and the oracle), VARIANTS (default
# "native published repository idm"), REPS (default: the study's), JOBS (default 1: one SUMO run at
# a time; more run variants as parallel processes, libsumo holding one simulation per process),
# BUILD (default build), SHARED (default ../shared), WORK (default a folder under /tmp), NICE
# (default 10).
# Writes WORK/<study>/<variant>/ (the study folder), <variant>.wall_s and <variant>.log, then every
# study folder found under WORK into validation/montgomery/host-report.md (REPORT overrides it).
set -eu
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../.." && pwd)
build=${BUILD:-$repo/build}
data=${SHARED:-$repo/../shared}/networks/montgomery
work=${WORK:-$(mktemp -d /tmp/sasim-table3.XXXXXX)}
study=${STUDY:-$here/table3.toml}
case $study in /*) ;; *) [ -f "$study" ] || study=$here/$study ;; esac
variants=${VARIANTS:-native published repository idm}
jobs=${JOBS:-1}
nice=${NICE:-10}
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}
out=$work/$(basename "$study" .toml)
mkdir -p "$out"
echo "work folder: $out"
host="$build/validation/host/sasim_sumo_host"
net="$data/moco.sumo115.net.xml"
reps=""
[ -n "${REPS:-}" ] && reps="-r $REPS"

run() {  # variant
  name=$1
  routes="$data/moco_jtr.rou.xml"
  opts=""
  share=""
  for part in $(echo "$name" | tr '+' ' '); do
    case $part in
      native) ;;
      published) ;;
      repository) opts="$opts --sumo-arg=--lanechange.overtake-right --sumo-arg=true --sumo-arg=--ignore-junction-blocker --sumo-arg=10" ;;
      idm) opts="$opts --sumo-arg=--lanechange.overtake-right --sumo-arg=true --sumo-arg=--ignore-junction-blocker --sumo-arg=10 --sumo-arg=--default.carfollowmodel --sumo-arg=IDM --sumo-arg=--default.speeddev --sumo-arg=0" ;;
      best) routes="$data/moco_jtr_best.rou.xml" ;;
      demand[0-9]*) share=${part#demand} ;;
      *) echo "unknown variant part '$part' in '$name'" >&2; return 2 ;;
    esac
  done
  native=false
  case "+$name+" in *+native+*) native=true ;; esac
  run_study=$study
  if [ -n "$share" ] && $native; then
    python3 "$here/scale_flows.py" "$study" "$out/$name.input" "$(echo "$share" | awk '{print $1 / 100}')" \
      > "$out/$name.routes.log"
    run_study="$out/$name.input/$(basename "$study")"
  elif [ -n "$share" ]; then
    scaled="$out/$name.rou.xml"
    python3 "$here/scale_routes.py" "$routes" "$scaled" "$(echo "$share" | awk '{print $1 / 100}')" > "$out/$name.routes.log"
    routes=$scaled
  fi
  start=$(date +%s)
  if $native; then
    # shellcheck disable=SC2086
    nice -n "$nice" "$build/tools/sasim" study "$run_study" $reps --jobs 1 -q --out "$out/$name" > "$out/$name.log" 2>&1
  else
    # shellcheck disable=SC2086
    nice -n "$nice" "$host" study "$study" $reps -q --net "$net" --routes "$routes" --out "$out/$name" $opts \
      > "$out/$name.log" 2>&1
  fi
  echo "$(( $(date +%s) - start ))" > "$out/$name.wall_s"
}

running=0
for v in $variants; do
  if [ "$jobs" -le 1 ]; then
    run "$v"
  else
    run "$v" &
    running=$((running + 1))
    if [ "$running" -ge "$jobs" ]; then
      wait
      running=0
    fi
  fi
done
wait
python3 "$here/host_table3.py" "$work" "$here/table3.toml" "${REPORT:-$here/host-report.md}"
