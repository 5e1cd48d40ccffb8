#!/usr/bin/python3
"""docs/analysis/filling_rate_law.py on synthetic run directories whose depth histories come
from the law itself, integrated here by RK4 (independent of the script's closed-form F): the
fit must give back K / w0^2 and the onset law t0 = a + b / w0^2, with a taken from the one setting
run at several w0 (a run of another seed with another b must not move it), or given (the same b
must come back); a run that never drills past the fit's minimum depth is not fitted and
extrapolates to depth 0. Tolerance 1e-6 relative: the
RK4 error at 4000 steps over the history is ~1e-12 relative, the linear least squares exact on
exact data, so 1e-6 leaves room only for rounding; a wrong F (checked: the decay exponent off
by 0.1) moves K by 2 %."""
import importlib.util
import pathlib
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parents[2]
spec = importlib.util.spec_from_file_location("law", ROOT / "docs" / "analysis" / "filling_rate_law.py")
law = importlib.util.module_from_spec(spec)
spec.loader.exec_module(law)

P_CORE, X_C, N, S = 218.2e6, 6.88e-3, 2.2, 3e-3
G, A, B = 5.8e4, 18e-6, 1.5e-16  # K / w0^2 [1/(Pa s m)], onset a [s] and b [m^2 s]


def pressure(h):
    return P_CORE * min(1.0, (X_C / (S + h)) ** N)


def history(w0, t_end, b, samples=200, steps=4000, h0=0.0, t0=None):
    """(t, h) rows of dh/dt = K p(h) from h = h0 at t0 (default A + b / w0^2), by RK4."""
    K, t0 = G * w0 ** 2, A + b / w0 ** 2 if t0 is None else t0
    dt = (t_end - t0) / steps
    rows, h, every = [], h0, steps // samples
    for i in range(steps + 1):
        if i % every == 0:
            rows.append((t0 + i * dt, h))
        k1 = K * pressure(h)
        k2 = K * pressure(h + 0.5 * dt * k1)
        k3 = K * pressure(h + 0.5 * dt * k2)
        k4 = K * pressure(h + dt * k3)
        h += dt / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4)
    return rows


def make_run(root, name, w0, t_end, stated_w0=None, seed=1, b=B, rows=None):
    """A run directory (fdem and coupling manifests, crater.csv) of the law at w0 with onset
    b (or the given (t, h) rows); its config states stated_w0 (default w0) as
    fdem.fracture.fill_aperture, and seed."""
    run = root / name
    (run / "fdem").mkdir(parents=True)
    (run / "coupling").mkdir()
    config = (f"coupling:\n  standoff: {S}\nfdem:\n  fracture:\n    fill_aperture: {w0 if stated_w0 is None else stated_w0}\n"
              f"    fill_viscosity: 0.001\n  mesh:\n    fracturable: [-0.004, -0.004, -0.009, 0.004, 0.004, 0]\n"
              f"    h_fine: 6e-04\n  granite:\n    seed: {seed}\n    defect_intensity: 0.3\n"
              f"    jet_target: {{location: feldspar_center}}\n")
    (run / "fdem" / "manifest.yaml").write_text("stage: fdem\nconfig: |\n" + "".join("  " + l + "\n" for l in config.splitlines()))
    (run / "coupling" / "manifest.yaml").write_text(
        f"notes:\n  decay_law: p_core = {P_CORE} Pa, x_c = {X_C} m, n = {N}\n")
    with open(run / "fdem" / "crater.csv", "w") as f:
        f.write("time_s,max_depth_m,width_m\n")
        for t, h in rows or history(w0, t_end, b):
            f.write(f"{t:.17g},{h:.17g},0\n")
    return run


def main():
    failures = []
    with tempfile.TemporaryDirectory() as tmp:
        root = pathlib.Path(tmp)
        runs = [law.read_run(make_run(root, n, w0, t, seed=seed, b=b), 1e-3, None)
                for n, w0, t, seed, b in (("a", 4.24e-6, 80e-6, 1, B), ("b", 3e-6, 150e-6, 1, B),
                                          ("c", 2.12e-6, 300e-6, 1, B), ("d", 3e-6, 150e-6, 2, 2 * B))]
        law.fit(runs)
        a = law.onset_law(runs)
        for r in runs:
            g = r["K"] / r["w0"] ** 2
            if abs(g / G - 1) > 1e-6:
                failures.append(f"{r['name']}: K / w0^2 {g} against {G}")
            b = 2 * B if r["name"] == "d" else B
            if abs(r["b"] / b - 1) > 1e-6:
                failures.append(f"{r['name']}: onset b {r['b']} against {b}")
        if abs(a / A - 1) > 1e-6:
            failures.append(f"onset a {a} against {A}")
        # A given offset: the same a gives back the same b per run.
        for r in runs:
            r["b"] = None
        if law.onset_law(runs, offset=A) != A:
            failures.append("--onset-offset was not used as a")
        for r in runs:
            b = 2 * B if r["name"] == "d" else B
            if abs(r["b"] / b - 1) > 1e-6:
                failures.append(f"{r['name']} with a given: onset b {r['b']} against {b}")
        # A run whose crater stays at one 0.3 mm tet: not fitted, depth 0 after any time.
        still = law.read_run(make_run(root, "still", 3e-6, 100e-6, rows=[(t * 1e-6, 3e-4 if t > 40 else 0.0)
                                                                         for t in range(101)]), 1e-3, None)
        if still["drills"]:
            failures.append("a run never deeper than 0.3 mm counts as drilling")
        both = runs + [still]
        law.fit(both)
        if abs(law.onset_law(both) / A - 1) > 1e-6:
            failures.append("a run that does not drill moved the onset a")
        if law.extrapolated_depth(still, A, 0.2, 0.05e-6) != 0.0:
            failures.append("a run that does not drill extrapolates to a crater")
        # A spike run: 2 mm blasted by 3 us (rows up to it are the impact), then the law from
        # there. Fitted on the later rows only, K / w0^2 comes back; extrapolated to another w0
        # it starts from 2 mm at 3 us with K scaled by w0^2 and no delay: the RK4 integral of the
        # same start at that w0 (tolerance as above); after a short time the spike's crater stays.
        T_S, H_S, W1 = 3e-6, 2e-3, 0.05e-6
        blast = [(t * 1e-7, H_S * t / 30) for t in range(30)]
        spiked = law.read_run(make_run(root, "spike", 3e-6, 100e-6, rows=blast + history(3e-6, 100e-6, 0.0, h0=H_S, t0=T_S)),
                              1e-3, None, impact_time=T_S)
        law.fit([spiked])
        if abs(spiked["K"] / spiked["w0"] ** 2 / G - 1) > 1e-6:
            failures.append(f"spike run: K / w0^2 {spiked['K'] / spiked['w0'] ** 2} against {G}")
        if spiked["h_s"] != H_S:  # the deepest row up to T_S: the law's first, at T_S
            failures.append(f"spike run: spike crater {spiked['h_s']} against {H_S}")
        want = history(W1, 0.2, 0.0, h0=H_S, t0=T_S)[-1][1]
        got = law.extrapolated_depth(spiked, law.onset_law([spiked]), 0.2, W1)
        if abs(got / want - 1) > 1e-6:
            failures.append(f"spike run extrapolated to w0 {W1}: {got} against {want}")
        if law.extrapolated_depth(spiked, 0.0, 1e-6, W1) != H_S:
            failures.append("spike run: the spike's crater is not kept before the drilling resumes")
        bad = make_run(root, "instant", 3e-6, 100e-6, stated_w0=0.0)
        try:
            law.read_run(bad, 1e-3, None)
            failures.append("fill_aperture 0 was accepted")
        except SystemExit as e:
            if "fill_aperture is 0" not in str(e):
                failures.append(f"fill_aperture 0: unexpected message {e}")
    for f in failures:
        print("FAIL:", f)
    print(f"{len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
