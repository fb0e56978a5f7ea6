#!/usr/bin/env python3
"""Margin map of a vls_sweep run: filled contours of margin_kg over
inclination x altitude from sweep.csv, the 0 kg contour in red, a negative
margin (the orbit is reached, but with less than the reference dry mass:
the payload does not fit) hatched, unreachable points (no ascent reaches
the orbit: the solver's minimum-violation evidence) shaded grey and
hatched, failed points marked x, unverified points marked o.

Usage: plot_sweep.py SWEEP.csv OUT.png [TITLE]
The PNG is written to a temporary name and renamed.
"""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def main():
    path, png = sys.argv[1], sys.argv[2]
    title = sys.argv[3] if len(sys.argv) > 3 else "margin (kg)"
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    alts = sorted({float(r["altitude_km"]) for r in rows})
    incs = sorted({float(r["inclination_deg"]) for r in rows})
    ia = {a: k for k, a in enumerate(alts)}
    ii = {i: k for k, i in enumerate(incs)}
    margin = np.full((len(alts), len(incs)), np.nan)
    unreachable = np.zeros_like(margin)
    failed, unverified = [], []
    for r in rows:
        a, i = ia[float(r["altitude_km"])], ii[float(r["inclination_deg"])]
        m = float(r["margin_kg"]) if r["margin_kg"] not in ("", "nan") else math.nan
        if r["status"] in ("converged", "unverified"):
            margin[a, i] = m
        if r["status"] == "unverified":
            unverified.append((incs[i], alts[a]))
        if r["status"] == "unreachable":
            unreachable[a, i] = 1.0
        if r["status"] == "failed":
            failed.append((incs[i], alts[a]))
    fig, ax = plt.subplots(figsize=(7.5, 5.5))
    X, Y = np.meshgrid(incs, alts)
    if len(incs) > 1 and len(alts) > 1 and np.isfinite(margin).sum() >= 4:
        cs = ax.contourf(X, Y, np.ma.masked_invalid(margin), levels=14, cmap="viridis")
        fig.colorbar(cs, ax=ax, label="margin = final mass - reference dry mass (kg)")
        if np.nanmin(margin) < 0.0 < np.nanmax(margin):
            lines = ax.contour(X, Y, np.ma.masked_invalid(margin), levels=[0.0], colors="red", linewidths=1.5)
            ax.clabel(lines, fmt={0.0: "0 kg"})
        short = np.where(np.isfinite(margin), (margin < 0).astype(float), 0.0)
        if short.any() and short.min() < 1.0:
            ax.contourf(X, Y, short, levels=[0.5, 1.5], colors="none", hatches=["\\\\"])
        if unreachable.any() and unreachable.min() < 1.0:
            ax.contourf(X, Y, unreachable, levels=[0.5, 1.5], colors="none", hatches=["///"])
    else:
        sc = ax.scatter(X.ravel(), Y.ravel(), c=margin.ravel(), cmap="viridis")
        fig.colorbar(sc, ax=ax, label="margin (kg)")
    ua = [(incs[i], alts[a]) for a in range(len(alts)) for i in range(len(incs)) if unreachable[a, i]]
    if ua:
        ax.scatter(*zip(*ua), marker="s", s=12, facecolors="lightgrey", edgecolors="grey", label="unreachable")
    if failed:
        ax.scatter(*zip(*failed), marker="x", color="k", label="failed")
    if unverified:
        ax.scatter(*zip(*unverified), marker="o", facecolors="none", edgecolors="orange", label="unverified")
    if ua or failed or unverified:
        ax.legend(fontsize=8, loc="best")
    # A little room so that markers on the grid's edge stay visible.
    pad_i = 0.02 * (incs[-1] - incs[0] or 1.0)
    pad_a = 0.02 * (alts[-1] - alts[0] or 1.0)
    ax.set_xlim(incs[0] - pad_i, incs[-1] + pad_i)
    ax.set_ylim(alts[0] - pad_a, alts[-1] + pad_a)
    ax.set_xlabel("inclination (deg)")
    ax.set_ylabel("target altitude (km)")
    ax.set_title(title, fontsize=10)
    fig.tight_layout()
    tmp = png + ".tmp.png"
    fig.savefig(tmp, dpi=110)
    plt.close(fig)
    os.replace(tmp, png)


if __name__ == "__main__":
    main()
