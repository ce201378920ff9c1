"""Our chaos metrics (master/analysis, through its `chaos` CLI) against nolds 0.5.2 on the
same series with the same parameters.

nolds builds N×N distance matrices, so the series here are ≤ 5k points. Tolerances:
- LLE (Rosenstein): nolds works in float32, we in float64. The series is rounded to float32
  first, so both see identical inputs; the divergence curves then agree to ~1e-6 except where
  float32 rounding picks a different (equally near) neighbour for a handful of reference
  points. Curve: max |Δ| < 1e-3; exponent (same fit range, least squares): relative 0.5 %.
- D2 (Grassberger–Procaccia, all points as references, nolds' radii): nolds counts the N self
  pairs (distance 0 < r) and divides by n(n−1); we count ordered pairs i ≠ j only. Our pair
  counts must equal nolds' counts minus the self pairs *exactly*, and the slope of ln C vs
  ln r rebuilt with nolds' normalisation from our counts must equal nolds' to 1e-9. Our own D2
  (without self pairs) is reported and must be within 10 % of nolds' (the self pairs bias
  nolds' slope low where C(r) is small).
"""

import json
import os
import pathlib
import subprocess
import sys

import numpy as np
import pytest

nolds = pytest.importorskip("nolds")
from nolds.measures import logarithmic_r  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "scripts"))

from bench_chaos import lorenz_x  # noqa: E402  (one Lorenz generator for the test and the benchmark)


@pytest.fixture(scope="module")
def chaos_bin():
    target = pathlib.Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))
    subprocess.run(
        ["cargo", "build", "--release", "--quiet", "-p", "drillcosim_analysis", "--bin", "chaos"],
        cwd=ROOT,
        check=True,
    )
    exe = target / "release" / "chaos"
    assert exe.exists(), exe
    return exe


def henon_x(n):
    x, y = 0.1, 0.1
    out = np.empty(n)
    for i in range(n + 1000):
        x, y = 1.0 - 1.4 * x * x + y, 0.3 * x
        if i >= 1000:
            out[i - 1000] = x
    return out


def write_csv(path, x):
    with open(path, "w") as f:
        f.write("time [s],x [m]\n")
        for i, v in enumerate(x):
            f.write(f"{i},{float(v)!r}\n")


def run(exe, *args):
    out = subprocess.run([str(exe), *map(str, args)], check=True, capture_output=True, text=True)
    return json.loads(out.stdout)


LLE_CASES = {
    # name: (series, emb_dim, lag, min_tsep, trajectory_len)
    "henon": (lambda: henon_x(5000), 2, 1, 5, 12),
    "lorenz": (lambda: lorenz_x(5000), 5, 10, 80, 60),
}


@pytest.mark.parametrize("case", sorted(LLE_CASES))
def test_lyap_r(case, chaos_bin, tmp_path):
    make, m, lag, tsep, tlen = LLE_CASES[case]
    x = make().astype(np.float32).astype(np.float64)
    csv = tmp_path / "x.csv"
    write_csv(csv, x)
    le, (ks, div, _poly) = nolds.lyap_r(
        x, emb_dim=m, lag=lag, min_tsep=tsep, trajectory_len=tlen, fit="poly", debug_data=True
    )
    ours = run(
        chaos_bin, "lle", "--csv", csv, "--column", "x", "--m", m, "--tau", lag,
        "--theiler", tsep, "--traj-len", tlen, "--fit-range", f"0:{tlen - 1}",
    )
    curve = np.array(ours["curve"])
    assert len(curve) == len(div) == tlen
    assert np.max(np.abs(curve - div)) < 1e-3, (curve, div)
    assert ours["lle_per_sample"] == pytest.approx(le, rel=5e-3)
    print(f"{case}: nolds {le:.6f} ours {ours['lle_per_sample']:.6f} "
          f"max|Δcurve| {np.max(np.abs(curve - div)):.2e}")


D2_CASES = {
    # name: (series, emb_dim)
    "henon_m2": (lambda: henon_x(4000), 2),
    "lorenz_m4": (lambda: lorenz_x(4000), 4),
}


@pytest.mark.parametrize("case", sorted(D2_CASES))
def test_corr_dim(case, chaos_bin, tmp_path):
    make, m = D2_CASES[case]
    x = make()
    csv = tmp_path / "x.csv"
    write_csv(csv, x)
    sd = np.std(x)
    rvals = logarithmic_r(0.1 * sd, 0.5 * sd, 1.03)
    d2, (logr, logc, _poly) = nolds.corr_dim(x, m, rvals=rvals, fit="poly", debug_data=True)
    ours = run(
        chaos_bin, "d2", "--csv", csv, "--column", "x", "--m", m, "--tau", 1, "--theiler", 0,
        "--max-refs", "all", "--radii", ",".join(repr(float(r)) for r in rvals),
    )
    n = len(x)
    n_orb = n - (m - 1)
    pairs = np.array(ours["pairs"], dtype=float)
    assert len(pairs) == len(rvals) == len(logc)  # no zero sums at these radii
    nolds_pairs = np.exp(logc) * n * (n - 1) - n_orb
    assert np.array_equal(pairs, np.round(nolds_pairs)), (pairs, nolds_pairs)
    rebuilt = np.polyfit(np.log(rvals), np.log((pairs + n_orb) / (n * (n - 1))), 1)[0]
    assert rebuilt == pytest.approx(d2, rel=1e-9, abs=1e-9)
    assert ours["d2_fit_all"] == pytest.approx(d2, rel=0.10)
    print(f"{case}: nolds {d2:.5f} ours (no self pairs) {ours['d2_fit_all']:.5f} "
          f"ours auto-scaling {ours['d2']}")
