#!/usr/bin/env bash
# The main job: builds the FMUs and the master, and runs the most complete scenario the project
# has through the drillcosim master (today: seed 002, torsional chain + RSS + Spanos bit),
# writing results/<scenario>.csv and a plot; plus every FMU's default experiment (fmpy).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup_venv.sh
scripts/build_fmus.sh
scenario=scenarios/seed002_rss_chain.toml
./target/release/drillcosim run "$scenario" --out results/seed002_rss_chain.csv
.venv/bin/python scripts/plot_csv.py results/seed002_rss_chain.csv \
    --columns chain.Omega chain.omega chain.twist bit.T_bit rss.T_Y rss.N chain.P_in bit.delta_c \
    --title "Seed 002: torsional chain + RSS + Spanos bit (drillcosim master)"
for fmu in dist/fmi2/*.fmu; do
    .venv/bin/python scripts/simulate_default.py "$fmu" --out results
done
