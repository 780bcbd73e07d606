#!/usr/bin/python3
"""Plots the time distributions of thesis_tables' CSV: one panel per scene cell, one box (with the
individual runs as dots) per planner, log time axis; failed runs are drawn as crosses at the time
limit row and counted in the label. Several CSV files are merged (the full protocol ran in
pieces); a run that appears twice (same table, planner, cell, geometry and seed) is an error.
Needs Debian's python3-matplotlib.

usage: plot_results.py results.csv [more.csv ...] out.png [--table main]
"""
import argparse
import csv
import math
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

PLANNER_ORDER = ["grasp-rrt", "pca-rrt", "cap-rrt", "sequential-ompl",
                 "igmp-rrtconnect", "ompl-rrtconnect"]
CELL_ORDER = ["tabletop-free-can", "tabletop-obstacles-can", "cupboard-free-can",
              "cupboard-obstacles-can", "tabletop-free-bottle", "tabletop-obstacles-bottle",
              "cupboard-free-bottle", "cupboard-obstacles-bottle"]


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("csv", nargs="+")
    parser.add_argument("png")
    parser.add_argument("--table", default="main", help="which table's rows to plot (main, core)")
    args = parser.parse_args()

    solved = defaultdict(list)   # (cell, planner) -> times of solved runs
    failed = defaultdict(int)
    longest = 0.0
    seen = {}  # (table, planner, cell, geometry, seed) -> file
    for path in args.csv:
        with open(path, newline="") as f:
            for row in csv.DictReader(f):
                if row["table"] != args.table or row["geometry"] not in ("simple", ""):
                    continue
                run = (row["table"], row["planner"], row["cell"], row["geometry"], row["seed"])
                if run in seen:
                    sys.exit("run %s is in both %s and %s" % ("/".join(run), seen[run], path))
                seen[run] = path
                key = (row["cell"], row["planner"])
                t = float(row["seconds"])
                longest = max(longest, t)
                if row["solved"] == "1":
                    solved[key].append(t)
                else:
                    failed[key] += 1
    keys = set(solved) | set(failed)
    if not keys:
        sys.exit("no rows for table '%s' in %s" % (args.table, ", ".join(args.csv)))
    cells = [c for c in CELL_ORDER if any(k[0] == c for k in keys)]
    planners = [p for p in PLANNER_ORDER if any(k[1] == p for k in keys)]

    cols = min(4, len(cells))
    rows = math.ceil(len(cells) / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(3.6 * cols, 3.4 * rows), squeeze=False,
                             sharey=True)
    all_times = [t for v in solved.values() for t in v]
    low = min(all_times) / 2 if all_times else 1e-3
    high = max(longest, max(all_times) if all_times else 1.0) * 2
    for index, cell in enumerate(cells):
        ax = axes[index // cols][index % cols]
        data, labels, positions = [], [], []
        for j, planner in enumerate(planners):
            times = solved.get((cell, planner), [])
            fails = failed.get((cell, planner), 0)
            if not times and not fails:
                continue
            n = len(times) + fails
            labels.append("%s\n%d/%d" % (planner, len(times), n))
            positions.append(j)
            data.append(times if times else [float("nan")])
            if times:
                ax.scatter([j + 0.25] * len(times), times, s=4, alpha=0.4, color="k", zorder=3)
            if fails:
                ax.scatter([j], [high / 1.5], marker="x", color="red", zorder=3)
        ax.boxplot(data, positions=positions, widths=0.5, showfliers=False)
        ax.set_xticks(positions)
        ax.set_xticklabels(labels, rotation=45, ha="right", fontsize=7)
        ax.set_yscale("log")
        ax.set_ylim(low, high)
        ax.set_title(cell, fontsize=9)
        ax.grid(True, axis="y", which="both", alpha=0.3)
        if index % cols == 0:
            ax.set_ylabel("time to grasp [s] (solved runs)")
    for index in range(len(cells), rows * cols):
        axes[index // cols][index % cols].axis("off")
    fig.suptitle("thesis_tables: time distributions per planner and cell (x: failed runs)",
                 fontsize=10)
    fig.tight_layout()
    fig.savefig(args.png, dpi=120)
    print("wrote", args.png)


if __name__ == "__main__":
    main()
