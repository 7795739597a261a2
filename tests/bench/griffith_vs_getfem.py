#!/usr/bin/python3
"""Side-by-side benchmark: GetFEM (python3-getfem) vs xefg on the Griffith near-tip patch.

Problem (both codes): ]-0.5,0.5[^2, straight crack {y = 0, x <= 0}, tip at the origin, plane
strain, E = 1, nu = 0.3, the exact mode-I near-tip field (K_I = 1) imposed on the whole boundary;
P1/T3 X-FEM on nx x nx squares split in two triangles, Heaviside + tip branch enrichment,
"topological" (tip element(s) only) or "fixed area" of radius 0.1 (xefg: "geometric").

  xefg:   <xefg> run apps/griffith/t3-{topological,geometric}.toml --set mesh.nx=N, median of
          --repeats runs of its internal timings.total_s (VTK export off unless --vtk);
  GetFEM: tests/bench/getfem_griffith.py (after GetFEM's interface/tests/python/demo_crack.py),
          run in a subprocess by $GETFEM_PYTHON, else this interpreter if it imports getfem, else
          /usr/bin/python3 (Debian's python3-getfem); its total is the
          perf_counter time of mesh + enrichment + assembly/solve + error norms + K_I
          (interpreter start and `import getfem` excluded, as xefg's total excludes its start).
          By default GetFEM runs on two meshes: 'regular_simplices' (the demo's; the squares'
          diagonals alternate in a checkerboard) and 'triangles grid' (every diagonal '/', which
          is xefg's T3 mesh) -- same nodes and dofs, different triangles (--getfem-mesh).

Usage:  /usr/bin/python3 tests/bench/griffith_vs_getfem.py [--nx "17 33 65"] [--out DIR]
Writes DIR/griffith_vs_getfem.json and prints a table. Without an importable GetFEM it says so,
runs xefg only and exits 0.
"""
import argparse
import json
import os
import platform
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_support import child_cpu, find_xefg, getfem_probe, git_state, sha256, snapshot_xefg  # noqa: E402

HERE = Path(__file__).resolve().parent
REPO = HERE.parent.parent
SCENES = {"topological": REPO / "apps/griffith/t3-topological.toml",
          "fixed_area": REPO / "apps/griffith/t3-geometric.toml"}
LABEL = {"topological": "topological", "fixed_area": "fixed area r=0.1"}
HELPER_BUILD = ("cmake -S %s -B /tmp/build-helper -G Ninja -DCMAKE_BUILD_TYPE=Release "
                "-DXEFG_BUILD_BENCHMARKS=OFF -DXEFG_BUILD_TESTS=OFF && "
                "ninja -C /tmp/build-helper -j1 xefg" % REPO)


def run_xefg(xefg, enrichment, nx, repeats, workdir, bc, vtk, env=None):
    runs = []
    for k in range(repeats):
        out = Path(workdir) / ("xefg-%s-nx%d-%d" % (enrichment, nx, k))
        cmd = [str(xefg), "run", str(SCENES[enrichment]), "--out", str(out), "--force",
               "--set", "mesh.nx=%d" % nx, "--set", "output.vtk=%s" % ("true" if vtk else "false")]
        if bc:
            cmd += ["--set", "bc.method=%s" % bc]
        t0, c0 = time.perf_counter(), child_cpu()
        p = subprocess.run(cmd, capture_output=True, text=True, env=env)
        wall, cpu = time.perf_counter() - t0, child_cpu() - c0
        if p.returncode != 0:
            raise RuntimeError("xefg failed (%d): %s\n%s" % (p.returncode, " ".join(cmd), p.stderr[-2000:]))
        with open(out / "summary.json") as f:
            s = json.load(f)
        runs.append((s["timings"]["total_s"], wall, s, cpu))
    totals = [r[0] for r in runs]
    med = statistics.median(totals)
    s = min(runs, key=lambda r: abs(r[0] - med))[2]   # the median run's summary
    return {
        "code": "xefg",
        "enrichment": enrichment,
        "nx": nx,
        "bc_method": s.get("bc_method"),
        "solver": s.get("solver"),
        "dofs": s["dofs"],
        "K_I": s.get("K_I"),
        "K_I_error": s.get("K_I_error"),
        "q_radius": (s.get("crack", {}).get("tips") or [{}])[0].get("q_radius"),
        "errors": {k: s["errors"].get(k) for k in ("h1_rel", "energy_rel", "l2_rel")},
        "condition_estimate": s.get("condition_estimate"),
        "enriched_dofs": s.get("enriched_dofs"),
        "total_s": med,
        "total_s_runs": totals,
        "process_wall_s_runs": [r[1] for r in runs],
        "process_cpu_s_runs": [r[3] for r in runs],
        "loadavg_1min_after": os.getloadavg()[0],
        "timings": s.get("timings"),
    }


def run_getfem(python, enrichment, nx, repeats, workdir, mesh):
    runs = []
    for k in range(repeats):
        out = Path(workdir) / ("getfem-%s-%s-nx%d-%d.json" % (mesh, enrichment, nx, k))
        cmd = [python, str(HERE / "getfem_griffith.py"), "--nx", str(nx), "--enrichment", enrichment,
               "--mesh", mesh, "--json", str(out)]
        t0, c0 = time.perf_counter(), child_cpu()
        p = subprocess.run(cmd, capture_output=True, text=True)
        wall, cpu = time.perf_counter() - t0, child_cpu() - c0
        if p.returncode != 0:
            raise RuntimeError("GetFEM run failed (%d): %s\n%s" % (p.returncode, " ".join(cmd), p.stderr[-2000:]))
        with open(out) as f:
            r = json.load(f)
        runs.append((r["timings"]["total_s"], wall, r, cpu))
    totals = [x[0] for x in runs]
    med = statistics.median(totals)
    r = min(runs, key=lambda x: abs(x[0] - med))[2]
    r["total_s"] = med
    r["total_s_runs"] = totals
    r["process_wall_s_runs"] = [x[1] for x in runs]
    r["process_cpu_s_runs"] = [x[3] for x in runs]
    return r


MESH_LABEL = {"regular_simplices": "alternating", "triangles_grid": "uniform"}


def fmt_row(code, mesh, enr, nx, dofs, kerr, h1, total, ratio, ratio2):
    return "%-7s %-11s %-17s %4s %6s %9s %9s %8s %11s %9s" % (code, mesh, enr, nx, dofs, kerr, h1, total, ratio,
                                                            ratio2)


def main(argv=None):
    ap = argparse.ArgumentParser(description="GetFEM vs xefg, Griffith near-tip patch")
    ap.add_argument("--nx", nargs="+", default=["17 33 65"], help='mesh sizes, e.g. --nx "17 33 65" or --nx 17 33')
    ap.add_argument("--out", default="griffith_vs_getfem_out", help="output directory")
    ap.add_argument("--repeats", type=int, default=3, help="xefg runs per case (median)")
    ap.add_argument("--getfem-repeats", type=int, default=1, help="GetFEM runs per case (median)")
    ap.add_argument("--xefg", help="xefg binary (default: $XEFG, build/bin/xefg, /tmp/build-helper/bin/xefg)")
    ap.add_argument("--getfem-python", default=None,
                    help="python that imports getfem (default: $GETFEM_PYTHON, else this interpreter "
                         "if it imports getfem, else /usr/bin/python3)")
    ap.add_argument("--xefg-bc", default="", help="override xefg's bc.method (scene default: direct)")
    ap.add_argument("--vtk", action="store_true", help="let xefg write its VTK file (off by default)")
    ap.add_argument("--getfem-mesh", default="both",
                    choices=["regular_simplices", "triangles_grid", "both"],
                    help="GetFEM mesh: regular_simplices (demo_crack.py's; diagonals alternate), "
                         "triangles_grid (uniform diagonals = xefg's T3 mesh), or both")
    ap.add_argument("--no-snapshot", action="store_true",
                    help="run the xefg binary in place (default: a copy of it and its libraries in a temp dir)")
    a = ap.parse_args(argv)
    nxs = [int(t) for s in a.nx for t in s.replace(",", " ").split()]
    outdir = Path(a.out)
    outdir.mkdir(parents=True, exist_ok=True)

    xefg = find_xefg(a.xefg)
    if xefg is None:
        print("xefg binary not found; build one without touching the main tree:\n  " + HELPER_BUILD)
        return 1
    if a.getfem_python is None:
        a.getfem_python = os.environ.get("GETFEM_PYTHON") or (
            sys.executable if getfem_probe(sys.executable)[0] else "/usr/bin/python3")
    gf_ok, gf_info = getfem_probe(a.getfem_python)
    if not gf_ok:
        print("GetFEM is not available (%s).\nInstall it with: apt-get install -y --no-install-recommends "
              "python3-getfem\nRunning xefg only." % gf_info)

    meta = {
        "date_utc": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
        "host": platform.node(), "nproc": os.cpu_count(), "platform": platform.platform(),
        "loadavg_start": os.getloadavg(),
        "xefg": {"binary": str(xefg), "sha256": sha256(xefg),
                 "mtime_utc": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime(xefg.stat().st_mtime)),
                 "repeats": a.repeats, "bc_override": a.xefg_bc or None, "vtk": a.vtk},
        "repo": git_state(),
        "getfem": {"available": gf_ok, "python": a.getfem_python,
                   ("python3_getfem_version" if gf_ok else "reason"): gf_info,
                   "repeats": a.getfem_repeats},
        "env": {k: v for k, v in os.environ.items() if k.startswith(("OPENBLAS", "OMP_", "XEFG_"))},
    }
    results = []
    with tempfile.TemporaryDirectory(prefix="griffith_vs_getfem-") as work:
        xbin, xenv = (xefg, None) if a.no_snapshot else snapshot_xefg(xefg, Path(work) / "xefg-snapshot")
        meta["xefg"]["snapshot"] = not a.no_snapshot
        meta["xefg"]["sha256"] = sha256(xbin)   # what actually ran (the tree may be rebuilt meanwhile)
        meta["xefg"]["libs_sha256"] = {p.name: sha256(p) for p in sorted((xbin.parent.parent / "lib").glob("*.so*"))}
        for nx in nxs:
            for enr in ("topological", "fixed_area"):
                x = run_xefg(xbin, enr, nx, a.repeats, work, a.xefg_bc, a.vtk, xenv)
                results.append(x)
                print("  xefg   %-12s nx=%-3d %.3f s (runs %s)" % (enr, nx, x["total_s"],
                      " ".join("%.3f" % v for v in x["total_s_runs"])), flush=True)
                if not gf_ok:
                    continue
                for mesh in (["regular_simplices", "triangles_grid"] if a.getfem_mesh == "both"
                             else [a.getfem_mesh]):
                    load = os.getloadavg()[0]
                    g = run_getfem(a.getfem_python, enr, nx, a.getfem_repeats, work, mesh)
                    g["loadavg_1min_before"] = load
                    g["ratio_total_getfem_over_xefg"] = g["total_s"] / x["total_s"]
                    # GetFEM's error-norm pass dominates its total; xefg's total keeps its own
                    g["ratio_getfem_without_errors_over_xefg"] = (
                        (g["total_s"] - g["timings"]["errors_s"]) / x["total_s"])
                    g["xefg_dofs_match"] = g["dofs"] == x["dofs"]
                    results.append(g)
                    print("  getfem %-12s nx=%-3d %-17s %.3f s" % (enr, nx, mesh, g["total_s"]), flush=True)
    meta["loadavg_end"] = os.getloadavg()

    lines = [fmt_row("code", "mesh", "enrichment", "nx", "dofs", "K_I err %", "H1 rel", "total s", "GetFEM/xefg",
                     "(no err)"),
             "-" * 100]
    for r in results:
        ratio = "%.1f" % r["ratio_total_getfem_over_xefg"] if r["code"] == "getfem" else ""
        ratio2 = "%.1f" % r["ratio_getfem_without_errors_over_xefg"] if r["code"] == "getfem" else ""
        lines.append(fmt_row(r["code"], MESH_LABEL[r.get("mesh", "triangles_grid")], LABEL[r["enrichment"]],
                             r["nx"], r["dofs"],
                             "%.3f" % (100 * r["K_I_error"]), "%.2e" % r["errors"]["h1_rel"],
                             "%.3f" % r["total_s"], ratio, ratio2))
    if not gf_ok:
        lines.append("GetFEM: not run (%s)" % gf_info)
    else:
        mism = [r for r in results if r["code"] == "getfem" and not r["xefg_dofs_match"]]
        lines.append("dofs GetFEM == xefg: %s" % ("yes, every case" if not mism else
                     "NO for " + ", ".join("%s nx=%d" % (r["enrichment"], r["nx"]) for r in mism)))
    if gf_ok:
        lines.append("(no err): GetFEM total less its error-norm pass (errors_s), over xefg's whole total")
    lines.append("mesh: diagonals of the squares; alternating = GetFEM 'regular_simplices' (demo_crack.py), "
                 "uniform = xefg's T3 mesh (GetFEM 'triangles grid')")
    lines.append("xefg: median of %d runs of timings.total_s (bc %s, VTK %s); GetFEM %s: perf_counter total, "
                 "median of %d" % (a.repeats, a.xefg_bc or "scene default", "on" if a.vtk else "off",
                                   gf_info if gf_ok else "-", a.getfem_repeats))
    table = "\n".join(lines)
    print(table)
    with open(outdir / "griffith_vs_getfem.json", "w") as f:
        json.dump({"meta": meta, "table": table, "results": results}, f, indent=2)
    print("wrote %s" % (outdir / "griffith_vs_getfem.json"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
