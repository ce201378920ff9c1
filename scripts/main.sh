#!/usr/bin/env bash
# The main job: builds the FMUs and runs the most complete scenario the project has.
# Until the master runs coupled scenarios: every FMU's default experiment through fmpy (CS),
# each written to results/<Model>.csv and results/<Model>.png.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup_venv.sh
scripts/build_fmus.sh
for fmu in dist/fmi2/*.fmu; do
    .venv/bin/python scripts/simulate_default.py "$fmu" --out results
done
