#!/usr/bin/env bash
# The project's own fuzzing, long round: every target of tests/fuzz with N mutants each
# (default 20000; CI runs a short round of 100-2000 per target inside scripts/test.sh).
#   scripts/fuzz.sh [cases] [target]     e.g. scripts/fuzz.sh 100000 model_description_parser
# Targets: scenario_parser, model_description_parser, fmu_unpacker, loader_checks,
# fmu_state_deserialiser. A failure prints the minimal failing input (proptest shrinks it).
set -euo pipefail
cd "$(dirname "$0")/.."
cases="${1:-20000}"
target="${2:-}"
[ -d dist/fmi2 ] || scripts/build_fmus.sh
PROPTEST_CASES="$cases" cargo test --release -p drillcosim_fuzz --test targets -- --test-threads 1 --nocapture $target
