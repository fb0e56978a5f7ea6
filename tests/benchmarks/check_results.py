#!/usr/bin/env python3
"""Checks the files of a libopt_bench run (the second half of the smoke test).

    check_results.py DIR PROBLEM...

results.json and results.csv must exist with one row per case and every key
documented in benchmarks/README.md, every PROBLEM must have a row, every row
must have converged, a row with a direct solve must have its time split, and
a row compared with a reference method must agree with it to 1e-5 relative
(deterministic numerics; timings are never checked).
Exits 1 with a message on the first failure.
"""
import csv
import json
import sys

KEYS = ["problem", "method", "threads", "median_s", "min_s", "max_s", "iterations",
        "objective", "max_residual", "converged", "speedup_vs_1_thread", "efficiency",
        "function_evaluations", "jacobian_evaluations", "hessian_evaluations",
        "reference", "agreement", "identical_runs", "evaluation_s", "ipopt_s", "mesh_s", "other_s"]
SPLIT = ["evaluation_s", "ipopt_s", "mesh_s"]
TOP_KEYS = ["repeat", "warmup_runs", "quick", "freed_memory_kept", "hardware_threads", "results"]
MAX_AGREEMENT = 1e-5


def fail(what):
    sys.exit(f"libopt_bench results: {what}")


def main(directory, problems):
    try:
        with open(f"{directory}/results.json") as f:
            top = json.load(f)
        rows = top["results"]
        with open(f"{directory}/results.csv", newline="") as f:
            csv_rows = list(csv.DictReader(f))
    except (OSError, ValueError, KeyError) as e:
        fail(f"cannot read the results in {directory}: {e}")
    if not rows:
        fail("results.json has no rows")
    # The run's settings: whether freed memory was kept (libopt::keep_freed_memory)
    # decides how comparable its times are with another run's.
    missing = [k for k in TOP_KEYS if k not in top]
    if missing:
        fail(f"results.json lacks the run's keys {missing}")
    if not isinstance(top["freed_memory_kept"], bool):
        fail("results.json: freed_memory_kept is not true or false")
    if len(csv_rows) != len(rows):
        fail(f"results.csv has {len(csv_rows)} rows, results.json {len(rows)}")
    missing = [k for k in KEYS if k not in csv_rows[0]]
    if missing:
        fail(f"results.csv lacks columns {missing}")
    for row in rows:
        name = f"{row.get('problem')}/{row.get('method')} ({row.get('threads')} threads)"
        missing = [k for k in KEYS if k not in row]
        if missing:
            fail(f"{name} lacks keys {missing}")
        if not row["converged"]:
            fail(f"{name} did not converge: {row.get('message', '')}")
        if not row["min_s"] <= row["median_s"] <= row["max_s"]:
            fail(f"{name}: median time outside [min, max]")
        # A direct solve's time split is measured (never compared with a figure).
        if row["method"] in ("direct", "direct+indirect"):
            bad = [k for k in SPLIT if row[k] is None or row[k] < 0]
            if bad:
                fail(f"{name}: no time split ({bad})")
        if row["agreement"] is not None and row["agreement"] > MAX_AGREEMENT:
            fail(f"{name} disagrees with {row['reference']}: {row['agreement']:.3g}")
    seen = {row["problem"] for row in rows}
    absent = [p for p in problems if p not in seen]
    if absent:
        fail(f"no rows for {absent}")
    print(f"libopt_bench results: {len(rows)} rows with every key")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2:])
