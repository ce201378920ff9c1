#!/usr/bin/env bash
# The main job: builds the FMUs and runs the most complete scenario the project has.
# For now: TwoMassTool's default experiment through fmpy (CS), results to results/.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup_venv.sh
scripts/build_fmus.sh
.venv/bin/python scripts/simulate_default.py dist/fmi2/TwoMassTool.fmu --out results
