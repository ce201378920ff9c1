#!/usr/bin/env bash
# Seed 000 end to end (issue #7): the two-mass tool with the Morse cone and regenerative
# cutting, time series of WOB, torque and bit speed, spectra, spectrograms and band energies
# against the bands the paper reports, and a step-convergence check; writes
# results/seed000/report.md with its figures. Usage:
#   scripts/reproduce_seed000.sh [--quick]   (~8 min; --quick: without the monolithic reference, ~4 min)
#
# Findings (2-core machine; details and numbers in the report):
# - Step convergence (bit speed against the monolithic reference, tests/seed000_reference):
#   within 5 % of its range up to 5 s for h <= 2e-4 s (2e-4: 4.2 %, 5e-5: 1.3 % at 5 s), 12-48 %
#   at 6 s. The Morse cone winds up (phi2 - phi1 grows 0.98 rad/s: the bit's mean speed 5.0 rad/s
#   is below the spindle's 6.28) and lets go at ~8 s; after that no run follows another
#   pointwise, and only h = 5e-5 s matches the reference's statistics over 8-12 s (longest
#   stick 1.8 vs 2.4 s, max WOB 41 vs 46 kN, 10 vs 13 % of w1 energy < 1 Hz); h >= 1e-4 s
#   chatter and overshoot the WOB 3-5x. So scenarios/seed000_long.toml runs at 5e-5 s.
# - 1-6 s (drilling): stick-slip of the bit against the constant spindle, w1 0.5-32 rad/s, at
#   1.555 Hz (the tool's lowest constrained torsional mode, 1.57 Hz) with harmonics 3.13,
#   4.63 Hz: 93.7 % of w1's energy in the paper's 1-5 Hz "loading" band (matches), 0.2 % below
#   1 Hz (the paper's 0.5 Hz "slippage"/stick-slip < 1 Hz: does not match in this phase). Bit
#   pauses of ~0.2 s (paper: tenths of a second) match; slips reach 6x the mean speed (paper:
#   2-3x) - no torsional damping in eq 10. WOB/TOB mostly ramp with the depth of cut; their
#   oscillating parts sit at 2-3 Hz (WOB) and 4.6/7.8 Hz (TOB), not the paper's 1-2 Hz torque.
# - 8-20 s (after the release): slow stick-slip, sticks up to 1.8 s, 23 % of w1 energy < 1 Hz,
#   peaks 0.27-0.42 Hz - qualitatively the paper's "slippage"; but WOB up to 267 kN on a 5 cm
#   bit (unphysical), and only 8-12 s is checked against the reference.
# - The paper gives no parameters: all frequencies follow from our chosen c1, J2, k1, d.
# - Regression: master/tests/seed000_regression.rs (dominant w1 frequency 1.555 +- 0.02 Hz and
#   loading-band share 0.939 +- 0.01 over 1-6 s at h = 2e-4 s).
set -euo pipefail
cd "$(dirname "$0")/.."
[ -x target/release/drillcosim ] && [ -f dist/fmi2/TwoMassTool.fmu ] && [ -f dist/fmi2/BitRock.fmu ] \
    || scripts/build_fmus.sh
[ -x .venv/bin/python ] || scripts/setup_venv.sh
if [ "${1:-}" = "--quick" ]; then
    .venv/bin/python scripts/seed000_report.py
else
    .venv/bin/python scripts/seed000_report.py --reference "$@"   # --reuse: keep earlier CSVs
fi
