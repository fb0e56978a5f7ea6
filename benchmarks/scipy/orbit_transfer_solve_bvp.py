#!/usr/bin/env python3
"""SciPy baseline: Bryson & Ho's maximum-radius orbit transfer (the
statement of problems/orbit_raising: mu = r0 = m0 = 1, T = 0.1405,
mdot = 0.0749, t_f = 3.32) as the two-point BVP of the minimum principle,
solved by scipy.integrate.solve_bvp from a constant-costate guess.

Usage: orbit_transfer_solve_bvp.py [--runs N] [--tol 1e-8] [--nodes 21]
Prints one JSON object: median/min/max wall time of the N timed runs (one
untimed warm-up first), r(t_f), the final mesh size and solve_bvp's status.
"""
import argparse
import json
import statistics
import sys
import time

import numpy as np
from scipy.integrate import solve_bvp

MU, THRUST, MDOT, M0, TF = 1.0, 0.1405, 0.0749, 1.0, 3.32


def rhs(t, y):
    r, _, u, v, lr, lth, lu, lv = y
    m = M0 - MDOT * t
    # Thrust against (lambda_u, lambda_v): minimises H = lambda^T f.
    phi = np.arctan2(-lu, -lv)
    s, c = np.sin(phi), np.cos(phi)
    dr = u
    dth = v / r
    du = v * v / r - MU / (r * r) + THRUST * s / m
    dv = -u * v / r + THRUST * c / m
    # lambda' = -dH/dx
    dlr = -(-lth * v / r**2 + lu * (-v * v / r**2 + 2.0 * MU / r**3) + lv * u * v / r**2)
    dlth = np.zeros_like(r)
    dlu = -(lr - lv * v / r)
    dlv = -(lth / r + 2.0 * lu * v / r - lv * u / r)
    return np.vstack([dr, dth, du, dv, dlr, dlth, dlu, dlv])


def bc(ya, yb):
    r, _, u, v, lr, lth, _, lv = yb
    return np.array([
        ya[0] - 1.0, ya[1], ya[2], ya[3] - 1.0,          # start: circular orbit r0 = 1
        u, v - np.sqrt(MU / r),                          # end: circular orbit
        lth,                                             # theta(t_f) free
        lr + 1.0 - 0.5 * lv * np.sqrt(MU) / r**1.5,      # d(-r + nu^T psi)/dr, nu_2 = lambda_v
    ])


def solve(tol, nodes):
    t = np.linspace(0.0, TF, nodes)
    s = t / TF
    y = np.zeros((8, nodes))
    y[0] = 1.0 + 0.5 * s                # radius grows to about the optimum
    y[3] = 1.0 / np.sqrt(y[0])          # near-circular speed
    y[1] = np.cumsum(np.r_[0.0, np.diff(t) * y[3][1:] / y[0][1:]])
    y[4:] = np.array([-1.0, 0.0, -1.0, -1.0])[:, None]  # constant costates
    return solve_bvp(rhs, bc, t, y, tol=tol, max_nodes=100000)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--tol", type=float, default=1e-8)
    ap.add_argument("--nodes", type=int, default=21)
    a = ap.parse_args()
    solve(a.tol, a.nodes)  # warm-up
    times = []
    for _ in range(a.runs):
        t0 = time.perf_counter()
        sol = solve(a.tol, a.nodes)
        times.append(time.perf_counter() - t0)
    out = {
        "problem": "orbit_transfer", "method": "scipy_solve_bvp",
        "runs": a.runs, "median_s": statistics.median(times),
        "min_s": min(times), "max_s": max(times),
        "converged": bool(sol.success), "status": int(sol.status), "message": sol.message,
        "r_tf": float(sol.y[0, -1]), "nodes": int(sol.x.size),
        "max_residual": float(np.max(sol.rms_residuals)) if sol.rms_residuals.size else 0.0,
    }
    json.dump(out, sys.stdout)
    sys.stdout.write("\n")
    return 0 if sol.success else 1


if __name__ == "__main__":
    sys.exit(main())
