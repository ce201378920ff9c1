#!/usr/bin/env bash
# Seed 001 (pipe conveying pulsating fluid) at the identified point, end to end:
#   scripts/reproduce_seed001.sh [--quick] [--jobs N] [--identify]
# → results/seed001/report.md with
#   1. the bifurcation diagrams over omega in [0.5, 120] (240 points) by continuation up and down
#      with initial-state ensembles (`drillcosim sweep --continuation both --ensemble M`), every
#      attractor marked by branch and member (`drillcosim analyze bifurcation`), for FluidPipe
#      (N = 2, 3 members) and FluidPipe_N4 (2 members);
#   2. the N = 2 vs N = 4 sensitivity figure and table (scripts/seed001_compare_n.py);
#   3. the regime table: every named regime of the seed (the ten of Fig. 5, and Figs. 4b, 6a,
#      8a, 10a), each approached by continuation from both sides with 4 ensemble members at the
#      identified point (scripts/seed001_identify.py --budget 1: one evaluation of the objective
#      at its START/START2, the identified point), N = 2, and the ten of Fig. 5 for N = 4.
#   --identify first re-runs the identification itself (scripts/seed001_identify.py --budget 18
#   --budget2 10 --members 4: about 25 evaluations of ~30-45 s CPU each) into results/seed001_id.
#   --quick: 60 omega points, fewer members (a smoke run, not for conclusions).
# Runtime of the full run (no --identify), 2026-12-17, shared 2-core machine (other engineers
# building): 303 s at a load average falling from ~6 to ~4 (sweeps + diagrams 231 s, N-comparison
# 10 s, regime tables 62 s), 534 s in an earlier run at a load of ~8; the report's last line
# gives each run's own.
#
# FINDINGS, 2026-12-17 (identification: results/seed001_id*/identify.log, 18 + 20 stage-1 and
# 10 + 8 + 8 stage-2 compass evaluations, 4 members, continuation from ±0.5 on both sides):
# - Identified point: u0 3.55, mu 0.4, beta 0.4225, alpha 0.004375, kappa 5000, the model's
#   omega = the seed's (omega_scale searched over 0.85-1.15: 0.925 and 1.075 both score lower).
#   Fig. 5's ten named regimes: 6 of 10 on some attractor (8 C, 21 P2, 47.5 P4, 59.5 C, 89.5 QP,
#   119 P2), 3 of 10 on the plain upward sweep from q = (0.01, 0); the earlier grid optimum
#   (u0 4, beta 0.35, alpha 0.002) scores 5 of 10 under the same evaluation.
# - The four misses: 29.9 QP: period-2 on every attractor of the ±0.5 approach (the paper's own
#   text puts 29.9 inside its inverse-period-doubling range 10.55-33.1; the diagram's downward
#   member 2 shows the toolkit's quasi-periodic verdict at 22-30: a coexisting attractor the
#   short approach misses). 35 C: period-2/4/6/12 — a period-doubling cascade that does not
#   complete at N = 2 (N = 4 finds one chaotic attractor there: a truncation effect). 46.35 P8:
#   period-4/2 — the period-4 band (down branch 30-51) has no period-8 stage at either N.
#   110 C: period-2/1 — the large-amplitude chaos the seed reports over [66.25, 120] sits at
#   72-89 here and ends before 110 (range shift; N = 4: 72-85).
# - N = 4 at the same point: also 6 of 10, not the same six (gains 35 C, loses 89.5 QP); the
#   diagrams agree in class at 78 % of the (omega, branch, member) runs; they differ at
#   omega < 7, on the down branch at 49-82 (N = 4's period-4 band ends at 49, its QP band at 72)
#   and in the up branch's chaotic band, 72-85 at N = 4 against 72-89 at N = 2.
# - Supports (Figs. 4b, 6a, 8a, 10a; k as printed scaled by 10^log_sa, 10^log_sb — only k/kappa
#   matters —, xi_a, xi_b and the unstated omega of the mu/beta/u0 sweeps): omega 34.75,
#   log_sa 0, log_sb -1, xi_a 0.5, xi_b 0.7: 5 of 13 (6 of 13 at the intermediate beta 0.495).
#   Most misses are period-2 where the seed reports chaos or QP: at any omega tried (21, 34.75,
#   48.5) the mu/beta/u0 sweeps stay periodic over most of their range.
set -euo pipefail
cd "$(dirname "$0")/.."
T0=$(date +%s)
[ -x target/release/drillcosim ] && [ -f dist/fmi2/FluidPipe.fmu ] && [ -f dist/fmi2/FluidPipe_N4.fmu ] \
    || scripts/build_fmus.sh
[ -x .venv/bin/python ] || scripts/setup_venv.sh
OUT=results/seed001
mkdir -p "$OUT"
QUICK=""
IDENTIFY=""
JOBS=$(nproc)
for a in "$@"; do
    case "$a" in
        --quick) QUICK=--quick ;;
        --identify) IDENTIFY=1 ;;
        --jobs) ;;
        *) [[ "$a" =~ ^[0-9]+$ ]] && JOBS=$a ;;
    esac
done
COUNT=240 M2=3 M4=2 MID=4
[ -n "$QUICK" ] && COUNT=60 M2=2 M4=1 MID=2
# The forcing-frequency scaling of the identified point (seed001_identify.py START omega_scale):
# the model is run at OMEGA_SCALE x the seed's omega.
OMEGA_SCALE=$(.venv/bin/python -c "import sys; sys.path.insert(0, 'scripts'); import seed001_identify as m; print(m.START['omega_scale'])")
PERTURB=(--perturb 'pipe.q[1]=-0.08:0.08' --perturb 'pipe.q[2]=-0.03:0.03' --perturb 'pipe.q_dot[1]=-1:1')

# 0. (optional) the identification itself.
if [ -n "$IDENTIFY" ]; then
    .venv/bin/python scripts/seed001_identify.py --stage both --budget 18 --budget2 10 \
        --members 4 --jobs "$JOBS" --out results/seed001_id
fi

# 1. Diagrams by continuation + ensembles, N = 2 and N = 4.
for model in FluidPipe FluidPipe_N4; do
    members=$M2
    [ "$model" = FluidPipe_N4 ] && members=$M4
    sed "s|FluidPipe.fmu|$model.fmu|" scenarios/seed001_bench.toml > "scenarios/.seed001_$model.toml"
    SW="$OUT/sweep_$model"
    rm -rf "$SW"
    ./target/release/drillcosim sweep "scenarios/.seed001_$model.toml" --parameter pipe.omega \
        --from 0.5 --to 120 --count $COUNT --continuation both --ensemble "$members" --seed 1 \
        "${PERTURB[@]}" --periods 400 --steps-per-period 50 --jobs "$JOBS" --out "$SW" >/dev/null
    rm -f "scenarios/.seed001_$model.toml"
    ./target/release/drillcosim analyze bifurcation "$SW" -c pipe.eta_050 --angular-frequency \
        --transient-periods 300 --out "$OUT/toolkit_$model" > "$OUT/toolkit_omega_$model.txt"
done
T1=$(date +%s)

# 2. N = 2 against N = 4.
.venv/bin/python scripts/seed001_compare_n.py "$OUT/toolkit_omega_FluidPipe.txt" \
    "$OUT/toolkit_omega_FluidPipe_N4.txt" --sweeps "$OUT/sweep_FluidPipe" "$OUT/sweep_FluidPipe_N4" \
    --png "$OUT/n2_vs_n4.png" --omega-scale "$OMEGA_SCALE" > "$OUT/n2_vs_n4.md"
T2=$(date +%s)

# 3. The regime table at the identified point (N = 2: all named points; N = 4: Fig. 5's ten).
rm -f "$OUT"/regimes/identify.log
.venv/bin/python scripts/seed001_identify.py --stage both --budget 1 --members $MID \
    --jobs "$JOBS" --out "$OUT/regimes" > /dev/null
.venv/bin/python scripts/seed001_identify.py --stage 1 --budget 1 --members $MID \
    --jobs "$JOBS" --out "$OUT/regimes" --fmu dist/fmi2/FluidPipe_N4.fmu > /dev/null
T3=$(date +%s)

{
    echo "# Seed 001 at the identified point (scripts/reproduce_seed001.sh $QUICK)"
    echo
    echo "Identified point: \`scenarios/seed001_bench.toml\` [fmus.pipe.start] (k_a = k_b = 0), omega scale $OMEGA_SCALE;"
    echo "the supports' point of Figs. 4b/6a/8a/10a: START2 of scripts/seed001_identify.py."
    echo
    echo "## 1. Regime table, N = 2 (FluidPipe)"
    echo
    cat "$OUT/regimes/regimes_FluidPipe.md"
    echo
    echo "## 2. Regime table, N = 4 (FluidPipe_N4), Fig. 5's ten"
    echo
    cat "$OUT/regimes/regimes_FluidPipe_N4.md"
    echo
    echo "## 3. Diagrams by continuation and ensembles (toolkit)"
    echo
    echo "\`drillcosim sweep scenarios/seed001_bench.toml --parameter pipe.omega --from 0.5 --to 120 --count $COUNT --continuation both --ensemble M --seed 1 ${PERTURB[*]} --periods 400 --steps-per-period 50\`"
    echo "(M = $M2 for N = 2, $M4 for N = 4) + \`drillcosim analyze bifurcation DIR -c pipe.eta_050 --angular-frequency --transient-periods 300\`:"
    echo
    echo "![N = 2](toolkit_FluidPipe/sweep_FluidPipe_pipe.eta_050_bifurcation.png)"
    echo "![N = 4](toolkit_FluidPipe_N4/sweep_FluidPipe_N4_pipe.eta_050_bifurcation.png)"
    echo
    echo "## 4. Sensitivity to N (N = 2 against N = 4)"
    echo
    echo "![N = 2 vs N = 4](n2_vs_n4.png)"
    echo
    cat "$OUT/n2_vs_n4.md"
    echo
    echo "Runtime: sweeps + diagrams $((T1 - T0)) s, comparison $((T2 - T1)) s, regime tables $((T3 - T2)) s; total $(( $(date +%s) - T0 )) s (load average at the end: $(cut -d' ' -f1-3 /proc/loadavg))."
} > "$OUT/report.md"
echo "wrote $OUT/report.md"
