#!/usr/bin/env bash
# The whole test suite: Rust tests (unit, physics, FMI conformance through the C ABI), the
# fmpy cross-checks and the drillcosim Python package's tests. Sets up everything it needs (venv
# with the package built into it) itself. One build profile: release.
set -uo pipefail
cd "$(dirname "$0")/.."
set -e
scripts/install_system_deps.sh
scripts/setup_venv.sh
scripts/build_fmus.sh
set +e
status=0
echo "== cargo fmt / clippy"
cargo fmt --all -- --check || status=1
cargo clippy --release --workspace --all-targets --quiet -- -D warnings || status=1
echo "== Rust tests"
cargo test --release --workspace --no-fail-fast 2>&1 | tee target/cargo-test.log
[ "${PIPESTATUS[0]}" -eq 0 ] || status=1
echo "== Rust test summary"
grep -E "^test result:" target/cargo-test.log | awk '{p+=$4; f+=$6; i+=$8} END {printf "%d passed, %d failed, %d skipped\n", p, f, i}'
echo "== fmi-rs (an independent Rust importer) loads every FMU"
scripts/fmi_rs_check.sh || status=1
echo "== fmpy cross-checks and the drillcosim Python package (pytest)"
# Temporary files in the clone (replaced by each run), not piling up in /tmp (~1 GB a run).
.venv/bin/python -m pytest -q tests/python --basetemp target/pytest-tmp
rc=$?
# pytest's exit 5 means "no tests collected": not a failure of the code under test.
[ "$rc" -eq 0 ] || [ "$rc" -eq 5 ] || status=1
exit $status
