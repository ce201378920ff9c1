#!/usr/bin/env bash
# Convergence of the seed-000 co-simulation (internal and external coupling) to the monolithic
# reference (tests/seed000_reference): prints, per scenario, the error against the reference and
# the measured order for each communication step. Usage:
#   scripts/seed000_convergence.sh [STOP_S] [STEPS]     (defaults: 2 s, 4e-4,2e-4,1e-4,5e-5)
# Results (reference and co-simulation CSVs) go to results/seed000_convergence/.
set -euo pipefail
cd "$(dirname "$0")/.."
STOP="${1:-2}"
STEPS="${2:-4e-4,2e-4,1e-4,5e-5}"
cargo build --release --quiet -p seed000_reference
[ -f dist/fmi2/TwoMassTool.fmu ] && [ -f dist/fmi2/BitRock.fmu ] || scripts/build_fmus.sh
OUT=results/seed000_convergence
mkdir -p "$OUT/internal" "$OUT/external"
for s in internal external; do
    echo "== seed000_$s: stop $STOP s, steps $STEPS =="
    ./target/release/seed000_reference "scenarios/seed000_$s.toml" --stop "$STOP" \
        --dt-out 8e-4 --out "$OUT/$s/reference.csv" --cosim "$STEPS"
done
