#!/usr/bin/python3
"""Runs an adaptive scene with a plugin and checks the rate its cycles reach.

usage: adaptive_rate.py XEFG PLUGIN SCENE OUT ESTIMATOR MIN_RATE [CYCLES]

Runs `XEFG --plugin PLUGIN run SCENE --out OUT --force`, then reads OUT/cycles.csv (dofs and
the true energy error per cycle) and OUT/summary.json: the run must have used ESTIMATOR, and
the least-squares slope of -ln(error) against ln(dofs) over the last CYCLES cycles (default 3)
must be at least MIN_RATE. The fit is written here, independent of the code under test.
"""
import csv
import json
import math
import subprocess
import sys


def slope(xs, ys):
    n = len(xs)
    mx, my = sum(xs) / n, sum(ys) / n
    sxx = sum((x - mx) ** 2 for x in xs)
    return sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sxx


def main():
    xefg, plugin, scene, out, estimator, min_rate = sys.argv[1:7]
    count = int(sys.argv[7]) if len(sys.argv) > 7 else 3
    subprocess.run([xefg, "--plugin", plugin, "run", scene, "--out", out, "--force"], check=True)
    with open(out + "/summary.json") as f:
        summary = json.load(f)
    used = summary["adaptivity"]["estimator"]
    if used != estimator:
        sys.exit(f"FAIL: the run used the estimator '{used}', not '{estimator}'")
    with open(out + "/cycles.csv") as f:
        rows = list(csv.DictReader(f))
    dofs = [float(r["dofs"]) for r in rows]
    error = [float(r["true_error"]) for r in rows]
    for d, e, est in zip(dofs, error, (float(r["estimate"]) for r in rows)):
        print(f"dofs {d:8.0f}  true error {e:.4e}  estimate {est:.4e}")
    if len(rows) < count + 2:
        sys.exit(f"FAIL: {len(rows)} cycles, fewer than {count + 2}")
    if min(error) <= 0.0:
        sys.exit("FAIL: a cycle has no true error (exact_energy missing?)")
    rate = slope([math.log(d) for d in dofs[-count:]], [-math.log(e) for e in error[-count:]])
    print(f"rate in dofs over the last {count} cycles: {rate:.3f} (at least {min_rate})")
    if not rate >= float(min_rate):
        sys.exit(f"FAIL: rate {rate:.3f} < {min_rate}")
    print("PASS")


if __name__ == "__main__":
    main()
