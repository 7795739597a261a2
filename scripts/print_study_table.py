#!/usr/bin/env python3
"""Prints the method-comparison table of an xefg study.csv: one row per run."""
import csv
import sys

cols = [("variant", "method", "{}"), ("dofs", "dofs", "{:.0f}"), ("errors.energy_rel", "energy err", "{:.3e}"),
        ("errors.l2_rel", "L2 err", "{:.3e}"), ("tip_deflection_ratio", "tip ratio", "{:.5f}"),
        ("timings.assembly_s", "assembly s", "{:.4f}"), ("timings.solve_s", "solve s", "{:.4f}"),
        ("timings.total_s", "total s", "{:.4f}")]
with open(sys.argv[1], newline="") as f:
    rows = list(csv.DictReader(f))
print("  ".join(f"{h:>12}" for _, h, _ in cols))
for r in rows:
    cells = []
    for key, _, fmt in cols:
        v = r.get(key, "")
        try:
            cells.append(fmt.format(float(v)) if fmt != "{}" else v)
        except ValueError:
            cells.append(v or "-")
    print("  ".join(f"{c:>12}" for c in cells))
