//! Seed 000 regression (issue #7): the characteristic number of the reproduction
//! (scripts/reproduce_seed000.sh) — the dominant frequency of the bit speed's stick-slip cycle
//! while the tool drills, and the share of its energy in the paper's 1–5 Hz "loading" band.
//!
//! Scenario: scenarios/seed000_external.toml (tool + bit, Morse cone and depth of cut coupled by
//! the master, h = 2e-4 s), run to 6 s; spectrum of tool.w1 over 1–6 s (Hann, mean removed,
//! resolution 0.2 Hz). This window is the converged one: over 0–5 s the bit speed at h = 4e-4,
//! 2e-4, 1e-4, 5e-5 s is within 12.7, 4.2, 2.3, 1.3 % of its range of the monolithic reference
//! (tests/seed000_reference), and the cycle's frequency and band shares agree to 0.004 Hz and
//! 0.2 % up to 6 s; the Morse cone winds up (φ2 − φ1 grows ~1 rad/s) and lets go at ~8 s,
//! after which the runs no longer agree pointwise.
//!
//! Measured (peak refined by a parabola through the log amplitudes): 1.5582, 1.5550, 1.5549,
//! 1.5547 Hz at h = 4e-4 … 5e-5 s; the analytic lowest constrained torsional mode of the tool is
//! 1.57 Hz (fmus/two_mass_tool/README.md). Loading-band share 93.92, 93.89, 93.79, 93.73 %.
//! Tolerances: ±0.02 Hz, six times the spread over the steps and a tenth of the resolution, so
//! the test trips when the cycle moves off the tool's torsional mode (1.3 %) but not on round-off
//! or a step change; ±1 % on the band share, five times its spread over the steps.
//! Needs dist/fmi2 (scripts/build_fmus.sh); ~2 s in release.

use drillcosim_analysis::csv_series::Series;
use drillcosim_analysis::signal::{band_energy, spectrum, Band, SpectrumOptions};
use std::path::PathBuf;

#[test]
fn seed000_stick_slip_cycle_frequency_and_loading_band() {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..");
    let dist = root.join("dist/fmi2");
    assert!(
        dist.join("TwoMassTool.fmu").is_file() && dist.join("BitRock.fmu").is_file(),
        "dist/fmi2 missing: run scripts/build_fmus.sh"
    );
    let text = std::fs::read_to_string(root.join("scenarios/seed000_external.toml")).unwrap();
    assert!(text.contains("\nstop = 5.0") && text.contains("\nstep = 2e-4"));
    let dir = tempfile::tempdir().unwrap();
    let text = text
        .replace("\nstop = 5.0", "\nstop = 6.0")
        .replace("\"../dist/fmi2/", &format!("\"{}/", dist.display()));
    let scen = dir.path().join("seed000_regression.toml");
    std::fs::write(&scen, text).unwrap();
    let plan = drillcosim::scenario::load(&scen).unwrap();
    let csv = dir.path().join("seed000.csv");
    drillcosim::run_with(&plan, &[], &csv, &mut |_| {}).unwrap();

    let series = Series::read(&csv).unwrap();
    let t = series.time.clone();
    let w = series.values("tool.w1").unwrap();
    let x: Vec<f64> = t
        .iter()
        .zip(w)
        .filter(|(t, _)| **t >= 1.0 - 1e-9 && **t <= 6.0 + 1e-9)
        .map(|(_, w)| *w)
        .collect();
    let dt = t[1] - t[0];
    let spec = spectrum(&x, dt, &SpectrumOptions::default()).unwrap();
    let peak = spec.peaks(0.01, 5)[0];
    eprintln!(
        "seed000: dominant bit-speed frequency {:.4} Hz (resolution {:.3} Hz)",
        peak.frequency,
        spec.resolution()
    );
    assert!(
        (peak.frequency - 1.555).abs() < 0.02,
        "dominant bit-speed frequency {} Hz, expected 1.555 ± 0.02 Hz",
        peak.frequency
    );
    let loading = band_energy(&spec, &[Band::new("loading", 1.0, 5.0)])[0].fraction;
    eprintln!("seed000: loading-band (1-5 Hz) share {:.4}", loading);
    assert!(
        (loading - 0.939).abs() < 0.01,
        "loading-band share {loading}, expected 0.939 ± 0.01"
    );
}
