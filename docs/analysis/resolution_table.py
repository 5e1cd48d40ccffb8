#!/usr/bin/python3
"""Run time against error over element size and seeds (issue 9 table (c), issue 11 point 2):
the runs of a sweep over fdem.mesh.h_fine and fdem.granite.seed (e.g.
cases/sidobre-benchmark/resolution-seeds-sweep.yaml), grouped by h_fine.

Per level: seeds, how many ignited (depth above --ignited, default 1 mm: a crater that did not
start has removed a few single tets), depth mean, sample std, min and max, removed volume
mean, cost (mean fdem wall time and tet-steps, model_tets x steps), and the depth error
against the finest level: |mean - mean_finest| with its standard error
sqrt(s^2 / n + s_finest^2 / n_finest), both over the seeds the level shares with the finest
level (the table names them when the finest level lacks some of the level's seeds). A level
is on the Pareto front of (wall time, error) if no other level is as cheap and as accurate
and better in one of them (the finest level, the reference, has error 0).

Usage: docs/analysis/resolution_table.py SWEEP_DIR [--ignited 1e-3] [--default H]
SWEEP_DIR holds one `jetgroove run` directory per variant (fdem/manifest.yaml and
fdem/crater.yaml are read; runs without crater.yaml are listed as failed). --default marks
the case's default level [m]. Reads SI units; prints mm, mm3, s.
"""
import argparse
import math
import pathlib

import yaml


def read_runs(sweep_dir):
    runs, failed = [], []
    for run in sorted(pathlib.Path(sweep_dir).iterdir()):
        manifest = run / "fdem" / "manifest.yaml"
        crater = run / "fdem" / "crater.yaml"
        if not (run / "fdem").is_dir():
            continue
        if not manifest.exists() or not crater.exists():
            failed.append(run.name)
            continue
        m = yaml.safe_load(manifest.read_text())
        cfg = yaml.safe_load(m["config"])
        c = yaml.safe_load(crater.read_text())
        runs.append({
            "name": run.name,
            "h": float(cfg["fdem"]["mesh"]["h_fine"]),
            "seed": int(cfg["fdem"]["granite"]["seed"]),
            "depth": float(c["max_depth_m"]),
            "volume": float(c["removed_volume_m3"]),
            "wall": float(m["timings_s"]["total"]),
            "tet_steps": float(m["notes"]["model_tets"]) * float(m["notes"]["steps"]),
        })
    return runs, failed


def mean_std(xs):
    mean = sum(xs) / len(xs)
    var = sum((x - mean) ** 2 for x in xs) / max(1, len(xs) - 1)
    return mean, math.sqrt(var)


def levels(runs, ignited):
    out = []
    for h in sorted({r["h"] for r in runs}, reverse=True):
        rs = [r for r in runs if r["h"] == h]
        depth_mean, depth_std = mean_std([r["depth"] for r in rs])
        out.append({
            "h": h, "n": len(rs), "seeds": sorted(r["seed"] for r in rs),
            "ignited": sum(r["depth"] > ignited for r in rs),
            "depth_mean": depth_mean, "depth_std": depth_std,
            "depth_min": min(r["depth"] for r in rs), "depth_max": max(r["depth"] for r in rs),
            "volume_mean": mean_std([r["volume"] for r in rs])[0],
            "wall_mean": mean_std([r["wall"] for r in rs])[0],
            "tet_steps_mean": mean_std([r["tet_steps"] for r in rs])[0],
        })
    ref = out[-1]  # the finest level
    for lv in out:
        # Over the seeds this level shares with the finest one: a seed missing from either would
        # otherwise count as a change of element size.
        common = sorted(set(lv["seeds"]) & set(ref["seeds"]))
        if not common:
            raise SystemExit(f"h_fine {lv['h']:g} m: no seed in common with the finest level "
                             f"(seeds {lv['seeds']} against {ref['seeds']})")
        mine = [r["depth"] for r in runs if r["h"] == lv["h"] and r["seed"] in common]
        theirs = [r["depth"] for r in runs if r["h"] == ref["h"] and r["seed"] in common]
        (m, s), (mf, sf) = mean_std(mine), mean_std(theirs)
        lv["compared_seeds"] = common
        lv["error"] = abs(m - mf)
        lv["error_se"] = 0.0 if lv is ref else math.sqrt(s ** 2 / len(mine) + sf ** 2 / len(theirs))
    for lv in out:
        lv["pareto"] = not any(
            o is not lv and o["wall_mean"] <= lv["wall_mean"] and o["error"] <= lv["error"]
            and (o["wall_mean"] < lv["wall_mean"] or o["error"] < lv["error"]) for o in out)
    return out


def table(lvs, default=None):
    rows = ["| h_fine [mm] | seeds | ignited | depth mean +- std [mm] | min-max [mm] | volume mean [mm3] "
            "| fdem wall mean [s] | tet-steps mean | error vs finest [mm] | Pareto front |",
            "|---|---|---|---|---|---|---|---|---|---|"]
    for lv in lvs:
        h = f"{lv['h'] * 1e3:g}" + (" (default)" if default is not None and abs(lv["h"] - default) < 1e-12 else "")
        err = "reference" if lv is lvs[-1] else f"{lv['error'] * 1e3:.2f} +- {lv['error_se'] * 1e3:.2f}"
        if lv is not lvs[-1] and lv["compared_seeds"] != lv["seeds"]:
            err += " (seed" + ("s " if len(lv["compared_seeds"]) > 1 else " ") + ", ".join(map(str, lv["compared_seeds"])) + ")"
        rows.append(f"| {h} | {lv['n']} | {lv['ignited']} | {lv['depth_mean'] * 1e3:.2f} +- {lv['depth_std'] * 1e3:.2f} "
                    f"| {lv['depth_min'] * 1e3:.2f}-{lv['depth_max'] * 1e3:.2f} | {lv['volume_mean'] * 1e9:.2f} "
                    f"| {lv['wall_mean']:.0f} | {lv['tet_steps_mean']:.3g} | {err} | {'yes' if lv['pareto'] else 'no'} |")
    return "\n".join(rows)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("sweep_dir")
    ap.add_argument("--ignited", type=float, default=1e-3, help="depth above which a crater counts as started [m]")
    ap.add_argument("--default", type=float, help="the case's default h_fine [m]")
    a = ap.parse_args()
    runs, failed = read_runs(a.sweep_dir)
    if not runs:
        raise SystemExit(f"{a.sweep_dir}: no run directory with fdem/manifest.yaml and fdem/crater.yaml")
    print(table(levels(runs, a.ignited), a.default))
    print()
    print("per run: h_fine [mm] | seed | depth [mm] | volume [mm3] | fdem wall [s]")
    for r in sorted(runs, key=lambda r: (-r["h"], r["seed"])):
        print(f"  {r['h'] * 1e3:g} | {r['seed']} | {r['depth'] * 1e3:.3f} | {r['volume'] * 1e9:.2f} | {r['wall']:.0f}")
    if failed:
        print("failed or unfinished (no crater.yaml or manifest.yaml): " + ", ".join(failed))


if __name__ == "__main__":
    main()
