#!/usr/bin/env python3
"""Benchmark our chaos metrics (master/analysis `chaos` CLI) against nolds 0.5.2.

    .venv/bin/python scripts/bench_chaos.py [--nolds-sizes 10000,30000] [--ours-sizes 10000,30000,100000]

Series: Lorenz x (RK4, h = 0.01). LLE: m = 6, τ = 10, Theiler 80, trajectory 20 steps, all
reference points (both). D2: m = 6, τ = 1 (nolds' fixed lag), nolds' radii 0.1–0.5 sd; nolds
uses all N² pairs, ours 2000 subsampled reference points (and, for the record, all points at
the nolds sizes). Every measurement runs in its own process; peak RSS is that process's
ru_maxrss (nolds) or /usr/bin/time -v's maximum resident set size (ours). Prints times, ratios, growth exponents t ∝ N^k, and nolds extrapolated to the
largest size with N^2.05 (NOTES.md) and with its measured exponent; memory likewise ∝ N².
nolds needs ~17 GB at 30k points: skip that size on smaller machines.
"""

import argparse
import json
import math
import os
import pathlib
import resource
import subprocess
import sys
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parents[1]
TARGET = pathlib.Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))
M_LLE, TAU_LLE, THEILER, TRAJ = 6, 10, 80, 20
M_D2 = 6


def lorenz_x(n, h=0.01, skip=2000):
    import numpy as np

    s = np.array([1.0, 1.0, 20.0])

    def f(s):
        return np.array(
            [10.0 * (s[1] - s[0]), s[0] * (28.0 - s[2]) - s[1], s[0] * s[1] - 8.0 / 3.0 * s[2]]
        )

    out = np.empty(n)
    for i in range(skip + n):
        k1 = f(s)
        k2 = f(s + h / 2 * k1)
        k3 = f(s + h / 2 * k2)
        k4 = f(s + h * k3)
        s = s + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        if i >= skip:
            out[i - skip] = s[0]
    return out


def worker(kind, what, csv, n):
    """Runs one measurement in this (fresh) process; prints JSON."""
    import numpy as np

    x = np.loadtxt(csv, delimiter=",", skiprows=1, usecols=1)
    sd = float(np.std(x))
    from_r, to_r = 0.1 * sd, 0.5 * sd
    t0 = time.perf_counter()
    if kind == "nolds":
        import nolds
        from nolds.measures import logarithmic_r

        if what == "lle":
            v = nolds.lyap_r(x, emb_dim=M_LLE, lag=TAU_LLE, min_tsep=THEILER,
                             trajectory_len=TRAJ, fit="poly")
        else:
            v = nolds.corr_dim(x, M_D2, rvals=logarithmic_r(from_r, to_r, 1.03), fit="poly")
        secs = time.perf_counter() - t0
        rss = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024
    else:
        from nolds.measures import logarithmic_r

        exe = TARGET / "release" / "chaos"
        if what == "lle":
            args = ["lle", "--m", M_LLE, "--tau", TAU_LLE, "--theiler", THEILER,
                    "--traj-len", TRAJ, "--fit-range", f"0:{TRAJ - 1}"]
        else:
            radii = ",".join(repr(float(r)) for r in logarithmic_r(from_r, to_r, 1.03))
            refs = "all" if kind == "ours_exact" else "2000"
            args = ["d2", "--m", M_D2, "--tau", 1, "--max-refs", refs, "--radii", radii]
        # /usr/bin/time -v reports the binary's own peak RSS (RUSAGE_CHILDREN here would
        # count this Python process's pre-exec fork).
        out = subprocess.run(["/usr/bin/time", "-v", str(exe), *map(str, args), "--csv", csv,
                              "--column", "x"], check=True, capture_output=True, text=True)
        j = json.loads(out.stdout)
        secs = j["compute_s"]
        v = j["lle_per_sample"] if what == "lle" else j["d2_fit_all"]
        kb = [ln for ln in out.stderr.splitlines() if "Maximum resident set size" in ln]
        rss = int(kb[0].split(":")[1]) * 1024
    print(json.dumps({"seconds": secs, "value": v, "peak_rss": rss}))


def measure(kind, what, csv, n):
    out = subprocess.run([sys.executable, __file__, "--worker", kind, what, csv, str(n)],
                         capture_output=True, text=True)
    if out.returncode != 0:
        return {"error": out.stderr.strip().splitlines()[-1] if out.stderr else "failed"}
    return json.loads(out.stdout.strip().splitlines()[-1])


def growth(rows):
    """Exponent k of t ∝ N^k between the smallest and largest size measured."""
    pts = [(n, r["seconds"]) for n, r in sorted(rows.items()) if "seconds" in r]
    if len(pts) < 2:
        return None
    (n1, t1), (n2, t2) = pts[0], pts[-1]
    return math.log(t2 / t1) / math.log(n2 / n1)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--nolds-sizes", default="10000,30000")
    ap.add_argument("--ours-sizes", default="10000,30000,100000")
    ap.add_argument("--worker", nargs=4)
    a = ap.parse_args()
    if a.worker:
        worker(*a.worker)
        return
    subprocess.run(["cargo", "build", "--release", "--quiet", "-p", "drillcosim_analysis",
                    "--bin", "chaos"], cwd=ROOT, check=True)
    nolds_sizes = [int(s) for s in a.nolds_sizes.split(",") if s]
    ours_sizes = [int(s) for s in a.ours_sizes.split(",") if s]
    big = max(ours_sizes)
    x = lorenz_x(max(nolds_sizes + ours_sizes))
    tmp = pathlib.Path(tempfile.mkdtemp(prefix="bench_chaos_"))
    csvs = {}
    for n in sorted(set(nolds_sizes + ours_sizes)):
        csvs[n] = str(tmp / f"lorenz_{n}.csv")
        with open(csvs[n], "w") as f:
            f.write("t,x\n")
            f.writelines(f"{i},{float(v)!r}\n" for i, v in enumerate(x[:n]))
    gib = 2.0**30
    for what in ("lle", "d2"):
        print(f"\n== {what.upper()} ==")
        res = {"nolds": {}, "ours": {}, "ours_exact": {}}
        for n in nolds_sizes:
            res["nolds"][n] = measure("nolds", what, csvs[n], n)
        for n in ours_sizes:
            res["ours"][n] = measure("ours", what, csvs[n], n)
        if what == "d2":
            for n in nolds_sizes:
                res["ours_exact"][n] = measure("ours_exact", what, csvs[n], n)
        kinds = [k for k in res if res[k]]
        for kind in kinds:
            for n, r in sorted(res[kind].items()):
                if "error" in r:
                    print(f"  {kind:10s} N={n:7d}  failed: {r['error']}")
                    continue
                line = (f"  {kind:10s} N={n:7d}  {r['seconds']:9.3f} s  "
                        f"peak RSS {r['peak_rss'] / gib:7.3f} GiB  value {r['value']:.5f}")
                if kind != "nolds" and n in res["nolds"] and "seconds" in res["nolds"][n]:
                    line += f"  nolds/ours {res['nolds'][n]['seconds'] / r['seconds']:8.1f}x"
                print(line)
            k = growth(res[kind])
            if k is not None:
                print(f"  {kind:10s} growth exponent t ∝ N^{k:.2f}")
        nk = [(n, r) for n, r in sorted(res["nolds"].items()) if "seconds" in r]
        if nk and big in res["ours"] and "seconds" in res["ours"][big]:
            n0, r0 = nk[-1]
            ours_big = res["ours"][big]["seconds"]
            for label, k in (("N^2.05 (NOTES.md)", 2.05), ("measured", growth(res["nolds"]))):
                if k is None:
                    continue
                t_ex = r0["seconds"] * (big / n0) ** k
                print(f"  nolds at N={big} extrapolated with {label} (k={k:.2f}): {t_ex:8.1f} s"
                      f" → ours is {t_ex / ours_big:7.1f}x faster")
            mem = r0["peak_rss"] * (big / n0) ** 2
            print(f"  nolds memory at N={big} extrapolated ∝ N²: {mem / gib:.1f} GiB "
                  f"(ours measured {res['ours'][big]['peak_rss'] / gib:.3f} GiB)")


if __name__ == "__main__":
    main()
