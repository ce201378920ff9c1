#!/usr/bin/env bash
# Third-party import check: every dist/fmi2/*.fmu loaded, instantiated (CS and ME) and run by
# the `fmi` crate (fmi-rs) and compared bit for bit with fmpy (tests/fmi_rs_check, a crate
# outside the workspace); every dist/fmi3/*.fmu through fmi-rs's FMI 3.0 importer in CS and ME,
# equal bit for bit to its FMI 2.0 build. Installs libclang-dev (fmi-rs builds its bindings with bindgen) when
# missing, builds the FMUs, runs the check with its own target dir.
set -euo pipefail
cd "$(dirname "$0")/.."
t0=$(date +%s)
if ! dpkg -s libclang-dev >/dev/null 2>&1; then
    echo "== installing libclang-dev (needed by fmi-rs's bindgen)"
    SUDO=""
    [ "$(id -u)" -eq 0 ] || SUDO="sudo"
    $SUDO apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq libclang-dev >/dev/null
fi
t1=$(date +%s)
scripts/setup_venv.sh
echo "== building the FMUs"
scripts/build_fmus.sh
t2=$(date +%s)
echo "== fmi-rs import check (tests/fmi_rs_check)"
export CARGO_TARGET_DIR="$PWD/target/fmi_rs_check"
mkdir -p "$CARGO_TARGET_DIR"
log="$CARGO_TARGET_DIR/cargo-test.log"
set +e
cargo test --release --manifest-path tests/fmi_rs_check/Cargo.toml -- --nocapture 2>&1 | tee "$log"
status=${PIPESTATUS[0]}
set -e
t3=$(date +%s)
echo "== fmi-rs check summary"
grep -E "^(ok|FAIL) " "$log" || true
grep -E "^test result:" "$log"
grep -E "^test result:" "$log" | awk '{p+=$4; f+=$6; i+=$8} END {printf "%d passed, %d failed, %d skipped\n", p, f, i}'
echo "time: apt $((t1 - t0)) s, venv + FMUs $((t2 - t1)) s, build + test $((t3 - t2)) s, total $((t3 - t0)) s"
exit "$status"
