#!/usr/bin/env python3
"""Draws a jetgroove line plot: plot.py DATA.csv OUT.png (format written by common/plot.cpp)."""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(data_path, png_path):
    meta, series = {}, []
    with open(data_path) as f:
        for line in f:
            line = line.rstrip("\n")
            if line.startswith("#"):
                key, _, value = line[1:].partition("=")
                meta[key] = value
            elif line.startswith("@series"):
                _, label, style = line.split("\t")
                series.append((label, style, [], []))
            elif line:
                x, y = line.split(",")
                series[-1][2].append(float(x))
                series[-1][3].append(float(y))
    fig, ax = plt.subplots(figsize=(6.4, 4.2), dpi=110)
    for label, style, xs, ys in series:
        ax.plot(xs, ys, style, label=label, markersize=4)
    ax.set_title(meta.get("title", ""))
    ax.set_xlabel(meta.get("xlabel", ""))
    ax.set_ylabel(meta.get("ylabel", ""))
    if meta.get("logx") == "1":
        ax.set_xscale("log")
    if meta.get("logy") == "1":
        ax.set_yscale("log")
    ax.grid(True, alpha=0.3)
    if any(s[0] for s in series):
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(png_path, format="png")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
