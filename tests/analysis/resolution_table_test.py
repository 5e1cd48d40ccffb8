#!/usr/bin/python3
"""docs/analysis/resolution_table.py on synthetic sweep directories: three levels x two seeds
whose depths, volumes and costs are chosen so the statistics are exact, plus a run without a
crater.yaml (listed as failed, not counted) and a seed the finest level lacks (counted in its
level, left out of that level's error against the finest). Checked: the per-level mean,
sample std and ignition count, the error against the finest level and its standard error,
and the Pareto flags (a level both slower and less accurate than another is off the front;
the cheapest level and the reference are on it). Tolerance 1e-12 relative: the sums are of a
few decimals."""
import importlib.util
import math
import pathlib
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parents[2]
spec = importlib.util.spec_from_file_location("res", ROOT / "docs" / "analysis" / "resolution_table.py")
res = importlib.util.module_from_spec(spec)
spec.loader.exec_module(res)


def make_run(root, h, seed, depth, wall, tets=1000, steps=100, crater=True):
    run = root / f"h_fine-{h}_seed-{seed}"
    (run / "fdem").mkdir(parents=True)
    config = f"fdem:\n  mesh:\n    h_fine: {h}\n  granite:\n    seed: {seed}\n"
    (run / "fdem" / "manifest.yaml").write_text(
        "stage: fdem\nconfig: |\n" + "".join("  " + l + "\n" for l in config.splitlines())
        + f"timings_s:\n  total: {wall}\nnotes:\n  model_tets: \"{tets}\"\n  steps: \"{steps}\"\n")
    if crater:
        (run / "fdem" / "crater.yaml").write_text(f"max_depth_m: {depth}\nremoved_volume_m3: {depth * 1e-5}\n")


def close(a, b):
    return abs(a - b) <= 1e-12 * max(abs(a), abs(b), 1e-30)


def main():
    failures = []
    with tempfile.TemporaryDirectory() as tmp:
        root = pathlib.Path(tmp)
        # 0.3 mm, the reference and the slowest: 4 and 2 mm (mean 3); 0.5 mm: 4 and 4 mm, the
        # cheapest (error 1 mm); 0.4 mm: 2 mm and no crater, slower than 0.5 and less accurate
        # (error 2 mm), so off the front.
        for h, seed, depth, wall in ((5e-4, 1, 4e-3, 100), (5e-4, 2, 4e-3, 100), (4e-4, 1, 2e-3, 300),
                                     (4e-4, 2, 0.0, 300), (3e-4, 1, 4e-3, 900), (3e-4, 2, 2e-3, 900)):
            make_run(root, h, seed, depth, wall, steps=int(wall))
        make_run(root, 3e-4, 3, 0.0, 10, crater=False)
        # Seed 3 at 0.5 mm has no finished partner at the finest level: the level's statistics
        # count it, its error against the finest level does not (still 1 mm over seeds 1, 2,
        # not |6 - 3| = 3 mm).
        make_run(root, 5e-4, 3, 10e-3, 100, steps=100)
        runs, failed = res.read_runs(root)
        if failed != ["h_fine-0.0003_seed-3"]:
            failures.append(f"failed runs {failed}")
        lv = {round(l["h"] * 1e4): l for l in res.levels(runs, 1e-3)}
        want = {5: (6e-3, math.sqrt(12) * 1e-3, 3, 1e-3), 4: (1e-3, math.sqrt(2) * 1e-3, 1, 2e-3), 3: (3e-3, math.sqrt(2) * 1e-3, 2, 0.0)}
        for k, (mean, std, ignited, err) in want.items():
            l = lv[k]
            if not (close(l["depth_mean"], mean) and close(l["depth_std"], std) and l["ignited"] == ignited
                    and close(l["error"], err)):
                failures.append(f"h {k / 10} mm: {l}")
        # Standard error of 0.4 against 0.3: sqrt(2 / 2 + 2 / 2) mm = 1.414 mm.
        if not close(lv[4]["error_se"], math.sqrt(2) * 1e-3):
            failures.append(f"standard error {lv[4]['error_se']}")
        # 0.5 against 0.3 over seeds 1, 2: sqrt(0 / 2 + 2 / 2) mm = 1 mm.
        if not close(lv[5]["error_se"], 1e-3) or lv[5]["compared_seeds"] != [1, 2]:
            failures.append(f"0.5 mm against the finest level: {lv[5]}")
        if not close(lv[4]["tet_steps_mean"], 1000 * 300):
            failures.append(f"tet-steps {lv[4]['tet_steps_mean']}")
        flags = {k: l["pareto"] for k, l in lv.items()}
        if flags != {5: True, 4: False, 3: True}:
            failures.append(f"Pareto flags {flags}")
        text = res.table(res.levels(runs, 1e-3), default=4e-4)
        if "| 0.4 (default) | 2 | 1 | 1.00 +- 1.41 |" not in text or "| 1.00 +- 1.00 (seeds 1, 2) | yes |" not in text:
            failures.append("table rows:\n" + text)
    if failures:
        print("\n".join(failures))
        sys.exit(1)
    print("resolution_table: all checks passed")


if __name__ == "__main__":
    main()
