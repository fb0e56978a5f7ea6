#!/usr/bin/env python3
"""Times two builds of libopt_bench against each other in one run.

    compare_builds.py OLD_BENCH NEW_BENCH [--rounds 3] [--repeat 5]
                      [--problems orbit_transfer,vls_thesis] [--output DIR]

OLD_BENCH and NEW_BENCH are libopt_bench executables, e.g. one built from
the previous commit in a git worktree beside this one:

    git worktree add ../baseline HEAD~1
    cmake -S ../baseline -B ../baseline/build -DCMAKE_BUILD_TYPE=Release
    cmake --build ../baseline/build -j --target libopt_bench

The two run alternately (old, new, old, new, ...), `--rounds` times each,
every invocation with `--repeat` timed runs after its warm-up, so that a
drift of the machine's speed affects both alike. For each (problem,
method, threads) row present in both, the table gives the median over all
the rounds' per-invocation medians, the ratio old / new, the iterations
and the objectives. The invocations' results.json files are kept in
OUTPUT/old-N and OUTPUT/new-N; the table goes to stdout and to
OUTPUT/comparison.md (written when everything ran).
Exit codes: 0 done; 1 a benchmark invocation failed; 2 usage error.
"""
import argparse
import json
import os
import statistics
import subprocess
import sys


def run(bench, directory, args):
    cmd = [bench, "--repeat", str(args.repeat), "--threads", args.threads, "--output", directory]
    if args.problems:
        cmd += ["--problems", args.problems]
    done = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    path = os.path.join(directory, "results.json")
    if not os.path.exists(path):
        sys.exit(f"compare_builds: {bench} wrote no results ({done.stderr.strip()[:400]})")
    with open(path) as f:
        return json.load(f)["results"]


def key(row):
    return (row["problem"], row["method"], row["threads"])


def fmt(v, digits=4):
    if v is None:
        return "–"
    return f"{v:.{digits}g}"


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("old")
    p.add_argument("new")
    p.add_argument("--rounds", type=int, default=3)
    p.add_argument("--repeat", type=int, default=5)
    p.add_argument("--threads", default="1")
    p.add_argument("--problems", default="")
    p.add_argument("--output", default="compare-out")
    args = p.parse_args()
    if args.rounds < 1 or args.repeat < 1:
        p.error("--rounds and --repeat must be positive")
    for exe in (args.old, args.new):
        if not os.access(exe, os.X_OK):
            p.error(f"{exe} is not an executable")
    os.makedirs(args.output, exist_ok=True)
    rows = {"old": {}, "new": {}}
    for r in range(args.rounds):
        for label, exe in (("old", args.old), ("new", args.new)):
            for row in run(exe, os.path.join(args.output, f"{label}-{r}"), args):
                rows[label].setdefault(key(row), []).append(row)
    lines = ["| problem | method | threads | old median (s) | new median (s) | old / new | "
             "iterations old → new | objective old | objective new |",
             "| --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    for k in sorted(set(rows["old"]) | set(rows["new"]), key=lambda k: (k[0], k[1], k[2])):
        old, new = rows["old"].get(k, []), rows["new"].get(k, [])
        mo = statistics.median(x["median_s"] for x in old) if old else None
        mn = statistics.median(x["median_s"] for x in new) if new else None
        ratio = f"{mo / mn:.2f}×" if mo and mn else "–"
        it = lambda rs: "–" if not rs or rs[0]["iterations"] is None else str(rs[0]["iterations"])
        obj = lambda rs: fmt(rs[0]["objective"], 11) if rs else "–"
        lines.append(f"| {k[0]} | {k[1]} | {k[2]} | {fmt(mo)} | {fmt(mn)} | {ratio} | "
                     f"{it(old)} → {it(new)} | {obj(old)} | {obj(new)} |")
    table = "\n".join(lines) + "\n"
    print(table, end="")
    tmp = os.path.join(args.output, "comparison.md.tmp")
    with open(tmp, "w") as f:
        f.write(table)
    os.replace(tmp, os.path.join(args.output, "comparison.md"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
