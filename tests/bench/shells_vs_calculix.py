#!/usr/bin/python3
"""xefg's EFG Kirchhoff-Love shells and CalculiX 2.20 S8R side by side, in one run on one
machine: the Scordelis-Lo roof to 1 % of 0.3024 and the pinched cylinder to 2 % of 1.8248e-5
(issue 31's performance point). CalculiX's decks come from calculix_shells.py (same folder;
its docstring states the models); xefg runs apps/shell/scordelis-lo.toml and
pinched-cylinder.toml (at dilation 3.0, which converges faster there) with --set geometry.divisions.

Per run: dofs (S8R: 6 x shell nodes; EFG: 3 x nodes), the ratio to the reference, the
process's CPU time (getrusage(RUSAGE_CHILDREN) user + sys: start-up, input, solve and output
for both codes) and, for xefg, its own timings.total_s from summary.json (the solve path
without process start-up: xefg loads VTK, CGAL, Gmsh and PETSc's shared libraries). Each run
is repeated --repeat times and the least CPU time kept. Single-threaded both.

For each case and code: the coarsest discretisation of the list within the tolerance, and the
ratios xefg / S8R of its dofs and CPU times.

Usage:  /usr/bin/python3 tests/bench/shells_vs_calculix.py [--repeat 3] [--out out/bench/shells_vs_calculix.json]
"""
import argparse
import json
import os
import pathlib
import sys
import tempfile

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import calculix_shells as ccx  # noqa: E402

ROOT = ccx.ROOT
XEFG = pathlib.Path(os.environ.get("XEFG", str(ROOT / "build/bin/xefg")))
CASES = {
    "roof": dict(scene="apps/shell/scordelis-lo.toml", tolerance=0.01, ref=ccx.ROOF["ref"],
                 efg=[[12, 8], [16, 12], [20, 14], [24, 16], [32, 24]], s8r=[2, 3, 4, 5, 6, 8],
                 probe="free_edge_midspan", sign=-1.0, sets=[]),
    "cylinder": dict(scene="apps/shell/pinched-cylinder.toml", tolerance=0.02, ref=ccx.CYLINDER["ref"],
                     efg=[[24, 24], [32, 32], [40, 40], [48, 48], [56, 56]], s8r=[8, 10, 12, 14, 16],
                     probe="under_load", sign=-1.0, sets=["method.dilation=3.0"]),
}


def run_xefg(work, case, divisions):
    c = CASES[case]
    out = work / f"xefg_{case}_{divisions[0]}x{divisions[1]}"
    cmd = [str(XEFG), "run", str(ROOT / c["scene"]), "--out", str(out), "--set", "output.vtk=false",
           "--set", f"geometry.divisions=[{divisions[0]}, {divisions[1]}]"]
    for extra in c["sets"]:
        cmd += ["--set", extra]
    wall, cpu, _ = ccx.run_timed(cmd, work, dict(os.environ, OMP_NUM_THREADS="1"))
    s = json.loads((out / "summary.json").read_text())
    disp = c["sign"] * s["probes"][c["probe"]]["u"][2]
    return {"code": "xefg EFG", "discretisation": f"{divisions[0]}x{divisions[1]}", "dofs": s["dofs"],
            "displacement": disp, "ratio": disp / c["ref"], "cpu_s": cpu, "wall_s": wall,
            "own_total_s": s["timings"]["total_s"]}


def run_s8r(work, case, n):
    g = ccx.ROOF if case == "roof" else ccx.CYLINDER
    r = ccx.run_case(work, case, "S8R", n, g["t"])
    return {"code": "CalculiX S8R", "discretisation": f"n={n}", "dofs": r["dofs"], "displacement": r["displacement"],
            "ratio": r["displacement"] / CASES[case]["ref"], "cpu_s": r["cpu_s"], "wall_s": r["wall_s"]}


def best_of(repeat, f):
    runs = [f() for _ in range(repeat)]
    best = min(runs, key=lambda r: r["cpu_s"])
    if "own_total_s" in best:
        best["own_total_s"] = min(r["own_total_s"] for r in runs)
    return best


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--repeat", type=int, default=3)
    p.add_argument("--out", default=str(ROOT / "out/bench/shells_vs_calculix.json"))
    a = p.parse_args()
    if not XEFG.exists():
        sys.exit(f"{XEFG} not built (bash scripts/build.sh)")
    report = {}
    with tempfile.TemporaryDirectory(prefix="shells_vs_calculix_") as tmp:
        work = pathlib.Path(tmp)
        for case, c in CASES.items():
            rows = [best_of(a.repeat, lambda d=d: run_xefg(work, case, d)) for d in c["efg"]]
            rows += [best_of(a.repeat, lambda n=n: run_s8r(work, case, n)) for n in c["s8r"]]
            first = {}
            for r in rows:
                r["within"] = abs(r["ratio"] - 1.0) <= c["tolerance"]
                if r["within"] and r["code"] not in first:
                    first[r["code"]] = r
            report[case] = {"tolerance": c["tolerance"], "runs": rows, "first_within": first}
            print(f"{case} (within {100 * c['tolerance']:g} % of {c['ref']:g}):")
            for r in rows:
                own = f" own {r['own_total_s']:.3f} s" if "own_total_s" in r else ""
                print(f"  {r['code']:13} {r['discretisation']:8} dofs {r['dofs']:6d} ratio {r['ratio']:.4f} "
                      f"CPU {r['cpu_s']:.3f} s{own}{'  <- first within' if first.get(r['code']) is r else ''}")
            if len(first) == 2:
                e, s = first["xefg EFG"], first["CalculiX S8R"]
                report[case]["xefg_over_s8r"] = {"dofs": e["dofs"] / s["dofs"], "cpu": e["cpu_s"] / s["cpu_s"],
                                                 "own_total_over_s8r_cpu": e["own_total_s"] / s["cpu_s"]}
                print(f"  xefg / S8R at the first within: dofs {e['dofs'] / s['dofs']:.2f}, process CPU "
                      f"{e['cpu_s'] / s['cpu_s']:.2f}, xefg's own total / S8R CPU {e['own_total_s'] / s['cpu_s']:.2f}")
    out = pathlib.Path(a.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(report, indent=1))
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
