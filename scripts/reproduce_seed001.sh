#!/usr/bin/env bash
# Seed 001 (pipe conveying pulsating fluid, FluidPipe N = 2) end to end, in one command:
#   scripts/reproduce_seed001.sh [--quick] [--jobs N]
# → results/seed001/report.md with its figures (Fig. 3, 4, 5, 6, 8, 10 of the seed, ours beside
# the paper's statements) and results/seed001/toolkit_fig4a.txt (the same ω ∈ [40, 60] through
# `drillcosim sweep` + `drillcosim analyze bifurcation`). About 10 min on 2 cores (--quick: ~3).
#
# FINDINGS (FluidPipe N = 2; full run, 0.5-step omega grid; --quick gives the same named points):
# - Unstated in the seed: u0, mu, beta, alpha, kappa, xi_a, xi_b of the omega sweep, and omega of
#   the mu/beta/u0 sweeps. FluidPipe's documented point (u0 4, mu 0.4, beta 0.06, alpha 0.005,
#   kappa 5000) matches 2.25/10 of the named Fig. 5 regimes; a 36-point grid (u0, mu, beta, alpha)
#   gives at best 5/10: u0 = 4, mu = 0.4, beta = 0.35, alpha = 0.002 (tie: mu 0.5, alpha 0.005).
# - Matches (identified point): omega = 8 chaotic, 21 period-2, 47.5 period-4, 89.5 quasi-periodic;
#   chaos on ~[6.5, 10.5]; period-2 plateau over (10.55, 33.1); period-4 band around 44-55.
# - Does not match: 29.9 (period-2, paper QP), 35 (period-2, paper chaotic), 46.35 (period-4,
#   paper period-8), 59.5 (QP, paper chaotic), 110 and 119 (period-1, paper chaotic/period-2):
#   above omega ~ 95 no candidate leaves period-1 (the paper's large-amplitude band [66.25, 120]
#   is QP/chaotic here on ~[58.5, 94.5] only). Fig. 4b (k_a 2.8e5, k_b 2e3) is mostly period-4, not the stated
#   chaotic bands. mu/beta/u0 sweeps match 1/3, 1.5/3, 2.5/4 named points (omega picked per sweep).
# - Regression: master/tests/seed001_regression.rs, omega = 21 period-2 at |eta(0.5)| = 0.0269377
#   +- 1e-6 (a 1 % change of mu or u0 moves it by >= 1e-4).
set -euo pipefail
cd "$(dirname "$0")/.."
[ -x target/release/drillcosim ] && [ -f dist/fmi2/FluidPipe.fmu ] || scripts/build_fmus.sh
[ -x .venv/bin/python ] || scripts/setup_venv.sh
OUT=results/seed001
mkdir -p "$OUT"

# 1. The toolkit path, as a cross-check (base point; output step 1e-3 ≤ period/100 up to ω = 60).
TMP=$(mktemp -d)
SW="$TMP/seed001_omega_sweep"
./target/release/drillcosim sweep scenarios/seed001_omega_sweep.toml --parameter pipe.omega \
    --from 40 --to 60 --count 21 --out "$SW" >/dev/null
./target/release/drillcosim analyze bifurcation "$SW" -c pipe.eta_050 --angular-frequency \
    --transient 100 --out "$OUT/toolkit" > "$OUT/toolkit_fig4a.txt"
rm -rf "$TMP"

# 2. Identification, sweeps, Poincaré maps and the report body (scripts/seed001_report.py).
.venv/bin/python scripts/seed001_report.py --out "$OUT" "$@"

{
    cat "$OUT/report_body.md"
    echo "## 6. Cross-check through the toolkit (base point, ω ∈ [40, 60], 21 runs)"
    echo
    echo '`drillcosim sweep scenarios/seed001_omega_sweep.toml --parameter pipe.omega --from 40 --to 60 --count 21`'
    echo '+ `drillcosim analyze bifurcation DIR -c pipe.eta_050 --angular-frequency --transient 100`:'
    echo
    echo '```'
    cat "$OUT/toolkit_fig4a.txt"
    echo '```'
} > "$OUT/report.md"
rm -f "$OUT/report_body.md"
echo "wrote $OUT/report.md"
