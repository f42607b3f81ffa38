#!/usr/bin/env python3
"""Table III on both hosts: the paper's PASS accuracy beside sasim's simulator and the SUMO host's
variants, from the study folders host-study.sh wrote.

usage: host_table3.py WORK TABLE3_STUDY.toml OUT.md
"""
import json
import os
import sys
import tomllib

work, study_file, out = sys.argv[1:4]
with open(study_file, "rb") as f:
    study = tomllib.load(f)
paper = study["paper"]
inter = paper["intersections"]
pens = paper["table3_penetration"]
accs = paper["table3_acceleration"]
hosts = [("native", "sasim (native, no lane changes)")] + [
    (d, "SUMO " + d[len("sumo-"):]) for d in ("sumo-published", "sumo-repository", "sumo-idm")]
hosts = [(d, name) for d, name in hosts if os.path.exists(os.path.join(work, d, "summary.json"))]


def load(d):
    with open(os.path.join(work, d, "summary.json")) as f:
        s = json.load(f)
    cells = {}
    for c in s["cells"]:
        for sig in c["signals"]:
            cells[(round(c["penetration"], 2), c["acceleration"], sig["signal"])] = sig
    wall = None
    p = os.path.join(work, d + ".wall_s")
    if os.path.exists(p):
        wall = float(open(p).read())
    return s, cells, wall


data = {d: load(d) for d, _ in hosts}


def acc(d, pen, a, sig):
    c = data[d][1].get((round(pen, 2), a, sig))
    return None if c is None else c["mismatch_accuracy_pct"]["mean"]


def ci(d, pen, a, sig):
    c = data[d][1].get((round(pen, 2), a, sig))
    return None if c is None else c["mismatch_accuracy_pct"]["ci95"]


def fmt(x, w=None):
    return "–" if x is None else f"{x:.1f}" + (f" ± {w:.1f}" if w is not None else "")


lines = ["# Table III on both hosts", "",
         "PASS accuracy as the paper measures it, 1 − mismatches / equipped crossings (%), Algorithm A, "
         "mean over replications ± 95 % interval; `validation/montgomery/host-study.sh` "
         "(study `validation/montgomery/table3.toml`). sasim runs `networks/montgomery.toml` (no lane "
         "changes within links, junctions without length); the SUMO host runs sasim's controllers, "
         "predictor and advisory on SUMO 1.15 with the original network (`moco.sumo115.net.xml`: "
         "internal lanes, SUMO's lane changing) and jtrrouter's routes of the published flows "
         "(`moco_jtr.rou.xml`), with loops where the scenario's detectors are.", ""]
reps = {d: data[d][0]["replications"] for d, _ in hosts}
lines.append("| host | replications | wall time s |")
lines.append("|---|---|---|")
for d, name in hosts:
    w = data[d][2]
    lines.append(f"| {name} | {reps[d]} | {'–' if w is None else f'{w:.0f}'} |")
lines.append("")
head = "| # | intersection | acceleration | SAS % | paper | " + " | ".join(n for _, n in hosts) + " |"
lines += [head, "|" + "---|" * (5 + len(hosts))]
summary = {d: [] for d, _ in hosts}
paper_all = []
for i, sig in enumerate(inter):
    for ai, a in enumerate(accs):
        for pi, pen in enumerate(pens):
            p = paper["table3_pct"][i][ai][pi]
            paper_all.append(p)
            row = [str(i + 1), f"`{sig}`", a, f"{pen * 100:.0f}", f"{p:.1f}"]
            for d, _ in hosts:
                x = acc(d, pen, a, sig)
                if x is not None:
                    summary[d].append((i, x))
                row.append(fmt(x, ci(d, pen, a, sig)))
            lines.append("| " + " | ".join(row) + " |")
lines.append("")
lines.append("| | paper | " + " | ".join(n for _, n in hosts) + " |")
lines.append("|---|---|" + "---|" * len(hosts))


def per_inter(vals):
    by = {}
    for i, x in vals:
        by.setdefault(i, []).append(x)
    return {i: sum(v) / len(v) for i, v in by.items()}


pm = sum(paper_all) / len(paper_all)
row_mean = ["mean of the 54 cells", f"{pm:.1f}"]
row_min = ["worst intersection (its mean)", f"{min(sum(paper['table3_pct'][i][a][p] for a in range(3) for p in range(2)) / 6 for i in range(len(inter))):.1f}"]
for d, _ in hosts:
    v = [x for _, x in summary[d]]
    row_mean.append("–" if not v else f"{sum(v) / len(v):.1f}")
    pi = per_inter(summary[d])
    row_min.append("–" if not pi else f"{min(pi.values()):.1f} (#{min(pi, key=pi.get) + 1})")
lines.append("| " + " | ".join(row_mean) + " |")
lines.append("| " + " | ".join(row_min) + " |")
lines.append("")
with open(out, "w") as f:
    f.write("\n".join(lines))
print("wrote", out)
