#!/usr/bin/env python3
"""Draws the PNG figures of a driver run from its CSV files.

Usage: plot.py SPEC.json
SPEC is a list of figures:
  {"png": "out/states.png", "title": "...", "columns": 2,
   "panels": [{"csv": "out/trajectory.csv", "x": "t_s", "y": ["r_m"],
               "title": "...", "ylabel": "...", "xlabel": "...",
               "style": "-", "logy": false}, ...]}
Each PNG is written to a temporary name and renamed, so no half-written file
is left behind.
"""
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_csv(path, cache):
    if path not in cache:
        with open(path, newline="") as f:
            rows = list(csv.reader(f))
        header, data = rows[0], rows[1:]
        cache[path] = {name: [float(r[i]) for r in data] for i, name in enumerate(header)}
    return cache[path]


def draw(figure, cache):
    panels = figure["panels"]
    ncols = figure.get("columns", 1)
    nrows = math.ceil(len(panels) / ncols)
    fig, axes = plt.subplots(nrows, ncols, figsize=(6 * ncols, 3.2 * nrows), squeeze=False)
    for ax in axes.flat[len(panels):]:
        ax.set_visible(False)
    for ax, panel in zip(axes.flat, panels):
        table = read_csv(panel["csv"], cache)
        x = table[panel["x"]]
        for name in panel["y"]:
            ax.plot(x, table[name], panel.get("style", "-"), label=name)
        if panel.get("logy"):
            ax.set_yscale("log")
        ax.set_xlabel(panel.get("xlabel", panel["x"]))
        ax.set_ylabel(panel.get("ylabel", ", ".join(panel["y"])))
        if "title" in panel:
            ax.set_title(panel["title"], fontsize=10)
        if len(panel["y"]) > 1:
            ax.legend(fontsize=8)
        ax.grid(True, alpha=0.3)
    if "title" in figure:
        fig.suptitle(figure["title"])
    fig.tight_layout()
    png = figure["png"]
    tmp = png + ".tmp.png"
    fig.savefig(tmp, dpi=110)
    plt.close(fig)
    os.replace(tmp, png)


def main():
    with open(sys.argv[1]) as f:
        figures = json.load(f)
    cache = {}
    for figure in figures:
        draw(figure, cache)


if __name__ == "__main__":
    main()
