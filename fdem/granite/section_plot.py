#!/usr/bin/env python3
"""Draws granite microstructure sections: section_plot.py DATA.csv OUT.png (format written by
fdem/granite/section_image.cpp: '#' header lines, then per panel an '@panel' line and rows of
mineral indices, -1 marking grain-boundary pixels)."""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.colors import ListedColormap  # noqa: E402
from matplotlib.patches import Patch  # noqa: E402

COLOURS = {"feldspar": "#e9b8a2", "quartz": "#d9dbe3", "biotite": "#3d2b1f"}
FALLBACK = ["#8fbf7f", "#7f9fcf", "#cfaf5f", "#af7fbf"]


def read(path):
    minerals, jet, title, panels = {}, None, "", []
    with open(path) as f:
        for line in f:
            line = line.rstrip("\n")
            if line.startswith("#mineral"):
                _, idx, name = line.split("\t")
                minerals[int(idx)] = name
            elif line.startswith("#jet"):
                _, x, y = line.split("\t")
                jet = (float(x), float(y))
            elif line.startswith("#title"):
                title = line.split("\t", 1)[1]
            elif line.startswith("@panel"):
                f_ = line.split("\t")
                panels.append({"title": f_[1], "u": f_[2], "v": f_[3], "ext": [float(v) * 1e3 for v in f_[4:8]],
                               "rows": []})
            elif line:
                panels[-1]["rows"].append([int(v) for v in line.split(",")])
    return minerals, jet, title, panels


def main(data_path, png_path):
    minerals, jet, title, panels = read(data_path)
    n = max(minerals) + 1 if minerals else 1
    colours = ["#101010"] + [COLOURS.get(minerals.get(i, ""), FALLBACK[i % len(FALLBACK)]) for i in range(n)]
    cmap = ListedColormap(colours)
    fig, axes = plt.subplots(1, len(panels), figsize=(5.2 * len(panels), 5.0), dpi=110)
    for ax, p in zip(axes if len(panels) > 1 else [axes], panels):
        ax.imshow(p["rows"], origin="lower", extent=p["ext"], cmap=cmap, vmin=-1.5, vmax=n - 0.5,
                  interpolation="nearest")
        ax.set_title(p["title"], fontsize=9)
        ax.set_xlabel(p["u"] + " [mm]")
        ax.set_ylabel(p["v"] + " [mm]")
        if jet is not None:
            if p["v"] == "y":
                ax.plot([jet[0] * 1e3], [jet[1] * 1e3], "r+", markersize=14, markeredgewidth=2)
            else:
                ax.axvline(jet[0] * 1e3, color="r", linestyle="--", linewidth=1.2)
    handles = [Patch(color=colours[i + 1], label=minerals[i]) for i in sorted(minerals)]
    handles.append(Patch(color=colours[0], label="grain boundary"))
    if jet is not None:
        handles.append(Patch(color="r", label="jet axis"))
    fig.legend(handles=handles, loc="lower center", ncol=len(handles), fontsize=8)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout(rect=(0, 0.06, 1, 0.96))
    fig.savefig(png_path, format="png")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
