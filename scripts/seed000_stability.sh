#!/usr/bin/env bash
# Stability map of the seed-000 tool + bit (issue #10): the rightmost characteristic root of
# the linearised tool + regenerative bit with the state-dependent delay
# (tests/seed000_reference/src/stability.rs) over spindle speed 1-32 rad/s x feed 0.5-30 m/h,
# for the physical default set (scenarios/seed000_external.toml) and the paper set
# (scenarios/seed000_paper.toml), with co-simulation points in each region.
# Writes results/seed000_stability/{physical,paper}/map.{csv,png,md} and points.csv.
# Usage: scripts/seed000_stability.sh   (~5 min on the 2-core machine)
set -euo pipefail
cd "$(dirname "$0")/.."
[ -f dist/fmi2/TwoMassTool.fmu ] && [ -f dist/fmi2/BitRock.fmu ] || scripts/build_fmus.sh
cargo build --release --quiet -p seed000_reference --bin seed000_stability
[ -x .venv/bin/python ] || scripts/setup_venv.sh
bin=target/release/seed000_stability
out=results/seed000_stability
# Physical set: stable cutting at (20 rad/s, 5 m/h) and (32, 1); torsional at the shipped
# (2 pi, 10) and at (8, 20). Each point 40 s from rest, verdict over 30-40 s.
"$bin" scenarios/seed000_external.toml --out "$out/physical" --points
# Paper set: axial chatter everywhere; co-simulated at (2 pi, 10) and (20, 5) over 1-4 s
# (the paper set's cone winds up and lets go near 8 s: not physics after that).
"$bin" scenarios/seed000_paper.toml --out "$out/paper" --point 6.283185307179586:10 \
    --point 20:5 --stop 4 --window 3
for set in physical paper; do
    .venv/bin/python scripts/seed000_stability.py "$out/$set"
done
