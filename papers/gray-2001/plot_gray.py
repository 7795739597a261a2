"""Gray, Monaghan & Swift 2001 re-run: the plate's tip history and period against resolution
(thin-plate theory T = 0.2541 s, ../shared/references/sph.md) and the rubber rings' rebound.
Prints each run's period (from the sign changes of the tip's vertical velocity), its error,
fragments and cost from summary.json. Usage: plot_gray.py OUT_DIR (the folder run.sh filled)."""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

THEORY = 0.2541  # s
PLATES = [("plate-tl-4", 4), ("plate-tl-8", 8), ("plate-tl-16", 16), ("plate-ul-8", 8)]
RINGS = ["rings-ul-as", "rings-ul-no-as", "rings-tl"]


def columns(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in rows[0]}


def period(t, v):
    """2 (t2 - t1) over the first two sign changes of v (T/4 and 3T/4 from the start)."""
    crossings = [t[k - 1] + (t[k] - t[k - 1]) * v[k - 1] / (v[k - 1] - v[k])
                 for k in range(1, len(t)) if (v[k - 1] > 0) != (v[k] > 0)]
    return 2 * (crossings[1] - crossings[0]) if len(crossings) > 1 else float("nan")


def main():
    out = sys.argv[1]
    fig, (a_tip, a_period, a_rings) = plt.subplots(1, 3, figsize=(16, 4.5))
    print(f"{'run':16s} {'period_s':>9s} {'error_%':>8s} {'particles':>9s} {'total_s':>8s} {'p-steps/s':>10s}")
    tl = []
    for name, layers in PLATES:
        track = columns(os.path.join(out, name, "track.csv"))
        summary = json.load(open(os.path.join(out, name, "summary.json")))
        T = period(track["t_s"], track["tip_vy_m_s"])
        err = 100 * (T / THEORY - 1)
        print(f"{name:16s} {T:9.4f} {err:8.2f} {summary['particles']:9d} {summary['timings']['total_s']:8.1f} "
              f"{summary['particle_steps_per_s']:10.3g}")
        y0 = track["tip_y_m"][0]
        a_tip.plot(track["t_s"], [y - y0 for y in track["tip_y_m"]], label=f"{name} (T = {T:.4f} s)")
        if name.startswith("plate-tl"):
            tl.append((layers, T))
        else:
            a_period.plot([layers], [T], "s", color="C3", label="updated Lagrangian + artificial stress")
    for k in range(1, 3):
        a_tip.axvline(k * THEORY, color="k", lw=0.6, ls=":")
    a_tip.set_xlabel("t [s]")
    a_tip.set_ylabel("tip deflection [m]")
    a_tip.set_title("Tip history (dotted: theory periods)")
    a_tip.legend(fontsize=7)
    a_period.plot([l for l, _ in tl], [T for _, T in tl], "o-", label="total Lagrangian")
    a_period.axhline(THEORY, color="k", label="thin-plate theory")
    a_period.axhspan(0.95 * THEORY, 1.05 * THEORY, color="0.9", label="±5 %")
    a_period.set_xscale("log", base=2)
    a_period.set_xlabel("particles through the thickness")
    a_period.set_ylabel("period [s]")
    a_period.set_title("Period against resolution")
    a_period.legend(fontsize=7)
    print(f"{'rings run':16s} {'fragments':>9s} {'clumped':>8s} {'final far-side x [m]':>21s}")
    for name in RINGS:
        track = columns(os.path.join(out, name, "track.csv"))
        summary = json.load(open(os.path.join(out, name, "summary.json")))
        fragments = summary.get("fragments")
        clumped = summary["diagnostics"]["clumped_pairs"]
        print(f"{name:16s} {fragments:9d} {clumped:8d} {track['left_x_m'][-1]:21.4f}")
        a_rings.plot([t * 1e3 for t in track["t_s"]], track["left_x_m"],
                     label=f"{name}: {fragments} pieces, {clumped} clumped pairs")
    a_rings.set_xlabel("t [ms]")
    a_rings.set_ylabel("left ring's far side x [m]")
    a_rings.set_title("Rubber rings: rebound (rising back) or sticking")
    a_rings.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "gray2001.png"), dpi=120)
    print("wrote", os.path.join(out, "gray2001.png"))


if __name__ == "__main__":
    main()
