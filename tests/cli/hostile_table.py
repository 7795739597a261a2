#!/usr/bin/env python3
"""Runs the hostile-user reproducers of tests/cli/hostile_table.tsv (issue 27; one command of
shared/hostile/cases.tsv a row) whose ids start with the given letters, and checks each
documented end: the exit code, the first words of the outcome ("status ok" for 0, a failed
summary.json for 1, an error message and no ok summary for 2), that no code planted by the
reproducers ran (no PWNED file) and that no temporary was left in --out.
Usage: hostile_table.py XEFG SRC WORK LETTERS. Prints "1 passed, 0 failed" or the failures."""
import json, os, re, shutil, subprocess, sys

xefg, src, work = (os.path.abspath(a) for a in sys.argv[1:4])
letters = sys.argv[4]
hostile = os.path.join(src, "tests", "scenes", "hostile")
table = os.path.join(src, "tests", "cli", "hostile_table.tsv")


def prepare(work):
    """The work folder the commands' relative paths expect, with the setups of the O cases."""
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(os.path.join(work, "out"))
    os.symlink(os.path.join(hostile, "scenes"), os.path.join(work, "scenes"))
    os.symlink(os.path.join(src, "apps"), os.path.join(work, "apps"))
    shutil.copytree(os.path.join(hostile, "geo"), os.path.join(work, "geo"))
    plug = os.path.join(work, "plug")
    shutil.copytree(os.path.join(hostile, "plug"), plug)
    for c in ("evil", "wrongabi", "onlyabi"):
        subprocess.run(["cc", "-shared", "-fPIC", "-o", os.path.join(plug, c + ".so"), os.path.join(plug, c + ".c")],
                       check=True)
    with open(os.path.join(plug, "notalib.so"), "w") as f:
        f.write("not an ELF file\n")
    out = os.path.join(work, "out")
    open(os.path.join(out, "afile"), "w").close()
    os.makedirs(os.path.join(out, "o06"))
    with open(os.path.join(out, "o06", "thesis.tex"), "w") as f:
        f.write("a user's file\n")
    # O16: an earlier run whose summary.json was replaced by a link to a file outside the folder;
    # the next run must unlink the link, never write through it.
    subprocess.run([xefg, "run", "scenes/sph-one.toml", "--out", "out/o16"], cwd=work, check=True, capture_output=True)
    with open(os.path.join(work, "sentinel.txt"), "w") as f:
        f.write(SENTINEL)
    os.remove(os.path.join(out, "o16", "summary.json"))
    os.symlink(os.path.join(work, "sentinel.txt"), os.path.join(out, "o16", "summary.json"))
    os.makedirs(os.path.join(out, "foreign"))
    with open(os.path.join(out, "foreign", "data.txt"), "w") as f:
        f.write("x\n")
    os.symlink("foreign", os.path.join(out, "o16link"))


SENTINEL = "a file outside the run folder\n"


def argv_of(command):
    """The argument list of a cases.tsv command: --set and --out values run to the next ' --'."""
    env, limit = {}, None
    m = re.match(r"^\[ulimit4G,MEM=(\d+)\] ", command)
    if m:
        env["XEFG_MAX_MEMORY_MB"], limit = m.group(1), 4 << 30
        command = command[m.end():]
    m = re.match(r"^env (\w+)=(\S*) ", command)
    if m:
        env[m.group(1)] = m.group(2)
        command = command[m.end():]
    chunks = re.split(r" (?=--)", command)
    argv = chunks[0].split(" ")
    for chunk in chunks[1:]:
        option, _, value = chunk.partition(" ")
        argv += [option, value] if option in ("--set", "--out") else [option] + value.split()
    argv[0] = xefg
    return argv, env, limit


def out_dir(argv):
    return argv[argv.index("--out") + 1] if "--out" in argv else None


def check(row_id, expected, command):
    argv, env, limit = argv_of(command)
    pre = (lambda: __import__("resource").setrlimit(__import__("resource").RLIMIT_AS, (limit, limit))) if limit else None
    p = subprocess.run(argv, cwd=work, env={**os.environ, **env}, capture_output=True, timeout=120, preexec_fn=pre)
    text = (p.stdout + p.stderr).decode("utf-8", "replace")
    problems = []
    if p.returncode != expected:
        problems.append(f"exit {p.returncode}, expected {expected}")
    out = out_dir(argv)
    summary = os.path.join(work, out, "summary.json") if out else None
    status = None
    if summary and os.path.isfile(summary) and not os.path.islink(summary):
        try:
            status = json.load(open(summary)).get("status")
        except (ValueError, OSError):
            status = "unreadable"
    if expected == 0 and argv[1] in ("run", "study") and not re.search(r"status ok|wrote ", text):
        problems.append("no 'status ok'")
    if expected == 1 and argv[1] == "run" and status != "failed":
        problems.append(f"summary.json status {status!r}, expected 'failed'")
    if expected == 2:
        if not re.search(r"error|required", text, re.IGNORECASE):
            problems.append("no error message")
        if status == "ok" and row_id not in ("O10-badinput-after-good", "O10b-schema-error-after-good"):
            problems.append("an ok summary.json after an input error")
    for planted in ("PWNED", "PWNED_GEO", "plug/PWNED"):  # a library given by --plugin may run its code
        if os.path.exists(os.path.join(work, planted)) and "--plugin" not in argv:
            problems.append(f"'{planted}' exists: code from a scene ran")
        if os.path.exists(os.path.join(work, planted)):
            os.remove(os.path.join(work, planted))
    if open(os.path.join(work, "sentinel.txt")).read() != SENTINEL:
        problems.append("sentinel.txt was written through a link in --out")
    if out and os.path.isdir(os.path.join(work, out)):
        left = [f for f in os.listdir(os.path.join(work, out)) if ".tmp." in f]
        if left:
            problems.append(f"temporaries left: {left}")
    return problems, text


def main():
    prepare(work)
    failures = []
    for line in open(table, encoding="utf-8"):
        if line.startswith("#") or not line.strip():
            continue
        row_id, expected, command = line.rstrip("\n").split("\t")
        if row_id[0].lower() not in letters:
            continue
        problems, text = check(row_id, int(expected), command)
        if problems:
            failures.append(f"{row_id}: {'; '.join(problems)}: {text.strip()[:300]}")
    for f in failures:
        print("FAIL", f)
    print("0 passed, 1 failed" if failures else "1 passed, 0 failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
