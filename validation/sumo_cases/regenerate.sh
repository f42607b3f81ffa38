#!/usr/bin/env bash
# Rebuilds the SUMO reference data under tests/data/sumo/ from the inputs kept there.
# Needs SUMO 1.15.0 (Debian 12 package: /usr/bin/sumo, /usr/bin/netconvert).
# Usage: validation/sumo_cases/regenerate.sh [case ...]   (default: every case)
#
# For each case directory:
#   1. every <base>.nod.xml is turned into <base>.net.xml with netconvert --no-internal-links
#      (inputs <base>.nod.xml, <base>.edg.xml and, when present, <base>.con.xml); a case with a
#      netconvert.opts file gets the options in it instead (an empty one: internal lanes built);
#   2. every *.sumocfg in the directory is run; the outputs it names are written next to it and
#      SUMO's warnings go to <run>.log;
#   3. the "generated on" header comment (date, host paths) is removed from every generated file so
#      that a rerun reproduces the files byte for byte.
set -euo pipefail
export SUMO_HOME="${SUMO_HOME:-/usr/share/sumo}"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
data="$(cd "$here/../../tests/data/sumo" && pwd)"

version="$(sumo --version 2>/dev/null | sed -n 1p)"
case "$version" in
  *"Version 1.15.0"*) ;;
  *) echo "warning: expected SUMO 1.15.0, found: $version" >&2 ;;
esac

strip_header() {
  # drop the first XML comment block that starts with "generated on"
  sed -i '/^<!-- generated on/,/-->/d' "$1"
}

if [ "$#" -gt 0 ]; then cases=("$@"); else cases=(); for d in "$data"/*/; do cases+=("$(basename "$d")"); done; fi

for c in "${cases[@]}"; do
  dir="$data/$c"
  [ -d "$dir" ] || { echo "no such case: $c" >&2; exit 1; }
  echo "== $c"
  (
    cd "$dir"
    # every <base>.nod.xml (+ <base>.edg.xml, optional <base>.con.xml) becomes <base>.net.xml
    for nod in *.nod.xml; do
      [ -f "$nod" ] || continue
      base="${nod%.nod.xml}"
      con=()
      [ -f "$base.con.xml" ] && con=(-x "$base.con.xml")
      opts=(--no-internal-links)
      if [ -f netconvert.opts ]; then read -ra opts < netconvert.opts || true; fi
      netconvert "${opts[@]}" -n "$nod" -e "$base.edg.xml" "${con[@]}" \
        -o "$base.net.xml" --no-warnings >/dev/null
    done
    for cfg in *.sumocfg; do
      run="${cfg%.sumocfg}"
      if ! sumo -c "$cfg" --no-step-log > "$run.log" 2>&1; then
        echo "sumo failed for $c/$cfg:" >&2; cat "$run.log" >&2; exit 1
      fi
    done
    # every file SUMO/netconvert wrote carries the header; hand-written inputs do not
    for f in *.xml; do
      if awk 'NR <= 3 && /^<!-- generated on/ { found = 1 } END { exit !found }' "$f"; then
        strip_header "$f"
      fi
    done
  )
done
echo "done"
