#!/usr/bin/env python3
"""Draws the seed paper's Figs. 5 and 6 from the two study.csv files written by run.sh:
tip deflection / exact against the number of nodes (Fig. 5) and against the node
perturbation (Fig. 6), one line per method."""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def rows(path):
    with open(path, newline="") as f:
        return [r for r in csv.DictReader(f) if r["status"] == "ok"]


def figure(path, x_key, x_label, out, title):
    data = rows(path)
    fig, ax = plt.subplots(figsize=(5.5, 4.2))
    for v in dict.fromkeys(r["variant"] for r in data):
        pts = [(float(r[x_key]), float(r["tip_deflection_ratio"])) for r in data if r["variant"] == v]
        ax.plot([p[0] for p in pts], [p[1] for p in pts], "-o", label=v)
    ax.axhline(1.0, color="k", lw=0.8, ls=":")
    ax.set_xlabel(x_label)
    ax.set_ylabel("tip deflection / exact")
    ax.set_title(title)
    ax.grid(True, alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(out, dpi=120)


out = sys.argv[1]
figure(f"{out}/fig5/study.csv", "nodes", "number of nodes", f"{out}/fig5.png", "Fig. 5: cantilever")
figure(f"{out}/fig6/study.csv", "level.mesh.perturbation", "node perturbation / spacing", f"{out}/fig6.png",
       "Fig. 6: distorted nodes (20x8)")
print(f"wrote {out}/fig5.png, {out}/fig6.png")
