"""Why scenarios/full_string_stick_slip.toml was not step-converged, and that Newton coupling is.

Runs the shipped scenario through the CLI with its [simulation] replaced (method, step, stop)
and measures:

1. Explicit Gauss-Seidel (foh and zoh) at several steps: when the period-2 (Nyquist) oscillation
   of the bit speed starts (first |w1[k+1] - 2 w1[k] + w1[k-1]| > 0.03 rad/s, the criterion of
   tests/seed000_reference/tests/long_run.rs), and the loop gain of the bit <-> tool loop then.
   BitRock is an algebraic law of the tool's outputs: inside the friction band |w1| < omega_eps
   its torque T = -(M_cut + M_fric) sgn_s(w1) acts on the bit as a viscous damper of rate
   c = (M_cut + M_fric) 1.5 (1 - (w1/omega_eps)^2) / omega_eps. Sampled explicitly by the
   co-simulation (the tool steps with the torque of t_k), the bit's speed obeys
   w_{k+1} = w_k - a (held torque), a = h c / J_eff, J_eff = J1 + m1 d^2 (the bit turns against
   its own inertia at the step's time scale: the thread, k1 d^2 = 1000 N m/rad, J1 = 0.05 kg m2,
   is a 141-rad/s mode, far slower than 1/h). zoh: w_{k+1} = (1 - a) w_k, unstable at a > 2;
   foh holds 1.5 T_k - 0.5 T_{k-1} on average over the step: z^2 - (1 - 1.5a) z - 0.5a = 0 has
   the root z = -1 at a = 1. The oscillation starts where a first exceeds the limit.
2. Fixed-point (Jacobi sweeps) at 2e-4 s: each sweep ramps the torque from T_k to the last
   sweep's T_{k+1}, so the sweep map has the gain a/2 and stops contracting where a > 2.
3. Newton coupling (algorithm = "jacobi", iterations = 20, iteration = "newton",
   tolerance = 1e-6, the shipped configuration) at h and h/2 over --stop seconds: no step-to-step
   oscillation, w1 the rate of phi1, and the same trajectory and statistics at h and h/2.

Usage: .venv/bin/python scripts/stickslip_study.py [--stop 60] [--quick | --only-explicit |
       --only-newton]
       (needs dist/fmi2 and target/release/drillcosim; --quick skips the Newton runs. CPU:
       ~2 min for the explicit and fixed-point runs, ~3 min for the 60-s Newton pair; the wall
       time is 2-4x that on the shared 2-core machine).
Writes results/stickslip_study/*.csv and prints the figures.
"""

import argparse
import subprocess
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
OUT = ROOT / "results" / "stickslip_study"
J_EFF = 0.05 + 15.0 * 1e-3**2  # J1 + m1 d^2 (TwoMassTool defaults), kg m2
OMEGA_EPS = 1.0  # the scenario's bit.omega_eps, rad/s
VARIABLES = ('["chain.omega", "tool.phi1", "tool.w1", "tool.x1", "tool.g", "bit.TOB", '
             '"bit.WOB", "bit.h", "bit.M_cut", "bit.M_fric"]')
METHODS = {
    "gs-foh": 'algorithm = "gauss-seidel"\nextrapolation = "foh"\n',
    "gs-zoh": 'algorithm = "gauss-seidel"\nextrapolation = "zoh"\n',
    "fixed-point": 'algorithm = "jacobi"\nextrapolation = "foh"\niterations = 20\n'
                   'iteration = "fixed-point"\ntolerance = 1e-6\n',
    "newton": 'algorithm = "jacobi"\nextrapolation = "foh"\niterations = 20\n'
              'iteration = "newton"\ntolerance = 1e-6\n',
}


def run(method, h, stop, every=1):
    """Runs the scenario with `method` at step h to `stop`; returns (columns, CLI message)."""
    src = (ROOT / "scenarios" / "full_string_stick_slip.toml").read_text()
    src = src.replace('"../dist/', f'"{ROOT}/dist/')
    a = src.index("[simulation]")
    b = src.index("\n[", a + 1)
    src = src[:a] + f"[simulation]\nstop = {stop}\nstep = {h}\n" + METHODS[method] + src[b:]
    csv = OUT / f"{method}_{h:g}_{stop:g}.csv"
    a = src.index("[output]")
    src = src[:a] + f'[output]\nfile = "{csv}"\nevery = {every}\nvariables = {VARIABLES}\n'
    toml = csv.with_suffix(".toml")
    toml.write_text(src)
    p = subprocess.run([str(ROOT / "target/release/drillcosim"), "run", "-q", str(toml)],
                       capture_output=True, text=True)
    msg = (p.stdout + p.stderr).strip()
    hdr = csv.read_text().split("\n", 1)[0].split(",")
    d = np.loadtxt(csv, delimiter=",", skiprows=1, ndmin=2)
    return {k.split(" ")[0]: d[:, i] for i, k in enumerate(hdr)}, msg


def loop_gain(c, h):
    """a = h c / J_eff of the bit's friction band, per row (0 outside the band)."""
    y = np.clip(c["tool.w1"] / OMEGA_EPS, -1.0, 1.0)
    rate = (c["bit.M_cut"] + c["bit.M_fric"]) * 1.5 * (1.0 - y * y) / OMEGA_EPS
    return h * rate / J_EFF


def onset(c):
    """Time of the first second difference of w1 over 0.03 rad/s (None if none)."""
    w = c["tool.w1"]
    dd = np.abs(w[2:] - 2.0 * w[1:-1] + w[:-2])
    k = np.nonzero(dd > 0.03)[0]
    return (c["time"][k[0] + 1], dd.max()) if len(k) else (None, dd.max())


def explicit(quick):
    print("## 1. explicit Gauss-Seidel: onset of the period-2 oscillation vs the loop gain")
    print("| method | h [s] | onset [s] | max a before onset | a limit | TOB at onset [N m] |")
    print("|---|---|---|---|---|---|")
    cases = [("gs-foh", 2e-4, 4.0), ("gs-foh", 1e-4, 5.0), ("gs-foh", 5e-5, 8.0),
             ("gs-foh", 2.5e-5, 10.0), ("gs-zoh", 1e-4, 6.0), ("gs-zoh", 5e-5, 8.0)]
    if quick:
        cases = cases[:2] + cases[4:5]
    for method, h, stop in cases:
        c, _ = run(method, h, stop)
        t0, worst = onset(c)
        a = loop_gain(c, h)
        limit = 1.0 if method == "gs-foh" else 2.0
        if t0 is None:
            print(f"| {method} | {h:g} | none to {stop:g} s (max |d2 w1| {worst:.2g}) | "
                  f"{a.max():.2f} | {limit:g} | - |")
            continue
        # The loop gain just before the oscillation shows (it corrupts a itself afterwards).
        i = np.searchsorted(c["time"], t0)
        before = a[max(0, i - int(0.05 / h)):i]
        print(f"| {method} | {h:g} | {t0:.3f} | {before.max():.2f} | {limit:g} | "
              f"{c['bit.TOB'][i]:.0f} |")


def fixed_point():
    print("\n## 2. fixed-point sweeps at 2e-4 s over 5 s")
    h = 2e-4
    c, msg = run("fixed-point", h, 5.0)
    t0, worst = onset(c)
    a = loop_gain(c, h)
    i = len(a) if t0 is None else np.searchsorted(c["time"], t0)
    print(f"onset {t0}, max |d2 w1| {worst:.3g} rad/s, max a before it {a[:i].max():.2f} "
          f"(limit 2); "
          f"{msg.splitlines()[-1] if msg else 'every step converged'}")


def rate_drift(c):
    t, w, phi = c["time"], c["tool.w1"], c["tool.phi1"]
    integral = np.concatenate([[0.0], np.cumsum(0.5 * (w[1:] + w[:-1]) * np.diff(t))])
    return np.abs(integral - (phi - phi[0])).max()


def stats(c, t0):
    s = c["time"] >= t0
    w, bha = c["tool.w1"][s], c["chain.omega"][s]
    # Stick: the BHA below 0.1 rad/s (of its 6.9 rad/s start).
    stuck = np.mean(bha < 0.1)
    return {
        "w1 mean": w.mean(), "w1 std": w.std(), "w1 max": w.max(),
        "BHA mean": bha.mean(), "BHA std": bha.std(), "BHA max": bha.max(),
        "BHA stuck share": stuck, "TOB mean": c["bit.TOB"][s].mean(),
        "WOB mean": c["bit.WOB"][s].mean(), "h mean": c["bit.h"][s].mean(),
        "x1 end": c["tool.x1"][-1], "phi1 end": c["tool.phi1"][-1],
    }


def newton(stop, h=2e-4):
    print(f"\n## 3. Newton coupling at h = {h:g} and h/2 over {stop:g} s")
    # Rows every 1 ms at both steps, so the same instants are compared.
    cs = []
    for hh, every in ((h, round(1e-3 / h)), (h / 2, round(2e-3 / h))):
        c_every, msg = run("newton", hh, stop, every)
        print(f"h = {hh:g}: {msg.splitlines()[-1] if msg else 'no warnings'}")
        cs.append(c_every)
    for hh, c in zip((h, h / 2), cs):
        print(f"h = {hh:g}: |int w1 dt - dphi1| <= {rate_drift(c):.3g} rad, "
              f"max |g| {np.abs(c['tool.g']).max():.2g} m, finite: "
              f"{all(np.isfinite(v).all() for v in c.values())}")
    for t0 in (1.0, stop / 2):
        a, b = stats(cs[0], t0), stats(cs[1], t0)
        print(f"\nfrom {t0:g} s to {stop:g} s | h = {h:g} | h/2 | relative difference")
        print("|---|---|---|---|")
        for k in a:
            rel = abs(a[k] - b[k]) / max(abs(b[k]), 1e-300)
            print(f"| {k} | {a[k]:.6g} | {b[k]:.6g} | {rel:.2e} |")
    n = min(len(cs[0]["time"]), len(cs[1]["time"]))
    for k, unit in (("tool.w1", "rad/s"), ("chain.omega", "rad/s"), ("bit.h", "m")):
        diff = np.abs(cs[0][k][:n] - cs[1][k][:n])
        rng = np.ptp(cs[1][k][:n])
        tt = cs[0]["time"][:n]
        first = tt[np.argmax(diff > 0.01 * rng)] if (diff > 0.01 * rng).any() else None
        print(f"{k}: max |h - h/2| {diff.max():.3g} {unit} of range {rng:.3g} "
              f"(first above 1 % of range at {first} s)")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--stop", type=float, default=60.0)
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--only-newton", action="store_true")
    ap.add_argument("--only-explicit", action="store_true")
    args = ap.parse_args()
    OUT.mkdir(parents=True, exist_ok=True)
    if not args.only_newton:
        explicit(args.quick)
        fixed_point()
    if not (args.quick or args.only_explicit):
        newton(args.stop)


if __name__ == "__main__":
    sys.exit(main())
