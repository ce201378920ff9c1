#!/usr/bin/env bash
# Builds every FMU in release mode and writes dist/fmi2/<Model>.fmu and dist/fmi3/<Model>.fmu,
# each with its Linux shared library and its Windows DLL. The DLLs are the FMU crates
# (fmus/*/fmu, fmus/*/fmu_*) cross-compiled for x86_64-pc-windows-gnu with Debian's MinGW-w64
# (scripts/install_system_deps.sh installs it) into target/x86_64-pc-windows-gnu/release/.
set -euo pipefail
cd "$(dirname "$0")/.."
windows=x86_64-pc-windows-gnu
if ! rustup target list --installed | grep -qx "$windows"; then
    rustup target add "$windows"
fi
if ! command -v x86_64-w64-mingw32-gcc >/dev/null; then
    echo "build_fmus.sh: x86_64-w64-mingw32-gcc not found: run scripts/install_system_deps.sh" >&2
    exit 1
fi
cargo build --release --workspace --quiet
fmu_crates=()
for manifest in fmus/*/fmu/Cargo.toml fmus/*/fmu_*/Cargo.toml; do
    fmu_crates+=(-p "$(sed -n 's/^name = "\(.*\)"$/\1/p' "$manifest" | head -n 1)")
done
cargo build --release --quiet --target "$windows" "${fmu_crates[@]}"
./target/release/fmu_package "$@"
