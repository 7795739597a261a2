"""The ring-compression calibration chart: inner-diameter change (%) against height reduction
(%) for each friction coefficient, from the force.csv (min_radius, stroke) of each run of
run.sh; FE as lines, EFG as markers. The homogeneous frictionless answer (the ring deforms as a
solid cylinder would: every radius grows as 1/sqrt(1 - reduction)) is the dashed reference.

Usage: plot_calibration.py OUT_DIR   (Debian's python3 with matplotlib: /usr/bin/python3 or $PYTHON)
"""
import csv
import json
import math
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

INNER_DIAMETER, HEIGHT = 30.0, 20.0  # mm, the scene's ring (6 : 3 : 2)


def curve(run):
    rows = list(csv.DictReader(open(run / "force.csv")))
    reduction = [0.0] + [200.0 * float(r["stroke"]) / HEIGHT for r in rows]
    change = [0.0] + [100.0 * (2.0 * float(r["min_radius"]) / INNER_DIAMETER - 1.0) for r in rows]
    return reduction, change


def main(out):
    out = pathlib.Path(out)
    fig, ax = plt.subplots(figsize=(6, 4.5))
    table = []
    for run in sorted(out.glob("*_mu*")):
        if not (run / "force.csv").exists():
            continue
        method, mu = run.name.split("_mu")
        reduction, change = curve(run)
        style = dict(label=f"{method.upper()} mu = {mu}")
        if method == "fe":
            ax.plot(reduction, change, "-", **style)
        else:
            ax.plot(reduction[::4], change[::4], "o", mfc="none", **style)
        summary = json.load(open(run / "summary.json"))
        table.append((method, mu, reduction[-1], change[-1], summary["timings"]["total_s"]))
    r = [x / 2.0 for x in range(0, 101)]
    ax.plot(r, [100.0 * (1.0 / math.sqrt(1.0 - x / 100.0) - 1.0) for x in r], "k--", lw=0.8,
            label="homogeneous (frictionless)")
    ax.axhline(0.0, color="grey", lw=0.5)
    ax.set_xlabel("height reduction (%)")
    ax.set_ylabel("change of inner diameter (%)")
    ax.set_title("Ring compression 6:3:2, Coulomb friction")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out / "calibration.png", dpi=150)
    print("method  mu    reduction %  inner diameter %  seconds")
    for method, mu, red, ch, sec in table:
        print(f"{method:6s}  {mu:4s}  {red:11.1f}  {ch:16.2f}  {sec:7.1f}")
    print("wrote", out / "calibration.png")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "out/ring-compression-calibration")
