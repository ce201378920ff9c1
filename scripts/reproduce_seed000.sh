#!/usr/bin/env bash
# Seed 000 end to end on physical runs (issues #7, #10): the two-mass tool with the Morse cone
# and regenerative cutting (deepest-cut rule, physical defaults), 60 s of WOB, torque and bit
# speed, spectra, spectrograms and band energies against the bands the paper reports, and the
# step-convergence study against the monolithic reference; writes results/seed000/report.md
# with its figures. Usage:
#   scripts/reproduce_seed000.sh [--reuse]   (~5 min on the 2-core machine; --reuse keeps CSVs)
#
# Findings (2-core machine, last run; the report has every number):
# - Regime at the shipped point (10 m/h, 60 rpm; the stability map's torsional region, root
#   0.125 + 8.40i): a torsional limit cycle of the bit against the constant spindle, close to
#   stick-slip: w1 0.80-13.1 rad/s (mean 6.290), below 1 rad/s 13 % of the time in dips of
#   median 0.10 s, peak/mean 2.1; WOB 4.4-6.1 kN, TOB 156-228 N m, h 0.57-0.85 mm, cone twist
#   0.16-0.24 rad. Stays physical over the 60 s.
# - Stick-slip frequency 1.342 Hz (resolution 0.02 Hz) with harmonics 2.68, 6.71 Hz; bands of
#   w1 <1 / 1-5 / 1-10 Hz: 0.0 / 99.4 / 99.5 % (WOB 0.0 / 96.9 / 99.2, TOB 0.0 / 95.9 / 98.7):
#   the paper's 1-5 Hz "loading" matches, its sub-Hz "slippage" does not (no energy below 1 Hz).
# - Steps: against the monolithic reference over 10-60 s, h = 2e-4, 1e-4, 5e-5 s give w1 mean,
#   std, WOB, TOB, h within 1 % and the same line (1.340 Hz); 4e-4 s misses the std by 2.2 %.
#   Pointwise, every step stays within 5 % of the range for 60 s (2e-4 s: 3.2 % at 60 s, the
#   limit cycle's phase). seed000_internal (2e-4 s) agrees with the reference to 0.15 %.
set -euo pipefail
cd "$(dirname "$0")/.."
[ -x target/release/drillcosim ] && [ -f dist/fmi2/TwoMassTool.fmu ] && [ -f dist/fmi2/BitRock.fmu ] \
    || scripts/build_fmus.sh
[ -x .venv/bin/python ] || scripts/setup_venv.sh
.venv/bin/python scripts/seed000_report.py "$@"
