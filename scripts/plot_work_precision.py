#!/usr/bin/env python3
"""Work-precision chart of an xefg study: error against total wall time and against dofs,
log-log, one line per variant; optionally error against a level key (e.g. the mesh
perturbation of a distortion sweep). Reads study.csv as written by `xefg study`."""
import argparse
import csv
import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--csv", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--title", default="")
    ap.add_argument("--y", action="append", default=[])
    ap.add_argument("--x-extra", default="")
    args = ap.parse_args()
    ys = args.y or ["errors.energy_rel"]
    with open(args.csv, newline="") as f:
        rows = [r for r in csv.DictReader(f) if r.get("status") == "ok"]
    variants = list(dict.fromkeys(r["variant"] for r in rows))
    # Cost: setup + assembly + solve where the runs report it (error norms and output apart).
    if rows and all(r.get("timings.compute_s") not in (None, "") for r in rows):
        xs = [("timings.compute_s", "setup + assembly + solve [s]"), ("dofs", "dofs")]
    else:
        xs = [("timings.total_s", "total wall time [s]"), ("dofs", "dofs")]
    if args.x_extra:
        xs.append((args.x_extra, args.x_extra.removeprefix("level.")))
    fig, axes = plt.subplots(1, len(xs), figsize=(5.2 * len(xs), 4.2))
    for ax, (xkey, xlabel) in zip(axes, xs):
        for v in variants:
            for y, style in zip(ys, ["-o", "--s", ":^"]):
                pts = []
                for r in rows:
                    if r["variant"] != v or not r.get(xkey) or not r.get(y):
                        continue
                    pts.append((float(r[xkey]), float(r[y])))
                pts = [p for p in pts if p[1] > 0 and math.isfinite(p[1])]
                if not pts:
                    continue
                # Keep level order (refinement order): timings of tiny runs are noisy.
                label = v if len(ys) == 1 else f"{v} {y}"
                ax.plot([p[0] for p in pts], [p[1] for p in pts], style, label=label)
        if xkey != args.x_extra:
            ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel(xlabel)
        ax.set_ylabel(", ".join(ys))
        ax.grid(True, which="both", alpha=0.3)
    axes[0].legend(fontsize=8)
    fig.suptitle(args.title)
    fig.tight_layout()
    tmp = args.out + ".tmp.png"
    fig.savefig(tmp, dpi=120)
    import os

    os.replace(tmp, args.out)


if __name__ == "__main__":
    main()
