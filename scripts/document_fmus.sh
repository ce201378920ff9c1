#!/usr/bin/env bash
# Regenerates each FMU's documentation plot (fmus/<crate>/default_experiment.png) from its
# default experiment in fmpy, then repackages so the plot ships in documentation/.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup_venv.sh
scripts/build_fmus.sh
tmp=$(mktemp -d)
while IFS=$'\t' read -r model dir; do
    .venv/bin/python scripts/simulate_default.py "dist/fmi2/$model.fmu" --out "$tmp"
    cp "$tmp/$model.png" "$dir/default_experiment.png"
done < dist/fmi2/index.tsv
rm -rf "$tmp"
scripts/build_fmus.sh
