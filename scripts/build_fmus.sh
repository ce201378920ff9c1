#!/usr/bin/env bash
# Builds every FMU in release mode and writes dist/fmi2/<Model>.fmu.
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release --workspace --quiet
./target/release/fmu_package "$@"
