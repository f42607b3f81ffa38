#!/usr/bin/env python3
"""Table III on both hosts: the paper's PASS accuracy beside sasim's simulator and the SUMO host's
variants, from the study folders host-study.sh wrote (WORK/<study>/<variant>/), then the notes.

usage: host_table3.py WORK TABLE3_STUDY.toml OUT.md [NOTES.md]
"""
import json
import os
import sys
import tomllib

work, study_file, out = sys.argv[1:4]
notes = sys.argv[4] if len(sys.argv) > 4 else os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                                           "host-report-notes.md")
with open(study_file, "rb") as f:
    paper = tomllib.load(f)["paper"]
inter = paper["intersections"]
ORDER = ["native", "published", "repository", "idm", "best"]


def variant_key(v):
    parts = v.split("+")
    return (0 if "native" in parts else 1, [ORDER.index(p) if p in ORDER else len(ORDER) for p in parts], v)


def label(v):
    parts = v.split("+")
    if "native" not in parts:
        return "SUMO " + v
    rest = "+".join(p for p in parts if p != "native")
    return "sasim (native" + (", " + rest if rest else "") + ")"


def paper_pct(i, pen, acc):
    try:
        return paper["table3_pct"][i][paper["table3_acceleration"].index(acc)][
            [round(p, 2) for p in paper["table3_penetration"]].index(round(pen, 2))]
    except ValueError:
        return None


def fmt(x, w=None):
    return "–" if x is None else f"{x:.1f}" + (f" ± {w:.1f}" if w is not None and w > 0 else "")


lines = ["# Table III on both hosts", "",
         "PASS accuracy as the paper measures it, 1 − mismatches / equipped crossings (%), mean over "
         "replications (± the 95 % interval when there are several). Written by "
         "`validation/montgomery/host-study.sh` (this table by `host_table3.py`, the notes below from "
         "`host-report-notes.md`). sasim runs `networks/montgomery.toml` (SUMO's LC2013 lane changes, "
         "junctions with length, junctions kept clear); the SUMO host runs sasim's controllers, predictors and advisory on "
         "SUMO 1.15 with the original network (`moco.sumo115.net.xml`: internal lanes, SUMO's lane "
         "changing) and jtrrouter's routes of the published flows (`moco_jtr.rou.xml`), with loops where "
         "the scenario's detectors are. Variants are described in `host-study.sh`. The summary rows "
         "*mean over advised vehicles* give the same measure over the equipped vehicles each signal "
         "advised (they crossed one of its counters).", ""]

studies = sorted(d for d in os.listdir(work) if os.path.isdir(os.path.join(work, d)))
runs_rows = []
tables = []
for st in studies:
    folder = os.path.join(work, st)
    variants = sorted((v for v in os.listdir(folder) if os.path.exists(os.path.join(folder, v, "summary.json"))),
                      key=variant_key)
    if not variants:
        continue
    data = {}
    for v in variants:
        with open(os.path.join(folder, v, "summary.json")) as f:
            s = json.load(f)
        host = {}
        if os.path.exists(os.path.join(folder, v, "host.json")):
            with open(os.path.join(folder, v, "host.json")) as f:
                host = json.load(f)
        wall = None
        if os.path.exists(os.path.join(folder, v + ".wall_s")):
            wall = float(open(os.path.join(folder, v + ".wall_s")).read())
        data[v] = (s, host, wall)
        sumo = host.get("sumo")
        n = host.get("runs", 0)
        tele = f"{sumo['teleports'] / n:.0f}" if sumo and n else "–"
        flow = f"{sumo['inserted'] / n:.0f} / {sumo['arrived'] / n:.0f}" if sumo and n else "–"
        runs_rows.append(f"| `{st}` | {label(v)} | {s['replications']} | {len(s['cells'])} | {n if sumo else '–'} | "
                         f"{'–' if wall is None else f'{wall:.0f}'} | {tele} | {flow} |")
    cells = []
    for c in data[variants[0]][0]["cells"]:
        cells.append((round(c["penetration"], 2), c["acceleration"], c.get("predictor", "A")))
    rows = [f"### `{st}`", "",
            "| # | intersection | acceleration | SAS % | predictor | paper | " +
            " | ".join(label(v) for v in variants) + " |",
            "|" + "---|" * (6 + len(variants))]
    means = {(v, c[2]): [] for v in variants for c in cells}
    advised = {(v, c[2]): [] for v in variants for c in cells}  # the same over advised vehicles
    paper_means = {c[2]: [] for c in cells}
    per_inter = {(v, c[2]): {} for v in variants for c in cells}
    for i, sig in enumerate(inter):
        for pen, acc, pred in cells:
            p = paper_pct(i, pen, acc) if pred == "A" else None
            if p is not None:
                paper_means[pred].append(p)
            row = [str(i + 1), f"`{sig}`", acc, f"{pen * 100:.0f}", pred, fmt(p)]
            for v in variants:
                x = w = None
                for c in data[v][0]["cells"]:
                    if (round(c["penetration"], 2), c["acceleration"], c.get("predictor", "A")) != (pen, acc, pred):
                        continue
                    for sg in c["signals"]:
                        if sg["signal"] == sig:
                            x = sg["mismatch_accuracy_pct"]["mean"]
                            w = sg["mismatch_accuracy_pct"]["ci95"]
                            if (sg.get("advised_accuracy_pct") or {}).get("mean") is not None:
                                advised[(v, pred)].append(sg["advised_accuracy_pct"]["mean"])
                if x is not None:
                    means[(v, pred)].append(x)
                    per_inter[(v, pred)].setdefault(i, []).append(x)
                row.append(fmt(x, w))
            rows.append("| " + " | ".join(row) + " |")
    rows += ["", "| predictor | | paper | " + " | ".join(label(v) for v in variants) + " |",
             "|---|---|---|" + "---|" * len(variants)]
    for pred in dict.fromkeys(c[2] for c in cells):
        pm = paper_means[pred]
        r1 = [pred, f"mean of the {len(means[(variants[0], pred)])} cells",
              fmt(sum(pm) / len(pm) if pm else None)]
        r2 = [pred, "worst intersection (its mean)", "–"]
        r3 = [pred, "mean over advised vehicles", "–"]
        for v in variants:
            m = means[(v, pred)]
            r1.append(fmt(sum(m) / len(m) if m else None))
            a = advised[(v, pred)]
            r3.append(fmt(sum(a) / len(a) if a else None))
            pi = {i: sum(x) / len(x) for i, x in per_inter[(v, pred)].items()}
            r2.append("–" if not pi else f"{min(pi.values()):.1f} (#{min(pi, key=pi.get) + 1})")
        rows += ["| " + " | ".join(r1) + " |", "| " + " | ".join(r2) + " |", "| " + " | ".join(r3) + " |"]
    tables += rows + [""]



def mismatch_classes(path):
    """Counts of twin_crossings.csv: crossings, and mismatches by where the twins crossed (the
    actuated green is phase 0 at every signal of this network), per signal."""
    import csv
    out = {}
    with open(path) as f:
        for r in csv.DictReader(f):
            if r["cell"] != "0":
                continue
            c = out.setdefault(r["signal"], {"n": 0, "later": 0, "a-a": 0, "o-a": 0, "o-o": 0, "rest": 0})
            c["n"] += 1
            if r["outcome"] != "later":
                continue
            c["later"] += 1
            off, sas = r["off_phase"], r["sas_phase"]
            c["a-a" if off == sas == "0" else "o-a" if sas == "0" else "o-o" if off == sas else "rest"] += 1
    return out


class_rows = []
for st in studies:
    if "table3-quick" in studies and st != "table3-quick":
        continue  # its first cell is every study's first cell
    folder = os.path.join(work, st)
    for v in sorted(os.listdir(folder), key=variant_key):
        path = os.path.join(folder, v, "twin_crossings.csv")
        if not os.path.exists(path):
            continue
        classes = mismatch_classes(path)
        for i, sig in enumerate(inter):
            c = classes.get(sig)
            if c:
                class_rows.append(f"| `{st}` | {label(v)} | {i + 1} | {c['n']} | {c['later']} | {c['a-a']} | "
                                  f"{c['o-a']} | {c['o-o']} | {c['rest']} |")

lines += ["## Runs", "",
          "Wall times are of one process each on a shared two-core machine; a study's SUMO runs include "
          "Algorithm B's prior run where the study has none given. Teleports and arrivals are SUMO's "
          "(`host.json`).", "",
          "| study | host | replications | cells | SUMO runs | wall time s | teleports per SUMO run | "
          "inserted / arrived per SUMO run |", "|---|---|---|---|---|---|---|---|"] + runs_rows + [""]
lines += ["## Accuracy", ""] + tables
if class_rows:
    lines += ["## Where the mismatches are (first cell, detail replication: `twin_crossings.csv`)", "",
              "Equipped crossings of each intersection and the mismatches among them by the phase each twin "
              "crossed in: *actuated → actuated*, both in the actuated green (phase 0), the SAS twin a cycle or "
              "more later; *other → actuated*, the no-SAS twin in another phase, the SAS twin in a later "
              "actuated green; *same other phase*, both in the same non-actuated phase (vehicles of other "
              "approaches, never advised at this signal); *rest*, the others.", "",
              "| study | host | # | crossings | mismatches | actuated → actuated | other → actuated | "
              "same other phase | rest |", "|---|---|---|---|---|---|---|---|---|"] + class_rows + [""]
if os.path.exists(notes):
    with open(notes) as f:
        lines += [f.read().rstrip("\n"), ""]
with open(out, "w") as f:
    f.write("\n".join(lines))
print("wrote", out)
