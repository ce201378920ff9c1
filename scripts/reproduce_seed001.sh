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
# FINDINGS, 2026-12-17 (FluidPipe N = 2 unless stated; figures from the full run's parts run so far):
# - Earlier (fixed initial state q = (0.01, 0) per point, scripts/seed001_report.py): a 36-point
#   grid over (u0, mu, beta, alpha) gave at best score 5/10 (partial credits; 4 exact matches:
#   8 C, 21 P2, 47.5 P4, 89.5 QP) at u0 4, mu 0.4, beta 0.35, alpha 0.002.
# - Re-identification, stage 1 (seed001_identify.py, continuous objective, each named omega
#   approached by continuation from both sides over omega +- 0.5 with 2 ensemble members, so 4
#   attractors per point; compass search, 9 evaluations, members 2): no neighbour of the grid
#   optimum at step 0.25 of the box (u0 3.2-5, mu 0.2-0.7, beta 0.02-0.6, alpha 5e-4-1e-2) scores
#   higher (objective 4.08/10 at the optimum; 2.4-4.0 around it). Named regimes matched by some
#   attractor found: 4/10 (8 C, 21 P2, 47.5 P4, 110 C — at 8 three of the four attractors are
#   chaotic, the upward member-0 one period-2; at 110 only the perturbed member's, member 0
#   from q = (0.01, 0) gives period-1 from both sides); by the plain upward sweep alone 2/10
#   (21, 47.5).
# - Stage 2 ((k_a, k_b) of Figs. 4b/6a/8a/10a scaled by 10^log_sa, 10^log_sb — with supports only
#   k/kappa matters — and xi_a, xi_b; omega = 21 for the mu/beta/u0 sweeps, as their omega is not
#   stated; 4 evaluations, members 2): best log_sa = -1 (every k_a ten times smaller than printed
#   for kappa = 5000), log_sb = 0, xi 0.3/0.7: objective 3.02/13 (2.28 as printed). Named points
#   matched: 3/13 (mu 0.576 P2, beta 0.218 P2, u0 4.018 periodic); every mu/beta/u0 point is
#   period-2 at omega = 21 (inside the period-2 plateau), so the unstated omega of those sweeps,
#   not the supports, is what stage 2 cannot fix; Fig. 4b's 40.6 QP, 45.2 and 53 chaotic come
#   out period-4/period-2 (one chaotic attractor at 40.6). A longer run (--budget 40 --members 4,
#   omega of those sweeps as a fifth unknown) is the next step.
# - What the evidence says for the six that do not match: 29.9 and 35 are period-2 on every
#   attractor found (the period-2 plateau of 10.55-33.1 extends past 35 here; the paper's
#   chaotic band 33.1-43.5 is absent); 46.35 is period-4 (the paper's period-8 at 46.35 is
#   inside a period-4 band here; no period-8 on any attractor); 59.5 is QP or period-4, not
#   chaotic; 89.5 is chaotic (0-1 test K > 0.5 on all four; the paper says quasi-periodic, and
#   the fixed-start run called it QP: a torus-breakdown borderline); 119 is period-1 or chaotic,
#   never period-2. Coexistence is everywhere above omega ~ 20: the 240-point continuation
#   (toolkit path below) shows a large-amplitude period-2 branch on the way up from 20 to 113
#   beside the small-amplitude structure (period-4 band 40-55, chaos 68-78, QP/chaos 82-95) on
#   the way down.
# - Truncation (FluidPipe_N4 beside FluidPipe, the same 480 continuation runs): the same class at
#   85 % of the (omega, branch) points, the same verdict at 83 %; the large-amplitude upward
#   branch is unchanged; the differences sit on the downward branch at 40-80 (N = 4: the
#   chaotic window moves to 62-68, QP patches at 44-49, period-6 near 76) and at omega < 11.
#   The unmatched named regimes are not rescued by N = 4 (47.5 becomes period-8 on the way down).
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
