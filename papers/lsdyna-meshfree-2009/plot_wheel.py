"""Figs. 10-11 of the seed paper, axisymmetric: equivalent plastic strain of the wheel forging at
the four published strokes (30.6, 47.6, 64.6, 81.6 mm), EFG with adaptive R (top row), without
(second row) and, when wheel.sh ran it, by explicit dynamics with adaptive R (third row); the
nodal spacing and the punch force against the stroke.

Usage: plot_wheel.py OUT_DIR   (OUT_DIR holds with_r/ and without_r/ from wheel.sh)
Needs Debian's python3 (matplotlib, vtk): run it with /usr/bin/python3 or $PYTHON.
"""
import csv
import json
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.collections import PolyCollection  # noqa: E402
import vtk  # noqa: E402
from vtk.util.numpy_support import vtk_to_numpy  # noqa: E402


def read_cells(path):
    """Cell polygons (current configuration) and their equivalent plastic strain."""
    reader = vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(str(path))
    reader.Update()
    grid = reader.GetOutput()
    points = vtk_to_numpy(grid.GetPoints().GetData())
    strain = vtk_to_numpy(grid.GetCellData().GetArray("equivalent_plastic_strain"))
    polygons = []
    for c in range(grid.GetNumberOfCells()):
        ids = grid.GetCell(c).GetPointIds()
        polygons.append([points[ids.GetId(k), :2] for k in range(ids.GetNumberOfIds())])
    return polygons, strain


def main(out):
    runs = [("with_r", "EFG, adaptive R"), ("without_r", "EFG, no R"), ("explicit_r", "EFG explicit, adaptive R")]
    runs = [(name, label) for name, label in runs if (out / name / "summary.json").exists()]
    summaries = {name: json.loads((out / name / "summary.json").read_text()) for name, _ in runs}
    n_snap = max(len(s["snapshots"]) for s in summaries.values())
    fig, axes = plt.subplots(len(runs), n_snap, figsize=(4.2 * n_snap, 3.6 * len(runs)), squeeze=False)
    vmax = max(s["max_equivalent_plastic_strain"] for sm in summaries.values() for s in sm["snapshots"])
    image = None
    for row, (name, label) in enumerate(runs):
        for col, snap in enumerate(summaries[name]["snapshots"]):
            ax = axes[row][col]
            polygons, strain = read_cells(out / name / snap["vtu"])
            mirrored = [[(-x, y) for x, y in p] for p in polygons]  # the full section about the axis
            for polys in (polygons, mirrored):
                image = PolyCollection(polys, array=strain, cmap="viridis", edgecolors="none")
                image.set_clim(0.0, vmax)
                ax.add_collection(image)
            ax.autoscale()
            ax.set_aspect("equal")
            ax.set_title(f"{label}: stroke {snap['stroke']:.1f} mm\n"
                         f"{snap['n_nodes']} nodes, largest spacing {snap['max_spacing']:.2f} mm", fontsize=9)
            ax.set_xlabel("r [mm]")
    fig.colorbar(image, ax=axes, shrink=0.8, label="equivalent plastic strain")
    fig.savefig(out / "fig10_11_wheel_plastic_strain.png", dpi=110)

    fig, ax = plt.subplots(figsize=(6, 4))
    for name, label in runs:
        with open(out / name / "force.csv") as f:
            rows = list(csv.DictReader(f))
        ax.plot([float(r["stroke"]) for r in rows], [float(r["max_spacing"]) for r in rows], label=label)
    target = summaries["with_r"]["inputs"]["remap"]["spacing"]
    ax.axhline(1.25 * target, color="k", ls="--", lw=0.8, label="band: 1.25 x target spacing")
    for snap in summaries["with_r"]["snapshots"]:
        ax.axvline(snap["stroke"], color="0.8", lw=0.6)
    ax.set_xlabel("punch stroke [mm]")
    ax.set_ylabel("largest nodal spacing [mm]")
    ax.legend()
    fig.tight_layout()
    fig.savefig(out / "wheel_spacing.png", dpi=110)

    fig, ax = plt.subplots(figsize=(6, 4))  # the punch force of each run (Newton and explicit)
    for name, label in runs:
        with open(out / name / "force.csv") as f:
            rows = list(csv.DictReader(f))
        ax.plot([float(r["stroke"]) for r in rows], [float(r["force"]) / 1e6 for r in rows], label=label)
    ax.set_xlabel("punch stroke [mm]")
    ax.set_ylabel("punch force [MN]")
    ax.legend()
    fig.tight_layout()
    fig.savefig(out / "wheel_force.png", dpi=110)


if __name__ == "__main__":
    main(pathlib.Path(sys.argv[1]))
