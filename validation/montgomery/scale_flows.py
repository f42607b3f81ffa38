#!/usr/bin/env python3
"""The native counterpart of scale_routes.py: a copy of a study whose scenario has every
`number` flow scaled to a share of its vehicles (period: SUMO's whole-millisecond headway of the
new count over the same hour), so that sasim's simulator runs the reduced demand of a SUMO
variant demandNN. Writes OUT_DIR/<scenario> and OUT_DIR/<study> (its network pointing there).

usage: scale_flows.py STUDY.toml OUT_DIR SHARE
"""
import math
import os
import re
import sys
import tomllib

study, out_dir, share = sys.argv[1], sys.argv[2], float(sys.argv[3])
if not 0.0 < share <= 1.0:
    sys.exit(f"{study}: share {share} must lie in (0, 1]")
with open(study, "rb") as f:
    network = tomllib.load(f)["study"]["network"]
src = os.path.join(os.path.dirname(os.path.abspath(study)), network)
flow = re.compile(r"(\s*\{ id = \"[^\"]+\", .*period_s = )([0-9.]+)(, begin_s = ([0-9.]+), end_s = ([0-9.]+), "
                  r"number = )(\d+)((?:, depart_lane = [^}]*)? \},?)$")
lines, scaled = [], 0
with open(src) as f:
    for line in f.read().split("\n"):
        m = flow.match(line)
        if m:
            n = max(1, round(share * int(m.group(6))))
            period = math.floor((float(m.group(5)) - float(m.group(4))) / n * 1000) / 1000
            line = f"{m.group(1)}{period:g}{m.group(3)}{n}{m.group(7)}"
            scaled += 1
        lines.append(line)
if not scaled:
    sys.exit(f"{src}: no flow with period_s and number to scale")
os.makedirs(out_dir, exist_ok=True)
scenario = os.path.join(out_dir, os.path.basename(src))
with open(scenario, "w") as f:
    f.write("\n".join(lines))
with open(study) as f:
    text = f.read()
text = re.sub(r'(?m)^network = ".*"', f'network = "{os.path.abspath(scenario)}"', text, count=1)
with open(os.path.join(out_dir, os.path.basename(study)), "w") as f:
    f.write(text)
print(f"{scenario}: {scaled} flows scaled to {share}")
