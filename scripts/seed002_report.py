"""Seed-002 report: pad-cycle section of the T_Y sweep, time series, report.md.

Usage: .venv/bin/python scripts/seed002_report.py results/seed002
Reads the CSVs and the logs written by scripts/reproduce_seed002.sh.
"""
import csv
import glob
import math
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

out = sys.argv[1]
TRANSIENT = 200.0


def load(path):
    with open(path) as f:
        header = [h.split(" ")[0] for h in f.readline().strip().split(",")]
    d = np.loadtxt(path, delimiter=",", skiprows=1)
    return {h: d[:, k] for k, h in enumerate(header)}


def pad_section(d, t0):
    """omega where the pad phase 3·phi_b crosses a multiple of 2π (start of a pad cycle)."""
    t, phi, w = d["time"], 3.0 * d["chain.phi_b"], d["chain.omega"]
    k = np.floor(phi / (2 * math.pi))
    idx = np.where((k[1:] > k[:-1]) & (t[1:] > t0))[0]
    pts = []
    for i in idx:
        level = k[i + 1] * 2 * math.pi
        a = (level - phi[i]) / (phi[i + 1] - phi[i])
        pts.append(w[i] + a * (w[i + 1] - w[i]))
    return np.array(pts)


def text(name):
    p = os.path.join(out, "logs", name)
    return open(p).read() if os.path.exists(p) else ""


def grab(s, pat, default="–"):
    m = re.search(pat, s)
    return m.group(1) if m else default


# --- sweep: pad-cycle section and classification -------------------------------------------
rows = list(csv.DictReader(open(os.path.join(out, "ty_sweep", "index.csv"))))
dps, secs, classes = [], [], []
for r in rows:
    d = load(os.path.join(out, "ty_sweep", r["file"]))
    s = pad_section(d, TRANSIENT)
    w = d["chain.omega"][d["time"] > TRANSIENT]
    dp = float(r["rss.dp"]) / 1e6
    spread = (s.max() - s.min()) / max(abs(s.mean()), 1e-12) if len(s) else float("nan")
    stuck = w.min() < 0.1  # below the stiction speed v_s
    cls = "stick-slip, irregular" if stuck else (
        "sliding, pad-locked (spread %.1f %%)" % (100 * spread))
    dps.append(dp)
    secs.append(s)
    classes.append((dp, w.mean(), w.min(), w.max(), len(s), cls))
onset = next((c[0] for c in classes if c[5].startswith("stick")), None)
last_sliding = max((c[0] for c in classes if not c[5].startswith("stick")), default=None)

fig, ax = plt.subplots(figsize=(9, 5))
for dp, s in zip(dps, secs):
    ax.plot(np.full(len(s), dp), s, ",", color="k", alpha=0.6)
    ax.plot(np.full(len(s), dp), s, ".", ms=1.5, color="C0")
ax.set_xlabel("rss.dp [MPa]  (F_steering = 5.4275e-7·dp + 0.0106 N, T_Y ∝ F_steering)")
ax.set_ylabel("BHA speed ω at each pad cycle [rad/s]")
ax.set_title("Seed 002, laboratory set: section at 3·φ_b = 2πk, t > 200 s")
fig.tight_layout()
fig.savefig(os.path.join(out, "bifurcation_pad_section.png"), dpi=110)
plt.close(fig)

# --- time series along the sequence --------------------------------------------------------
pick = [0, 10, 15, 16, 20, 30]
fig, axs = plt.subplots(len(pick), 1, figsize=(10, 2.0 * len(pick)), sharex=True)
for a, k in zip(axs, pick):
    d = load(os.path.join(out, "ty_sweep", "point_%04d.csv" % k))
    sel = (d["time"] >= 300) & (d["time"] <= 400)
    a.plot(d["time"][sel], d["chain.omega"][sel], lw=0.8, label="ω (BHA)")
    a.plot(d["time"][sel], d["chain.Omega"][sel], lw=0.8, label="Ω (top drive)")
    a.set_ylabel("rad/s")
    a.set_title("dp = %g MPa" % dps[k], fontsize=9, loc="left")
axs[0].legend(loc="upper right", fontsize=8)
axs[-1].set_xlabel("time [s]")
fig.tight_layout()
fig.savefig(os.path.join(out, "time_series_sweep.png"), dpi=100)
plt.close(fig)

# --- 3-D delay portrait of the chaotic run (the paper's Fig. 9 uses (A, V, S)) --------------
d = load(os.path.join(out, "seed002_lab.csv"))
sel = (d["time"] >= 100) & (d["time"] <= 400)
w = d["chain.omega"][sel]
acc = np.gradient(w, d["time"][sel])
fig = plt.figure(figsize=(11, 4.5))
a1 = fig.add_subplot(1, 2, 1)
a1.plot(w, acc, lw=0.3)
a1.set_xlabel("ω [rad/s]")
a1.set_ylabel("dω/dt [rad/s²]")
a1.set_title("dp = 20 MPa: velocity–acceleration (Fig. 10 col. 1)")
a2 = fig.add_subplot(1, 2, 2)
a2.plot(w, d["rss.N"][sel], lw=0.3)
a2.set_xlabel("ω [rad/s]")
a2.set_ylabel("pad normal force N [N]")
a2.set_title("velocity–steering force (Fig. 10 col. 2)")
fig.tight_layout()
fig.savefig(os.path.join(out, "phase_lab_dp20.png"), dpi=100)
plt.close(fig)

# --- report ---------------------------------------------------------------------------------
p10 = text("chaos_tau10_m6.txt")
pa = text("chaos_auto.txt")
wins = [text("chaos_window_%d.txt" % a) for a in (100, 400, 700)]
lle_pat = r"Lyapunov exponent \(Rosenstein\): ([-\d.e]+) per sample, ([-\d.e]+) per s"
d2_pat = r"D2 = ([\d.]+)"


def lle(s):
    m = re.search(lle_pat, s)
    return (m.group(1), m.group(2)) if m else ("–", "–")


def d2(s):
    m = re.search(d2_pat, s)
    return m.group(1) if m else "no plateau"


phase_imgs = sorted(glob.glob(os.path.join(out, "phase", "*.png")))
rel = lambda p: os.path.relpath(p, out)  # noqa: E731
L10, La = lle(p10), lle(pa)
tau_a = grab(pa, r"delay τ = (\d+)")
m_a = grab(pa, r"embedding m = (\d+)")

md = []
md.append("# Seed 002 — *The chaotic dynamics of drilling*: reproduction\n")
md.append("Made by `scripts/reproduce_seed002.sh` (drillcosim master + analysis toolkit). "
          "Parameter set: **laboratory scale** (`scenarios/seed002_lab.toml`, "
          "`scenarios/seed002_ty_sweep.toml`) unless stated; the field-scale scenario "
          "`seed002_rss_chain.toml` is run for reference only (`seed002_field.csv`, 60 s).\n")
md.append("## Parameters: Table 2 and what we use\n")
md.append("| quantity | Table 2 | laboratory set (used) | field set (`seed002_rss_chain`) |")
md.append("|---|---|---|---|")
for r in [
    ("J_s, J, J_b [kg·m²]", "0.518, 0.025, 0.0318", "same (params = 0)", "930, 69.96, 258.8"),
    ("K_t, K_b [N·m/rad]", "0.073, 0.073", "same", "1256, 6.53e4"),
    ("C_t, C_b [N·m·s/rad]", "1e-4, 0.01", "same + c_bha 0.01, c_top 1e-4", "0.0125 s·K"),
    ("p (elements)", "4", "4", "4"),
    ("r_h (bit), R (pads)", "0.1555 'mm', 0.0841 m (text)", "0.1555 m, 0.0841 m", "same"),
    ("ζ, e1, e2", "0.01, 1.57e-5, −0.658", "0.01, 0.157 (= e1/S), −0.658", "Table 2"),
    ("μ_s, μ_d", "0.35, 0.3", "same (v_s 0.1, v_d 1 rad/s: not given)", "same"),
    ("F_w", "field data (Fig. 8)", "10 N (= 100 kN × S)", "100 kN"),
    ("eq 18 F_steering", "5.4275 Δp + 0.1057 [kN, MPa]", "× S: 5.4275e-7 N/Pa, 0.0106 N", "as printed (kN)"),
    ("T_drive", "field data (Fig. 8)", "0.4 N·m", "4 kN·m"),
    ("M_1, M_2, K_s", "1000, 12.5, 1.2e-4", "1000, 12.5, 1e8 N/m (RssActuator README)", "same"),
]:
    md.append("| " + " | ".join(r) + " |")
md.append("\nS = 1e-4 scales every force of the bit and of the pads: the bit friction "
          "(0.31 N·m) twists the Table 2 string as a field bit twists a field string, and the "
          "Stribeck fall (μ_s → μ_d) is steeper than the BHA damping, as at field scale. "
          "With the unscaled field loads on the Table 2 chain the bit torque (3.1 kN·m) is "
          "4·10⁴ times what the chain's stiffness can carry: not usable.\n")

md.append("## Order → chaos as T_Y grows (sweep of rss.dp, 0 … 30 MPa)\n")
md.append("Paper (Fig. 10): with T_bit only a stable limit cycle; as F(f_F), i.e. T_Y, grows "
          "the limit cycle loses stability and the trajectory becomes fractal; "
          "\"the vibration sequences are transition from order to chaos along with the T_Y increased\".\n")
md.append("![pad-cycle section](bifurcation_pad_section.png)\n")
md.append("![toolkit bifurcation (local maxima)](ty_sweep_chain.omega_bifurcation.png)\n")
md.append("![time series](time_series_sweep.png)\n")
md.append("| dp [MPa] | mean ω | min ω | max ω | section points | motion (t > 200 s) |")
md.append("|---|---|---|---|---|---|")
for c in classes:
    md.append("| %g | %.3f | %.3f | %.3f | %d | %s |" % c)
md.append("\nOurs: sliding with the pads' 3-per-revolution ripple up to %s MPa (mean speed "
          "falling as the mean pad torque grows), then irregular stick-slip from %s MPa on. "
          "Matches the paper qualitatively (order at small T_Y, chaos at large T_Y). Does not "
          "match in detail: (i) at T_Y → 0 our motion is steady sliding with a small "
          "quasi-periodic residue (Table 2's C_t = 1e-4 leaves the internal chain modes almost "
          "undamped, so the pad-cycle section is a thin closed curve, not a point), not a "
          "stick-slip limit cycle; (ii) no period-doubling cascade is visible between order and "
          "chaos at 1-MPa (and 0.25-MPa, explored) resolution: the jump to stick-slip is abrupt. "
          "The toolkit's `analyze bifurcation` labels every point NonPeriodic "
          "(its distinct-maxima count sees the quasi-periodic residue).\n"
          % (last_sliding, onset))

md.append("## Phase portraits\n")
md.append("![dp=20 MPa](phase_lab_dp20.png)\n")
for p in phase_imgs:
    md.append("![%s](%s)\n" % (os.path.basename(p), rel(p)))

md.append("## Chaos metrics (dp = 20 MPa, BHA speed, 100,000 points at 100 Hz, 100 … 1100 s)\n")
md.append("| | paper (simulation, Fig. 11b/d) | ours, τ = 10, m = 6 (paper's) | ours, τ = %s, m = %s (MI + Cao) |"
          % (tau_a, m_a))
md.append("|---|---|---|---|")
md.append("| LLE per sample | 0.013 (unit not stated) | %s | %s |" % (L10[0], La[0]))
md.append("| LLE per second | (0.013 or 1.3 if per sample at 100 Hz) | %s | %s |" % (L10[1], La[1]))
md.append("| D2 | 1.8 | %s | %s |" % (d2(p10), d2(pa)))
md.append("| Kaplan–Glass κ | 0.5–0.9 (measured data) | %s | %s |"
          % (grab(p10, r"κ = ([\d.]+)"), grab(pa, r"κ = ([\d.]+)")))
md.append("| stationarity (cross-prediction) | stationary (1000 s) | %s | %s |"
          % (grab(p10, r"→ (.*)"), grab(pa, r"→ (.*)")))
md.append("\nLLE on 300-s windows (τ = 181, m = 8): " + ", ".join(
    "%s–%s s: %s /sample, D2 %s" % (a, a + 300, lle(s)[0], d2(s)) for a, s in zip((100, 400, 700), wins)) + ".\n")
md.append("![LLE tau10](chaos_paper_embedding/seed002_lab_chain.omega_lle.png)\n")
md.append("![D2 tau10](chaos_paper_embedding/seed002_lab_chain.omega_d2.png)\n")
md.append("![LLE auto](chaos_auto/seed002_lab_chain.omega_lle.png)\n")
md.append("![D2 auto](chaos_auto/seed002_lab_chain.omega_d2.png)\n")
md.append("**What matches:** a positive LLE in the high-T_Y regime, of the paper's order per "
          "sample with our own embedding (0.009 vs 0.013); a low-dimensional attractor "
          "(D2 ≈ 1–1.4, < 2). **What does not:** with the paper's τ = 10, m = 6 our LLE is "
          "0.048 /sample and there is no D2 plateau: at 100 Hz τ = 10 is 0.1 s, far below our "
          "first mutual-information minimum (1.8 s, set by the ~10-s slip cycle), so the paper's "
          "embedding does not unfold our attractor; our D2 (1.15 on 1000 s) is below the "
          "paper's 1.8; our record fails the cross-prediction stationarity test the paper "
          "passes; the determinism κ depends entirely on τ. The paper's 0.013 has no unit; "
          "per second our value is 0.88 /s. Table 2 alone does not define the paper's runs "
          "(T_drive, Δp and F_w come from field data, Fig. 8, not given), so no exact "
          "reproduction of its series is possible.\n")
md.append("## Regression test\n")
md.append("`master/tests/seed002_regression.rs`: LLE of ω at dp = 20 MPa, τ = 181, m = 8, on "
          "100 … 400 s (30,001 points): 0.00918 /sample, accepted 0.0060 … 0.0120 (the 300-s "
          "windows of the 1000-s record scatter 0.0072–0.0092); dp = 10 MPa must stay below a "
          "third of it (−0.008). About 6 s in release.\n")
open(os.path.join(out, "report.md"), "w").write("\n".join(md))
print("wrote", os.path.join(out, "report.md"))
