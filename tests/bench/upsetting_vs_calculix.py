#!/usr/bin/python3
"""Side-by-side benchmark: billet upsetting, top face tied to a sticking platen, xefg vs CalculiX.

Problem (both codes; ../shared/references/forging.md): billet R = 10 mm, H = 30 mm, the
axisymmetric upper half r in [0, 10], z in [0, 15], u_z = 0 on z = 0, u_r = 0 on r = 0; the
top face tied (u_r = 0, u_z = -d), d to 7.5 mm (50 %). E = 200 GPa, nu = 0.3, von Mises,
sigma = 700 + 300 eps_p MPa. Units mm, N, MPa; forces of the full 360 deg billet in kN.

  ccx      CalculiX 2.20 (`ccx`, single-threaded: OMP_NUM_THREADS=1): CAX8R on an nr x nz grid
           (default 20 x 30), *STATIC with NLGEOM, increments <= 0.02 of the stroke. CAX
           elements model a 2 deg segment: the top face's total reaction is multiplied by 180.
  xefg-fe  <xefg> run apps/forging/upsetting-tied.toml (FE Q4, F-bar cell mean, 20 x 30)
  xefg-efg the same with method.type=efg bc.method=transformation (linear MLS, 20 x 30 nodes)

Reported: force at each tabulated stroke per code and its ratio to CalculiX's, Newton
iterations, CPU seconds (getrusage of the child process), xefg's time per Newton iteration
split into assembly, solve and contact (summary.json). CPU seconds are the better figure on a
loaded machine. The xefg runs write no .vtu (output.vtk = false).

Usage:  /usr/bin/python3 tests/bench/upsetting_vs_calculix.py [--xefg build/bin/xefg]
            [--nr 20 --nz 30] [--reduction 0.5] [--runs ccx,xefg-fe,xefg-efg] [--out DIR]
"""
import argparse
import json
import os
import pathlib
import re
import resource
import shutil
import subprocess
import sys
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parents[2]
STROKES = [0.375, 0.75, 1.5, 2.25, 3.0, 3.75, 4.5, 5.25, 6.0, 6.75, 7.5]


def run_timed(cmd, cwd, env=None):
    """Runs cmd; returns (wall s, CPU s of the child: user + system)."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    subprocess.run(cmd, cwd=cwd, env=env, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return wall, (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def calculix_deck(nr, nz, stroke, radius=10.0, half_height=15.0, increment=0.02):
    """CAX8R grid: nodes on the (2 nr + 1) x (2 nz + 1) lattice without the cell centres."""
    nodes, ids = [], {}
    for j in range(2 * nz + 1):
        for i in range(2 * nr + 1):
            if i % 2 == 1 and j % 2 == 1:
                continue
            ids[(i, j)] = len(nodes) + 1
            nodes.append((radius * i / (2 * nr), half_height * j / (2 * nz)))
    elements = []
    for j in range(nz):
        for i in range(nr):
            a, b = 2 * i, 2 * j
            corners = [(a, b), (a + 2, b), (a + 2, b + 2), (a, b + 2)]
            mids = [(a + 1, b), (a + 2, b + 1), (a + 1, b + 2), (a, b + 1)]
            elements.append([ids[c] for c in corners + mids])
    top = [ids[(i, 2 * nz)] for i in range(2 * nr + 1)]
    bottom = [ids[(i, 0)] for i in range(2 * nr + 1)]
    axis = [ids[(0, j)] for j in range(2 * nz + 1)]
    lines = ["*NODE"] + [f"{k + 1}, {r:.12g}, {z:.12g}" for k, (r, z) in enumerate(nodes)]
    lines += ["*ELEMENT, TYPE=CAX8R, ELSET=BILLET"]
    lines += [f"{e + 1}, " + ", ".join(map(str, conn)) for e, conn in enumerate(elements)]

    def nset(name, members):
        out = [f"*NSET, NSET={name}"]
        for k in range(0, len(members), 12):
            out.append(", ".join(map(str, members[k:k + 12])))
        return out

    lines += nset("TOP", top) + nset("BOTTOM", bottom) + nset("AXIS", axis)
    lines += ["*MATERIAL, NAME=STEEL", "*ELASTIC", "200000., 0.3", "*PLASTIC",
              "700., 0.", "1000., 1.", "3700., 10.", "*SOLID SECTION, ELSET=BILLET, MATERIAL=STEEL",
              "*STEP, NLGEOM, INC=10000", "*STATIC", f"{increment}, 1., 1e-6, {increment}",
              "*BOUNDARY", "BOTTOM, 2, 2, 0.", "AXIS, 1, 1, 0.", "TOP, 1, 1, 0.", f"TOP, 2, 2, {-stroke}",
              "*NODE PRINT, NSET=TOP, TOTALS=ONLY", "RF", "*END STEP"]
    return "\n".join(lines) + "\n"


def run_calculix(work, nr, nz, stroke):
    work.mkdir(parents=True, exist_ok=True)
    (work / "upset.inp").write_text(calculix_deck(nr, nz, stroke))
    env = dict(os.environ, OMP_NUM_THREADS="1", CCX_NPROC_STIFFNESS="1", CCX_NPROC_EQUATION_SOLVER="1")
    wall, cpu = run_timed(["ccx", "-i", "upset"], work, env)
    dat = (work / "upset.dat").read_text()
    curve = [(0.0, 0.0)]
    for m in re.finditer(r"total force \(fx,fy,fz\) for set TOP and time\s+(\S+)\s*\n\s*(\S+)\s+(\S+)\s+(\S+)", dat):
        t, fz = float(m.group(1)), float(m.group(3))
        curve.append((t * stroke, -fz * 180.0 / 1e3))  # 2 deg segment -> 360 deg, kN
    iterations = 0
    for line in (work / "upset.sta").read_text().splitlines():
        cells = line.split()
        if len(cells) >= 4 and cells[0].isdigit() and cells[1].isdigit():
            iterations += int(cells[3])
    return {"curve": curve, "wall_s": wall, "cpu_s": cpu, "iterations": iterations}


def run_xefg(binary, work, sets):
    cmd = [str(binary), "run", str(ROOT / "apps/forging/upsetting-tied.toml"), "--out", str(work), "--force",
           "--set", "output.vtk=false"]
    for s in sets:
        cmd += ["--set", s]
    wall, cpu = run_timed(cmd, ROOT)
    summary = json.loads((work / "summary.json").read_text())
    curve = [(0.0, 0.0)] + [(f["stroke"], f["force"] / 1e3) for f in summary["forces"]]
    t = summary["timings"]
    return {"curve": curve, "wall_s": wall, "cpu_s": cpu, "iterations": summary["iterations"],
            "status": summary["status"], "per_iteration_ms": {k: 1e3 * t[k + "_per_iteration_s"]
                                                              for k in ("assembly", "bc", "solve", "contact")}}


def force_at(curve, d):
    for (d0, f0), (d1, f1) in zip(curve, curve[1:]):
        if d0 - 1e-9 <= d <= d1 + 1e-9:
            return f0 + (f1 - f0) * (d - d0) / (d1 - d0) if d1 > d0 else f1
    return float("nan")


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--xefg", default=str(ROOT / "build/bin/xefg"))
    p.add_argument("--nr", type=int, default=20)
    p.add_argument("--nz", type=int, default=30)
    p.add_argument("--reduction", type=float, default=0.5)
    p.add_argument("--runs", default="ccx,xefg-fe,xefg-efg")
    p.add_argument("--out", default=str(ROOT / "out/bench/upsetting_vs_calculix"))
    a = p.parse_args()
    out = pathlib.Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    stroke = 15.0 * a.reduction
    runs = a.runs.split(",")
    results = {}
    mesh = [f"mesh.nr={a.nr}", f"mesh.nz={a.nz}", f"geometry.reduction={a.reduction}"]
    if "ccx" in runs:
        if shutil.which("ccx") is None:
            print("ccx not installed (apt-get install calculix-ccx): skipping CalculiX", file=sys.stderr)
        else:
            results["ccx"] = run_calculix(out / "ccx", a.nr, a.nz, stroke)
    if "xefg-fe" in runs:
        results["xefg-fe"] = run_xefg(a.xefg, out / "xefg-fe", mesh)
    if "xefg-efg" in runs:
        results["xefg-efg"] = run_xefg(a.xefg, out / "xefg-efg",
                                       mesh + ['method.type="efg"', 'bc.method="transformation"'])
    names = list(results)
    print(f"upsetting, top face tied, {a.nr} x {a.nz}, to {100 * a.reduction:.0f} %: force [kN]")
    print("d [mm]  " + "  ".join(f"{n:>10}" for n in names) + ("  " + "  ".join(f"{n + '/ccx':>14}" for n in names
                                                                               if n != "ccx") if "ccx" in results else ""))
    for d in [s for s in STROKES if s <= stroke + 1e-9]:
        f = {n: force_at(results[n]["curve"], d) for n in names}
        row = f"{d:6.3f}  " + "  ".join(f"{f[n]:10.2f}" for n in names)
        if "ccx" in results:
            row += "  " + "  ".join(f"{f[n] / f['ccx']:14.4f}" for n in names if n != "ccx")
        print(row)
    print("\nrun        iterations  CPU s   wall s   ms/iteration (assembly, BC, solve, contact)")
    for n in names:
        r = results[n]
        split = ", ".join(f"{v:.2f}" for v in r.get("per_iteration_ms", {}).values())
        print(f"{n:10} {r['iterations']:10d} {r['cpu_s']:7.2f} {r['wall_s']:8.2f}   {split}")
    if "ccx" in results:
        for n in names:
            if n != "ccx":
                print(f"CPU {n} / ccx = {results[n]['cpu_s'] / results['ccx']['cpu_s']:.3f}")
    (out / "results.json").write_text(json.dumps(results, indent=2))


if __name__ == "__main__":
    main()
