#!/usr/bin/env python3
"""Benchmark: a seed-001 bifurcation sweep by `drillcosim sweep` beside a vectorised numpy RK4
of the same equations on the same points, in one run on one machine; prints both wall times
and their ratio.

The sweep: FluidPipe (N = 2) at the identified point of scenarios/seed001_bench.toml (read from
it for both sides; the runs below were at u0 4, mu 0.4, beta 0.35, alpha 0.002; kappa 5000,
k_a = k_b = 0), omega over COUNT points of [LO, HI] (default 240 points, 0.5 … 120,
the seed's Fig. 3 range), continuation up and down (480 runs), each run 300 transient + 100
recorded forcing periods, one recorded row per period (the stroboscopic points), 50
communication steps per period.

    drillcosim sweep scenarios/seed001_bench.toml --parameter pipe.omega --from LO --to HI \
        --count COUNT --continuation both --periods 400 --steps-per-period 50

The numpy side is what a researcher would write: the Galerkin equations (seed 001 eqs 8-13,
N = 2, coefficients written out here from their closed forms), classical RK4 vectorised over
all 2·COUNT (omega, branch) lanes at once, each lane with its own step h = 2π/(ω·S), the same
number of steps S per period for every lane. S is the smallest with h ≤ 6.25e-3 τ on the
slowest lane (the FMU's largest internal step, a quarter of 1/λ_2²), so both sides integrate
with steps of the same size at the lowest ω; the FMU's adaptive Dormand-Prince (tolerance 1e-8)
may take smaller ones. Vectorised lanes cannot continue from their neighbour, so every lane
starts from q = (0.01, 0): the same amount of integration, not the same attractors. Both record
the 100 stroboscopic points per lane; the numpy side keeps them in memory, drillcosim writes
480 CSV files.

    .venv/bin/python scripts/bench_seed001_sweep.py [--count 240] [--lo 0.5] [--hi 120] [--jobs 2]

Measured 2026-12-17 on the shared 2-core machine, other engineers building (load average ~7
throughout, neither side had a free core; CPU times are the less load-dependent figure):
- before (FluidPipe evaluating every Galerkin integral and ~25 sines per stage), load ~10:
  drillcosim 625 s, numpy 1385 s: 2.2×;
- after (precompiled right-hand side, one sin/cos per stage; commit 832f7a7), one run, load
  6.2-7.1: drillcosim 78.2 s wall / 39.0 s CPU, numpy 1534 s wall / 562 s CPU
  (1985 steps per period): **19.6× wall, 14.4× CPU**;
- again at the re-identified point (u0 3.55, beta 0.4225, alpha 0.004375; commit dc4ca70,
  FluidPipe without scratch copies), load 2.0-2.7: drillcosim 25.8 s wall / 25.6 s CPU, numpy
  558 s wall / 516 s CPU: **21.6× wall, 20.2× CPU**. The drillcosim side used about one core
  on average (CPU ≈ wall: the up and down chains did not both get a core; not examined).
  Profile of the drillcosim side (perf, one sweep point): the FMU's Dormand-Prince and the
  model's evaluation ~85 %, libm sin/cos ~10 %, the master, recorder and CSV < 6 %; the FMU
  is loaded once per point (~1 ms). `--steps-per-period 1` (the FMU's adaptive integrator
  sets the accuracy; the section agrees to ~1e-8 on periodic attractors) halves the
  drillcosim time at ω > 20, where 50 communication steps per period force steps smaller than
  the integrator's own.
"""
import argparse
import math
import os
import pathlib
import subprocess
import sys
import tempfile
import time
import tomllib

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[1]
DRILLCOSIM = ROOT / "target" / "release" / "drillcosim"
SCENARIO = ROOT / "scenarios" / "seed001_bench.toml"

# The numpy side integrates the scenario's own point (k_a = k_b = 0, κ the FMU's default).
_START = tomllib.loads(SCENARIO.read_text())["fmus"]["pipe"]["start"]
U0, MU, BETA, ALPHA = (float(_START[k]) for k in ("u0", "mu", "beta", "alpha"))
KAPPA = 5000.0
TRANSIENT, RECORDED, SUB = 300, 100, 50
MAX_STEP = 0.25 / (2 * math.pi) ** 2


def coefficients():
    """λ_r, b_ij, c_ij, d_ij for N = 2 (pinned-pinned basis √2 sin(rπξ))."""
    lam = np.array([math.pi, 2 * math.pi])
    b = np.zeros((2, 2))
    d = np.zeros((2, 2))
    c = np.diag(-lam ** 2)
    for i in range(2):
        for j in range(2):
            li, lj = lam[i], lam[j]
            odd = 2.0 if (i + j) % 2 == 1 else 0.0
            if i == j:
                d[i, j] = -0.5 * li * li
            else:
                b[i, j] = -2 * li * lj * odd / (lj * lj - li * li)
                d[i, j] = 4 * li * lj ** 3 * odd / (lj * lj - li * li) ** 2
    return lam, b, c, d


def numpy_sweep(omegas):
    """RK4 over all lanes; returns (stroboscopic η(0.5) per lane [lanes, RECORDED], steps/period)."""
    lam, b, c, d = coefficients()
    l2, l4 = lam ** 2, lam ** 4
    sb = math.sqrt(BETA)
    phi_mid = math.sqrt(2) * np.sin(lam * 0.5)
    w = np.asarray(omegas, float)
    sub = max(SUB, math.ceil(2 * math.pi / (w.min() * MAX_STEP)))
    h = 2 * math.pi / (w * sub)
    lanes = len(w)
    q = np.zeros((lanes, 2))
    q[:, 0] = 0.01
    qd = np.zeros((lanes, 2))

    def rhs(t, q, qd):
        s = np.sin(w * t)
        co = np.cos(w * t)
        u = U0 * (1 + MU * s)
        ud = U0 * MU * w * co
        stretch = (q * q) @ l2
        half_rate = (q * qd) @ l2
        membrane = KAPPA * (stretch + 2 * ALPHA * half_rate)
        force = (ALPHA * l4 * qd + l4 * q
                 + 2 * sb * u[:, None] * (qd @ b.T)
                 + (u * u)[:, None] * (q @ c.T)
                 + (sb * ud)[:, None] * (q @ (c - d).T)
                 + membrane[:, None] * l2 * q)
        return qd, -force

    out = np.empty((lanes, RECORDED))
    t = np.zeros(lanes)
    for k in range(TRANSIENT + RECORDED):
        for _ in range(sub):
            k1q, k1v = rhs(t, q, qd)
            hh = (0.5 * h)[:, None]
            k2q, k2v = rhs(t + 0.5 * h, q + hh * k1q, qd + hh * k1v)
            k3q, k3v = rhs(t + 0.5 * h, q + hh * k2q, qd + hh * k2v)
            hf = h[:, None]
            k4q, k4v = rhs(t + h, q + hf * k3q, qd + hf * k3v)
            q = q + hf / 6 * (k1q + 2 * k2q + 2 * k3q + k4q)
            qd = qd + hf / 6 * (k1v + 2 * k2v + 2 * k3v + k4v)
            t = t + h
        if k >= TRANSIENT:
            out[:, k - TRANSIENT] = q @ phi_mid
    return out, sub


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--count", type=int, default=240)
    ap.add_argument("--lo", type=float, default=0.5)
    ap.add_argument("--hi", type=float, default=120.0)
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 2)
    ap.add_argument("--steps-per-period", type=int, default=SUB,
                    help="drillcosim's communication steps per forcing period (default 50; the "
                    "FMU's adaptive integrator sets the accuracy, so 1 gives the same section to "
                    "~1e-8 on periodic attractors with fewer forced internal steps at high ω)")
    ap.add_argument("--no-numpy", action="store_true", help="time the drillcosim side only")
    args = ap.parse_args()
    if not DRILLCOSIM.exists() or not (ROOT / "dist/fmi2/FluidPipe.fmu").exists():
        sys.exit("build first: scripts/build_fmus.sh")
    omegas = np.linspace(args.lo, args.hi, args.count)

    with tempfile.TemporaryDirectory() as tmp:
        out = pathlib.Path(tmp) / "sweep"
        cmd = [str(DRILLCOSIM), "sweep", str(SCENARIO), "--parameter", "pipe.omega",
               "--from", repr(args.lo), "--to", repr(args.hi), "--count", str(args.count),
               "--continuation", "both", "--periods", str(TRANSIENT + RECORDED),
               "--steps-per-period", str(args.steps_per_period), "--jobs", str(args.jobs),
               "--out", str(out)]
        if args.steps_per_period != SUB:
            # One recorded row per period: a copy of the scenario recording every step.
            text = SCENARIO.read_text().replace("every = 50", f"every = {args.steps_per_period}")
            text = text.replace('"../', f'"{ROOT}/')
            alt = pathlib.Path(tmp) / "bench.toml"
            alt.write_text(text)
            cmd[2] = str(alt)
        load0 = os.getloadavg()[0]
        c0 = os.times()
        t0 = time.perf_counter()
        r = subprocess.run(cmd, capture_output=True, text=True)
        t_ours = time.perf_counter() - t0
        c1 = os.times()
        cpu_ours = (c1.children_user + c1.children_system) - (c0.children_user + c0.children_system)
        load_ours = (load0, os.getloadavg()[0])
        if r.returncode != 0:
            sys.exit(f"drillcosim sweep failed: {r.stderr.strip()}")
        runs = sorted(out.glob("*.csv"))
        runs = [p for p in runs if p.name != "index.csv"]
        rows = sum(sum(1 for _ in open(p)) - 1 for p in runs)

    if args.no_numpy:
        print(f"drillcosim sweep ({args.count} points up and down, {args.steps_per_period} "
              f"communication steps per period, {args.jobs} jobs, {len(runs)} runs, {rows} rows): "
              f"{t_ours:.2f} s wall, {cpu_ours:.2f} s CPU, load average {load_ours[0]:.1f} → "
              f"{load_ours[1]:.1f}")
        return
    load0 = os.getloadavg()[0]
    c0 = time.process_time()
    t0 = time.perf_counter()
    # Both branches: 2·COUNT lanes (the numpy side has no continuation; see the docstring).
    strobe, sub = numpy_sweep(np.concatenate([omegas, omegas[::-1]]))
    t_numpy = time.perf_counter() - t0
    cpu_numpy = time.process_time() - c0
    load_numpy = (load0, os.getloadavg()[0])
    assert np.isfinite(strobe).all()

    print(f"seed-001 sweep: {args.count} points ω ∈ [{args.lo:g}, {args.hi:g}], up and down, "
          f"{TRANSIENT} + {RECORDED} forcing periods per point")
    print(f"  drillcosim sweep (continuation, {args.jobs} jobs, {len(runs)} runs, {rows} rows "
          f"written): {t_ours:.2f} s wall, {cpu_ours:.2f} s CPU, load average "
          f"{load_ours[0]:.1f} → {load_ours[1]:.1f}")
    print(f"  numpy RK4 ({2 * args.count} lanes vectorised, {sub} steps per period, one "
          f"process): {t_numpy:.2f} s wall, {cpu_numpy:.2f} s CPU, load average "
          f"{load_numpy[0]:.1f} → {load_numpy[1]:.1f}")
    print(f"  ratio numpy / drillcosim: {t_numpy / t_ours:.1f}× wall, "
          f"{cpu_numpy / cpu_ours:.1f}× CPU")


if __name__ == "__main__":
    main()
