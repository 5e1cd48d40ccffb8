#!/usr/bin/python3
"""Filling-limited drilling law fitted to FDEM runs with finite crack filling (docs/validation.md,
"Finite crack filling"), and its extrapolation to the experiments' jetting time.

With fdem.fracture.fill_aperture w0 a crack hop of length L fills in 12 mu L^2 / (w0^2 dp), so
if the filling, not the rock's mechanics, sets the pace, the crater floor advances at
    dh/dt = K p(h),   K = g w0^2 / (12 mu L)   (g: hops per unit depth, geometry only)
with p(h) = p_core min(1, (x_c / (S + h))^n) the coupling stage's standoff law. Integrating,
t = t0 + F(h) / K with F(h) = int_0^h dh' / p(h'): a straight line in F(h) per run. The test of
the law: K / w0^2 is the same for every w0 (runs otherwise alike), and so is t0 scaled as
a + b / w0^2 (the onset is filling-limited too; a from the setting run at several w0). The extrapolation: the w0 for which the law gives
a depth in [h_lo, h_hi] after t_exp of jetting.

Usage: docs/analysis/filling_rate_law.py RUN_DIR... [--min-depth 1e-3] [--max-depth M]
       [--t-exp 0.2] [--depth-range 2e-3 6e-3] [--onset-offset A] [--w0 W] [--plot PNG]
       [--impact-time T]
Rows are fitted from min-depth (the first removals are single tets) to max-depth (default: the
fracturable zone's floor less two elements, where the zone, not the rock, sets the depth). A run
whose crater never gets deeper than min-depth is not fitted: it does not drill, and counts as
depth 0 in the extrapolation. --onset-offset gives a instead of fitting it (for runs without a
w0 series); --w0 prints every run's extrapolated depth at that aperture.
--impact-time T (runs with a water-hammer spike, coupling.time.spike_peak): the crater the spike
blasts by T is mechanical, not filling-limited, so its depth h_s (the deepest row up to T) is kept
at any w0; the law is fitted on the rows after T deeper than max(min-depth, h_s), and extrapolated
from h_s at the fitted line's time there, with K scaled by w0^2 and no filling delay before it
(the spike leaves the cracks around its crater open, wider than w0).
Each RUN_DIR is a `jetgroove run` directory (fdem/manifest.yaml, fdem/crater.csv and
coupling/manifest.yaml are read). Reads SI units; prints mm, us, um.
"""
import argparse
import csv
import math
import pathlib
import re

import numpy as np
import yaml


def read_run(run_dir, min_depth, max_depth, impact_time=None):
    run = pathlib.Path(run_dir)
    manifest = yaml.safe_load((run / "fdem" / "manifest.yaml").read_text())
    cfg = yaml.safe_load(manifest["config"])  # the resolved case, as a YAML text
    w0 = float(cfg["fdem"]["fracture"]["fill_aperture"])
    mu = float(cfg["fdem"]["fracture"]["fill_viscosity"])
    standoff = float(cfg["coupling"]["standoff"])
    zone = cfg["fdem"]["mesh"]["fracturable"]  # [xmin, ymin, zmin, xmax, ymax, zmax], surface z = 0
    if max_depth is None:  # within two elements of the zone floor the depth is the zone's
        max_depth = -float(zone[2]) - 2.0 * float(cfg["fdem"]["mesh"]["h_fine"])
    if w0 <= 0:
        raise SystemExit(f"{run}/fdem/manifest.yaml: fdem.fracture.fill_aperture is 0 (instant wetting): "
                         "the law needs finite filling")
    coupling = (run / "coupling" / "manifest.yaml").read_text()
    m = re.search(r"p_core = ([0-9.eE+-]+) Pa, x_c = ([0-9.eE+-]+) m, n = ([0-9.eE+-]+)", coupling)
    if not m:
        raise SystemExit(f"{run}/coupling/manifest.yaml: no decay_law line (expected 'p_core = .. Pa, x_c = .. m, n = ..')")
    p_core, x_c, n = map(float, m.groups())
    t, h, deepest, end, h_s = [], [], 0.0, 0.0, 0.0
    with open(run / "fdem" / "crater.csv") as f:
        for row in csv.DictReader(f):
            ti, hi = float(row["time_s"]), float(row["max_depth_m"])
            deepest, end = max(deepest, hi), ti
            if impact_time is not None and ti <= impact_time:
                h_s = max(h_s, hi)  # the spike's crater
            elif max(min_depth, h_s) <= hi <= max_depth and (impact_time is None or hi > h_s):
                t.append(ti)
                h.append(hi)
    drills = deepest >= min_depth
    if drills and len(t) < 3:
        raise SystemExit(f"{run}/fdem/crater.csv: fewer than 3 rows with depth in [{min_depth}, {max_depth}] m")
    granite = cfg["fdem"]["granite"]
    setting = (granite["seed"], granite["defect_intensity"], granite["jet_target"]["location"])
    return dict(name=run.name, w0=w0, mu=mu, S=standoff, p_core=p_core, x_c=x_c, n=n, setting=setting,
                t=np.array(t), h=np.array(h), drills=drills, deepest=deepest, end=end,
                impact=impact_time is not None, h_s=h_s)


def F(h, r):
    """int_0^h dh' / p(h') [m / Pa], p the standoff law (flat p_core until S + h = x_c)."""
    S, xc, n, p = r["S"], r["x_c"], r["n"], r["p_core"]
    h1 = np.clip(xc - S, 0.0, None)  # depth where the decay starts
    flat = np.minimum(h, h1) / p
    s = np.maximum(S + h, S + h1)
    decay = (s ** (n + 1) - (S + h1) ** (n + 1)) / ((n + 1) * p * xc ** n)
    return flat + decay


def depth_at(t, K, t0, r):
    """Inverse of t = t0 + F(h)/K by bisection [m]."""
    if t <= t0:
        return 0.0
    lo, hi = 0.0, 1.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if t0 + F(mid, r) / K < t else (lo, mid)
    return lo


def fit(runs):
    """Per run: K and t0 of t = t0 + F(h)/K (least squares), and its rms depth misfit."""
    print("run | w0 [um] | rows | K [m/(Pa s)] | K / w0^2 [1/(Pa s m)] | t0 [us] | rms depth misfit [mm]")
    for r in runs:
        if not r["drills"]:
            print(f"{r['name']} | {r['w0'] * 1e6:.3g} | 0 | - | - | - | - (deepest {r['deepest'] * 1e3:.2f} mm "
                  f"by {r['end'] * 1e6:.1f} us: does not drill)")
            continue
        x = F(r["h"], r)
        slope, t0 = np.polyfit(x, r["t"], 1)
        r["K"], r["t0"] = 1.0 / slope, t0
        misfit = [depth_at(ti, r["K"], t0, r) - hi for ti, hi in zip(r["t"], r["h"])]
        print(f"{r['name']} | {r['w0'] * 1e6:.3g} | {len(x)} | {r['K']:.4g} | {r['K'] / r['w0'] ** 2:.4g} | "
              f"{t0 * 1e6:.1f} | {1e3 * math.sqrt(np.mean(np.square(misfit))):.3f}")
    g = np.array([r["K"] / r["w0"] ** 2 for r in runs if r["drills"]])
    print(f"K / w0^2: mean {g.mean():.4g}, max/min {g.max() / g.min():.3f}")


def onset_law(runs, offset=None):
    """t0 = a + b_run / w0^2. a (the delay that does not scale with the filling) is fitted on one
    setting's w0 series: the runs sharing seed, DI and jet target with the most distinct w0, so
    the scatter between seeds does not leak into it (0 if no setting has two w0). b per run from
    its own t0, floored at 0 (a slower filling cannot start a crater earlier) [s, m^2 s]. With
    offset, a is that value and not fitted."""
    drilling = [r for r in runs if r["drills"] and not r["impact"]]
    if not drilling:
        print("onset: not used (every run starts from its spike's crater, --impact-time)")
        return 0.0
    groups = {}
    for r in drilling:
        groups.setdefault(r["setting"], []).append(r)
    series = max(groups.values(), key=lambda g: len({r["w0"] for r in g}))
    a, b = 0.0, 0.0
    if offset is not None:
        a = offset
        source = "a given by --onset-offset, b per run"
    else:
        if len({r["w0"] for r in series}) > 1:
            b, a = np.polyfit([1.0 / r["w0"] ** 2 for r in series], [r["t0"] for r in series], 1)
        seed, di, target = series[0]["setting"]
        source = f"b {b:.4g} m^2 s: fit over the {len(series)} runs of seed {seed}, DI {di}, {target}"
    for r in drilling:
        r["b"] = max(0.0, (r["t0"] - a) * r["w0"] ** 2)
    floored = [r["name"] for r in drilling if r["t0"] < a and not r["impact"]]
    print(f"onset: t0 = {a * 1e6:.1f} us + b / w0^2 ({source}); b floored at 0 for: {', '.join(floored) or 'none'}")
    return a


def extrapolated_depth(r, a, t_exp, w0):
    """Depth of run r after t_exp with aperture w0 (its K and onset scaled with w0^2; 0 if the run
    does not drill) [m]."""
    if not r["drills"]:
        return 0.0
    K = r["K"] / r["w0"] ** 2 * w0 ** 2
    if r["impact"]:  # from the spike's crater h_s at the fitted time there, no filling delay
        t_s = r["t0"] + F(r["h_s"], r) / r["K"]
        return max(r["h_s"], depth_at(t_exp, K, t_s - F(r["h_s"], r) / K, r))
    return depth_at(t_exp, K, a + r["b"] / w0 ** 2, r)


def extrapolate(runs, a, t_exp, depth_range):
    """Depth after t_exp per run for a grid of w0 (K and the onset scaled with w0^2) [m];
    prints every 10th row and the w0 intervals that put the mean, and every run, in range."""
    print(f"extrapolation to {t_exp:g} s, each run with its own K / w0^2 and onset: depth [mm] mean (min-max)")
    grid = np.geomspace(0.01e-6, 0.2e-6, 261)
    inside_mean, inside_all = [], []
    for i, w0 in enumerate(grid):
        d = np.array([extrapolated_depth(r, a, t_exp, w0) for r in runs])
        if depth_range[0] <= d.mean() <= depth_range[1]:
            inside_mean.append(w0)
        if d.min() >= depth_range[0] and d.max() <= depth_range[1]:
            inside_all.append(w0)
        if i % 10 == 0:
            print(f"  w0 {w0 * 1e6:.4f} um: {d.mean() * 1e3:.2f} ({d.min() * 1e3:.2f}-{d.max() * 1e3:.2f})")
    for what, w in (("the mean", inside_mean), ("every run", inside_all)):
        span = f"w0 {w[0] * 1e6:.4f}-{w[-1] * 1e6:.4f} um" if w else "no w0 of the grid"
        print(f"{what} inside [{depth_range[0] * 1e3:g}, {depth_range[1] * 1e3:g}] mm: {span}")


def per_run(runs, a, t_exp, w0):
    """Every run's extrapolated depth after t_exp at aperture w0."""
    print(f"depth after {t_exp:g} s at w0 {w0 * 1e6:.4g} um, per run: seed | DI | target | depth [mm]")
    for r in runs:
        seed, di, target = r["setting"]
        print(f"  {seed} | {di} | {target} | {extrapolated_depth(r, a, t_exp, w0) * 1e3:.2f}"
              + ("" if r["drills"] else " (does not drill)"))


def plot(runs, a, path):
    """Depth vs time with the fitted law (left) and vs the filling-scaled time (right)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10, 4))
    for r in (r for r in runs if r["drills"]):
        label = f"{r['name']} (w0 {r['w0'] * 1e6:.3g} um)"
        line, = ax1.plot(r["t"] * 1e6, r["h"] * 1e3, ".", ms=3, label=label)
        tt = np.linspace(r["t0"], r["t"].max(), 100)
        ax1.plot(tt * 1e6, [depth_at(t, r["K"], r["t0"], r) * 1e3 for t in tt], "-", color=line.get_color(), lw=1)
        ax2.plot((r["t"] - a) * r["w0"] ** 2 * 1e18, r["h"] * 1e3, ".", ms=3, color=line.get_color(), label=label)
    ax1.set(xlabel="jet time t [us]", ylabel="max crater depth [mm]", title="FDEM (dots) and fitted law (lines)")
    ax2.set(xlabel="(t - a) w0^2 [um^2 us]", ylabel="max crater depth [mm]", title="filling-scaled time")
    ax1.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    print(f"plot written to {path}")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--min-depth", type=float, default=1e-3, help="fit rows deeper than this [m]")
    ap.add_argument("--max-depth", type=float, default=None,
                    help="fit rows up to this depth [m] (default: the zone floor less 2 h_fine)")
    ap.add_argument("--t-exp", type=float, default=0.2, help="the experiments' jetting time [s]")
    ap.add_argument("--depth-range", type=float, nargs=2, default=[2e-3, 6e-3], help="target depths [m]")
    ap.add_argument("--onset-offset", type=float, default=None,
                    help="onset offset a [s] to use instead of fitting it on a w0 series")
    ap.add_argument("--w0", type=float, default=None, help="print every run's depth after t-exp at this w0 [m]")
    ap.add_argument("--plot", help="write the depth-time figure to this PNG")
    ap.add_argument("--impact-time", type=float, default=None,
                    help="runs with a water-hammer spike: the crater by this time [s] is kept at any w0")
    args = ap.parse_args()
    runs = [read_run(d, args.min_depth, args.max_depth, args.impact_time) for d in args.runs]
    if not any(r["drills"] for r in runs):
        raise SystemExit(f"no run drills deeper than {args.min_depth} m: nothing to fit")
    fit(runs)
    a = onset_law(runs, args.onset_offset)
    extrapolate(runs, a, args.t_exp, args.depth_range)
    if args.w0 is not None:
        per_run(runs, a, args.t_exp, args.w0)
    if args.plot:
        plot(runs, a, args.plot)


if __name__ == "__main__":
    main()
