#!/usr/bin/env python3
"""Draws the boundary table's jet increment dp(r, s) as a colour map: pressure_map.py DATA.csv OUT.png.

DATA.csv (written by pipelines/pressure_map_plot.cpp): a line "title", then r [mm] values, s [mm]
values, the surface standoff [mm], then one row of dp [MPa] per s (comma separated).
"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(data_path, png_path):
    with open(data_path) as f:
        title = f.readline().rstrip("\n")
        rows = [[float(v) for v in line.split(",")] for line in f if line.strip()]
    r, s, surface, dp = rows[0], rows[1], rows[2][0], rows[3:]
    fig, ax = plt.subplots(figsize=(6.4, 4.2), dpi=110)
    mesh = ax.pcolormesh(r, s, dp, shading="gouraud", cmap="viridis")
    fig.colorbar(mesh, ax=ax, label="p - Pb [MPa]")
    ax.axhline(surface, color="w", lw=0.8, ls="--")
    ax.text(r[-1], surface, " original surface", color="w", va="bottom", ha="right", fontsize=8)
    ax.set_ylim(s[-1], s[0])  # deeper (larger effective standoff) downward
    ax.set_xlabel("r, distance from the jet axis [mm]")
    ax.set_ylabel("effective standoff s [mm]")
    ax.set_title(title)
    fig.tight_layout()
    fig.savefig(png_path, format="png")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
