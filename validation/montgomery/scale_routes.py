#!/usr/bin/env python3
"""Thin a SUMO routes file of flow vehicles `<flow>.<n>` to a share of its demand, evenly within
each flow: vehicle n of a flow is kept when floor((n + 1) * share) > floor(n * share), so every
flow keeps round(share * its count) vehicles spread over its hour and the ids (sasim's vehicle
keys) stay those of the published file. Optionally sets every vehicle's departLane.

usage: scale_routes.py IN.rou.xml OUT.rou.xml SHARE [DEPART_LANE]
"""
import math
import sys
import xml.etree.ElementTree as ET

src, out, share = sys.argv[1], sys.argv[2], float(sys.argv[3])
depart_lane = sys.argv[4] if len(sys.argv) > 4 else None
if not 0.0 < share <= 1.0:
    sys.exit(f"{src}: share {share} must lie in (0, 1]")
tree = ET.parse(src)
root = tree.getroot()
kept = dropped = 0
for v in list(root):
    if v.tag != "vehicle":
        continue
    flow, _, n = v.get("id").rpartition(".")
    if not flow or not n.isdigit():
        sys.exit(f"{src}: vehicle {v.get('id')}: not a flow vehicle <flow>.<n>")
    n = int(n)
    if math.floor((n + 1) * share) > math.floor(n * share):
        kept += 1
        if depart_lane:
            v.set("departLane", depart_lane)
    else:
        root.remove(v)
        dropped += 1
tree.write(out, encoding="UTF-8", xml_declaration=True)
print(f"{out}: kept {kept} of {kept + dropped} vehicles (share {share})")
