#!/usr/bin/python3
"""docs/analysis/direct_runs.py on synthetic run directories: three finished runs (seed 2 at DI
0.30 and 0.20, seed 3 at DI 0.30 with no removal) and one without crater.yaml (unfinished, not
counted). Checked: the first removal (the first crater.csv row with a removed tet), the depth at
half the end time (the last row at or before it), the count inside [2, 6] mm with fragments
removed (the run without removal is out though its depth is inside), the DI volume and
broken-joint ratios against DI 0.30 of the same seed and target, the depths' range, mean and
sample standard deviation, a table row (broken joints and flaws from crater.yaml), the wall
time's mark for a resumed run whose manifest counts only its last invocation, the largest
depth rise within 5 us after 0.1 ms (a burst after a larger spike crater), and that the plot is
written. progress() on a synthetic run.log of three invocations (one restarted from
scratch, then one cut and resumed from a checkpoint older than its last progress line): the rows
the result descends from, the wall time summed over them; keep() writes them to progress.csv and
keeps coupling/manifest.yaml. Tolerance 1e-12 relative: the values are decimals read back."""
import importlib.util
import pathlib
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parents[2]
spec = importlib.util.spec_from_file_location("direct", ROOT / "docs" / "analysis" / "direct_runs.py")
direct = importlib.util.module_from_spec(spec)
spec.loader.exec_module(direct)


def make_run(root, name, seed, di, rows, volume, fragments, finished=True, resumed_old=False, revision=None):
    """rows: (time [s], depth [m], removed tets); the last row is the end."""
    fdem = root / name / "fdem"
    fdem.mkdir(parents=True)
    config = (f"fdem:\n  granite:\n    seed: {seed}\n    defect_intensity: {di}\n"
              "    jet_target: {location: feldspar_center}\n")
    (fdem / "manifest.yaml").write_text(
        "stage: fdem\nconfig: |\n" + "".join("  " + l + "\n" for l in config.splitlines())
        + (f"versions:\n  git_revision: {revision}\n" if revision else "")
        + "timings_s:\n  total: 600\nnotes:\n  steps: 1000\n  fast_forward_jumps: 7\n"
        "  max_relative_energy_residual: 0.002\n" + ("  resumed_from_step: 400\n" if resumed_old else ""))
    (fdem / "crater.csv").write_text("time_s,max_depth_m,removed_tets\n"
                                     + "".join(f"{t},{h},{n}\n" for t, h, n in rows))
    if finished:
        t, h, _ = rows[-1]
        (fdem / "crater.yaml").write_text(f"end_time_s: {t}\nmax_depth_m: {h}\nwidth_m: 0.002\n"
                                          f"removed_volume_m3: {volume}\nremoved_fragments: {fragments}\n"
                                          f"broken_joints: {3 * fragments + 1}\nbroken_flaw: {2 * fragments + 1}\n")


def progress_line(t, step, wall, broken=10, fragments=2):
    return (f"[ {wall + 1:7.1f}s] INFO  fdem: t {t:.4e} s  dt 2.659e-09 s  step {step}  KE 5.6e-04 J  "
            f"broken {broken}  softening 30  removed fragments {fragments} (3 tets)  residual 5.6e-04  wall {wall:.1f} s\n")


LOG = ("[     0.1s] INFO  fdem: contact: candidates free_faces\n"
       + progress_line(1e-6, 100, 10.0) + progress_line(2e-6, 200, 20.0)  # an attempt dropped by a restart
       + "jetgroove: interrupted:\n"
       + progress_line(1e-6, 90, 12.0) + progress_line(2e-6, 180, 22.0) + progress_line(3e-6, 270, 32.0, 11, 3)
       + "jetgroove: interrupted:\n"
       + "[     1.7s] INFO  fdem: resumed from /x/checkpoint_000000000250.h5 (step 250, t = 2.8e-06 s)\n"
       + progress_line(3e-6, 275, 10.0, 11, 3) + progress_line(4e-6, 350, 20.0, 12, 4))
WANT_PROGRESS = [(1e-6, 90, 12.0, 10, 2), (2e-6, 180, 22.0, 10, 2), (3e-6, 275, 32.0, 11, 3), (4e-6, 350, 42.0, 12, 4)]


def close(a, b):
    return abs(a - b) <= 1e-12 * max(abs(a), abs(b), 1e-30)


def main():
    failures = []
    with tempfile.TemporaryDirectory() as tmp:
        root = pathlib.Path(tmp) / "sweep"
        make_run(root, "a", 2, 0.3, [(0.0, 0.0, 0), (0.05, 0.0, 0), (0.1, 1e-3, 3), (0.15, 3e-3, 9), (0.2, 4e-3, 20)],
                 8e-9, 100)
        make_run(root, "b", 2, 0.2, [(0.0, 0.0, 0), (0.08, 0.5e-3, 1), (0.12, 2e-3, 5), (0.2, 2.5e-3, 9)], 2e-9, 30,
                 revision="e93a605")
        make_run(root, "c", 3, 0.3, [(0.0, 0.0, 0), (0.2, 3e-3, 0)], 0.0, 0, resumed_old=True)
        make_run(root, "d", 4, 0.3, [(0.0, 0.0, 0), (0.01, 0.0, 0)], 0.0, 0, finished=False)
        runs, unfinished = [], []
        for d in direct.run_dirs([root]):
            r = direct.read_run(d)
            (unfinished.append(d.name) if r is None else runs.append(r))
        if unfinished != ["d"]:
            failures.append(f"unfinished {unfinished}")
        by = {r["name"]: r for r in runs}
        want = {"a": (0.1, 1e-3, 4e-3), "b": (0.08, 0.5e-3, 2.5e-3), "c": (None, 0.0, 3e-3)}
        for name, (first, half, depth) in want.items():
            r = by[name]
            if (r["first_removal"] is None) != (first is None) or (first is not None and not close(r["first_removal"], first)) \
                    or not close(r["depth_half"], half) or not close(r["depth"], depth):
                failures.append(f"{name}: {r}")
        # depths 4, 2.5 and 3 mm: mean 19/6 mm, sample variance ((5/6)^2 + (2/3)^2 + (1/6)^2) / 2 mm^2
        stats = direct.depth_stats(runs)
        if not all(close(a, b) for a, b in zip(stats, (2.5e-3, 4e-3, 19 / 6 * 1e-3, (7 / 12) ** 0.5 * 1e-3))):
            failures.append(f"depth stats {stats}")
        ok = sorted(r["name"] for r in direct.inside(runs, 2e-3, 6e-3))
        if ok != ["a", "b"]:
            failures.append(f"inside [2, 6] mm with removal: {ok}")
        pairs = direct.di_pairs(runs, 0.3)
        if len(pairs) != 1 or pairs[0][:3] != (2, "feldspar_center", 0.2) or not close(pairs[0][3], 0.25) \
                or not close(pairs[0][4], 91 / 301):  # broken joints 3 x fragments + 1
            failures.append(f"DI pairs {pairs}")
        if "| 2 | feldspar_center | 0.20 | 80 | 0.50 | 2.50 | 0.2 | 2.00 | 2.00 | 30 | 91 | 61 | 1000 | 7 | 10 | 0.20 % | e93a605 |" \
                not in direct.table(runs) or "| 0.20 % | ? |" not in direct.table(runs):  # a manifest without versions
            failures.append("table row of run b:\n" + direct.table(runs))
        marked = [r["name"] for r in runs if r["wall_last_only"]]
        if marked != ["c"] or "| 10* |" not in direct.table(runs):
            failures.append(f"last-invocation wall marks {marked}:\n" + direct.table(runs))
        # A 1.5 mm spike crater at 50 us (before 0.1 ms: not counted), then a burst of 0.9 mm within
        # 4 us at 10 ms (from the depth held since the spike, 1.5 mm, to 2.4 mm, 5 tets), then 0.1 mm.
        burst = [(0.0, 0.0, 0), (5e-5, 1.5e-3, 5), (0.01, 1.6e-3, 6), (0.010002, 1.9e-3, 8), (0.010004, 2.4e-3, 10),
                 (0.02, 2.5e-3, 11)]
        rise = direct.largest_rise(burst)
        if rise is None or not all(close(a, b) for a, b in zip(rise, (0.9e-3, 1.5e-3, 2.4e-3, 5, 0.010004))):
            failures.append(f"largest rise {rise}")
        if direct.largest_rise([(0.0, 0.0, 0), (5e-5, 1e-3, 1)]) is not None:
            failures.append("largest rise of a run ending before 0.1 ms + 5 us")
        got = direct.progress(LOG.splitlines(keepends=True))
        if len(got) != len(WANT_PROGRESS) or not all(close(a, b) for g, w in zip(got, WANT_PROGRESS) for a, b in zip(g, w)):
            failures.append(f"progress {got}")
        (root / "a" / "run.log").write_text(LOG)
        (root / "a" / "coupling").mkdir()
        (root / "a" / "coupling" / "manifest.yaml").write_text("stage: coupling\n")
        kept_run = pathlib.Path(tmp) / "kept"
        direct.keep(root / "a", kept_run)
        if (kept_run / "coupling" / "manifest.yaml").read_text() != "stage: coupling\n":
            failures.append("coupling/manifest.yaml not kept")
        kept = kept_run / "fdem"
        lines = (kept / "progress.csv").read_text().splitlines()
        if lines[0] != "time_s,step,wall_s,broken_joints,removed_fragments" or lines[-1] != "4e-06,350,42.0,12,4" \
                or len(lines) != 1 + len(WANT_PROGRESS) or not (kept / "crater.yaml").exists():
            failures.append("kept progress.csv:\n" + "\n".join(lines))
        png = pathlib.Path(tmp) / "direct.png"
        direct.plot(runs, 2e-3, 6e-3, png)
        if not png.exists() or png.read_bytes()[:8] != b"\x89PNG\r\n\x1a\n":
            failures.append("no PNG written by plot()")
    if failures:
        print("\n".join(failures))
        sys.exit(1)
    print("direct_runs: all checks passed")


if __name__ == "__main__":
    main()
