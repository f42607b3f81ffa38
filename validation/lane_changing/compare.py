#!/usr/bin/env python3
"""Compares sasim (keyed random numbers) with SUMO 1.15 on the scenarios run.sh ran, as means over
seeds: loop counts per lane, lane changes per reason, mean travel time per flow. Reads the work
folders run.sh fills (<scenario>/sasim/<seed>/ and <scenario>/sumo/<seed>/) and prints the
markdown report; exits 1 when a criterion fails.

usage: compare.py SEEDS COMMAND_LINE WORK_DIR...
"""
import csv
import json
import math
import os
import sys
import xml.etree.ElementTree as ET
from collections import Counter, defaultdict

LOOP_TOL = 0.05
LC_TOL = 0.10
TT_TOL = 0.03
LOOPS = ["loop_M_0", "loop_M_1", "loop_M_2"]


def flow_of(vehicle_id):
    return vehicle_id.rsplit(".", 1)[0]


def sasim_seed(d):
    loops = {name: Counter() for name in LOOPS}
    with open(os.path.join(d, "detector_events.csv")) as f:
        for r in csv.DictReader(f):
            if r["detector"] in loops:
                loops[r["detector"]][r["event"]] += 1
    lcs = Counter()
    lc_path = os.path.join(d, "lanechanges.csv")
    with open(lc_path) as f:
        for r in csv.DictReader(f):
            lcs[r["reason"]] += 1
    tt = defaultdict(list)
    with open(os.path.join(d, "trips.csv")) as f:
        for r in csv.DictReader(f):
            tt[flow_of(r["id"])].append(float(r["travel_time_s"]))
    depart_lane = Counter()  # (flow, lane) of each vehicle's first fcd row
    seen = set()
    with open(os.path.join(d, "fcd.csv")) as f:
        for r in csv.DictReader(f):
            if r["vehicle"] not in seen:
                seen.add(r["vehicle"])
                depart_lane[(flow_of(r["vehicle"]), r["lane"])] += 1
    with open(os.path.join(d, "summary.json")) as f:
        summary = json.load(f)
    # the file and the summary must agree, or the run's outputs are inconsistent
    assert summary["lane_changes"]["by_reason"] == dict(lcs), d
    return {
        "entered": {k: v["enter"] for k, v in loops.items()},
        "passed": {k: v["leave"] for k, v in loops.items()},
        "lc": lcs,
        "tt": {k: sum(v) / len(v) for k, v in tt.items()},
        "arrived": sum(len(v) for v in tt.values()),
        "depart_lane": depart_lane,
    }


def sumo_seed(d):
    entered, passed = Counter(), Counter()
    for name in os.listdir(d):
        if not name.endswith(".xml"):
            continue
        root = ET.parse(os.path.join(d, name)).getroot()
        if root.tag == "detector":
            for iv in root.iter("interval"):
                entered[iv.get("id")] += int(iv.get("nVehEntered"))
                passed[iv.get("id")] += int(iv.get("nVehContrib"))
    lcs = Counter(c.get("reason") for c in ET.parse(os.path.join(d, "lanechanges.xml")).getroot().iter("change"))
    tt = defaultdict(list)
    depart_lane = Counter()
    for t in ET.parse(os.path.join(d, "tripinfo.xml")).getroot().iter("tripinfo"):
        if t.get("departLane"):
            depart_lane[(flow_of(t.get("id")), t.get("departLane"))] += 1
        if float(t.get("arrival")) < 0:
            continue
        tt[flow_of(t.get("id"))].append(float(t.get("duration")))
    return {
        "entered": {k: entered[k] for k in LOOPS},
        "passed": {k: passed[k] for k in LOOPS},
        "lc": lcs,
        "tt": {k: sum(v) / len(v) for k, v in tt.items()},
        "arrived": sum(len(v) for v in tt.values()),
        "depart_lane": depart_lane,
    }


def mean_sd(xs):
    n = len(xs)
    m = sum(xs) / n
    sd = math.sqrt(sum((x - m) ** 2 for x in xs) / (n - 1)) if n > 1 else 0.0
    return m, sd


def compare(work, seeds, out):
    """Appends the section of one scenario to `out`; returns (failed, criteria)."""
    a = [sasim_seed(os.path.join(work, "sasim", str(s))) for s in range(1, seeds + 1)]
    b = [sumo_seed(os.path.join(work, "sumo", str(s))) for s in range(1, seeds + 1)]
    rows = []  # (group, item, sasim mean, sd, sumo mean, sd, tolerance)

    def add(group, item, get, tol):
        ma, sa = mean_sd([get(x) for x in a])
        mb, sb = mean_sd([get(x) for x in b])
        rows.append((group, item, ma, sa, mb, sb, tol))

    for k in LOOPS:
        add("loop vehicles passed (nVehContrib)", k, lambda x, k=k: x["passed"][k], LOOP_TOL)
    for k in LOOPS:
        add("loop vehicles entered (nVehEntered)", k, lambda x, k=k: x["entered"][k], None)
    reasons = sorted(set().union(*[x["lc"].keys() for x in a + b]))
    for r in reasons:
        add("lane changes", r, lambda x, r=r: x["lc"].get(r, 0), LC_TOL)
    add("lane changes", "total", lambda x: sum(x["lc"].values()), None)
    for f in sorted(set().union(*[x["tt"].keys() for x in a + b])):
        add("mean travel time (s)", f, lambda x, f=f: x["tt"].get(f, float("nan")), TT_TOL)
    add("arrived vehicles", "all", lambda x: x["arrived"], None)
    # Departures per entry lane of the flows entering a multi-lane link (the lane is the link id
    # and an index; a single-lane entry only has "_0").
    lanes = sorted(set().union(*[x["depart_lane"].keys() for x in a + b]))
    multi = {f for f, lane in lanes if not lane.endswith("_0")}
    for f, lane in lanes:
        if f in multi:
            add("departures per entry lane", f"{f} on {lane}", lambda x, k=(f, lane): x["depart_lane"].get(k, 0), None)

    out.append(f"\n## `{os.path.basename(work)}.toml`\n")
    fails = 0
    group = None
    for g, item, ma, sa, mb, sb, tol in rows:
        if g != group:
            out.append(f"\n### {g}\n")
            out.append("| item | sasim | SUMO | difference | se | tolerance | result |")
            out.append("|---|---|---|---|---|---|---|")
            group = g
        rel = (ma - mb) / mb if mb else None
        se = math.sqrt(sa * sa / seeds + sb * sb / seeds) / mb if mb else None
        if tol is None:
            res, tol_s = "(shown)", "—"
        else:
            ok = rel is not None and abs(rel) <= tol
            fails += not ok
            res, tol_s = ("pass" if ok else "**FAIL**"), f"±{tol:.0%}"
        rel_s = "—" if rel is None else f"{rel:+.1%}"
        se_s = "—" if se is None else f"{se:.1%}"
        out.append(f"| {item} | {ma:.2f} ± {sa:.2f} | {mb:.2f} ± {sb:.2f} | {rel_s} | {se_s} | {tol_s} | {res} |")
    criteria = sum(r[6] is not None for r in rows)
    out.append(f"\n{fails} of {criteria} criteria fail.\n")
    return fails, criteria


def main():
    seeds, command, works = int(sys.argv[1]), sys.argv[2], sys.argv[3:]
    out = ["# Lane changing: sasim against SUMO 1.15 (LC2013)\n",
           f"{seeds} seeds per side (sasim with its keyed random numbers, SUMO with its own generators), 1800 s "
           f"each, scenarios in `validation/lane_changing/`. Written by `{command}`; see README.md there.\n",
           "Each figure is the mean over the seeds of a per-seed total (travel time: the per-seed mean over the "
           "vehicles that arrived), ± the standard deviation between seeds. The difference is "
           "(sasim − SUMO) / SUMO; *se* is the standard error of that difference.\n"]
    fails = criteria = 0
    for w in works:
        f, c = compare(w, seeds, out)
        fails += f
        criteria += c
    out.append(f"\n**Overall: {fails} of {criteria} criteria fail.**\n")
    print("\n".join(out))
    return 1 if fails else 0


if __name__ == "__main__":
    sys.exit(main())
