#!/usr/bin/env python3
"""SUMO against sasim on the Montgomery County network: the tables of report-data.md.

Usage: compare.py WORK_DIR OUT.md

WORK_DIR is what compare.sh fills: sasim-{fixed,actuated}/ (sasim's trips.csv, greens.csv),
sumo-fixed/ (tripinfo.xml, states.xml: SUMO's own fixed-time switching) and sumo-actuated/
(tripinfo.xml, greens.csv: sasim's controllers driving SUMO). For each set-up: per signal the
phase-0 greens (count, mean length, termination shares), per flow the travel times of the
vehicles that finished in both, and the totals; differences beyond 10 % are marked.
Standard library only.
"""

import csv
import json
import os
import sys
import xml.etree.ElementTree as ET
from collections import defaultdict

PAPER = {
    "cluster_290051904_49145925": "1",
    "cluster_298135838_49135231": "2",
    "cluster_290051912_298136030_648538909": "3",
    "cluster_2511020106_49297289": "4",
    "cluster_2511020102_2511020103_290051922_298135886": "5",
    "49228579": "6",
    "cluster_648538736_648538737": "7",
    "cluster_648538756_648538758": "8",
    "cluster_296990787_49145247": "9",
    "49286890": "–",
}


def sasim_trips(path):
    out = {}
    with open(path) as f:
        for r in csv.DictReader(f):
            arrived = float(r["arrival_s"]) >= 0
            out[r["id"]] = {
                "arrived": arrived,
                "tt": float(r["travel_time_s"]),
                "fuel_g": float(r["fuel_mg"]) / 1000.0,
                "len": float(r["route_length_m"]),
                "wait": float(r["waiting_time_s"]),
                "delay": float(r["depart_delay_s"]),
            }
    return out


def sumo_trips(path):
    out = {}
    for t in ET.parse(path).getroot().iter("tripinfo"):
        arrived = float(t.get("arrival", "-1")) >= 0 and t.get("vaporized", "") == ""
        em = t.find("emissions")
        out[t.get("id")] = {
            "arrived": arrived,
            "tt": float(t.get("duration")),
            "fuel_g": float(em.get("fuel_abs")) / 1000.0 if em is not None else float("nan"),
            "len": float(t.get("routeLength")),
            "wait": float(t.get("waitingTime")),
            "delay": float(t.get("departDelay")),
        }
    return out


def greens_csv(path):
    """Phase-0 greens per signal: list of (duration, termination)."""
    out = defaultdict(list)
    with open(path) as f:
        for r in csv.DictReader(f):
            if r["phase"] == "0":
                out[r["signal"]].append((float(r["end_s"]) - float(r["start_s"]), r.get("termination", "")))
    return out


def sumo_state_greens(path, end_s):
    """Phase-0 greens from SUMO's SaveTLSSwitchStates output."""
    switches = defaultdict(list)
    for s in ET.parse(path).getroot().iter("tlsState"):
        switches[s.get("id")].append((float(s.get("time")), int(s.get("phase"))))
    out = defaultdict(list)
    for tl, seq in switches.items():
        seq.sort()
        for (t, p), nxt in zip(seq, seq[1:] + [(end_s, -1)]):
            if p == 0 and t > 0:
                out[tl].append((nxt[0] - t, ""))
    return out


def pct_diff(a, b):
    if not (a == a and b == b) or b == 0:
        return float("nan")
    return 100.0 * (a - b) / b


def fmt(x, d=1):
    return "–" if x != x else f"{x:.{d}f}"


def flag(d):
    return " **>10 %**" if d == d and abs(d) > 10 else ""


def section(name, sasim_dir, sumo_trip_file, sumo_greens, out):
    s = sasim_trips(os.path.join(sasim_dir, "trips.csv"))
    u = sumo_trips(sumo_trip_file)
    g_s = greens_csv(os.path.join(sasim_dir, "greens.csv"))
    out.append(f"## {name}\n")
    both = [k for k in s if k in u and s[k]["arrived"] and u[k]["arrived"]]
    tele = ""
    stats = os.path.join(os.path.dirname(sumo_trip_file), "statistics.xml")
    if os.path.exists(stats):
        t = ET.parse(stats).getroot().find("teleports")
        if t is not None:
            tele = f" SUMO teleported {t.get('total')} vehicles (jam {t.get('jam')}, yield {t.get('yield')}, wrong lane {t.get('wrongLane')})."
    summary = os.path.join(sasim_dir, "summary.json")
    if os.path.exists(summary):
        t = json.load(open(summary)).get("teleports", {"total": 0, "jam": 0, "yield": 0, "wrong_lane": 0})
        tele += f" sasim teleported {t['total']} (jam {t['jam']}, yield {t['yield']}, wrong lane {t['wrong_lane']})."
    out.append(
        f"Vehicles: {len(s)} in sasim, {len(u)} in SUMO; finished: sasim {sum(v['arrived'] for v in s.values())}, "
        f"SUMO {sum(v['arrived'] for v in u.values())}, both {len(both)}.{tele}\n"
    )
    out.append("### Phase-0 greens per signal\n")
    out.append("| paper | signal | greens sasim | greens SUMO | mean green sasim s | mean green SUMO s | diff % | omit / gap-out / max-out sasim % | omit / gap-out / max-out SUMO % |")
    out.append("|---|---|---|---|---|---|---|---|---|")
    for sig in sorted(set(g_s) | set(sumo_greens), key=lambda x: (PAPER.get(x, "z"), x)):
        a, b = g_s.get(sig, []), sumo_greens.get(sig, [])
        ma = sum(x for x, _ in a) / len(a) if a else float("nan")
        mb = sum(x for x, _ in b) / len(b) if b else float("nan")
        d = pct_diff(ma, mb)

        def shares(v):
            if not v or not v[0][1]:
                return "–"
            n = len(v)
            return " / ".join(f"{100.0 * sum(1 for _, t in v if t == k) / n:.0f}" for k in ("omit", "gap-out", "max-out"))

        out.append(f"| {PAPER.get(sig, '')} | `{sig}` | {len(a)} | {len(b)} | {fmt(ma)} | {fmt(mb)} | {fmt(d)}{flag(d)} | {shares(a)} | {shares(b)} |")
    out.append("")
    out.append("### Travel time per flow (vehicles finished in both)\n")
    out.append("| flow | vehicles | sasim s | SUMO s | diff % | route sasim m | route SUMO m | waiting sasim s | waiting SUMO s | depart delay sasim s | depart delay SUMO s |")
    out.append("|---|---|---|---|---|---|---|---|---|---|---|")
    flows = defaultdict(list)
    for k in both:
        flows[k.split(".")[0]].append(k)

    def mean(keys, src, field):
        return sum(src[k][field] for k in keys) / len(keys) if keys else float("nan")

    for fl in sorted(flows, key=lambda x: int(x) if x.isdigit() else 1 << 30):
        ks = flows[fl]
        a, b = mean(ks, s, "tt"), mean(ks, u, "tt")
        d = pct_diff(a, b)
        out.append(
            f"| {fl} | {len(ks)} | {fmt(a)} | {fmt(b)} | {fmt(d)}{flag(d)} | {fmt(mean(ks, s, 'len'), 0)} | {fmt(mean(ks, u, 'len'), 0)} | "
            f"{fmt(mean(ks, s, 'wait'))} | {fmt(mean(ks, u, 'wait'))} | {fmt(mean(ks, s, 'delay'))} | {fmt(mean(ks, u, 'delay'))} |"
        )
    a, b = mean(both, s, "tt"), mean(both, u, "tt")
    fa, fb = sum(s[k]["fuel_g"] for k in both) / 1000.0, sum(u[k]["fuel_g"] for k in both) / 1000.0
    out.append(f"| all | {len(both)} | {fmt(a)} | {fmt(b)} | {fmt(pct_diff(a, b))}{flag(pct_diff(a, b))} | {fmt(mean(both, s, 'len'), 0)} | "
               f"{fmt(mean(both, u, 'len'), 0)} | {fmt(mean(both, s, 'wait'))} | {fmt(mean(both, u, 'wait'))} | "
               f"{fmt(mean(both, s, 'delay'))} | {fmt(mean(both, u, 'delay'))} |")
    out.append("")
    d = pct_diff(fa, fb)
    out.append(f"Total fuel of the vehicles finished in both: sasim {fa:.1f} kg, SUMO {fb:.1f} kg ({fmt(d)} %{flag(d)}); "
               f"per km: sasim {1000 * fa / max(1e-9, sum(s[k]['len'] for k in both) / 1000):.1f} g, "
               f"SUMO {1000 * fb / max(1e-9, sum(u[k]['len'] for k in both) / 1000):.1f} g.\n")


def main():
    work, out_path = sys.argv[1], sys.argv[2]
    alt_label = sys.argv[3] if len(sys.argv) > 3 else ""
    end_s = 7200.0
    out = ["# SUMO 1.15 against sasim, Montgomery County (generated by compare.py)\n",
           "Same 4094 vehicles (moco_jtr.rou.xml). SUMO: the original network (internal lanes, lane changing, "
           "teleport after 300 s). sasim: the import (lane changing, junctions with length, teleport after 300 s). "
           "See report.md for the discussion.\n"]
    variants = [("sasim", "")]
    if alt_label and os.path.isdir(os.path.join(work, "alt-fixed")):
        variants.append(("alt", f", sasim {alt_label}"))
    for prefix, label in variants:
        section(f"Fixed-time programs as published{label}", os.path.join(work, f"{prefix}-fixed"),
                os.path.join(work, "sumo-fixed", "tripinfo.xml"), sumo_state_greens(os.path.join(work, "sumo-fixed", "states.xml"), end_s), out)
        section(f"Time-gap control (networks/montgomery.toml's signals){label}", os.path.join(work, f"{prefix}-actuated"),
                os.path.join(work, "sumo-actuated", "tripinfo.xml"), greens_csv(os.path.join(work, "sumo-actuated", "greens.csv")), out)
    with open(out_path, "w") as f:
        f.write("\n".join(out) + "\n")
    print(out_path)


if __name__ == "__main__":
    main()
