#!/usr/bin/env python3
"""Draw the figures of a sasim Monte-Carlo study.

Usage: python3 tools/plot/plot_study.py STUDY_DIR

Reads the CSV tables that the study runner writes into STUDY_DIR (cells.csv, and when present
green_errors.csv and pog.csv) and writes PNG figures into STUDY_DIR/figures/:

  fuel_savings.png                fuel saving of equipped and ordinary vehicles by demand and
                                  penetration (one file per acceleration scenario and predictor,
                                  fuel_savings_<acceleration>_<predictor>.png, when there are
                                  several of those)
  green_errors_<signal>.png       histograms of green-length prediction errors per served signal
  termination.png                 shares of omitted, gapped-out and maxed-out greens
  pog.png                         per-cycle percent on green by penetration
  pcd_<demand>_<signal>.png       Purdue Coordination Diagram of one replication per demand and
                                  served signal: arrival time in cycle against cycle start, with
                                  the green and yellow bands, without SAS beside the largest
                                  penetration (from pcd.csv and pcd_cycles.csv)
  index.txt                       the names of the figures written, one per line

Each written figure is printed on its own line. Figures whose data are missing are skipped
with a notice on standard error. Output is deterministic: fixed sizes and dpi, matplotlib's
built-in defaults (no user matplotlibrc) and no version or date in the PNG metadata. Every
file is written under a temporary name first and then renamed into place.

Needs only the standard library and matplotlib (with numpy, which matplotlib depends on).
"""

import csv
import math
import os
import re
import sys
import textwrap

try:
    import matplotlib

    matplotlib.use("Agg")
    matplotlib.rcdefaults()
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Patch
    import numpy as np
except ImportError as exc:  # pragma: no cover - depends on the machine
    sys.stderr.write(
        "plot_study.py: matplotlib is not available to %s (%s).\n"
        "Install it (Debian: apt-get install python3-matplotlib) and run this script with that "
        "Python, e.g. /usr/bin/python3.\n" % (sys.executable, exc)
    )
    sys.exit(3)

DPI = 110
PNG_METADATA = {"Software": None}

TEXT_COLUMNS = {"acceleration", "predictor", "signal", "twin"}

#: Prediction-error columns of green_errors.csv with their panel titles, in drawing order.
ERROR_COLUMNS = [
    ("err_a_s", "Algorithm A"),
    ("err_b08_s", "Algorithm B, \u03b7 = 0.8"),
    ("err_b01_s", "Algorithm B, \u03b7 = 0.1"),
    ("err_oracle_s", "Oracle"),
]

#: Termination columns of cells.csv (SAS twin, no-SAS twin, legend label, colour).
TERMINATION = [
    ("omit_share_pct", "omit_share_off_pct", "omit", "#9e9e9e"),
    ("gap_out_share_pct", "gap_out_share_off_pct", "gap-out", "#2c7fb8"),
    ("max_out_share_pct", "max_out_share_off_pct", "max-out", "#f03b20"),
]

#: Largest number of signals drawn as separate rows of the termination and POG figures.
MAX_SIGNAL_ROWS = 4

#: Errors below this magnitude (s) are what the paper calls insignificant.
INSIGNIFICANT_S = 3.0


class StudyError(Exception):
    """A study directory that cannot be plotted."""


def notice(message):
    """Print a notice about a skipped figure or odd data on standard error."""
    sys.stderr.write("plot_study.py: %s\n" % message)


def parse_number(text):
    """Parse a CSV number; empty, 'nan', '-nan' and garbage give NaN."""
    text = (text or "").strip()
    if not text:
        return math.nan
    try:
        return float(text)
    except ValueError:
        return math.nan


def parse_cell_id(text):
    """Normalise a cell id so that '3', ' 3' and '3.0' join alike."""
    text = (text or "").strip()
    try:
        value = float(text)
    except ValueError:
        return text
    if math.isfinite(value) and value == int(value):
        return int(value)
    return text


def read_csv(path):
    """Read a CSV file with a header row into a list of dicts.

    Text columns stay strings, 'cell' becomes a normalised id and everything else a float
    (NaN where it is not a number). Returns (rows, set of column names).
    """
    with open(path, newline="", encoding="utf-8") as handle:
        reader = csv.reader(handle)
        try:
            header = [h.strip() for h in next(reader)]
        except StopIteration:
            return [], set()
        rows = []
        for record in reader:
            if not record or all(not field.strip() for field in record):
                continue
            row = {}
            for name, value in zip(header, record):
                if name in TEXT_COLUMNS:
                    row[name] = value.strip()
                elif name == "cell":
                    row[name] = parse_cell_id(value)
                else:
                    row[name] = parse_number(value)
            for name in header[len(record):]:
                row[name] = "" if name in TEXT_COLUMNS else math.nan
            rows.append(row)
    return rows, set(header)


def finite(x):
    """True for a finite float."""
    return isinstance(x, float) and math.isfinite(x)


def demand_key(d):
    """Key that groups demand values printed with different rounding."""
    return round(d, 5) if finite(d) else math.inf


def demand_label(d):
    """Human label of a demand level (arrival probability per second per approach)."""
    if not finite(d):
        return "unknown"
    if d < 0:
        return "as in the network"
    if abs(d - 1.0 / 40) < 1e-6:
        return "low (1/40)"
    if abs(d - 0.1) < 1e-6:
        return "medium (1/10)"
    if abs(d - 1.0 / 3) < 1e-4:
        return "high (1/3)"
    return "%g veh/s" % d


def penetration_label(p):
    """Penetration share as a percent label."""
    return "%g %%" % round(100.0 * p, 2) if finite(p) else "?"


def safe_name(text):
    """File-name-safe form of a signal, scenario or predictor name."""
    cleaned = re.sub(r"[^A-Za-z0-9._-]", "_", text.strip())
    return cleaned or "_"


class Study:
    """The cells of a study with their per-signal rows, in the order of cells.csv."""

    def __init__(self, rows, columns):
        """Group the rows of cells.csv by cell."""
        for required in ("cell", "demand_per_s", "penetration"):
            if required not in columns:
                raise StudyError("cells.csv has no '%s' column" % required)
        self.columns = columns
        self.cells = {}  # cell id -> dict
        self.order = []
        self.signals = []
        for row in rows:
            cid = row["cell"]
            signal = row.get("signal", "") or "all"
            if cid not in self.cells:
                self.cells[cid] = {
                    "id": cid,
                    "demand": row["demand_per_s"],
                    "penetration": row["penetration"],
                    "acceleration": row.get("acceleration", "") or "",
                    "predictor": row.get("predictor", "") or "",
                    "signals": {},
                    "signal_order": [],
                }
                self.order.append(cid)
            cell = self.cells[cid]
            if signal not in cell["signals"]:
                cell["signals"][signal] = row
                cell["signal_order"].append(signal)
            if signal not in self.signals:
                self.signals.append(signal)
        if not self.order:
            raise StudyError("cells.csv has no data rows")
        self.combos = []
        for cid in self.order:
            combo = self.combo_of(self.cells[cid])
            if combo not in self.combos:
                self.combos.append(combo)

    @staticmethod
    def combo_of(cell):
        """(acceleration scenario, predictor) of a cell."""
        return (cell["acceleration"], cell["predictor"])

    def demands(self):
        """Distinct demand values, ascending (one representative value per level)."""
        seen = {}
        for cid in self.order:
            d = self.cells[cid]["demand"]
            seen.setdefault(demand_key(d), d)
        return [seen[k] for k in sorted(seen)]

    def penetrations(self, demand=None):
        """Distinct finite penetrations, ascending, optionally of one demand only."""
        values = set()
        for cid in self.order:
            cell = self.cells[cid]
            if demand is not None and demand_key(cell["demand"]) != demand_key(demand):
                continue
            if finite(cell["penetration"]):
                values.add(round(cell["penetration"], 6))
        return sorted(values)

    def find(self, demand, penetration, combo):
        """The cell of a demand and penetration, preferring `combo`; None if there is none."""
        fallback = None
        for cid in self.order:
            cell = self.cells[cid]
            if demand_key(cell["demand"]) != demand_key(demand):
                continue
            if not finite(cell["penetration"]) or round(cell["penetration"], 6) != penetration:
                continue
            if self.combo_of(cell) == combo:
                return cell
            if fallback is None:
                fallback = cell
        return fallback

    def combo_text(self, combo):
        """Short description of an (acceleration, predictor) pair for titles."""
        parts = []
        if combo[0]:
            parts.append("acceleration %s" % combo[0])
        if combo[1]:
            parts.append("predictor %s" % combo[1])
        text = ", ".join(parts)
        if len(self.combos) > 1 and text:
            text += " (first of %d scenario/predictor combinations)" % len(self.combos)
        return text

    def replications_text(self, cells):
        """'N replications' (or a range) of the given cells, or '' when unknown."""
        counts = sorted({int(c["signals"][c["signal_order"][0]].get("replications", math.nan))
                         for c in cells
                         if finite(c["signals"][c["signal_order"][0]].get("replications", math.nan))})
        if not counts:
            return ""
        if len(counts) == 1:
            return "%d replications" % counts[0]
        return "%d\u2013%d replications" % (counts[0], counts[-1])

    def row_signals(self):
        """Signals drawn as rows of the per-signal figures, and a title note."""
        if len(self.signals) > MAX_SIGNAL_ROWS:
            return self.signals[:1], "signal %s only (first of %d signals)" % (self.signals[0], len(self.signals))
        return list(self.signals), ""


def save_figure(fig, figures_dir, name, written):
    """Save a figure atomically under figures_dir/name and record it."""
    final = os.path.join(figures_dir, name)
    temp = os.path.join(figures_dir, ".%s.tmp" % name)
    try:
        fig.savefig(temp, format="png", dpi=DPI, metadata=PNG_METADATA)
        os.replace(temp, final)
    finally:
        plt.close(fig)
        if os.path.exists(temp):
            os.remove(temp)
    written.append(name)
    print(final)
    sys.stdout.flush()


def write_index(figures_dir, written):
    """Write figures/index.txt atomically and remove figures of an earlier run not drawn now."""
    index = os.path.join(figures_dir, "index.txt")
    old = []
    if os.path.exists(index):
        with open(index, encoding="utf-8") as handle:
            old = [line.strip() for line in handle if line.strip()]
    for name in old:
        if name not in written and name.endswith(".png") and os.path.basename(name) == name:
            stale = os.path.join(figures_dir, name)
            if os.path.isfile(stale):
                os.remove(stale)
    temp = os.path.join(figures_dir, ".index.txt.tmp")
    with open(temp, "w", encoding="utf-8", newline="\n") as handle:
        for name in written:
            handle.write(name + "\n")
    os.replace(temp, index)


def titled(fig, title, sub, fontsize=11):
    """Set a figure title with a subtitle wrapped to the figure's width."""
    width_chars = max(30, int(fig.get_figwidth() * 120 / fontsize))
    lines = [title] + (textwrap.wrap(sub, width_chars) if sub else [])
    fig.suptitle("\n".join(lines), fontsize=fontsize)


def no_data(ax, text="no data"):
    """Mark an empty panel."""
    ax.text(0.5, 0.5, text, transform=ax.transAxes, ha="center", va="center", color="0.4")


def plot_fuel(study, figures_dir, written):
    """Grouped bars of fuel savings by demand and penetration, per scenario and predictor."""
    needed = ["fuel_saving_equipped_pct_mean", "fuel_saving_ordinary_pct_mean"]
    if not any(c in study.columns for c in needed):
        notice("cells.csv has no fuel_saving_* columns: fuel savings figure skipped")
        return
    several = len(study.combos) > 1
    for combo in study.combos:
        name = "fuel_savings_%s_%s.png" % (safe_name(combo[0] or "any"), safe_name(combo[1] or "any")) if several \
            else "fuel_savings.png"
        demands = study.demands()
        pens = [p for p in study.penetrations() if p > 0]
        if not pens:
            notice("no cell with penetration > 0: %s skipped" % name)
            continue
        group_w = 0.8
        bar_w = group_w / len(pens)
        colours = plt.cm.viridis(np.linspace(0.15, 0.85, len(pens)))
        width = max(10.0, 2.0 * (1.4 * len(demands) * max(1.0, len(pens) / 3.0) + 1.2) + 1.5)
        fig, axes = plt.subplots(1, 2, figsize=(width, 4.8), layout="constrained")
        used = []
        panels = [
            ("fuel_saving_equipped_pct", "Equipped (SAS) vehicles"),
            ("fuel_saving_ordinary_pct", "Ordinary (unequipped) vehicles"),
        ]
        for ax, (base, title) in zip(axes, panels):
            mean_col, ci_col = base + "_mean", base + "_ci"
            any_bar = False
            missing = []
            for j, p in enumerate(pens):
                xs, ys, es = [], [], []
                for i, d in enumerate(demands):
                    cell = study.find(d, p, combo)
                    if cell is None or study.combo_of(cell) != combo:
                        continue
                    used.append(cell)
                    row = cell["signals"][cell["signal_order"][0]]
                    x = i - group_w / 2 + bar_w * (j + 0.5)
                    m = row.get(mean_col, math.nan)
                    if not finite(m):
                        missing.append(p)
                        ax.text(x, 0, " n/a", ha="center", va="bottom", fontsize=8, color="0.35",
                                rotation=90 if len(pens) > 4 else 0)
                        continue
                    xs.append(x)
                    ys.append(m)
                    es.append(row.get(ci_col, math.nan))
                if xs:
                    any_bar = True
                    ax.bar(xs, ys, bar_w * 0.92, color=colours[j])
                    ex = [x for x, e in zip(xs, es) if finite(e)]
                    ey = [y for y, e in zip(ys, es) if finite(e)]
                    ee = [e for e in es if finite(e)]
                    if ex:
                        ax.errorbar(ex, ey, yerr=ee, fmt="none", ecolor="black", elinewidth=1, capsize=3)
            ax.axhline(0, color="black", linewidth=0.8)
            ax.set_xticks(range(len(demands)))
            ax.set_xticklabels([demand_label(d) for d in demands])
            ax.set_xlim(-0.6, len(demands) - 0.4)
            ax.set_xlabel("demand per approach (veh/s)")
            ax.set_ylabel("fuel saving (%)")
            ax.set_title(title)
            ax.grid(axis="y", alpha=0.3)
            if not any_bar:
                no_data(ax)
            if missing:
                why = "n/a: no value in cells.csv"
                if base == "fuel_saving_ordinary_pct" and all(p >= 1 for p in missing):
                    why = "n/a: no ordinary vehicles at 100 % penetration"
                ax.set_xlabel("demand per approach (veh/s)\n" + why)
        handles = [Patch(facecolor=colours[j], label=penetration_label(p)) for j, p in enumerate(pens)]
        axes[1].legend(handles=handles, title="SAS penetration", loc="upper left", bbox_to_anchor=(1.02, 1.0),
                       fontsize=9)
        desc = study.combo_text(combo) if not several else "acceleration %s, predictor %s" % combo
        sub = ", ".join(t for t in (desc, study.replications_text(used)) if t)
        titled(fig, "Fuel saving with SAS vs the no-SAS twin, mean \u00b1 95 % CI", sub, fontsize=12)
        save_figure(fig, figures_dir, name, written)


def plot_green_errors(study, errors, err_columns, figures_dir, written):
    """Histograms of green-length prediction errors per signal, one row per demand."""
    columns = [(c, t) for c, t in ERROR_COLUMNS if c in err_columns]
    if not columns:
        notice("green_errors.csv has none of the err_* columns: green error figures skipped")
        return
    combo = study.combos[0]
    demands = study.demands()
    chosen = []  # (demand, cell)
    for d in demands:
        pens = study.penetrations(d)
        cell = study.find(d, pens[-1], combo) if pens else None
        if cell is not None:
            chosen.append((d, cell))
    by_key = {}
    for row in errors:
        by_key.setdefault((row.get("cell"), row.get("signal", "") or "all"), []).append(row)
    bins = np.arange(-15, 16, 1.0)
    for signal in study.signals:
        if not any((cell["id"], signal) in by_key for _, cell in chosen):
            notice("no green errors for signal %s: green_errors_%s.png skipped" % (signal, safe_name(signal)))
            continue
        # Drop the oracle column when it holds no number at all for this signal.
        cols = []
        for col, title in columns:
            has = any(finite(r.get(col, math.nan)) for _, cell in chosen for r in by_key.get((cell["id"], signal), []))
            if has or col != "err_oracle_s":
                cols.append((col, title))
        nrows, ncols = len(chosen), len(cols)
        fig, axes = plt.subplots(nrows, ncols, figsize=(3.6 * ncols + 2.4, 2.9 * nrows + 1.2), squeeze=False,
                                 sharex=True, layout="constrained")
        for r_i, (d, cell) in enumerate(chosen):
            rows = by_key.get((cell["id"], signal), [])
            for c_i, (col, title) in enumerate(cols):
                ax = axes[r_i][c_i]
                values = np.array([r[col] for r in rows if finite(r.get(col, math.nan))], dtype=float)
                ax.axvspan(-INSIGNIFICANT_S, INSIGNIFICANT_S, color="#c7e9c0", alpha=0.6, zorder=0,
                           label="|error| < %g s" % INSIGNIFICANT_S)
                ax.axvline(0, color="0.3", linewidth=0.8, zorder=1)
                if values.size:
                    weights = np.full(values.size, 100.0 / values.size)
                    ax.hist(np.clip(values, -15, 15), bins=bins, weights=weights, color="#3182bd",
                            edgecolor="white", linewidth=0.5, zorder=2)
                    beyond = int(np.sum(np.abs(values) > 15))
                    small = 100.0 * np.mean(np.abs(values) < INSIGNIFICANT_S)
                    text = "n = %d\nMAE %.2f s\nmean %+.2f s\n|err| < %g s: %.0f %%" % (
                        values.size, float(np.mean(np.abs(values))), float(np.mean(values)), INSIGNIFICANT_S, small)
                    if beyond:
                        text += "\n%d beyond \u00b115 s\n(in edge bins)" % beyond
                    ax.text(0.98, 0.97, text, transform=ax.transAxes, ha="right", va="top", fontsize=7.5,
                            bbox=dict(boxstyle="round", facecolor="white", alpha=0.8, edgecolor="0.7"))
                else:
                    no_data(ax, "no completed greens")
                ax.set_xlim(-15, 15)
                ax.set_xticks(range(-15, 16, 5))
                if r_i == 0:
                    ax.set_title(title)
                if c_i == 0:
                    ax.set_ylabel("%s, %s\nshare of greens (%%)" % (demand_label(d), penetration_label(cell["penetration"])))
                if r_i == nrows - 1:
                    ax.set_xlabel("predicted \u2212 actual green (s)")
                ax.grid(axis="y", alpha=0.3)
        handles = [Patch(facecolor="#c7e9c0", alpha=0.6, label="|error| < %g s (insignificant)" % INSIGNIFICANT_S)]
        axes[0][ncols - 1].legend(handles=handles, loc="upper left", bbox_to_anchor=(1.02, 1.0), fontsize=8)
        reps = study.replications_text([c for _, c in chosen])
        sub = ", ".join(t for t in ("highest penetration of each demand", study.combo_text(combo),
                                    reps + " pooled" if reps else "") if t)
        titled(fig, "Green-length prediction error at signal %s" % signal, sub)
        save_figure(fig, figures_dir, "green_errors_%s.png" % safe_name(signal), written)


def plot_termination(study, figures_dir, written):
    """Stacked shares of omit, gap-out and max-out greens per demand and penetration."""
    if not any(t[0] in study.columns for t in TERMINATION):
        notice("cells.csv has no termination share columns: termination.png skipped")
        return
    has_off = any(t[1] in study.columns for t in TERMINATION)
    combo = study.combos[0]
    signals, note = study.row_signals()
    demands = study.demands()
    nrows, ncols = len(signals), len(demands)
    panel_w = max(4.2, 0.9 * max(len(study.penetrations(d)) for d in demands) + 1.8)
    fig, axes = plt.subplots(nrows, ncols, figsize=(max(8.0, panel_w * ncols + 1.6), 3.3 * nrows + 1.2),
                             squeeze=False, sharey=True, layout="constrained")
    used = []
    for r_i, signal in enumerate(signals):
        for c_i, d in enumerate(demands):
            ax = axes[r_i][c_i]
            pens = study.penetrations(d)
            drawn = False
            for x, p in enumerate(pens):
                cell = study.find(d, p, combo)
                row = cell["signals"].get(signal) if cell else None
                if row is None:
                    continue
                used.append(cell)
                for twin, offset, width, extra in (("sas", -0.12, 0.5, {}),
                                                  ("off", 0.27, 0.16, {"hatch": "///", "alpha": 0.55})):
                    if twin == "off" and not has_off:
                        continue
                    idx = 0 if twin == "sas" else 1
                    vals = [row.get(t[idx], math.nan) for t in TERMINATION]
                    if not any(finite(v) for v in vals) or sum(v for v in vals if finite(v)) <= 0:
                        if twin == "sas":
                            ax.text(x + offset, 2, "n/a" if not any(finite(v) for v in vals) else "no greens",
                                    ha="center", va="bottom", fontsize=8, rotation=90, color="0.35")
                        continue
                    bottom = 0.0
                    for v, (_, _, label, colour) in zip(vals, TERMINATION):
                        v = v if finite(v) else 0.0
                        ax.bar(x + offset, v, width, bottom=bottom, color=colour, edgecolor="white", linewidth=0.5,
                               **extra)
                        bottom += v
                    drawn = True
            ax.set_xticks(range(len(pens)))
            ax.set_xticklabels([penetration_label(p) for p in pens])
            ax.set_xlim(-0.6, len(pens) - 0.4)
            ax.set_ylim(0, 105)
            ax.grid(axis="y", alpha=0.3)
            if r_i == 0:
                ax.set_title("demand %s" % demand_label(d))
            if r_i == nrows - 1:
                ax.set_xlabel("SAS penetration")
            if c_i == 0:
                ax.set_ylabel("signal %s\nshare of greens (%%)" % signal)
            if not drawn:
                no_data(ax)
    handles = [Patch(facecolor=colour, label=label) for _, _, label, colour in TERMINATION]
    handles.append(Patch(facecolor="white", edgecolor="0.3", label="wide bar: SAS twin"))
    if has_off:
        handles.append(Patch(facecolor="0.8", edgecolor="0.3", hatch="///", label="thin bar: no-SAS twin"))
    axes[0][ncols - 1].legend(handles=handles, title="green ended by", loc="upper left", bbox_to_anchor=(1.02, 1.0),
                              fontsize=8)
    sub = ", ".join(t for t in (study.combo_text(combo), note, study.replications_text(used)) if t)
    titled(fig, "How actuated greens ended", sub)
    save_figure(fig, figures_dir, "termination.png", written)


def plot_pog(study, pog_rows, figures_dir, written):
    """Box plots of per-cycle percent on green by penetration, one panel per demand and signal."""
    combo = study.combos[0]
    signals, note = study.row_signals()
    demands = study.demands()
    data = {}  # (cell, signal, twin) -> values
    for row in pog_rows:
        v = row.get("pog_pct", math.nan)
        if finite(v):
            twin = (row.get("twin", "") or "sas").lower()
            data.setdefault((row.get("cell"), row.get("signal", "") or "all", twin), []).append(v)
    if not data:
        notice("pog.csv holds no finite pog_pct: pog.png skipped")
        return
    nrows, ncols = len(signals), len(demands)
    most = max(len(study.penetrations(d)) for d in demands) + 1
    panel_w = max(4.2, 0.85 * most + 1.5)
    fig, axes = plt.subplots(nrows, ncols, figsize=(max(8.0, panel_w * ncols + 1.6), 3.4 * nrows + 1.2),
                             squeeze=False, sharey=True, layout="constrained")
    used = []
    for r_i, signal in enumerate(signals):
        for c_i, d in enumerate(demands):
            ax = axes[r_i][c_i]
            boxes, labels = [], []
            pens = study.penetrations(d)
            cells = [(p, study.find(d, p, combo)) for p in pens]
            cells = [(p, c) for p, c in cells if c is not None]
            if cells and cells[0][0] > 0:
                # No penetration-0 cell: the no-SAS twin of the lowest penetration stands in.
                values = data.get((cells[0][1]["id"], signal, "off"), [])
                if values:
                    boxes.append(values)
                    labels.append("no SAS\n(twin)\nn=%d" % len(values))
            for p, cell in cells:
                values = data.get((cell["id"], signal, "sas"), [])
                if not values:
                    continue
                used.append(cell)
                boxes.append(values)
                labels.append("%s%s\nn=%d" % (penetration_label(p), "\n(no SAS)" if p == 0 else "", len(values)))
            if boxes:
                ax.boxplot(boxes, showmeans=True, widths=0.6, patch_artist=True,
                           boxprops=dict(facecolor="#9ecae1", edgecolor="0.2"),
                           medianprops=dict(color="#08519c", linewidth=1.5),
                           meanprops=dict(marker="D", markerfacecolor="#f03b20", markeredgecolor="none", markersize=5),
                           flierprops=dict(marker=".", markersize=3, markerfacecolor="0.4", markeredgecolor="none"))
                ax.set_xticks(range(1, len(boxes) + 1))
                ax.set_xticklabels(labels, fontsize=8)
            else:
                no_data(ax)
            ax.set_ylim(-3, 103)
            ax.grid(axis="y", alpha=0.3)
            if r_i == 0:
                ax.set_title("demand %s" % demand_label(d))
            if r_i == nrows - 1:
                ax.set_xlabel("SAS penetration")
            if c_i == 0:
                ax.set_ylabel("signal %s\narrivals on green per cycle (%%)" % signal)
    handles = [Patch(facecolor="#9ecae1", edgecolor="0.2", label="quartiles, whiskers 1.5 IQR"),
               plt.Line2D([], [], color="#08519c", linewidth=1.5, label="median"),
               plt.Line2D([], [], marker="D", color="none", markerfacecolor="#f03b20", markeredgecolor="none",
                          label="mean")]
    axes[0][ncols - 1].legend(handles=handles, loc="upper left", bbox_to_anchor=(1.02, 1.0), fontsize=8)
    sub = ", ".join(t for t in ("SAS twin, per cycle, pooled over replications", study.combo_text(combo), note) if t)
    titled(fig, "Percent on green (arrival on green: first stop, else stop line)", sub)
    save_figure(fig, figures_dir, "pog.png", written)


def plot_pcd(study, arrivals, cycles, figures_dir, written):
    """Purdue Coordination Diagrams: per demand and signal, SAS 0 % beside the largest penetration."""
    combo = study.combos[0]
    by_cell = {}
    for row in arrivals:
        by_cell.setdefault((row["cell"], row["signal"], row["twin"]), []).append(row)
    bands = {}
    for row in cycles:
        bands.setdefault((row["cell"], row["signal"], row["twin"]), []).append(row)
    for d in study.demands():
        pens = study.penetrations(d)
        if not pens:
            continue
        panels = [(study.find(d, pens[0], combo), "SAS %s" % penetration_label(pens[0]))]
        if len(pens) > 1:
            panels.append((study.find(d, pens[-1], combo), "SAS %s" % penetration_label(pens[-1])))
        for signal in study.signals:
            keys = [(cell["id"], signal, "sas") for cell, _ in panels if cell is not None]
            if not any(k in by_cell for k in keys):
                continue
            fig, axes = plt.subplots(1, len(panels), figsize=(6.0 * len(panels), 4.2), squeeze=False, sharey=True)
            for ax, (cell, label) in zip(axes[0], panels):
                key = (cell["id"], signal, "sas") if cell is not None else None
                pts = by_cell.get(key, [])
                own = sorted(bands.get(key, []), key=lambda b: b["cycle_start_s"])
                starts = [b["cycle_start_s"] / 60.0 for b in own]
                gaps = sorted(b - a for a, b in zip(starts, starts[1:]) if b > a)
                width = gaps[len(gaps) // 2] if gaps else 1.5  # one cycle, in minutes
                for b in own:
                    x0 = b["cycle_start_s"] / 60.0
                    ax.bar(x0, b["green_end_in_cycle_s"] - b["green_start_in_cycle_s"], width=width, bottom=b["green_start_in_cycle_s"],
                           align="edge", color="#a1d99b", linewidth=0)
                    ax.bar(x0, b["yellow_end_in_cycle_s"] - b["green_end_in_cycle_s"], width=width, bottom=b["green_end_in_cycle_s"],
                           align="edge", color="#fee391", linewidth=0)
                if not pts:
                    no_data(ax)
                xs = [r["cycle_start_s"] / 60.0 for r in pts]
                ys = [r["arrival_in_cycle_s"] for r in pts]
                ax.scatter(xs, ys, s=3, color="#252525", linewidths=0)
                on = sum(1 for r in pts if r["on_green"] > 0)
                share = " (%.0f %% on green)" % (100.0 * on / len(pts)) if pts else ""
                ax.set_title("%s%s" % (label, share), fontsize=10)
                ax.set_xlabel("cycle start (min)")
                ax.set_facecolor("#fcbba1")
            axes[0][0].set_ylabel("arrival time in cycle (s)")
            handles = [Patch(facecolor="#a1d99b", label="green"), Patch(facecolor="#fee391", label="yellow"),
                       Patch(facecolor="#fcbba1", label="red"),
                       plt.Line2D([], [], marker="o", color="none", markerfacecolor="#252525", markersize=3, label="arrival")]
            axes[0][-1].legend(handles=handles, loc="upper left", bbox_to_anchor=(1.02, 1.0), fontsize=8)
            sub = ", ".join(t for t in ("signal %s" % signal, "demand %s" % demand_label(d),
                                        "arrival: first stop on the approach, else the stop line", study.combo_text(combo)) if t)
            fig.subplots_adjust(top=0.80, right=0.88, wspace=0.08)
            titled(fig, "Purdue Coordination Diagram", sub)
            save_figure(fig, figures_dir, "pcd_%s_%s.png" % (safe_name(demand_label(d).split(" ")[0]), safe_name(signal)), written)


def main(argv):
    """Entry point: draw every figure the study directory has data for."""
    if len(argv) != 2 or argv[1] in ("-h", "--help"):
        sys.stderr.write("usage: plot_study.py STUDY_DIR\n")
        return 2
    study_dir = argv[1]
    cells_path = os.path.join(study_dir, "cells.csv")
    if not os.path.isdir(study_dir):
        sys.stderr.write("plot_study.py: %s is not a directory\n" % study_dir)
        return 1
    if not os.path.isfile(cells_path):
        sys.stderr.write("plot_study.py: %s has no cells.csv (expected cells.csv, green_errors.csv and pog.csv "
                         "written by the study runner)\n" % study_dir)
        return 1
    try:
        study = Study(*read_csv(cells_path))
    except StudyError as exc:
        sys.stderr.write("plot_study.py: %s: %s\n" % (cells_path, exc))
        return 1
    figures_dir = os.path.join(study_dir, "figures")
    os.makedirs(figures_dir, exist_ok=True)
    written = []
    plot_fuel(study, figures_dir, written)
    errors_path = os.path.join(study_dir, "green_errors.csv")
    if os.path.isfile(errors_path):
        errors, err_columns = read_csv(errors_path)
        plot_green_errors(study, errors, err_columns, figures_dir, written)
    else:
        notice("%s not found: green error figures skipped" % errors_path)
    plot_termination(study, figures_dir, written)
    pog_path = os.path.join(study_dir, "pog.csv")
    if os.path.isfile(pog_path):
        pog_rows, pog_columns = read_csv(pog_path)
        if "pog_pct" in pog_columns:
            plot_pog(study, pog_rows, figures_dir, written)
        else:
            notice("pog.csv has no pog_pct column: pog.png skipped")
    else:
        notice("%s not found: pog.png skipped" % pog_path)
    pcd_path = os.path.join(study_dir, "pcd.csv")
    cycles_path = os.path.join(study_dir, "pcd_cycles.csv")
    if os.path.isfile(pcd_path) and os.path.isfile(cycles_path):
        plot_pcd(study, read_csv(pcd_path)[0], read_csv(cycles_path)[0], figures_dir, written)
    else:
        notice("%s not found: Purdue Coordination Diagrams skipped" % pcd_path)
    write_index(figures_dir, written)
    if not written:
        notice("no figure could be drawn from %s" % study_dir)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
