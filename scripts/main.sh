#!/usr/bin/env bash
# The main job: builds the FMUs and the master, and runs the project's scenarios through the
# drillcosim master (seed 002: torsional chain + RSS + Spanos bit; seed 000: tool + bit with the
# Morse-cone constraint and the depth-of-cut delay buffer), writing results/<scenario>.csv and a
# plot of each; plus every FMU's default experiment (fmpy).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup_venv.sh
scripts/build_fmus.sh
scenario=scenarios/seed002_rss_chain.toml
./target/release/drillcosim run "$scenario" --out results/seed002_rss_chain.csv
.venv/bin/python scripts/plot_csv.py results/seed002_rss_chain.csv \
    --columns chain.Omega chain.omega chain.twist bit.T_bit rss.T_Y rss.N chain.P_in bit.delta_c \
    --title "Seed 002: torsional chain + RSS + Spanos bit (drillcosim master)"
# Seed 000, both coupling paths: the master's Morse-cone constraint and delay buffer, and the
# same couplings inside the FMUs.
for variant in external internal; do
    ./target/release/drillcosim run "scenarios/seed000_$variant.toml" --out "results/seed000_$variant.csv"
    .venv/bin/python scripts/plot_csv.py "results/seed000_$variant.csv" \
        --columns tool.x1 tool.v1 tool.w1 tool.lambda tool.g bit.WOB bit.TOB bit.h \
        --title "Seed 000: tool + bit, couplings $variant (drillcosim master)"
done
for fmu in dist/fmi2/*.fmu; do
    .venv/bin/python scripts/simulate_default.py "$fmu" --out results
done
