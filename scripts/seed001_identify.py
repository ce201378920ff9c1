#!/usr/bin/env python3
"""Seed 001 re-identified with a continuous objective, through `drillcosim sweep` with
continuation and initial-state ensembles (a long study; scripts/reproduce_seed001.sh runs it).

What is identified (the seed states none of it):
- stage 1, (u0, μ, β, α) on the ten named ω regimes of Fig. 3/5 (k_a = k_b = 0, κ = 5000:
  without supports κ only scales the amplitude, η√κ is invariant);
- stage 2, (k_a/κ, k_b/κ, ξ_a, ξ_b) on the named regimes of Figs. 4b, 6, 8 and 10a with
  (u0, μ, β, α) from stage 1 (with supports only the ratios k/κ matter, κ kept at 5000).

How one named point (parameter value v, wanted class) is simulated: one `drillcosim sweep` over
three values centred on v (v − 2Δ, v, v + 2Δ), `--continuation both` and `--ensemble M` (member 0
from q = (0.01, 0), the others drawn from the --perturb ranges, seed 1), `--periods 400
--steps-per-period 50` for ω sweeps (one recorded row per forcing period: the stroboscopic
points; a fixed ω, the seed's, for the others). At v every branch and member gives one attractor
(2M in all: M approached from below, M from above); the last 100 section points of each are
scored.

The continuous score of one attractor for the wanted class (1 = a clear match, 0 = none):
- period n: exp(−r_n / 1e-3) · (1 − exp(−r_{n/2} / 1e-3)) for even n, where r_m = median
  |x_{k+m} − x_k| / max(range(x), max |x|) over the section (its m-periodicity residual; 0 exactly
  for period m); so a period-n orbit scores 1 and a period-n/2 orbit 0;
- chaotic: K of the 0–1 test (Gottwald & Melbourne; the same correlation form as
  drillcosim_analysis::chaos::zero_one_test) times the non-periodicity 1 − exp(−r_* / 1e-3),
  r_* = min over m ≤ 32 of r_m;
- quasi-periodic: (1 − K) · (1 − exp(−r_* / 1e-3)).
A named point scores the best of its 2M attractors (the paper's sweep found one of them; we
cannot know which basin it was in); the objective is the sum over the named points, maximised
by a compass (pattern) search in normalised coordinates, from the earlier grid optimum.

The regime count reported is the discrete one of the report (period-n by clusters, else the
0–1 test: K > 0.5 chaotic), for the best attractor and, separately, for member 0 of the up
branch alone (what a plain upward sweep from q = (0.01, 0) sees).

    .venv/bin/python scripts/seed001_identify.py [--quick] [--jobs 2] [--out results/seed001]
    [--fmu dist/fmi2/FluidPipe.fmu] [--stage 1|2|both]
"""
import argparse
import concurrent.futures as cf
import json
import math
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
MASTER = ROOT / "target" / "release" / "drillcosim"
PERIODS, RECORDED, SUB = 400, 100, 50
TOL = 1e-3

# (ω, class) of Fig. 5 / section 3; (value, class) of Figs. 7, 9, 11 (scripts/seed001_report.py)
PAPER_OMEGA = [(8, "C"), (21, "P2"), (29.9, "Q"), (35, "C"), (46.35, "P8"), (47.5, "P4"),
               (59.5, "C"), (89.5, "Q"), (110, "C"), (119, "P2")]
# Fig. 4b (k_a 2.8e5, k_b 2e3): midpoints of its stated intervals
PAPER_OMEGA_KAB = [(40.6, "Q"), (45.2, "C"), (53.0, "C")]
PAPER_MU = [(0.426, "C"), (0.571, "Q"), (0.576, "P2")]          # Fig. 6a: k_a 3.1e6
PAPER_BETA = [(0.218, "P2"), (0.521, "Q"), (0.752, "C")]        # Fig. 8a: k_a 2.1e6, k_b 8.6e4
PAPER_U0 = [(2.0, "P1"), (3.384, "Q"), (4.018, "P"), (4.386, "C")]  # Fig. 10a: k_a 2.6e6

KAPPA = 5000.0
# The identified point (2026-12-17: stage 1 from the 36-point grid's optimum u0 4, μ 0.4,
# β 0.35, α 0.002 (5/10), 18 + 20 compass evaluations, 4 members: objective 4.51 → 5.78, 6/10;
# results/seed001_id*/identify.log). --resume starts from an earlier run instead.
START = dict(u0=3.55, mu=0.4, beta=0.4225, alpha=0.004375, omega_scale=1.0)
# omega_scale s: the model is run at s·ω for the paper's ω (its τ may differ from ours by a
# constant factor; our resonances sit at its landmarks 2ω1 ≈ 21, 2ω2 ≈ 70 to a few %, hence the
# narrow range).
BOUNDS1 = dict(u0=(3.2, 5.0), mu=(0.2, 0.7), beta=(0.02, 0.6), alpha=(0.0005, 0.01),
               omega_scale=(0.85, 1.15))
# stage 2 in log10 of the paper's k over κ scaled by s: k/κ = s·k_paper/κ_paper-free; we search
# log10 s_a, log10 s_b (one factor for every figure's k_a, one for k_b) and ξ_a, ξ_b.
# omega_fix: the (unstated) ω of the μ, β and u0 sweeps of Figs. 6a, 8a, 10a.
# (omega_fix first: the compass polls in this order, and ω decides most of those regimes.)
BOUNDS2 = dict(omega_fix=(5.0, 60.0), log_sa=(-3.0, 1.0), log_sb=(-3.0, 1.0), xi_a=(0.1, 0.9),
               xi_b=(0.1, 0.9))
# Identified 2026-12-17 (10 + 8 evaluations from omega_fix 21, log_sa = log_sb = 0, ξ 0.3/0.7
# with stage 1's intermediate u0 3.55, β 0.495: objective 3.00 → 5.99, 3/13 → 6/13; then 8 more
# at the final stage-1 point above, where that point gave 5.11 (4/13): log_sb −1, 5.85, 5/13).
START2 = dict(omega_fix=34.75, log_sa=0.0, log_sb=-1.0, xi_a=0.5, xi_b=0.7)


def scenario(path, fmu, params, omega):
    start = "\n".join(f"{k} = {float(v)!r}" for k, v in params.items())
    omega = float(omega)
    period = 2 * math.pi / omega
    path.write_text(f"""description = "seed 001 identification point (scripts/seed001_identify.py)"
[simulation]
stop = {PERIODS * period!r}
step = {period / SUB!r}
algorithm = "gauss-seidel"
[fmus.pipe]
path = "{fmu}"
[fmus.pipe.start]
{start}
omega = {float(omega)!r}
[output]
file = "{path.with_suffix('.csv')}"
every = {SUB}
variables = ["pipe.eta_050"]
""")


def residual(x, m):
    """Median |x_{k+m} − x_k| relative to the section's scale: the larger of its range and its
    largest |x| (a period-1 section has no range), as the clustering in `discrete`."""
    if len(x) <= m:
        return 1.0
    scale = max(np.ptp(x), np.max(np.abs(x)), 1e-9)
    return float(np.median(np.abs(x[m:] - x[:-m]))) / scale


def zero_one_k(x):
    """0-1 test, correlation method, median over 32 c in (π/5, 4π/5), seeded."""
    x = np.asarray(x, float)
    if np.std(x) < 1e-12 * max(abs(x.mean()), 1e-300):
        return 0.0
    rng = np.random.default_rng(1)
    n = len(x)
    ncut = n // 10
    j = np.arange(1, n + 1)
    ks = []
    mean = x.mean()
    for c in rng.uniform(math.pi / 5, 4 * math.pi / 5, 32):
        p = np.cumsum(x * np.cos(j * c))
        q = np.cumsum(x * np.sin(j * c))
        m = np.array([np.mean((p[k:] - p[:-k]) ** 2 + (q[k:] - q[:-k]) ** 2)
                      for k in range(1, ncut + 1)])
        d = m - mean ** 2 * (1 - np.cos(np.arange(1, ncut + 1) * c)) / (1 - np.cos(c))
        ks.append(np.corrcoef(np.arange(1, ncut + 1), d)[0, 1])
    return float(np.nanmedian(ks))


def discrete(x):
    """Period-n (n ≤ 32) by cyclic clusters at TOL of the range, else C/Q by the 0-1 test."""
    tol = TOL * max(np.ptp(x), np.max(np.abs(x)), 1e-9)
    seeds, labels = [], []
    for v in x:
        for c, s in enumerate(seeds):
            if abs(v - s) <= tol:
                labels.append(c)
                break
        else:
            seeds.append(v)
            labels.append(len(seeds) - 1)
            if len(seeds) > 32:
                break
    n = len(seeds)
    if n <= 32 and len(labels) == len(x) and all(
            labels[i] == labels[i + n] for i in range(len(labels) - n)):
        return f"P{n}"
    return "C" if zero_one_k(x) > 0.5 else "Q"


def soft(x, want):
    """Continuous score of one attractor's section x for the wanted class."""
    if not np.isfinite(x).all():
        return 0.0
    r = {m: residual(x, m) for m in range(1, 33)}
    nonper = 1 - math.exp(-min(r.values()) / TOL)
    if want == "C":
        return max(zero_one_k(x), 0.0) * nonper
    if want == "Q":
        return (1 - min(max(zero_one_k(x), 0.0), 1.0)) * nonper
    if want == "P":
        return max(math.exp(-r[m] / TOL) for m in range(1, 9))
    n = int(want[1:])
    s = math.exp(-r[n] / TOL)
    if n % 2 == 0:
        s *= 1 - math.exp(-r[n // 2] / TOL)
    return s


def match(code, want):
    return code == want or (want == "P" and code.startswith("P"))


def named_point(fmu, params, name, value, want, delta, members, work, tag, jobs):
    """The 2M attractors at `value`: [(branch, member, section)]."""
    d = Path(work) / tag
    d.mkdir(parents=True, exist_ok=True)
    omega = value if name == "omega" else params["omega"]
    p = {k: v for k, v in params.items() if k != "omega"}
    toml = d / "point.toml"
    scenario(toml, fmu, p, omega)
    values = [float(value - 2 * delta), float(value), float(value + 2 * delta)]
    cmd = [str(MASTER), "sweep", str(toml), "--parameter", f"pipe.{name}",
           "--from", repr(values[0]), "--to", repr(values[-1]), "--count", "3",
           "--continuation", "both", "--ensemble", str(members), "--seed", "1",
           "--perturb", "pipe.q[1]=-0.08:0.08", "--perturb", "pipe.q[2]=-0.03:0.03",
           "--perturb", "pipe.q_dot[1]=-1:1", "--jobs", str(jobs), "--out", str(d / "sweep")]
    if name == "omega":
        cmd += ["--periods", str(PERIODS), "--steps-per-period", str(SUB)]
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        raise RuntimeError(f"{tag}: {r.stderr.strip()[-400:]}")
    out = []
    lines = (d / "sweep" / "index.csv").read_text().splitlines()
    for line in lines[1:]:
        point, _v, branch, member, file, err = line.split(",", 5)
        if int(point) != 1:
            continue
        if err.strip('"'):
            out.append((branch, int(member), np.array([np.nan])))
            continue
        data = np.loadtxt(d / "sweep" / file, delimiter=",", skiprows=1, ndmin=2)
        out.append((branch, int(member), data[-RECORDED:, 1]))
    subprocess.run(["rm", "-rf", str(d)])
    return out


def evaluate(fmu, params, points, name, delta, members, work, tag, jobs, scale=1.0):
    """Sum of the soft scores over `points` ((paper value, class)); an ω point is run at
    scale·ω (scale·Δ around it)."""
    rows = []
    for i, (v, want) in enumerate(points):
        atts = named_point(fmu, params, name, v * scale, want, delta * scale, members, work,
                           f"{tag}_{i}", jobs)
        scores = [soft(x, want) for *_, x in atts]
        codes = [discrete(x) if np.isfinite(x).all() else "fail" for *_, x in atts]
        up0 = next(c for (b, m, _), c in zip(atts, codes) if b == "up" and m == 0)
        rows.append(dict(value=v, run_at=v * scale, want=want, score=max(scores), codes=codes,
                         scores=scores, attractors=[f"{b}/m{m}" for b, m, _ in atts], up0=up0,
                         any=any(match(c, want) for c in codes), plain=match(up0, want)))
    return sum(r["score"] for r in rows), rows


def fmt(x):
    return ", ".join(f"{k} = {float(v):.4g}" for k, v in x.items())


def compass(f, x0, bounds, steps, budget, log, first=None, on_best=None):
    """Maximise f over the box by compass search in coordinates normalised to [0, 1];
    `first` = f(x0) when already known."""
    keys = list(x0)
    lo = np.array([bounds[k][0] for k in keys])
    hi = np.array([bounds[k][1] for k in keys])
    z = (np.array([x0[k] for k in keys]) - lo) / (hi - lo)
    to_x = lambda z: dict(zip(keys, map(float, lo + np.clip(z, 0, 1) * (hi - lo))))  # noqa: E731
    best, best_rows = first if first is not None else f(to_x(z))
    seen = {tuple(np.round(z, 6)): best}
    evals = 1
    step = steps
    log(f"start {fmt(to_x(z))}: {best:.3f}")
    while evals < budget and step > 0.01:
        improved = False
        for k in range(len(keys)):
            for sgn in (1, -1):
                if evals >= budget:
                    break
                zz = z.copy()
                zz[k] = min(max(zz[k] + sgn * step, 0.0), 1.0)
                if np.allclose(zz, z) or tuple(np.round(zz, 6)) in seen:
                    continue
                val, rows = f(to_x(zz))
                seen[tuple(np.round(zz, 6))] = val
                evals += 1
                log(f"eval {evals}: {fmt(to_x(zz))}: {val:.3f} (best {best:.3f})")
                if val > best + 1e-9:
                    best, best_rows, z, improved = val, rows, zz, True
                    if on_best:
                        on_best(to_x(z), best, best_rows, evals)
                    break
            if improved:
                break
        if not improved:
            step /= 2
    return to_x(z), best, best_rows, evals


CLASS = {"C": "chaotic", "Q": "quasi-periodic", "P": "periodic"}


def regime_table(result):
    """Markdown: one row per named point of the stages run, with every attractor's class."""
    def cls(c):
        return CLASS.get(c, f"period-{c[1:]}" if c.startswith("P") else c)

    lines = []
    for stage, title in (("stage1", "Fig. 3/5: the ten named ω regimes (k_a = k_b = 0)"),
                         ("stage2", "Figs. 4b, 6a, 8a, 10a (supports)")):
        if stage not in result:
            continue
        r = result[stage]
        lines += [f"### {title}", "",
                  "parameters: " + fmt(r["params"]) + f"; objective {r['objective']:.3f}", "",
                  "| figure | paper value | run at | paper | attractors found (2 branches × "
                  "members) | plain up sweep, member 0 | matched |",
                  "|---|---|---|---|---|---|---|"]
        for row in r["rows"]:
            counts = {}
            for c in row["codes"]:
                counts[c] = counts.get(c, 0) + 1
            found = ", ".join(f"{cls(c)} ×{n}" for c, n in sorted(counts.items(),
                                                                    key=lambda kv: -kv[1]))
            lines.append(f"| {row.get('figure', 'omega')} | {row['value']:g} | "
                         f"{row.get('run_at', row['value']):.4g} | {cls(row['want'])} | {found} | "
                         f"{cls(row['up0'])} | {'yes' if row['any'] else 'no'} |")
        n_any = sum(x["any"] for x in r["rows"])
        n_plain = sum(x["plain"] for x in r["rows"])
        lines += ["", f"matched by some attractor: **{n_any} of {len(r['rows'])}**; by the plain "
                  f"upward sweep from q = (0.01, 0) alone: {n_plain} of {len(r['rows'])}", ""]
    return "\n".join(lines) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--out", default=str(ROOT / "results" / "seed001"))
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 2)
    ap.add_argument("--quick", action="store_true", help="2 members, 6 evaluations per stage")
    ap.add_argument("--fmu", default=str(ROOT / "dist" / "fmi2" / "FluidPipe.fmu"))
    ap.add_argument("--stage", choices=["1", "2", "both"], default="both")
    ap.add_argument("--budget", type=int, default=None, help="evaluations per stage")
    ap.add_argument("--budget2", type=int, default=None, help="evaluations of stage 2 "
                    "(default: --budget)")
    ap.add_argument("--members", type=int, default=None)
    ap.add_argument("--resume", help="identify_*.json of an earlier run: start stage 1 (and 2) "
                    "from its results instead of START (START2)")
    ap.add_argument("--step", type=float, default=0.25, help="initial compass step (fraction "
                    "of each parameter's range)")
    args = ap.parse_args()
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    members = args.members or (2 if args.quick else 4)
    budget = args.budget or (6 if args.quick else 40)
    work = tempfile.mkdtemp(prefix="seed001_id_")
    logf = open(out / "identify.log", "a")

    def log(s):
        print(s, flush=True)
        logf.write(s + "\n")
        logf.flush()

    fmu = Path(args.fmu).resolve()
    log(f"# seed001_identify: fmu {fmu.name}, members {members}, budget {budget}")
    base = dict(kappa=KAPPA, xi_a=0.3, xi_b=0.7, k_a=0.0, k_b=0.0)
    json_path = out / f"identify_{fmu.stem}.json"
    result = {"fmu": fmu.name, "members": members}
    stage1 = dict(START)
    start2 = dict(START2)
    if args.resume:
        prev = json.loads(Path(args.resume).read_text())
        if "stage1" in prev:
            stage1 = dict(START, **prev["stage1"]["params"])
        if "stage2" in prev:
            start2 = {k: float(prev["stage2"]["params"].get(k, v)) for k, v in START2.items()}
        log(f"resuming from {args.resume}: {fmt(stage1)}; {fmt(start2)}")
    if args.stage == "2" and json_path.exists():
        # Stage 2 alone continues from the stage-1 result of an earlier run.
        result = json.loads(json_path.read_text())
        if "stage1" in result:
            stage1 = {k: float(v) for k, v in result["stage1"]["params"].items()}
            log(f"stage 2 from the stage-1 result in {json_path.name}: {fmt(stage1)}")
    if args.stage in ("1", "both"):
        counter = [0]

        def f1(x):
            counter[0] += 1
            p = dict(base, **{k: v for k, v in x.items() if k != "omega_scale"})
            t0 = time.time()
            v = evaluate(fmu, p, PAPER_OMEGA, "omega", 0.25, members, work,
                         f"s1e{counter[0]}", args.jobs, scale=x["omega_scale"])
            log(f"  ({time.time() - t0:.0f} s; matched {sum(r['any'] for r in v[1])}/10)")
            return v

        def keep1(x, v, rows, n):
            result["stage1_best_so_far"] = dict(params=x, objective=v, evaluations=n, rows=rows)
            json_path.write_text(json.dumps(result, indent=1, default=float))
        start1 = dict(stage1)
        start_val, start_rows = f1(start1)
        log(f"start objective {start_val:.3f}")
        x1, v1, rows1, n1 = compass(f1, start1, BOUNDS1, args.step, budget, log,
                                    first=(start_val, start_rows), on_best=keep1)
        stage1 = x1
        result["stage1"] = dict(params=x1, objective=v1, evaluations=n1,
                                start_objective=start_val, rows=rows1, start_rows=start_rows)
        log(f"stage 1: {fmt(x1)} objective {v1:.3f} (start {start_val:.3f}); "
            f"regimes matched by some attractor: {sum(r['any'] for r in rows1)}/10, "
            f"by the plain upward sweep: {sum(r['plain'] for r in rows1)}/10 "
            f"(start: {sum(r['any'] for r in start_rows)}/10, {sum(r['plain'] for r in start_rows)}/10)")
        json_path.write_text(json.dumps(result, indent=1, default=float))

    if args.stage in ("2", "both"):
        # Each figure's (k_a, k_b) as printed, scaled by the searched factors, and the fixed
        # parameter of the sweep: ω for the μ/β/u0 sweeps is not stated; 21 (the centre of
        # the period-2 plateau) is used.
        figs = [("omega", PAPER_OMEGA_KAB, 2.8e5, 2e3, 0.25),
                ("mu", PAPER_MU, 3.1e6, 0.0, 0.003),
                ("beta", PAPER_BETA, 2.1e6, 8.6e4, 0.005),
                ("u0", PAPER_U0, 2.6e6, 0.0, 0.02)]
        counter = [0]
        scale = stage1.get("omega_scale", 1.0)
        model1 = {k: v for k, v in stage1.items() if k != "omega_scale"}

        def f2(x):
            counter[0] += 1
            total, rows = 0.0, []
            t0 = time.time()
            for name, pts, ka, kb, delta in figs:
                p = dict(base, **model1, xi_a=x["xi_a"], xi_b=x["xi_b"],
                         k_a=ka * 10 ** x["log_sa"], k_b=kb * 10 ** x["log_sb"])
                if name != "omega":
                    p.pop(name, None)
                    p["omega"] = x["omega_fix"] * scale
                v, r = evaluate(fmu, p, pts, name, delta, members, work,
                                f"s2e{counter[0]}{name}", args.jobs,
                                scale=scale if name == "omega" else 1.0)
                total += v
                rows += [dict(r_, figure=name) for r_ in r]
            log(f"  ({time.time() - t0:.0f} s; matched {sum(r['any'] for r in rows)}/13)")
            return total, rows

        def keep2(x, v, rows, n):
            result["stage2_best_so_far"] = dict(params=x, objective=v, evaluations=n, rows=rows)
            json_path.write_text(json.dumps(result, indent=1, default=float))
        x2, v2, rows2, n2 = compass(f2, start2, BOUNDS2, args.step, args.budget2 or budget, log,
                                    on_best=keep2)
        result["stage2"] = dict(params=x2, objective=v2, evaluations=n2, rows=rows2)
        log(f"stage 2: {fmt(x2)} objective {v2:.3f}; named points matched by some attractor: "
            f"{sum(r['any'] for r in rows2)}/{len(rows2)}, plain upward sweep "
            f"{sum(r['plain'] for r in rows2)}/{len(rows2)}")
    json_path.write_text(json.dumps(result, indent=1, default=float))
    log(f"wrote {json_path}")
    table = regime_table(result)
    (out / f"regimes_{fmu.stem}.md").write_text(table)
    log(f"wrote {out / f'regimes_{fmu.stem}.md'}")


if __name__ == "__main__":
    sys.exit(main())
