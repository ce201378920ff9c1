//! Seed 000 regression (issues #7, #10): the characteristic numbers of the reproduction
//! (scripts/reproduce_seed000.sh) — the dominant frequency of the bit speed's torsional
//! (stick-slip) cycle and the share of its energy in the paper's 1–5 Hz "loading" band.
//!
//! Scenario: scenarios/seed000_external.toml as shipped (physical defaults, deepest-cut rule,
//! h = 2e-4 s), run to 30 s; spectrum of tool.w1 over 10–30 s (Hann, mean removed, resolution
//! 0.05 Hz). The operating point is in the stability map's torsional region (rightmost root
//! 0.125 + 8.40i, 1.337 Hz), and the motion is a limit cycle converged in the step: over
//! 10–60 s h = 2e-4, 1e-4, 5e-5 s match the monolithic reference's statistics to < 1 %
//! (results/seed000/report.md).
//!
//! Measured over 10–30 s (peak refined by a parabola through the log amplitudes): 1.3416,
//! 1.3415, 1.3415, 1.3415 Hz at h = 4e-4 … 5e-5 s; loading-band share 99.42, 99.37, 99.35,
//! 99.35 %. Tolerances: ±0.02 Hz, 0.4 of the resolution, so the test trips when the cycle
//! moves off the linear root (1.5 %) but not on round-off or a step change; ±0.35 % on the band
//! share, five times its spread over the steps.
//! Needs dist/fmi2 (scripts/build_fmus.sh); ~3 s in release.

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
    assert!(text.contains("\nstop = 60.0") && text.contains("\nstep = 2e-4"));
    let dir = tempfile::tempdir().unwrap();
    let text = text
        .replace("\nstop = 60.0", "\nstop = 30.0")
        .replace("\"../dist/fmi2/", &format!("\"{}/", dist.display()));
    let scen = dir.path().join("seed000_regression.toml");
    std::fs::write(&scen, text).unwrap();
    let plan = drillcosim::scenario::load(&scen).unwrap();
    let csv = dir.path().join("seed000.csv");
    drillcosim::run(&plan, &drillcosim::RunOptions::default(), &csv, &mut |_| {}).unwrap();

    let series = Series::read(&csv).unwrap();
    let t = series.time.clone();
    let w = series.values("tool.w1").unwrap();
    let x: Vec<f64> = t
        .iter()
        .zip(w)
        .filter(|(t, _)| **t >= 10.0 - 1e-9 && **t <= 30.0 + 1e-9)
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
        (peak.frequency - 1.3415).abs() < 0.02,
        "dominant bit-speed frequency {} Hz, expected 1.3415 ± 0.02 Hz",
        peak.frequency
    );
    let loading = band_energy(&spec, &[Band::new("loading", 1.0, 5.0)])[0].fraction;
    eprintln!("seed000: loading-band (1-5 Hz) share {:.4}", loading);
    assert!(
        (loading - 0.9937).abs() < 0.0035,
        "loading-band share {loading}, expected 0.9937 ± 0.0035"
    );
}
