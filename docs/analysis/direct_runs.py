#!/usr/bin/python3
"""Craters jetted for the experiments' whole time (issue 11 points 1 and 2; docs/validation.md,
"The fast forward, and seed 1 jetted for the whole 0.2 s"): one row per run of a sweep such as
cases/sidobre-deep-zone/spike-targets-direct-sweep.yaml.

Per run: seed, jet target, DI, the first removal (the first crater.csv row with a removed tet),
the depth at half the run's end time and at its end (the last doubling of simulated time,
point 2), width, removed volume and fragments, broken joints and how many of them are flaws,
steps, fast-forward jumps, the fdem wall time (the manifest's total; a resumed run's manifest
written before 3517386 counts only its last invocation, marked *), the largest energy-audit
residual and the binary's git revision (a run reproduces bitwise on binaries of the same fdem
code; across others as a sample, docs/validation.md). Then: how many runs end inside [lo, hi]
with fragments removed (point 1), with the depths' range, mean and standard deviation, per run
the largest rise of its depth within 5 us after the first 0.1 ms (a burst, against the
filling-limited drilling the predicted bounds assume), and, per seed and target run at several
DI, each DI's removed volume and broken joints against the reference DI's, with their range per
DI (point 1's second part).

With --plot PNG: depth against time of every finished run, the range shaded.
With --keep DIR: each finished run's fdem/crater.csv, crater.yaml and manifest.yaml copied to
DIR/<sweep>/<run>/fdem/ (a few hundred kB a run), and its coupling/manifest.yaml (the standoff
law docs/analysis/filling_rate_law.py reads) to DIR/<sweep>/<run>/coupling/, which this script
and that one read as they read a run directory: the results outlive the machine's run
directories (docs/data/, committed). Beside them progress.csv, the run's progress from its
run.log (simulated time, step, fdem wall time summed over the invocations that led to the
result, broken joints, removed fragments), so that a run's cost up to an intermediate time can
be read back too.

Usage: docs/analysis/direct_runs.py RUN_OR_SWEEP_DIR... [--range 2e-3 6e-3] [--reference-di 0.3] [--plot PNG]
                                   [--keep DIR]
A directory holding fdem/ is a run; any other is a sweep whose subdirectories are runs (those
without fdem/crater.yaml are listed as unfinished and not counted). Reads SI units; prints ms,
mm, mm3, min.
"""
import argparse
import csv
import pathlib
import re
import shutil
import statistics

import yaml


KEPT = ("crater.csv", "crater.yaml", "manifest.yaml")  # all that read_run reads


PROGRESS_LINE = re.compile(r"INFO  fdem: t (\S+) s .*\bstep (\d+) .*\bbroken (\d+) .*\bremoved fragments (\d+) .*\bwall (\S+) s")
RESUMED_LINE = re.compile(r"INFO  fdem: resumed from .*\(step (\d+),")


def progress(log_lines):
    """(t [s], step, wall [s], broken joints, removed fragments) of each progress line of a run.log
    that the result descends from. The log is appended by every invocation: a resumed one starts
    at its checkpoint's step (rows past it, from the interrupted invocation, are dropped; its wall
    time continues from the last row kept); an invocation that restarts from scratch (wall time
    falls without a resume) discards everything before it."""
    rows, offset, last_wall = [], 0.0, 0.0
    for line in log_lines:
        m = RESUMED_LINE.search(line)
        if m:
            rows = [r for r in rows if r[1] <= int(m.group(1))]
            offset, last_wall = (rows[-1][2] if rows else 0.0), 0.0
            continue
        m = PROGRESS_LINE.search(line)
        if not m:
            continue
        wall = float(m.group(5))
        if wall < last_wall:
            rows, offset = [], 0.0
        last_wall = wall
        rows.append((float(m.group(1)), int(m.group(2)), offset + wall, int(m.group(3)), int(m.group(4))))
    return rows


def keep(run, dest_run):
    """Copy KEPT to dest_run/fdem with progress.csv (from run.log, when there is one), and
    coupling/manifest.yaml (when there is one) to dest_run/coupling."""
    dest = dest_run / "fdem"
    dest.mkdir(parents=True, exist_ok=True)
    for f in KEPT:
        shutil.copy2(run / "fdem" / f, dest / f)
    coupling = run / "coupling" / "manifest.yaml"
    if coupling.exists():
        (dest_run / "coupling").mkdir(exist_ok=True)
        shutil.copy2(coupling, dest_run / "coupling" / "manifest.yaml")
    log = run / "run.log"
    if log.exists():
        with open(log, errors="replace") as f:
            rows = progress(f)
        with open(dest / "progress.csv", "w") as f:
            f.write("time_s,step,wall_s,broken_joints,removed_fragments\n")
            f.writelines(f"{t:.6g},{step},{wall:.1f},{broken},{frags}\n" for t, step, wall, broken, frags in rows)


def run_dirs(paths):
    for p in map(pathlib.Path, paths):
        if (p / "fdem").is_dir():
            yield p
        else:
            yield from sorted(d for d in p.iterdir() if (d / "fdem").is_dir())


def read_run(run):
    fdem = run / "fdem"
    if not (fdem / "crater.yaml").exists() or not (fdem / "manifest.yaml").exists():
        return None
    m = yaml.safe_load((fdem / "manifest.yaml").read_text())
    cfg = yaml.safe_load(m["config"])
    c = yaml.safe_load((fdem / "crater.yaml").read_text())
    notes = m.get("notes", {})
    rows = []
    with open(fdem / "crater.csv") as f:
        for row in csv.DictReader(f):
            rows.append((float(row["time_s"]), float(row["max_depth_m"]), int(row["removed_tets"])))
    end = float(c["end_time_s"])
    half = [h for t, h, _ in rows if t <= 0.5 * end]
    first = next((t for t, _, n in rows if n > 0), None)
    granite = cfg["fdem"]["granite"]
    return {
        "name": run.name,
        "seed": int(granite["seed"]),
        "target": granite["jet_target"]["location"],
        "di": float(granite["defect_intensity"]),
        "first_removal": first,
        "depth_half": half[-1] if half else 0.0,
        "depth": float(c["max_depth_m"]),
        "end": end,
        "width": float(c["width_m"]),
        "volume": float(c["removed_volume_m3"]),
        "fragments": int(c["removed_fragments"]),
        "broken": int(c["broken_joints"]),
        "flaws": int(c["broken_flaw"]) if "broken_flaw" in c else None,
        "steps": int(float(notes.get("steps", 0))),
        "jumps": int(float(notes.get("fast_forward_jumps", 0))),
        "wall": float(m["timings_s"]["total"]),
        "wall_last_only": "resumed_from_step" in notes and "this_invocation" not in m["timings_s"],
        "rows": rows,
        "residual": float(notes.get("max_relative_energy_residual", "nan")),
        "binary": str(m.get("versions", {}).get("git_revision", "?")),
    }


def table(runs):
    out = ["| seed | target | DI | first removal [ms] | depth at end / 2 [mm] | depth [mm] | end [s] | width [mm] "
           "| volume [mm3] | fragments | broken joints | of them flaws | steps | jumps | fdem wall [min] | max residual | binary |",
           "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in runs:
        first = "none" if r["first_removal"] is None else f"{r['first_removal'] * 1e3:.4g}"
        out.append(f"| {r['seed']} | {r['target']} | {r['di']:.2f} | {first} | {r['depth_half'] * 1e3:.2f} | "
                   f"{r['depth'] * 1e3:.2f} | {r['end']:.4g} | {r['width'] * 1e3:.2f} | {r['volume'] * 1e9:.2f} | "
                   f"{r['fragments']} | {r['broken']} | {'?' if r['flaws'] is None else r['flaws']} | {r['steps']} | {r['jumps']} | {r['wall'] / 60:.0f}{'*' if r['wall_last_only'] else ''} | "
                   f"{r['residual'] * 100:.2f} % | {r['binary']} |")
    if any(r["wall_last_only"] for r in runs):
        out.append("\n\\* the last invocation of a resumed run only (manifest written before 3517386)")
    return "\n".join(out)


def largest_rise(rows, window=5e-6, after=1e-4):
    """The largest rise of the depth within `window` [s] of simulated time, from `after` [s] on (past
    the spike's crater, drilling only): (rise [m], depth before, depth after [m], removed tets
    gained, time the rise ended [s]), or None if the run ends before after + window. The depth
    before is that of the last row at or before the window's start."""
    best, j = None, 0
    for t, h, n in rows:
        if t - window < after:
            continue
        while j + 1 < len(rows) and rows[j + 1][0] <= t - window:
            j += 1
        rise = h - rows[j][1]
        if best is None or rise > best[0]:
            best = (rise, rows[j][1], h, n - rows[j][2], t)
    return best


def depth_stats(runs):
    """(smallest, largest, mean, sample standard deviation) of the runs' depths [m]; the deviation
    is 0 for a single run."""
    d = [r["depth"] for r in runs]
    return min(d), max(d), statistics.mean(d), statistics.stdev(d) if len(d) > 1 else 0.0


def inside(runs, lo, hi):
    """Runs ending inside [lo, hi] with fragments removed."""
    return [r for r in runs if lo <= r["depth"] <= hi and r["fragments"] > 0]


def di_pairs(runs, reference):
    """(seed, target, DI, volume / the reference DI's volume, broken joints / the reference DI's)
    for each run with a reference partner."""
    ref = {(r["seed"], r["target"]): r for r in runs if abs(r["di"] - reference) < 1e-9}
    pairs = []
    for r in runs:
        p = ref.get((r["seed"], r["target"]))
        if abs(r["di"] - reference) >= 1e-9 and p and p["volume"] > 0 and p["broken"] > 0:
            pairs.append((r["seed"], r["target"], r["di"], r["volume"] / p["volume"], r["broken"] / p["broken"]))
    return pairs


def plot(runs, lo, hi, path):
    """Depth against time of every run, one panel per DI, colour by seed, line style by target,
    the target range shaded."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    dis = sorted({r["di"] for r in runs}, reverse=True)
    seeds = sorted({r["seed"] for r in runs})
    styles = dict(zip(sorted({r["target"] for r in runs}), ["-", "--", ":", "-."] * 4))
    fig, axes = plt.subplots(1, len(dis), figsize=(6.5 * len(dis), 4.5), sharey=True, squeeze=False)
    for ax, di in zip(axes[0], dis):
        ax.axhspan(lo * 1e3, hi * 1e3, color="0.9", label=f"target {lo * 1e3:g}-{hi * 1e3:g} mm")
        for r in (r for r in runs if r["di"] == di):
            ax.step([t for t, _, _ in r["rows"]], [h * 1e3 for _, h, _ in r["rows"]], where="post", lw=1,
                    color=f"C{seeds.index(r['seed']) % 10}", ls=styles[r["target"]],
                    label=f"seed {r['seed']} {r['target'].replace('_', ' ')}")
        ax.set(xlabel="jet time [s]", title=f"DI {di:.2f}")
        ax.legend(fontsize=6, loc="upper left", ncol=2)
    axes[0][0].set_ylabel("max crater depth [mm]")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    print(f"plot written to {path}")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("paths", nargs="+")
    ap.add_argument("--range", nargs=2, type=float, default=[2e-3, 6e-3], metavar=("LO", "HI"))
    ap.add_argument("--reference-di", type=float, default=0.3)
    ap.add_argument("--plot", help="write depth against time of every finished run to this PNG")
    ap.add_argument("--keep", help="copy each finished run's crater and manifest files under this directory")
    a = ap.parse_args()
    runs, unfinished = [], []
    for d in run_dirs(a.paths):
        r = read_run(d)
        if r is None:
            unfinished.append(d.name)
            continue
        runs.append(r)
        if a.keep:
            keep(d, pathlib.Path(a.keep) / d.parent.name / d.name)
    runs.sort(key=lambda r: (r["seed"], r["target"], r["di"]))
    print(table(runs))
    lo, hi = a.range
    ok = inside(runs, lo, hi)
    print(f"\n{len(ok)} of {len(runs)} finished runs end inside [{lo * 1e3:g}, {hi * 1e3:g}] mm with fragments removed")
    if runs:
        lo_d, hi_d, mean_d, std_d = depth_stats(runs)
        print(f"depth {lo_d * 1e3:.2f}-{hi_d * 1e3:.2f} mm (mean {mean_d * 1e3:.2f}, standard deviation {std_d * 1e3:.2f} mm); "
              f"change over the last doubling of time (end / 2 -> end): "
              + ", ".join(f"{(r['depth'] / r['depth_half'] - 1) * 100:+.0f} %" if r["depth_half"] > 0 else "from 0"
                          for r in runs))
    for r in runs:
        rise = largest_rise(r["rows"])
        if rise:
            print(f"seed {r['seed']} {r['target']} DI {r['di']:.2f}: largest depth rise within 5 us after 0.1 ms "
                  f"{rise[0] * 1e3:.2f} mm ({rise[1] * 1e3:.2f} -> {rise[2] * 1e3:.2f} mm, {rise[3]:+d} removed tets) "
                  f"by {rise[4]:.6g} s")
    pairs = di_pairs(runs, a.reference_di)
    for seed, target, di, volume, broken in pairs:
        print(f"seed {seed} {target}: DI {di:.2f} removes {volume:.2f}x the volume of DI {a.reference_di:.2f} "
              f"and breaks {broken:.2f}x its joints")
    for di in sorted({p[2] for p in pairs}):
        of = [p for p in pairs if p[2] == di]
        print(f"DI {di:.2f} against DI {a.reference_di:.2f} over {len(of)} pair(s): volume "
              f"{min(p[3] for p in of):.2f}-{max(p[3] for p in of):.2f}x, broken joints "
              f"{min(p[4] for p in of):.2f}-{max(p[4] for p in of):.2f}x")
    if a.plot and runs:
        plot(runs, lo, hi, a.plot)
    if unfinished:
        print("unfinished (no fdem/crater.yaml): " + ", ".join(unfinished))


if __name__ == "__main__":
    main()
