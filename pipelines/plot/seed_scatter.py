#!/usr/bin/env python3
"""Seed scatter of a sweep: seed_scatter.py DATA.csv OUT.png.

DATA.csv (written by pipelines/sweep.cpp, write_seed_summary): a line "title", a line "x label",
then rows "metric,x,mean,std,min,max,n". One panel per metric (up to 4): the mean with +-1 sample
standard deviation as error bars and the min/max of the seeds as small markers.
"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(data_path, png_path):
    with open(data_path) as f:
        title = f.readline().rstrip("\n")
        xlabel = f.readline().rstrip("\n")
        rows = [line.rstrip("\n").split(",") for line in f if line.strip()]
    metrics = []
    for r in rows:
        if r[0] not in metrics:
            metrics.append(r[0])
    metrics = metrics[:4]
    cols = 2 if len(metrics) > 1 else 1
    nrow = (len(metrics) + 1) // 2
    fig, axes = plt.subplots(nrow, cols, figsize=(5.2 * cols, 3.6 * nrow), dpi=110, squeeze=False)
    for ax, m in zip(axes.flat, metrics):
        pts = sorted((float(r[1]), *map(float, r[2:7])) for r in rows if r[0] == m)
        x = [p[0] for p in pts]
        ax.errorbar(x, [p[1] for p in pts], yerr=[p[2] for p in pts], fmt="o-", capsize=3, label="mean +- std")
        ax.plot(x, [p[3] for p in pts], "v", ms=4, color="grey", label="min / max of the seeds")
        ax.plot(x, [p[4] for p in pts], "^", ms=4, color="grey")
        ax.set_xlabel(xlabel)
        ax.set_ylabel(m)
        ax.grid(alpha=0.3)
    axes.flat[0].legend(fontsize=7)
    for ax in list(axes.flat)[len(metrics):]:
        ax.set_visible(False)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(png_path, format="png")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
