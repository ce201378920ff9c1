#!/usr/bin/env bash
# System packages the project needs at run time, installed only when missing (idempotent).
#   fonts-dejavu-core: the TrueType font (DejaVuSans.ttf) that drillcosim_analysis's PNG plots
#   load at run time (plotters' ab_glyph text; no fontconfig or freetype needed, SVG needs none).
#   gcc-mingw-w64-x86-64: Debian's MinGW-w64 toolchain (x86_64-w64-mingw32-gcc and binutils),
#   the linker of the Windows DLLs that scripts/build_fmus.sh cross-compiles for
#   x86_64-pc-windows-gnu, and the compiler of the wine test's loader (tests/windows/).
#   wine, wine64: runs the Windows loader and DLLs in tests/python/test_windows.py.
set -euo pipefail

packages=(fonts-dejavu-core gcc-mingw-w64-x86-64 wine wine64)

missing=()
for p in "${packages[@]}"; do
    if ! dpkg -s "$p" >/dev/null 2>&1; then
        missing+=("$p")
    fi
done

if [ ${#missing[@]} -eq 0 ]; then
    echo "system packages present: ${packages[*]}"
    exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then
    SUDO="sudo"
fi
echo "installing system packages: ${missing[*]}"
$SUDO apt-get update
$SUDO env DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends "${missing[@]}"
