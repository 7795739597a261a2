"""Helpers shared by the side-by-side benchmarks (griffith_vs_getfem.py, l_shape_vs_getfem.py):
finding and snapshotting the xefg binary, child CPU time, file hashes, the git state, and probing
an interpreter for GetFEM."""
import hashlib
import os
import resource
import shutil
import subprocess
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent.parent


def find_xefg(explicit):
    for c in [explicit, os.environ.get("XEFG"), REPO / "build/bin/xefg", "/tmp/build-helper/bin/xefg"]:
        if c and Path(c).is_file() and os.access(c, os.X_OK):
            return Path(c)
    return None


def snapshot_xefg(xefg, dest):
    """Copy the binary and the shared libraries next to it (../lib/*.so*) so that a rebuild of
    the tree during the benchmark neither changes nor crashes the runs; returns (binary, env)."""
    dest = Path(dest)
    (dest / "bin").mkdir(parents=True)
    (dest / "lib").mkdir()
    shutil.copy2(xefg, dest / "bin" / xefg.name)
    for lib in sorted((xefg.parent.parent / "lib").glob("*.so*")):
        shutil.copy2(lib, dest / "lib" / lib.name, follow_symlinks=True)
    env = dict(os.environ)
    # the binary's RUNPATH names the build tree's lib/; LD_LIBRARY_PATH is searched before RUNPATH
    env["LD_LIBRARY_PATH"] = str(dest / "lib") + (":" + env["LD_LIBRARY_PATH"] if env.get("LD_LIBRARY_PATH") else "")
    return dest / "bin" / xefg.name, env


def child_cpu():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def sha256(path):
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for chunk in iter(lambda: f.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()


def git_state():
    try:
        head = subprocess.run(["git", "-C", str(REPO), "rev-parse", "--short", "HEAD"],
                              capture_output=True, text=True, check=True).stdout.strip()
        dirty = subprocess.run(["git", "-C", str(REPO), "status", "--porcelain", "--untracked-files=no"],
                               capture_output=True, text=True).stdout.strip() != ""
        return {"head": head, "dirty": dirty}
    except (OSError, subprocess.CalledProcessError):
        return None


def getfem_probe(python):
    """(ok, version or reason)"""
    try:
        p = subprocess.run([python, "-c", "import getfem"], capture_output=True, text=True, timeout=120)
    except (OSError, subprocess.TimeoutExpired) as e:
        return False, "%s: %s" % (python, e)
    if p.returncode != 0:
        last = (p.stderr.strip().splitlines() or ["import failed"])[-1]
        return False, "%s -c 'import getfem': %s" % (python, last)
    try:
        v = subprocess.run(["dpkg-query", "-W", "-f", "${Version}", "python3-getfem"],
                           capture_output=True, text=True).stdout.strip()
    except OSError:
        v = ""
    return True, v or "unknown"
