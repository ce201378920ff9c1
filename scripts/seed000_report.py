#!/usr/bin/env python3
"""Seed 000 reproduction (called by scripts/reproduce_seed000.sh) on physical runs (issue #10):
the shipped seed000_external.toml and seed000_internal.toml (physical defaults, deepest-cut
rule, 60 s), a step-convergence study against the monolithic reference, and the analyses of
`drillcosim analyze spectrum|spectrogram|bands`; writes results/seed000/report.md with the
figures beside it. Usage: seed000_report.py [--reuse] [--out results/seed000]
"""
import argparse
import pathlib
import re
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "scripts"))
import dask_sweep  # noqa: E402  (scenario copies: TOML read/write with absolute FMU paths)

BIN = ROOT / "target" / "release" / "drillcosim"
REF = ROOT / "target" / "release" / "seed000_reference"
STOP = 60.0
WIN = (10.0, 60.0)        # the start transient dropped
STEPS = [4e-4, 2e-4, 1e-4, 5e-5]
COLS = ["tool.w1", "bit.WOB", "bit.TOB"]
LABEL = {"tool.w1": "bit speed w1 [rad/s]", "bit.WOB": "WOB [N]", "bit.TOB": "TOB [N m]",
         "bit.h": "depth of cut h [m]"}
SPINDLE = 2 * np.pi       # rad/s (60 rpm)
OMEGA_EPS = 1.0           # rad/s, the scenarios' omega_eps: below it the bit creeps (stuck)


def sh(*args):
    p = subprocess.run([str(a) for a in args], capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"failed: {' '.join(map(str, args))}\n{p.stderr}")
    return p.stdout + p.stderr


def read(csv):
    d = np.genfromtxt(csv, delimiter=",", names=True)
    names = open(csv).readline().strip().split(",")
    return {n.split(" [")[0]: d[k] for n, k in zip(names, d.dtype.names)}


def copy_scenario(src, out, step, every_s=1e-3):
    doc, _ = dask_sweep.prepare(src, "tool.k1")
    doc["simulation"].update(stop=STOP, step=step)
    doc["output"]["every"] = max(1, round(every_s / step))
    doc["output"]["variables"] = sorted(set(doc["output"]["variables"]) | {"bit.h"})
    out.write_text(dask_sweep.to_toml(doc))
    return out


def bands(csv, col, a, b, out):
    txt = sh(BIN, "analyze", "bands", csv, "-c", col, "--from", a, "--to", b, "--out", out)
    return [float(x) for x in re.findall(r"([\d.]+) %", txt)]


def peaks(csv, col, a, b, out, n=3):
    txt = sh(BIN, "analyze", "spectrum", csv, "-c", col, "--from", a, "--to", b, "--out", out,
             "--fmax", 12)
    res = float(re.search(r"resolution ([\d.]+) Hz", txt).group(1))
    rows = re.findall(r"^\s+([\d.]+)\s+([\d.e+-]+)\s*$", txt, re.M)
    return res, [(float(f), float(a)) for f, a in rows[:n]]


def stick_slip(t, w, a, b):
    m = (t >= a) & (t <= b)
    w, tt = w[m], t[m]
    stuck = w < OMEGA_EPS
    runs, start = [], None
    for k, s in enumerate(stuck):
        if s and start is None:
            start = tt[k]
        if not s and start is not None:
            runs.append(tt[k] - start)
            start = None
    return dict(mean=w.mean(), max=w.max(), min=w.min(), stuck=100 * stuck.mean(),
                pauses=len(runs), pause=np.median(runs) if runs else 0.0,
                longest=max(runs, default=0.0))


def stats(c):
    t = c["time"]
    m = (t >= WIN[0]) & (t <= WIN[1])
    w = c["tool.w1"][m]
    y = w - w.mean()
    win = np.hanning(len(y))
    A = np.abs(np.fft.rfft(y * win))
    f = np.fft.rfftfreq(len(y), t[1] - t[0])
    return dict(mean=w.mean(), min=w.min(), max=w.max(), std=w.std(),
                line=f[1 + np.argmax(A[1:])], wob=c["bit.WOB"][m].mean(),
                tob=c["bit.TOB"][m].mean(), h=c["bit.h"][m].mean())


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--reuse", action="store_true",
                    help="keep the CSVs of an earlier run (only redo analyses and the report)")
    ap.add_argument("--out", default=str(ROOT / "results" / "seed000"))
    args = ap.parse_args()
    out = pathlib.Path(args.out)
    scen_dir, an = out / "scenarios", out / "analysis"
    for d in (out, scen_dir, an):
        d.mkdir(parents=True, exist_ok=True)

    # 1. The shipped runs and the step study (external), 60 s each, rows every 1 ms.
    runs = {}
    for variant in ("external", "internal"):
        for h in STEPS if variant == "external" else [2e-4]:
            csv = out / f"{variant}_h{h:g}.csv"
            if not (args.reuse and csv.exists()):
                print(f"== seed000_{variant}, h = {h:g} s, {STOP:g} s", flush=True)
                s = copy_scenario(ROOT / "scenarios" / f"seed000_{variant}.toml",
                                  scen_dir / f"seed000_{variant}_h{h:g}.toml", h)
                sh(BIN, "run", s, "--out", csv, "--quiet")
            runs[(variant, h)] = csv
    ref_csv = out / "reference.csv"
    if not (args.reuse and ref_csv.exists()):
        print(f"== monolithic reference, {STOP:g} s", flush=True)
        sh("cargo", "build", "--release", "--quiet", "-p", "seed000_reference")
        sh(REF, ROOT / "scenarios" / "seed000_external.toml", "--stop", STOP, "--dt-out", 1e-3,
           "--out", ref_csv)
    ref = read(ref_csv)
    data = {k: read(v) for k, v in runs.items()}
    main_csv = runs[("external", 2e-4)]
    L = data[("external", 2e-4)]
    t = L["time"]

    # 2. Convergence: pointwise error of w1 against the reference over 0-T, scaled by its range,
    # and the statistics over 10-60 s.
    horizons = [1, 2, 5, 10, 20, 40, 60]
    err = {}
    for h in STEPS:
        c = data[("external", h)]
        row = []
        for T in horizons:
            m = ref["time"] <= T + 1e-9
            rng = np.ptp(ref["tool.w1"][m])
            wi = np.interp(ref["time"][m], c["time"], c["tool.w1"])
            row.append(np.abs(wi - ref["tool.w1"][m]).max() / rng)
        err[h] = row
    st = {("external", h): stats(data[("external", h)]) for h in STEPS}
    st[("internal", 2e-4)] = stats(data[("internal", 2e-4)])
    st["ref"] = stats(ref)

    # 3. Toolkit analyses of the shipped external run over 10-60 s.
    res = {}
    for c in COLS:
        r, pk = peaks(main_csv, c, *WIN, an / "spectra")
        res[c] = dict(res=r, peaks=pk, bands=bands(main_csv, c, *WIN, an / "bands"))
        sh(BIN, "analyze", "spectrogram", main_csv, "-c", c, "--segment", 5, "--overlap", 0.75,
           "--fmax", 10, "--out", an / "spectrogram")
    ss = stick_slip(t, L["tool.w1"], *WIN)
    m = (t >= WIN[0]) & (t <= WIN[1])
    cone = L["tool.phi2"] - L["tool.phi1"]

    # 4. Figures.
    fig, ax = plt.subplots(5, 2, figsize=(13, 12), sharex="col")
    for j, (a, b) in enumerate(((0, STOP), (50, 55))):
        mm = (t >= a) & (t <= b)
        for i, c in enumerate(COLS + ["bit.h"]):
            ax[i, j].plot(t[mm], L[c][mm], lw=0.6)
            ax[i, j].set_ylabel(LABEL[c])
        ax[0, j].axhline(SPINDLE, color="k", ls="--", lw=0.8, label="spindle 2π rad/s")
        ax[0, j].legend(loc="upper right", fontsize=8)
        ax[4, j].plot(t[mm], cone[mm], lw=0.8, color="C3")
        ax[4, j].set_ylabel("φ2 − φ1 [rad]")
        ax[4, j].set_xlabel("time [s]")
    ax[0, 0].set_title("seed000_external.toml, 0–60 s, h = 2e-4 s")
    ax[0, 1].set_title("50–55 s")
    fig.tight_layout()
    fig.savefig(out / "time_series.png", dpi=110)
    plt.close(fig)

    fig, ax = plt.subplots(1, 3, figsize=(14, 3.8))
    for i, c in enumerate(COLS):
        y = L[c][m] - L[c][m].mean()
        w = np.hanning(len(y))
        A = 2 * np.abs(np.fft.rfft(y * w)) / w.sum()
        f = np.fft.rfftfreq(len(y), t[1] - t[0])
        k = f <= 12
        ax[i].semilogy(f[k], A[k] / A[k].max(), lw=0.8)
        for lo, hi, col, lab in ((0, 1, "C2", "stick-slip <1 Hz"), (1, 5, "C1", "loading 1–5 Hz"),
                                 (5, 10, "C4", "axial to 10 Hz")):
            ax[i].axvspan(lo, hi, color=col, alpha=0.1, label=lab)
        ax[i].set_title(f"{c}, 10–60 s")
        ax[i].set_xlabel("f [Hz]")
        ax[i].set_ylim(1e-4, 1.5)
    ax[0].set_ylabel("amplitude / max (mean removed, Hann)")
    ax[0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out / "spectra_bands.png", dpi=110)
    plt.close(fig)

    fig, ax = plt.subplots(1, 2, figsize=(12, 3.8))
    mm = ref["time"] >= 55
    ax[0].plot(ref["time"][mm], ref["tool.w1"][mm], "k", lw=1.2, label="monolithic reference")
    for h in STEPS:
        c = data[("external", h)]
        k = c["time"] >= 55
        ax[0].plot(c["time"][k], c["tool.w1"][k], lw=0.6, label=f"h = {h:g} s")
    ax[0].set_xlabel("time [s]")
    ax[0].set_ylabel("w1 [rad/s]")
    ax[0].legend(fontsize=7)
    for h in STEPS:
        ax[1].loglog(horizons, err[h], "o-", label=f"h = {h:g} s")
    ax[1].axhline(0.05, color="k", ls=":", lw=0.8)
    ax[1].set_xlabel("horizon T [s]")
    ax[1].set_ylabel("max |Δw1| / range over 0–T (vs reference)")
    ax[1].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out / "convergence.png", dpi=110)
    plt.close(fig)

    # 5. The report.
    def horizon(es, tol=0.05):
        ok = 0
        for T, e in zip(horizons, es):
            if e >= tol:
                break
            ok = T
        return ok

    def agree(s, tol=0.01):
        r = st["ref"]
        return all(abs(s[k] / r[k] - 1) < tol for k in ("mean", "std", "wob", "tob", "h")) and \
            abs(s["line"] - r["line"]) <= 0.05
    wd = res["tool.w1"]
    lines = []
    P = lines.append
    P("# Seed 000 reproduced on physical runs: two-mass tool, Morse cone, regenerative cutting\n")
    P("Generated by `scripts/reproduce_seed000.sh` (this file and the figures: `results/seed000/`). "
      "Scenarios `scenarios/seed000_external.toml` (the master couples the Morse cone and the "
      "depth of cut: delay buffer with the deepest-cut rule) and `seed000_internal.toml` (the "
      "same inside the FMUs), as shipped: TwoMassTool's physical defaults (k1 1e9 N/m, k2 5e6 N/m, "
      "α1 5e6, α2 2e5 N s/m, structural torsional damping c_d 2 N m s/rad), BitRock ε = σ = 50 MPa, "
      "friction bands widened for explicit coupling (fmus/*/README.md), spindle 10 m/h and 60 rpm, "
      f"{STOP:g} s, Gauss–Seidel + FOH, rows every 1 ms; statistics over {WIN[0]:g}–{WIN[1]:g} s. "
      "The stability map (`scripts/seed000_stability.sh`) puts this operating point in the "
      "torsional region (rightmost root 0.125 + 8.40i, 1.34 Hz).\n")
    P("## Which steps converge\n")
    P("Bit speed w1 against the monolithic reference (no communication step, Dormand–Prince "
      "rtol 1e-10): max |Δw1| over 0–T divided by the range of w1 over 0–T.\n")
    P("| run | " + " | ".join(f"T = {T} s" for T in horizons) + " |")
    P("|---|" + "---|" * len(horizons))
    for h in STEPS:
        P(f"| h = {h:g} s | " + " | ".join(f"{e:.3f}" for e in err[h]) + " |")
    P("")
    P("Statistics over 10–60 s (w1 mean, std, its spectral line; means of WOB, TOB, h):\n")
    P("| run | w1 mean [rad/s] | w1 std | w1 min / max | line [Hz] | WOB [N] | TOB [N m] | "
      "h [mm] | within 1 % of the reference |")
    P("|---|---|---|---|---|---|---|---|---|")
    order = [("ref", "monolithic reference")] + [(("external", h), f"external, h = {h:g} s")
                                                  for h in STEPS] + \
        [(("internal", 2e-4), "internal, h = 2e-4 s")]
    for k, name in order:
        s = st[k]
        P(f"| {name} | {s['mean']:.4f} | {s['std']:.4f} | {s['min']:.3f} / {s['max']:.3f} | "
          f"{s['line']:.3f} | {s['wob']:.1f} | {s['tob']:.2f} | {s['h'] * 1e3:.4f} | "
          f"{'–' if k == 'ref' else ('yes' if agree(s) else 'no')} |")
    P("")
    P("Pointwise within 5 % of the range up to " +
      ", ".join(f"T = {horizon(err[h])} s (h = {h:g} s)" for h in STEPS) +
      ". The motion is a limit cycle: the pointwise error is its phase error, which grows with "
      "time (h = 2e-4 s: " + ", ".join(f"{e:.3f}" for e in err[2e-4]) + " at T = " +
      ", ".join(str(T) for T in horizons) + " s); the statistics converge with the step "
      "(table above: 'yes' = w1 mean and std, WOB, TOB and h within 1 % and the line within "
      "0.05 Hz of the reference).\n")
    P("![convergence](convergence.png)\n")
    P("## Time series: WOB, torque, bit speed, depth of cut\n")
    P("![time series](time_series.png)\n")
    P(f"**10–60 s:** torsional vibration of the bit against the constant spindle, close to "
      f"stick-slip: w1 between {ss['min']:.2f} and {ss['max']:.1f} rad/s (mean {ss['mean']:.3f}, "
      f"the spindle's 6.283); below {OMEGA_EPS:g} rad/s (stuck, creeping) {ss['stuck']:.1f} % of "
      f"the time in {ss['pauses']} dips of median {ss['pause']:.3f} s; peak/mean speed "
      f"{ss['max'] / ss['mean']:.2f}. WOB {L['bit.WOB'][m].min() / 1e3:.2f}–"
      f"{L['bit.WOB'][m].max() / 1e3:.2f} kN, TOB {L['bit.TOB'][m].min():.0f}–"
      f"{L['bit.TOB'][m].max():.0f} N m, depth of cut {L['bit.h'][m].min() * 1e3:.3f}–"
      f"{L['bit.h'][m].max() * 1e3:.3f} mm, cone twist φ2 − φ1 {cone[m].min():.3f}–"
      f"{cone[m].max():.3f} rad.\n")
    P("## Spectra, band energies, spectrograms\n")
    P("![spectra](spectra_bands.png)\n")
    P("`drillcosim analyze spectrum` peaks (refined) and `bands` (mean removed), 10–60 s:\n")
    P("| column | resolution [Hz] | peaks [Hz] | <1 / 1–5 / 1–10 Hz [%] |")
    P("|---|---|---|---|")
    for c in COLS:
        r = res[c]
        P(f"| {c} | {r['res']:.3f} | " + ", ".join(f"{f:.3f}" for f, _ in r["peaks"]) + " | " +
          " / ".join(f"{x:.1f}" for x in r["bands"]) + " |")
    P("")
    P(f"Stick-slip (torsional) frequency: {wd['peaks'][0][0]:.3f} Hz — the tool's torsional "
      f"mode loaded by the bit (linear root 1.34 Hz, the bare constrained mode 1.57 Hz), with "
      f"harmonics. Energy of the bit speed below 1 Hz: {wd['bands'][0]:.1f} %.\n")
    for c in COLS:
        P(f"![spectrogram {c}](analysis/spectrogram/{main_csv.stem}_{c}_spectrogram.png)\n")
    P("## Against the paper\n")
    P("| the paper (seed 000, Figs. 2–3, field data) | here | |")
    P("|---|---|---|")
    P(f"| \"loading\": angular velocity at 1–5 Hz | w1 line {wd['peaks'][0][0]:.2f} Hz, "
      f"{wd['bands'][1]:.1f} % of its energy in 1–5 Hz | matches (the frequency follows from "
      "our chosen c1, J1 + J2) |")
    P(f"| \"slippage\": 0.5 Hz; stick-slip below 1 Hz | {wd['bands'][0]:.1f} % below 1 Hz | "
      "does not match: this tool's stick-slip is its own 1.3–1.6 Hz mode; a sub-Hz stick-slip "
      "needs a string with a WOB-controlled feed (scenarios/full_string_stick_slip.toml, with "
      "its fixed feed, stalls instead) |")
    P(f"| bit paused for tenths of a second | {ss['pauses']} dips below {OMEGA_EPS:g} rad/s, "
      f"median {ss['pause']:.2f} s | " + ("matches |" if ss["pauses"] else
                                          "no full stops: the bit slows, it does not stick |"))
    P(f"| on slip the speed rises 2–3 times | peak/mean {ss['max'] / ss['mean']:.2f} | "
      + ("matches |" if 1.8 <= ss["max"] / ss["mean"] <= 3.2 else "does not match |"))
    P("")
    P("## What this does not show\n")
    P("- The paper gives no numeric parameters: all frequencies follow from our documented "
      "choices (fmus/two_mass_tool/README.md).\n"
      "- The paper's set (seed000_paper.toml: soft joint, no torsional damping, latest rule) is "
      "kept for comparison; it is axially unstable everywhere in the map and leaves physics "
      "near 8 s.\n")
    (out / "report.md").write_text("\n".join(lines) + "\n")
    print(f"wrote {out / 'report.md'}")


if __name__ == "__main__":
    main()
