#!/usr/bin/env python3
"""How far two hosts' Table III means lie apart, with the spread between replications.

For each study folder (WORK/<study>/<variant>/replications.csv, as host-study.sh writes them) the
mean over the paper's 54 cells (its nine intersections x the study's cells) of the paper's
measure, 1 - mismatches / equipped crossings, is taken per replication; the table gives each
variant's mean over replications with its 95 % interval (Student's t), and the difference of the
first variant from each other one with the interval of a difference of two independent means
(Welch). A gap within 1 point is met when the whole interval lies within [-1, 1].

usage: replication_gap.py WORK/<study> TABLE3_STUDY.toml VARIANT [VARIANT ...]
"""
import csv
import math
import os
import sys
import tomllib

# Two-sided 95 % quantiles of Student's t by degrees of freedom (1..30); beyond, the normal's.
T95 = [12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228, 2.201, 2.179, 2.160, 2.145,
       2.131, 2.120, 2.110, 2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048,
       2.045, 2.042]


def t95(df):
    if df < 1:
        return float("nan")
    return T95[min(int(round(df)), 30) - 1] if df <= 30 else 1.960


def per_replication(folder, signals):
    sums = {}
    with open(os.path.join(folder, "replications.csv")) as f:
        for row in csv.DictReader(f):
            if row["signal"] not in signals:
                continue
            crossings = int(row["equipped_crossing"])
            if crossings == 0:
                continue
            acc = 100.0 * (1.0 - int(row["mismatches"]) / crossings)
            s = sums.setdefault(int(row["replication"]), [0.0, 0])
            s[0] += acc
            s[1] += 1
    return [sums[r][0] / sums[r][1] for r in sorted(sums)], sorted({n for _, n in sums.values()})


def mean_ci(xs):
    n = len(xs)
    m = sum(xs) / n
    if n < 2:
        return m, float("nan"), 0.0
    var = sum((x - m) ** 2 for x in xs) / (n - 1)
    return m, t95(n - 1) * math.sqrt(var / n), var


def main():
    if len(sys.argv) < 4:
        sys.exit(__doc__)
    study_dir, study_file, variants = sys.argv[1], sys.argv[2], sys.argv[3:]
    with open(study_file, "rb") as f:
        signals = set(tomllib.load(f)["paper"]["intersections"])
    rows = {}
    for v in variants:
        folder = os.path.join(study_dir, v)
        if not os.path.isfile(os.path.join(folder, "replications.csv")):
            sys.exit(f"{folder}: no replications.csv (run host-study.sh for variant '{v}' first)")
        reps, cells = per_replication(folder, signals)
        rows[v] = reps
        m, w, _ = mean_ci(reps)
        print(f"{v}: {len(reps)} replications of {cells} cells; per replication "
              + ", ".join(f"{x:.2f}" for x in reps) + f"; mean {m:.2f} ± {w:.2f} %")
    base = variants[0]
    for v in variants[1:]:
        a, b = rows[base], rows[v]
        ma, _, va = mean_ci(a)
        mb, _, vb = mean_ci(b)
        se2 = va / len(a) + vb / len(b)
        se = math.sqrt(se2)
        # Welch-Satterthwaite degrees of freedom.
        denom = (va / len(a)) ** 2 / max(len(a) - 1, 1) + (vb / len(b)) ** 2 / max(len(b) - 1, 1)
        df = se2 ** 2 / denom if denom > 0 else float("inf")
        half = t95(df) * se
        d = ma - mb
        within = "met" if -1.0 <= d - half and d + half <= 1.0 else ("not settled" if abs(d) <= 1.0 + half else "missed")
        print(f"{base} - {v}: {d:+.2f} ± {half:.2f} points (Welch, {df:.1f} df): within 1 point {within}")


if __name__ == "__main__":
    main()
