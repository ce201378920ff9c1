#!/usr/bin/env bash
# Seed 001 (pipe conveying pulsating fluid) end to end, in one command:
#   scripts/reproduce_seed001.sh [--quick] [--jobs N]
# → results/seed001/report.md with its figures:
#   1. the toolkit's diagrams by continuation: `drillcosim sweep --continuation both --periods
#      400` over omega in [0.5, 120] (240 points) at the identified point, FluidPipe (N = 2) and
#      FluidPipe_N4 beside it (truncation sensitivity), each through `drillcosim analyze
#      bifurcation --angular-frequency --transient-periods 300` (verdicts per point and branch);
#   2. the re-identification with a continuous objective, continuation and ensembles
#      (scripts/seed001_identify.py: stage 1 (u0, mu, beta, alpha) on the ten named omega
#      regimes, stage 2 (k_a/kappa, k_b/kappa, xi_a, xi_b) on Figs. 4b/6/8/10a) → identify.log,
#      identify_FluidPipe.json;
#   3. the figure-by-figure report of scripts/seed001_report.py (fixed initial state per point,
#      its own 36-point grid) as before.
# Long: about 1-2 h on 2 free cores (--quick: a few evaluations per stage, ~15 min).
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
[ -x target/release/drillcosim ] && [ -f dist/fmi2/FluidPipe.fmu ] && [ -f dist/fmi2/FluidPipe_N4.fmu ] \
    || scripts/build_fmus.sh
[ -x .venv/bin/python ] || scripts/setup_venv.sh
OUT=results/seed001
mkdir -p "$OUT"
QUICK=""
JOBS=$(nproc)
for a in "$@"; do
    case "$a" in
        --quick) QUICK=--quick ;;
        --jobs) ;;
        *) [[ "$a" =~ ^[0-9]+$ ]] && JOBS=$a ;;
    esac
done
COUNT=240
[ -n "$QUICK" ] && COUNT=60

# 1. The toolkit path: continuation up and down over omega, N = 2 and N = 4.
TMP=$(mktemp -d)
for model in FluidPipe FluidPipe_N4; do
    sed "s|FluidPipe.fmu|$model.fmu|" scenarios/seed001_bench.toml > "scenarios/.seed001_$model.toml"
    SW="$TMP/$model"
    ./target/release/drillcosim sweep "scenarios/.seed001_$model.toml" --parameter pipe.omega \
        --from 0.5 --to 120 --count $COUNT --continuation both --periods 400 \
        --steps-per-period 50 --jobs "$JOBS" --out "$SW" >/dev/null
    rm -f "scenarios/.seed001_$model.toml"
    ./target/release/drillcosim analyze bifurcation "$SW" -c pipe.eta_050 --angular-frequency \
        --transient-periods 300 --out "$OUT/toolkit_$model" > "$OUT/toolkit_omega_$model.txt"
done
rm -rf "$TMP"
.venv/bin/python scripts/seed001_compare_n.py "$OUT/toolkit_omega_FluidPipe.txt" \
    "$OUT/toolkit_omega_FluidPipe_N4.txt" > "$OUT/n2_vs_n4.md"

# 2. Re-identification (continuous objective, continuation + ensembles).
.venv/bin/python scripts/seed001_identify.py $QUICK --jobs "$JOBS" --out "$OUT"

# 3. The figure-by-figure report (fixed initial state; see its docstring).
.venv/bin/python scripts/seed001_report.py --out "$OUT" $QUICK --jobs "$JOBS"

{
    cat "$OUT/report_body.md"
    echo "## 6. Diagrams by continuation through the toolkit (identified point, N = 2 and N = 4)"
    echo
    echo '`drillcosim sweep scenarios/seed001_bench.toml --parameter pipe.omega --from 0.5 --to 120 --count '"$COUNT"' --continuation both --periods 400 --steps-per-period 50`'
    echo '+ `drillcosim analyze bifurcation DIR -c pipe.eta_050 --angular-frequency --transient-periods 300`:'
    echo
    cat "$OUT/n2_vs_n4.md"
    echo
    echo "## 7. Re-identification (scripts/seed001_identify.py)"
    echo
    echo '```'
    grep -E '^(#|start|stage)' "$OUT/identify.log" | tail -8
    echo '```'
} > "$OUT/report.md"
rm -f "$OUT/report_body.md"
echo "wrote $OUT/report.md"
