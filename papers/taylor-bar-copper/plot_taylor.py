"""Copper Taylor bar: the top's height (final length) and the foot's radius against time for
each run (track.csv: top minus base centre plus d0, and the rim particle's radius plus d0/2), with the reported final values
(21.4-21.7 mm and 6.9-7.1 mm, ../shared/references/sph.md). Prints the final values, their
distance to the reported bands, how far the base has lifted off the wall and each run's cost.
Usage: plot_taylor.py OUT_DIR RUN:D0 [RUN:D0 ...]"""
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

LENGTH = (21.4, 21.7)  # mm
FOOT = (6.9, 7.1)  # mm


def main():
    out, runs = sys.argv[1], sys.argv[2:]
    fig, (a_len, a_foot) = plt.subplots(1, 2, figsize=(11, 4.5))
    print(f"{'run':12s} {'particles':>9s} {'length_mm':>9s} {'vs 21.4-21.7':>12s} {'foot_mm':>8s} "
          f"{'vs 6.9-7.1':>10s} {'lift_mm':>8s} {'total_s':>8s}")
    for spec in runs:
        name, d0 = spec.split(":")
        d0 = float(d0)
        with open(os.path.join(out, name, "track.csv")) as f:
            rows = list(csv.DictReader(f))
        summary = json.load(open(os.path.join(out, name, "summary.json")))
        t = [float(r["t_s"]) * 1e6 for r in rows]
        length = [(float(r["top_z_m"]) - float(r["base_z_m"]) + d0) * 1e3 for r in rows]
        lift = (float(rows[-1]["base_z_m"]) - d0 / 2) * 1e3
        foot = [(math.hypot(float(r["rim_x_m"]), float(r["rim_y_m"])) + d0 / 2) * 1e3 for r in rows]
        per_radius = round(3.2e-3 / d0)
        label = f"{per_radius} particles per radius ({summary['particles']} in the quarter)"
        a_len.plot(t, length, label=label)
        a_foot.plot(t, foot, label=label)
        dl = length[-1] - (LENGTH[1] if length[-1] > LENGTH[1] else LENGTH[0] if length[-1] < LENGTH[0] else length[-1])
        df = foot[-1] - (FOOT[1] if foot[-1] > FOOT[1] else FOOT[0] if foot[-1] < FOOT[0] else foot[-1])
        print(f"{name:12s} {summary['particles']:9d} {length[-1]:9.2f} {dl:+12.2f} {foot[-1]:8.2f} {df:+10.2f} {lift:8.3f} "
              f"{summary['timings']['total_s']:8.1f}")
    for ax, band, what in ((a_len, LENGTH, "length [mm]"), (a_foot, FOOT, "foot radius [mm]")):
        ax.axhspan(*band, color="0.85", label="reported final value")
        ax.set_xlabel("t [µs]")
        ax.set_ylabel(what)
        ax.legend(fontsize=8)
    a_len.set_title("Copper Taylor bar: length")
    a_foot.set_title("Copper Taylor bar: mushroom radius")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "taylor_bar.png"), dpi=120)
    print("wrote", os.path.join(out, "taylor_bar.png"))


if __name__ == "__main__":
    main()
