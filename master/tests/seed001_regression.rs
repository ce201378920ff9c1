//! Seed 001 regression: the pipe conveying pulsating fluid at ω = 21 (scenarios/seed001_pipe.toml:
//! FluidPipe alone, u0 = 4, μ = 0.4, β = 0.06, α = 0.005, κ = 5000) is period-2, as the seed's
//! Fig. 5b. The characteristic number is the stroboscopic value of η(0.5): the pipe snaps between
//! its two buckled states once per forcing period, so the section alternates between +η* and −η*.
//!
//! The run goes through the master (scenario::load + run_with) and the analysis library
//! (stroboscopic_section, classify_motion), as `drillcosim run` + `drillcosim analyze poincare`.

use drillcosim::scenario;
use drillcosim_analysis::csv_series::Series;
use drillcosim_analysis::signal::{classify_motion, stroboscopic_section, Motion, Tolerance};
use std::path::PathBuf;

/// |η(0.5)| on the section, from this test at tolerance 1e-8 (and FluidPipe's own test,
/// fmus/fluid_pipe/tests/physics.rs: ±0.0269377 after 300 periods).
const ETA_STAR: f64 = 0.026_937_7;

#[test]
fn omega_21_is_period_2_with_the_documented_amplitude() {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../scenarios/seed001_pipe.toml");
    let mut plan = scenario::load(&path).unwrap();
    let omega = 21.0;
    let period = 2.0 * std::f64::consts::PI / omega;
    // 200 forcing periods (τ ≈ 60: the mode-1 decay time 2/(αλ₁⁴) is ≈ 4 τ), with 50
    // communication steps per period so that the stroboscopic times k·period fall on recorded
    // rows (the section's linear interpolation is then exact up to round-off).
    plan.sim.stop = 200.0 * period;
    plan.sim.step = period / 50.0;
    plan.every = 1;
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("seed001_omega21.csv");
    let o = plan.override_start("pipe.omega", omega).unwrap();
    drillcosim::run(
        &plan,
        &drillcosim::RunOptions::overriding(&[o]),
        &csv,
        &mut |_| {},
    )
    .unwrap();

    let s = Series::read(&csv).unwrap();
    let (t, x, y) = (
        &s.time,
        s.values("pipe.eta_050").unwrap(),
        s.values("pipe.eta_dot_050").unwrap(),
    );
    // Section over the last 100 periods.
    let t0 = 100.0 * period;
    let section = stroboscopic_section(t, x, y, t0, period).unwrap();
    assert!(section.points.len() >= 99, "{}", section.points.len());
    let skip = t.partition_point(|&v| v < t0);
    let tol = Tolerance::relative(1e-3, &x[skip..], &y[skip..]);
    assert_eq!(
        classify_motion(&section.points, tol, 32),
        Motion::Periodic(2)
    );

    // The two points are ±η*: alternate signs, equal magnitudes. Tolerance 1e-6 absolute
    // (3.7e-5 relative): the FMU integrates at relative tolerance 1e-8 and the attractor is a
    // stable period-2 orbit (errors do not grow), so 1e-6 is two orders above the integration
    // error yet 100× below the effect of a 1 % change of a parameter (checked through the same
    // master: μ = 0.404 gives 0.0270378, μ = 0.396 0.0268374, u0 = 4.04 0.0271626).
    for w in section.points.windows(2) {
        assert!(w[0][0] * w[1][0] < 0.0, "no sign alternation: {w:?}");
    }
    for p in &section.points {
        assert!(
            (p[0].abs() - ETA_STAR).abs() < 1e-6,
            "|η(0.5)| on the section = {} (expected {ETA_STAR})",
            p[0].abs()
        );
    }
}

/// |η(0.5)| on the section at the identified point of scenarios/seed001_bench.toml (u0 = 3.55,
/// μ = 0.4, β = 0.4225, α = 0.004375, scripts/seed001_identify.py), from `drillcosim run` at
/// tolerance 1e-8 after 200 periods.
const ETA_STAR_IDENTIFIED: f64 = 0.031_615_33;

/// The identified point (the scenario the continuation diagrams and the benchmark run) keeps
/// the seed's period-2 at ω = 21 (Fig. 5b), at its own amplitude. The scenario records one row
/// per forcing period (every = 50 of 50 steps per period), i.e. the section itself.
#[test]
fn identified_point_omega_21_is_period_2() {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../scenarios/seed001_bench.toml");
    let mut plan = scenario::load(&path).unwrap();
    let period = 2.0 * std::f64::consts::PI / 21.0;
    assert!((plan.sim.step - period / 50.0).abs() < 1e-15 && plan.every == 50);
    plan.sim.stop = 200.0 * period;
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("seed001_identified.csv");
    drillcosim::run(&plan, &drillcosim::RunOptions::default(), &csv, &mut |_| {}).unwrap();
    let s = Series::read(&csv).unwrap();
    let x = s.values("pipe.eta_050").unwrap();
    // Rows 0..=200 are the forcing phases 0; the last 100 are the attractor.
    assert_eq!(x.len(), 201);
    let section: Vec<[f64; 2]> = x[101..].iter().map(|&v| [v, 0.0]).collect();
    let tol = Tolerance::relative(1e-3, &x[101..], &x[101..]);
    assert_eq!(classify_motion(&section, tol, 32), Motion::Periodic(2));
    // ±η*, alternating. Tolerance 1e-6 absolute, as above: a stable period-2 orbit integrated
    // at relative tolerance 1e-8, while a 1 % change of μ moves η* by 8.0e-5 and of u0 by
    // 2.5e-4 (drillcosim run --set pipe.mu=0.404: 0.0316957; pipe.u0=3.5855: 0.0318619).
    for w in x[101..].windows(2) {
        assert!(w[0] * w[1] < 0.0, "no sign alternation: {w:?}");
    }
    for v in &x[101..] {
        assert!(
            (v.abs() - ETA_STAR_IDENTIFIED).abs() < 1e-6,
            "|η(0.5)| on the section = {} (expected {ETA_STAR_IDENTIFIED})",
            v.abs()
        );
    }
}
