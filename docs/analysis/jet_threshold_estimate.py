#!/usr/bin/python3
"""Elastic estimate of the jet pressure at which each joint row of a rock file first fails,
and the crater depth PHYSICS.md section 5's threshold model gives for it (docs/validation.md,
"What sets the model's threshold").

Dry loading: the quadratic jet increment p0 (1 - (r/a)^2) on an elastic half-space under a
hydrostatic confinement; the axis stresses superpose the uniform-disc solution (Timoshenko &
Goodier) over discs of radius b <= a. A row fails where the axis stress state first reaches its
Mohr-Coulomb envelope with the tension cut-off (the joint law of docs/fdem.md): tau_max >=
c cos(phi) + sigma_m sin(phi) on the optimally oriented plane, or sigma_3 <= -T.
Wedged crack: water in a crack at the jet's increment above Pb (= the confinement here) opens
it against the closure; an intact joint at the crack tip then fails in tension once the
increment reaches about its tensile strength T (order of magnitude: a crack-tip stress
concentration only lowers it).
The depth: h_max = x_c (p_core / p_th)^(1/n) - S (the boundary table's standoff law).

Usage: docs/analysis/jet_threshold_estimate.py [ROCK.yaml] [--nu 0.2] [--confinement 20e6]
       [--p-core 218.2e6] [--x-core 6.88e-3] [--exponent 2.2] [--standoff 3e-3]
       [--table-standoff 10e-3]
Defaults: cases/materials/sidobre.yaml and the sidobre-benchmark table's fit (docs/validation.md).
"""
import argparse
import math
import pathlib

import numpy as np
import yaml

UNITS = {"MPa": 1e6, "GPa": 1e9, "Pa": 1.0, "N/m": 1.0, "kg/m3": 1.0}


def value(v):
    if isinstance(v, (int, float)):
        return float(v)
    number, unit = str(v).split()
    return float(number) * UNITS[unit]


def rows(rock):
    """(name, cohesion [Pa], tan_phi, tensile strength [Pa]) of every joint row of the file."""
    out = []
    def add(name, j):
        out.append((name, value(j["cohesion"]), value(j["tan_phi"]), value(j["tensile_strength"])))
    for m in rock["minerals"]:
        add(m["name"], m["joint"])
        add(m["name"] + " flaw", m["microcrack"])
    for p in rock["pairs"]:
        name = "-".join(p["minerals"])
        add(name + " boundary", p["joint"])
        add(name + " boundary flaw", p["microcrack"])
    add("macro", rock["macro"]["joint"])
    return out


def axis_stresses(nu, depths, discs=2000):
    """sigma_z, sigma_r on the axis per unit p0 (compression positive) at depths z/a."""
    b = (np.arange(discs) + 0.5) / discs  # disc radii / a; weight of each: -dp/db db = 2 b db
    w = 2.0 * b / discs
    sz, sr = [], []
    for z in depths:
        r = np.sqrt(b * b + z * z)
        sz.append(np.sum(w * (1.0 - z**3 / r**3)))
        sr.append(np.sum(w * 0.5 * ((1 + 2 * nu) - 2 * (1 + nu) * z / r + z**3 / r**3)))
    return np.array(sz), np.array(sr)


def dry_threshold(c, tan_phi, t, conf, sz, sr):
    """Smallest p0 [Pa] at which some axis point fails, or inf."""
    phi = math.atan(tan_phi)
    def fails(p0):
        s1, s3 = p0 * sz + conf, p0 * sr + conf
        shear = 0.5 * (s1 - s3) >= c * math.cos(phi) + 0.5 * (s1 + s3) * math.sin(phi)
        return bool(np.any(shear | (s3 <= -t)))
    lo, hi = 0.0, 1e11
    if not fails(hi):
        return math.inf
    for _ in range(80):
        mid = 0.5 * (lo + hi)
        lo, hi = (lo, mid) if fails(mid) else (mid, hi)
    return hi


def depth(p_th, a):
    """h_max [mm] as text: '-' above p_core (no crater), '> X (extrapolated)' beyond the
    table's largest standoff."""
    if p_th >= a.p_core:
        return "-"
    h = max(0.0, a.x_core * (a.p_core / p_th) ** (1.0 / a.exponent) - a.standoff)
    if a.standoff + h > a.table_standoff:
        return f"> {(a.table_standoff - a.standoff) * 1e3:.0f} (law extrapolated: {h * 1e3:.0f})"
    return f"{h * 1e3:.1f}"


def main():
    root = pathlib.Path(__file__).resolve().parents[2]
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("rock", nargs="?", default=root / "cases/materials/sidobre.yaml")
    ap.add_argument("--nu", type=float, default=0.2)
    ap.add_argument("--confinement", type=float, default=20e6)
    ap.add_argument("--p-core", type=float, default=218.2e6)
    ap.add_argument("--x-core", type=float, default=6.88e-3)
    ap.add_argument("--exponent", type=float, default=2.2)
    ap.add_argument("--standoff", type=float, default=3e-3)
    ap.add_argument("--table-standoff", type=float, default=10e-3, help="largest standoff of the table [m]")
    a = ap.parse_args()
    rock = yaml.safe_load(pathlib.Path(a.rock).read_text())
    sz, sr = axis_stresses(a.nu, np.linspace(0.005, 4.0, 400))
    print("| joint row | dry: p0 at first failure [MPa] | h_max [mm] | wedged: p0 ~ T [MPa] | h_max [mm] |")
    print("|---|---|---|---|---|")
    for name, c, tp, t in rows(rock):
        p_dry = dry_threshold(c, tp, t, a.confinement, sz, sr)
        dry = "never (> 100 GPa)" if p_dry == math.inf else f"{p_dry / 1e6:.1f}"
        print(f"| {name} | {dry} | {depth(p_dry, a)} | {t / 1e6:.3g} | {depth(t, a)} |")


if __name__ == "__main__":
    main()
