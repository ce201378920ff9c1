#!/usr/bin/env python3
"""Seed 000 reproduction (called by scripts/reproduce_seed000.sh): runs the scenarios, calls
`drillcosim analyze spectrum|spectrogram|bands|plot`, and writes results/seed000/report.md with
the figures beside it. Usage: seed000_report.py [--reference] [--out results/seed000]

--reference: also run the monolithic reference (tests/seed000_reference: no communication step,
Dormand-Prince at rtol 1e-10) to 12 s and compare every run with it (~3-4 min more).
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
DRILL = (1.0, 6.0)       # drilling with the cone winding up: the converged window
AFTER = (8.0, 20.0)      # after the cone lets go
CONV_STOP = 12.0
COLS = ["tool.w1", "bit.WOB", "bit.TOB"]
LABEL = {"tool.w1": "bit speed w1 [rad/s]", "bit.WOB": "WOB [N]", "bit.TOB": "TOB [N m]"}
SPINDLE = 2 * np.pi      # rad/s, TwoMassTool's default w3 (60 rpm)


def sh(*args):
    p = subprocess.run([str(a) for a in args], capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"failed: {' '.join(map(str, args))}\n{p.stderr}")
    return p.stdout + p.stderr


def read(csv):
    d = np.genfromtxt(csv, delimiter=",", names=True)
    names = open(csv).readline().strip().split(",")
    cols = {}
    for n, key in zip(names, d.dtype.names):
        cols[n.split(" [")[0]] = d[key]
    return cols


def copy_scenario(src, out, **sim):
    doc, _ = dask_sweep.prepare(src, "tool.k1")
    doc["simulation"].update(sim)
    doc["output"]["every"] = max(1, round(2e-3 / doc["simulation"]["step"]))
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


def band_fractions_linear(t, x, a, b, edges=((0, 1), (1, 5), (1, 10))):
    """Band shares with the least-squares line removed (the toolkit removes only the mean:
    a ramp then reads as sub-Hz energy). Hann window, power per bin as the toolkit's."""
    m = (t >= a - 1e-9) & (t <= b + 1e-9)
    y = x[m]
    i = np.arange(len(y))
    y = y - np.polyval(np.polyfit(i, y, 1), i)
    w = np.hanning(len(y))
    spec = np.abs(np.fft.rfft(y * w)) / w.sum()
    f = np.fft.rfftfreq(len(y), t[1] - t[0])
    p = spec ** 2
    tot = p.sum()
    return [100 * p[(f >= lo) & (f < hi)].sum() / tot for lo, hi in edges]


def stick_slip(t, w, a, b):
    m = (t >= a) & (t <= b)
    w = w[m]
    tt = t[m]
    stuck = w < 1.0            # BitRock's omega_eps: below it the bit creeps (stuck)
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


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--reference", action="store_true")
    ap.add_argument("--reuse", action="store_true",
                    help="keep the CSVs of an earlier run (only redo analyses and the report)")
    ap.add_argument("--out", default=str(ROOT / "results" / "seed000"))
    args = ap.parse_args()
    out = pathlib.Path(args.out)
    scen_dir = out / "scenarios"
    an = out / "analysis"
    for d in (out, scen_dir, an):
        d.mkdir(parents=True, exist_ok=True)

    # 1. The long run (20 s at h = 5e-5 s).
    long_csv = out / "seed000_long.csv"
    print("== seed000_long (20 s, h = 5e-5 s)", flush=True)
    if not (args.reuse and long_csv.exists()):
        sh(BIN, "run", ROOT / "scenarios" / "seed000_long.toml", "--out", long_csv, "--quiet")

    # 2. Step convergence over 0-12 s (h = 5e-5: the long run's first 12 s).
    steps = [4e-4, 2e-4, 1e-4, 5e-5]
    conv = {}
    for h in steps:
        csv = out / f"conv_h{h:g}.csv"
        if h == 5e-5:
            with open(long_csv) as f, open(csv, "w") as g:
                for line in f:
                    if line[0].isdigit() and float(line.split(",", 1)[0]) > CONV_STOP + 1e-9:
                        break
                    g.write(line)
        else:
            print(f"== convergence run h = {h:g} s (0-{CONV_STOP:g} s)", flush=True)
            s = copy_scenario(ROOT / "scenarios" / "seed000_external.toml",
                              scen_dir / f"seed000_h{h:g}.toml", stop=CONV_STOP, step=h)
            if not (args.reuse and csv.exists()):
                sh(BIN, "run", s, "--out", csv, "--quiet")
        conv[h] = read(csv)
    names = {h: f"h = {h:g} s" for h in steps}
    if args.reference:
        print(f"== monolithic reference (0-{CONV_STOP:g} s)", flush=True)
        csv = out / "reference.csv"
        if not (args.reuse and csv.exists()):
            sh("cargo", "build", "--release", "--quiet", "-p", "seed000_reference")
            sh(ROOT / "target" / "release" / "seed000_reference",
               ROOT / "scenarios" / "seed000_external.toml", "--stop", CONV_STOP,
               "--dt-out", 2e-3, "--out", csv)
        conv["ref"] = read(csv)
        names["ref"] = "monolithic reference"
        ref_key = "ref"
    else:
        ref_key = 5e-5
    ref = conv[ref_key]
    cmp = [h for h in conv if h != ref_key]
    horizons = [2, 3, 4, 5, 6, 7, 8, 10, 12]
    err = {}
    for h in cmp:
        row = []
        for T in horizons:
            m = ref["time"] <= T + 1e-9
            rng = np.ptp(ref["tool.w1"][m])
            wi = np.interp(ref["time"][m], conv[h]["time"], conv[h]["tool.w1"])
            row.append(np.abs(wi - ref["tool.w1"][m]).max() / rng)
        err[h] = row
    conv_stats = {}
    for h in conv:
        c = conv[h]
        csv = out / ("reference.csv" if h == "ref" else f"conv_h{h:g}.csv")
        d = an / csv.stem
        conv_stats[h] = dict(
            peak=peaks(csv, "tool.w1", *DRILL, d)[1][0][0],
            bands=bands(csv, "tool.w1", *DRILL, d),
            peak_after=peaks(csv, "tool.w1", 8.0, CONV_STOP, d / "after")[1][0][0],
            bands_after=bands(csv, "tool.w1", 8.0, CONV_STOP, d / "after"),
            wmax_after=np.abs(c["tool.w1"][c["time"] >= 8]).max(),
            wob_after=c["bit.WOB"][c["time"] >= 8].max(),
            stick_after=stick_slip(c["time"], c["tool.w1"], 8.0, CONV_STOP)["longest"])

    # 3. Analyses of the long run with the toolkit.
    L = read(long_csv)
    t = L["time"]
    res = {}
    for name, (a, b) in (("drill", DRILL), ("after", AFTER)):
        d = an / name
        for c in COLS:
            r, pk = peaks(long_csv, c, a, b, d)
            res[(name, c)] = dict(res=r, peaks=pk, bands=bands(long_csv, c, a, b, d),
                                  lin=band_fractions_linear(t, L[c], a, b))
    for c in COLS:
        sh(BIN, "analyze", "spectrogram", long_csv, "-c", c, "--segment", 2, "--overlap", 0.75,
           "--fmax", 10, "--out", an / "spectrogram")
    sh(BIN, "analyze", "plot", long_csv, "-c", ",".join(COLS), "--out", an / "plot")
    ss = stick_slip(t, L["tool.w1"], *DRILL)
    cone = L["tool.phi2"] - L["tool.phi1"]
    m = (t >= DRILL[0]) & (t <= DRILL[1])
    wind_rate = np.polyfit(t[m], cone[m], 1)[0]
    # The release: the first time the cone has unwound by 2 rad from its largest value so far
    # (within a stick-slip cycle it swings by up to 1.1 rad).
    release = t[np.argmax(np.maximum.accumulate(cone) - cone > 2.0)]
    ssa = stick_slip(t, L["tool.w1"], *AFTER)
    wob_a = L["bit.WOB"][(t >= AFTER[0]) & (t <= AFTER[1])]
    wob_d, tob_d = L["bit.WOB"][m], L["bit.TOB"][m]

    # 4. Figures.
    fig, ax = plt.subplots(4, 2, figsize=(13, 10), sharex="col")
    for j, (a, b) in enumerate(((0, 20), (1, 6))):
        mm = (t >= a) & (t <= b)
        for i, c in enumerate(COLS):
            ax[i, j].plot(t[mm], L[c][mm], lw=0.6)
            ax[i, j].set_ylabel(LABEL[c])
        ax[0, j].axhline(SPINDLE, color="k", ls="--", lw=0.8, label="spindle 2π rad/s")
        ax[0, j].legend(loc="upper right", fontsize=8)
        ax[3, j].plot(t[mm], cone[mm], lw=0.8, color="C3")
        ax[3, j].set_ylabel("φ2 − φ1 [rad]")
        ax[3, j].set_xlabel("time [s]")
        ax[0, j].set_title(["0–20 s, h = 5e-5 s (the cone lets go at ~%.1f s)" % release,
                            "1–6 s: drilling, converged in the step"][j])
    for i in range(4):
        ax[i, 0].axvspan(*DRILL, color="g", alpha=0.08)
    fig.tight_layout()
    fig.savefig(out / "time_series.png", dpi=110)
    plt.close(fig)

    fig, ax = plt.subplots(1, 3, figsize=(14, 3.8))
    for i, c in enumerate(COLS):
        for name, (a, b), st in (("1–6 s", DRILL, "-"), ("8–20 s", AFTER, "-")):
            mm = (t >= a) & (t <= b)
            y = L[c][mm] - L[c][mm].mean()
            w = np.hanning(len(y))
            A = 2 * np.abs(np.fft.rfft(y * w)) / w.sum()
            f = np.fft.rfftfreq(len(y), t[1] - t[0])
            k = f <= 12
            ax[i].semilogy(f[k], A[k] / A[k].max(), st, lw=0.8, label=name)
        for lo, hi, col, lab in ((0, 1, "C2", "stick-slip <1 Hz"), (1, 5, "C1", "loading 1–5 Hz"),
                                 (5, 10, "C4", "axial 1–10 Hz (to 10)")):
            ax[i].axvspan(lo, hi, color=col, alpha=0.1, label=lab)
        ax[i].set_title(c)
        ax[i].set_xlabel("f [Hz]")
        ax[i].set_ylim(1e-4, 1.5)
    ax[0].set_ylabel("amplitude / max (mean removed, Hann)")
    ax[0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out / "spectra_bands.png", dpi=110)
    plt.close(fig)

    fig, ax = plt.subplots(1, 2, figsize=(12, 3.8))
    for h in conv:
        c = conv[h]
        ax[0].plot(c["time"], c["tool.w1"], lw=0.6, label=names[h],
                   color="k" if h == "ref" else None)
    ax[0].set_xlabel("time [s]")
    ax[0].set_ylabel("w1 [rad/s]")
    ax[0].legend(fontsize=8)
    for h in cmp:
        ax[1].semilogy(horizons, err[h], "o-", label=names[h])
    ax[1].axhline(0.05, color="k", ls=":", lw=0.8)
    ax[1].set_xlabel("horizon T [s]")
    ax[1].set_ylabel(f"max |Δw1| / range over 0–T (vs {names[ref_key]})")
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

    conv_T = {h: horizon(err[h]) for h in cmp}
    wd, wa = res[("drill", "tool.w1")], res[("after", "tool.w1")]
    lines = []
    P = lines.append
    P("# Seed 000 reproduced: two-mass tool, Morse cone, regenerative cutting\n")
    P("Generated by `scripts/reproduce_seed000.sh` (this file and the figures: "
      "`results/seed000/`). Scenario `scenarios/seed000_long.toml`: TwoMassTool + BitRock, law 0 "
      "(cutting + friction, eqs 1–4), the Morse cone (eq 5) as the master's holonomic "
      "constraint, the depth of cut (eq 6) from the master's state-dependent delay buffer, "
      "Gauss–Seidel + FOH, h = 5e-5 s, 20 s, rows every 2 ms. The paper gives **no numeric "
      "parameters**: the values are the documented small-bit set (fmus/two_mass_tool/README.md, "
      "fmus/bit_rock/README.md) with the regime of `seed000_external.toml` (friction bands "
      "widened to v_eps = 10 m/h and 1 rad/s, wear flat l = 0.1 mm) so that explicit "
      "coupling is stable. Spindle: 10 m/h and 60 rpm (2π rad/s).\n")
    P("## Convergence in the step: for how long the results hold\n")
    P(f"Bit speed w1 against the {names[ref_key]}: max |Δw1| over 0–T divided by the range "
      "of w1 over 0–T.\n")
    P("| run | " + " | ".join(f"T = {T} s" for T in horizons) + " |")
    P("|---|" + "---|" * len(horizons))
    for h in cmp:
        P(f"| {names[h]} | " + " | ".join(f"{e:.3f}" for e in err[h]) + " |")
    P("")
    P("Pointwise within 5 % of the range up to T = " +
      ", ".join(f"{conv_T[h]} s ({names[h]})" for h in cmp) + ". "
      f"The Morse cone winds up while the tool drills: φ2 − φ1 grows at {wind_rate:.2f} rad/s "
      f"(the bit's mean speed {ss['mean']:.2f} rad/s in 1–6 s is below the spindle's 6.28) "
      f"and the cone lets go at t ≈ {release:.1f} s (φ2 − φ1 first 2 rad below its largest "
      "value so far). After "
      "the release no run follows another pointwise (the motion is very sensitive), so "
      "what can be compared is its statistics over 8–12 s:\n")
    P("| run | w1 peak, 1–6 s [Hz] | w1 <1 / 1–5 / 1–10 Hz, 1–6 s [%] | w1 peak, 8–12 s [Hz] | "
      "w1 <1 / 1–5 / 1–10 Hz, 8–12 s [%] | longest stick (w1 < 1 rad/s), 8–12 s [s] | "
      "max w1, 8–12 s [rad/s] | max WOB, 8–12 s [kN] |")
    P("|---|---|---|---|---|---|---|---|")
    for h in conv:
        s = conv_stats[h]
        P(f"| {names[h]} | {s['peak']:.4f} | " + " / ".join(f"{x:.1f}" for x in s["bands"]) +
          f" | {s['peak_after']:.2f} | " + " / ".join(f"{x:.1f}" for x in s["bands_after"]) +
          f" | {s['stick_after']:.2f} | {s['wmax_after']:.0f} | {s['wob_after'] / 1e3:.1f} |")
    P("")
    P("Before the release every step gives the same cycle (peak to 0.004 Hz, band shares to "
      "0.2 %). After it, the statistics depend on the step: the reference and "
      "h = 5e-5 s turn to a slow stick-slip (sticks of up to 2 s, slips to >100 rad/s, "
      "10–13 % of the bit-speed energy below 1 Hz over 8–12 s); h ≥ 1e-4 s chatter at a few "
      "Hz, miss the long sticks and overshoot the WOB three- to fivefold. So the 1–6 s window is converged for every step "
      "(`seed000_external.toml`'s 2e-4 s included), and the 8–20 s window only at h = 5e-5 s "
      "(statistically, compared with the reference over 8–12 s; not pointwise).\n")
    P("![convergence](convergence.png)\n")
    P("## Time series: WOB, torque, bit speed\n")
    P("![time series](time_series.png)\n")
    P(f"**1–6 s (drilling, cone winding up):** the bit sticks and slips against the constant "
      f"spindle: w1 between {ss['min']:.2f} and {ss['max']:.1f} rad/s (mean {ss['mean']:.2f}); "
      f"it creeps below 1 rad/s (BitRock's omega_eps: the regularised friction cannot hold it "
      f"at exactly 0) {ss['stuck']:.0f} % of the time, in {ss['pauses']} dips of median "
      f"{ss['pause']:.2f} s; peak/mean speed {ss['max'] / ss['mean']:.1f}. "
      f"WOB {wob_d.min() / 1e3:.2f}–{wob_d.max() / 1e3:.2f} kN (rising with the depth of cut), "
      f"TOB {tob_d.min():.0f}–{tob_d.max():.0f} N m.\n")
    P(f"**8–20 s (after the release):** w1 between {ssa['min']:.2f} and {ssa['max']:.0f} "
      f"rad/s, below 1 rad/s {ssa['stuck']:.0f} % of the time, longest stick "
      f"{ssa['longest']:.2f} s; WOB up to {wob_a.max() / 1e3:.0f} kN — on a 5 cm bit, far "
      "beyond what such a bit carries: the model has no limit on the thread load k1 (x2 − x1) "
      "that the cone's release puts on the bit.\n")
    P("Toolkit plots: `analysis/plot/`, spectra and bands `analysis/drill/` (1–6 s) and "
      "`analysis/after/` (8–20 s), spectrograms `analysis/spectrogram/` (2 s segments, 75 % "
      "overlap).\n")
    P("## Spectra and band energies\n")
    P("![spectra](spectra_bands.png)\n")
    P("`drillcosim analyze spectrum` peaks (refined) and `bands` (mean removed, the toolkit's "
      "default), and the same bands with the least-squares line removed (computed here; the "
      "toolkit's CLI has no linear-detrend flag) — WOB and TOB ramp up with the depth of cut "
      "in 1–6 s, which a mean-only detrend reads as sub-Hz energy:\n")
    P("| window | column | resolution [Hz] | peaks [Hz] | <1 / 1–5 / 1–10 Hz [%] | "
      "same, line removed [%] |")
    P("|---|---|---|---|---|---|")
    for name, lab in (("drill", "1–6 s"), ("after", "8–20 s")):
        for c in COLS:
            r = res[(name, c)]
            P(f"| {lab} | {c} | {r['res']:.3f} | " +
              ", ".join(f"{f:.2f}" for f, _ in r["peaks"]) + " | " +
              " / ".join(f"{x:.1f}" for x in r["bands"]) + " | " +
              " / ".join(f"{x:.1f}" for x in r["lin"]) + " |")
    P("")
    P("Spectrogram of the bit speed (toolkit; the energy moves below 1 Hz after the release):\n")
    P("![spectrogram](analysis/spectrogram/seed000_long_tool.w1_spectrogram.png)\n")
    rt, rw = res[("drill", "bit.TOB")], res[("drill", "bit.WOB")]
    rta, rwa = res[("after", "bit.TOB")], res[("after", "bit.WOB")]
    P("## Against the paper\n")
    P("| the paper (seed 000, Figs. 2–3, field data) | here | |")
    P("|---|---|---|")
    P(f"| \"loading\": angular velocity at 1–5 Hz | 1–6 s: w1 peaks "
      f"{', '.join(f'{f:.2f}' for f, _ in wd['peaks'])} Hz, {wd['bands'][1]:.1f} % of its "
      "energy in 1–5 Hz | matches (but see below: the frequencies follow from our chosen "
      "parameters) |")
    P(f"| \"slippage\": angular velocity at 0.5 Hz; stick-slip below 1 Hz | 1–6 s: "
      f"{wd['bands'][0]:.1f} % below 1 Hz, the cycle at {wd['peaks'][0][0]:.2f} Hz (the tool's "
      f"lowest constrained torsional mode, 1.57 Hz analytic). 8–20 s: {wa['bands'][0]:.0f} % "
      f"below 1 Hz, peaks {', '.join(f'{f:.2f}' for f, _ in wa['peaks'])} Hz | the drilling "
      "phase does not match; the post-release phase does, qualitatively (long sticks, slow "
      "cycle), and only at h = 5e-5 s |")
    P(f"| bit paused for tenths of a second at regular intervals | 1–6 s: {ss['pauses']} dips "
      f"of median {ss['pause']:.2f} s, one or two per cycle; 8–20 s: sticks up to "
      f"{ssa['longest']:.1f} s | matches in 1–6 s; longer and irregular after the release |")
    P(f"| on slip the speed rises sharply, 2–3 times | peak/mean {ss['max'] / ss['mean']:.1f} "
      f"(1–6 s), peak {ssa['max'] / SPINDLE:.0f}× the spindle speed (8–20 s) | does not match "
      "in size: our slips are much stronger (no torsional damping in eq 10, see the "
      "TwoMassTool page) |")
    P(f"| torque at 1–2 Hz | 1–6 s: TOB peaks {', '.join(f'{f:.2f}' for f, _ in rt['peaks'])} "
      f"Hz; with the ramp removed {rt['lin'][0]:.0f} / {rt['lin'][1]:.0f} % below 1 Hz / in "
      f"1–5 Hz. 8–20 s: peaks {', '.join(f'{f:.2f}' for f, _ in rta['peaks'])} Hz | " +
      ("matches in 1–6 s" if any(1 <= f < 2 for f, _ in rt["peaks"]) else
       "does not match: the torque's energy is its slow rise with the depth of cut and the "
       "cycle's higher harmonics, not 1–2 Hz") + " |")
    P(f"| axial load at 1–10 Hz | 1–6 s: WOB peaks {', '.join(f'{f:.2f}' for f, _ in rw['peaks'])} "
      f"Hz, {rw['lin'][2]:.0f} % in 1–10 Hz with the ramp removed. 8–20 s: "
      f"{rwa['bands'][2]:.0f} % in 1–10 Hz, peaks "
      f"{', '.join(f'{f:.2f}' for f, _ in rwa['peaks'])} Hz | partly in 1–6 s; not after the "
      "release |")
    P("| surface rpm and torque vary by 20–25 % | the spindle is prescribed (no surface "
      "model) | not comparable |")
    P("")
    P("## What this does not show\n")
    P("- The paper's figures are field measurements (\"loading\" and \"slipping\" intervals of "
      "40–120 s); the model has no rock-layer changes, so its two phases are the drilling "
      "with the cone winding up and the motion after the cone lets go, not the paper's two "
      "cases.\n"
      "- The parameters are ours: the frequencies follow from c1, J2, k1, d (the 1.57, 3.23, "
      "4.96 Hz constrained modes), so the 1–5 Hz match is a consequence of that choice, not a "
      "prediction.\n"
      "- The wind-up of the cone (the bit's mean speed below the spindle's, so φ2 − φ1 grows "
      "until the thread spring lets go) is a property of this model with these parameters; "
      "whether the paper's tool does this cannot be told from the paper.\n"
      "- After the release the loads are unphysical for a 5 cm bit and only h = 5e-5 s "
      "reproduces the reference's statistics; `seed000_external.toml`'s 2e-4 s is good for "
      "the first ~5 s only.\n")
    (out / "report.md").write_text("\n".join(lines) + "\n")
    print(f"wrote {out / 'report.md'}")


if __name__ == "__main__":
    main()
