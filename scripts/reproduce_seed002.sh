#!/usr/bin/env bash
# Seed 002 ("The chaotic dynamics of drilling") end to end: results/seed002/report.md + figures.
#
# Parameter set (MODELS.md "Parameter scale"): LABORATORY scale, scenarios/seed002_lab.toml —
# the Table 2 chain as printed (TorsionChain params = 0), Table 2 bit/pad constants (r_h 0.1555 m,
# R 0.0841 m, zeta, e2, mu_s, mu_d), and every force of the bit and the pads scaled by S = 1e-4
# against the field values (F_w = 10 N, e1 = 1.57e-5/S, eq-18 gain and offset x S, so dp keeps its
# MPa meaning), T_drive = 0.4 N·m. The field-scale scenario (seed002_rss_chain.toml) is run too
# (60 s, for reference); the T_Y sweep and the chaos metrics use the laboratory set.
#
# Findings (2 cores, ~3 min):
# - Order -> chaos as T_Y grows (sweep rss.dp 0..30 MPa, F_steering 0.01..16 N): up to 15 MPa the
#   string slides (omega 8.7 -> 2.7 rad/s) with the pads' 3-per-revolution ripple; the section
#   at each pad cycle is a small closed curve (a torus: Table 2's C_t = 1e-4 leaves the chain's
#   internal modes almost undamped), not a single point. Between 15.5 and 16 MPa the motion
#   falls into irregular stick-slip (omega 0.05 <-> 2.2 rad/s, slip intervals 7..20 s),
#   kept up to 30 MPa. No period-doubling cascade is seen: the transition is abrupt
#   (a crisis-like jump once the mean pad torque brings the load near T_drive).
# - Chaos metrics at dp = 20 MPa, 100,000 points at 100 Hz (1000 s after 100 s):
#   with the paper's tau = 10, m = 6: LLE 0.048 /sample (4.8 /s), no D2 plateau (the stuck
#   phases collapse onto one point at 0.1-s embedding windows); with our own embedding (mutual
#   information tau = 181, Cao m = 8): LLE 0.0088 /sample (0.88 /s), D2 = 1.15.
#   Paper (simulation): LLE 0.013 (unit not stated), D2 = 1.8. Per sample our 0.0088 is of the
#   paper's order; per second it is 68x larger. D2 is lower than 1.8 (1.0..1.4 on 300-s windows).
#   Kaplan-Glass k: 0.97 (tau = 10) / 0.05 (tau = 181); the paper finds 0.5-0.9.
# - The regression test master/tests/seed002_regression.rs guards the LLE at dp = 20 MPa on
#   300 s (0.00918 /sample, accepted 0.0060..0.0120) and that dp = 10 MPa stays far below it.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="${JOBS:-2}"
out=results/seed002
dc=./target/release/drillcosim
[ -x .venv/bin/python ] || scripts/setup_venv.sh
if [ ! -x "$dc" ] || [ ! -f dist/fmi2/TorsionChain.fmu ] || [ ! -f dist/fmi2/RssActuator.fmu ]; then
    scripts/build_fmus.sh
fi
mkdir -p "$out/logs"

# 1. The chaotic laboratory point, 1100 s at 100 Hz, and the field-scale scenario (reference).
$dc run scenarios/seed002_lab.toml | tee "$out/logs/run_lab.txt"
$dc run scenarios/seed002_rss_chain.toml --out "$out/seed002_field.csv" | tee "$out/logs/run_field.txt"

# 2. T_Y grows: sweep the RSS pressure drop (eq 18: F_steering grows with dp).
rm -rf "$out/ty_sweep"
$dc sweep scenarios/seed002_ty_sweep.toml --parameter rss.dp --from 0 --to 30e6 --count 31 \
    --out "$out/ty_sweep" --jobs "$jobs" | tail -3
$dc analyze bifurcation "$out/ty_sweep" -c chain.omega --transient 200 --out "$out" \
    | tee "$out/logs/bifurcation.txt"

# 3. Phase portraits along the sequence (omega against its rate), sweep points 0, 10, 16, 20 MPa.
for k in 0000 0010 0016 0020; do
    $dc analyze phase "$out/ty_sweep/point_$k.csv" -c chain.omega --from 300 --out "$out/phase" \
        | tee "$out/logs/phase_$k.txt"
done
$dc analyze phase "$out/seed002_lab.csv" -c chain.omega --from 100 --to 400 --out "$out/phase" \
    | tee "$out/logs/phase_lab.txt"

# 4. Chaos metrics on 100,000 points (100 Hz, 100..1100 s): the paper's embedding, then ours.
$dc analyze chaos "$out/seed002_lab.csv" -c chain.omega --tau 10 --m 6 --from 100 \
    --out "$out/chaos_paper_embedding" | tee "$out/logs/chaos_tau10_m6.txt"
$dc analyze chaos "$out/seed002_lab.csv" -c chain.omega --from 100 \
    --out "$out/chaos_auto" | tee "$out/logs/chaos_auto.txt"
for a in 100 400 700; do
    $dc analyze chaos "$out/seed002_lab.csv" -c chain.omega --tau 181 --m 8 --from $a \
        --to $((a + 300)) --out "$out/chaos_windows" | tee "$out/logs/chaos_window_$a.txt"
done

# 5. Section at every pad cycle, time series, and the report.
.venv/bin/python scripts/seed002_report.py "$out"
echo "report: $out/report.md"
