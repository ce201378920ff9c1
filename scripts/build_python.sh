#!/usr/bin/env bash
# Builds the drillcosim Python package (master/python: pyo3 + maturin) and installs it into the
# project's venv (.venv; scripts/setup_venv.sh calls this after the pinned requirements, maturin
# among them). Offline once the crates are in cargo's cache: maturin runs cargo, pip installs
# the local wheel without an index. Quick when up to date: cargo finds nothing to rebuild and
# the wheel is installed only when its native module changed.
#
# maturin builds in its own target directory (target/python): it compiles the extension with
# PYO3_BUILD_EXTENSION_MODULE set (no libpython link), which a plain `cargo build --workspace`
# does not, so sharing target/release would rebuild pyo3 and the package on every switch.
set -euo pipefail
cd "$(dirname "$0")/.."
PY=.venv/bin/python
[ -x "$PY" ] || { echo "build_python.sh: no .venv (run scripts/setup_venv.sh)" >&2; exit 2; }
export CARGO_TARGET_DIR="$PWD/target/python"
wheels="$CARGO_TARGET_DIR/wheels"
mkdir -p "$CARGO_TARGET_DIR"
rm -rf "$wheels"
t0=$(date +%s)
# --compatibility linux: a wheel for this machine's venv, not for upload (no manylinux audit).
nice "$PY" -m maturin build --release --quiet --manifest-path master/python/Cargo.toml \
    --interpreter "$PY" --compatibility linux --out "$wheels" >"$CARGO_TARGET_DIR/maturin.log" 2>&1 \
    || { cat "$CARGO_TARGET_DIR/maturin.log" >&2; exit 1; }
wheel=$(ls "$wheels"/drillcosim-*.whl)
so=$(ls "$CARGO_TARGET_DIR"/release/lib_drillcosim.so)
stamp=.venv/.drillcosim-python.sha
want=$(cat "$so" master/python/python/drillcosim/*.py master/python/pyproject.toml | sha256sum | cut -d' ' -f1)
if [ "$(cat "$stamp" 2>/dev/null)" != "$want" ] || ! "$PY" -c "import drillcosim" 2>/dev/null; then
    "$PY" -m pip install --quiet --disable-pip-version-check --no-index --no-deps \
        --force-reinstall "$wheel"
    echo "$want" > "$stamp"
    echo "drillcosim Python package installed into .venv ($(( $(date +%s) - t0 )) s)"
fi
