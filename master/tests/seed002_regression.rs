//! Seed 002 regression (issue #11), through the master (scenario::load + run_with) and the
//! analysis library, as `drillcosim run` + `drillcosim analyze chaos` do it:
//!
//! 1. The baseline of Fig. 10a (`scenarios/seed002_baseline.toml`: Table 2 chain + Spanos bit
//!    with the stick-step friction law, no pads) is a self-excited stick-slip limit cycle: the
//!    BHA stops (|ω| < v_s) once per cycle, with a fixed period and stick fraction.
//! 2. A chaotic point of the route (`scenarios/seed002_lab.toml`: the same string with the pads
//!    forced at Ω_F and driven by the actuator's states) has a positive largest Lyapunov
//!    exponent in a band and a non-integer correlation dimension.
//!
//! Reference values come from `scripts/reproduce_seed002.sh` (results/seed002/report.md). Needs
//! dist/fmi2 (scripts/build_fmus.sh).

use drillcosim::scenario;
use drillcosim_analysis::csv_series::Series;
use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// Runs `scenarios/<name>` up to `stop` with start-value overrides; returns the series.
fn run(name: &str, stop: f64, overrides: &[(&str, f64)], dir: &Path) -> Series {
    let root = root();
    assert!(
        root.join("dist/fmi2/TorsionChain.fmu").is_file(),
        "dist/fmi2 missing: run scripts/build_fmus.sh"
    );
    let mut plan = scenario::load(&root.join("scenarios").join(name)).unwrap();
    plan.sim.stop = stop;
    let o: Vec<_> = overrides
        .iter()
        .map(|(k, v)| plan.override_start(k, *v).unwrap())
        .collect();
    let csv = dir.join(name.replace(".toml", ".csv"));
    drillcosim::run(
        &plan,
        &drillcosim::RunOptions::overriding(&o),
        &csv,
        &mut |_| {},
    )
    .unwrap();
    Series::read(&csv).unwrap()
}

/// Stick statistics of ω over `t ≥ from`: (stick fraction, onset times), a stick being
/// |ω| < v_s and an onset the first sample of a stick run.
/// Stick statistics of ω over `t ≥ from`, a stick being |ω| < v_s and an onset the first
/// sample of a stick run: (stick fraction over whole cycles — from the first onset to the
/// last —, onset times).
fn sticks(t: &[f64], w: &[f64], from: f64, v_s: f64) -> (f64, Vec<f64>) {
    let k0 = t.partition_point(|&x| x < from);
    let stuck = |k: usize| w[k].abs() < v_s;
    let onsets: Vec<usize> = (k0 + 1..t.len())
        .filter(|&k| stuck(k) && !stuck(k - 1))
        .collect();
    assert!(
        onsets.len() >= 2,
        "fewer than two stick onsets after {from} s"
    );
    let (a, b) = (onsets[0], *onsets.last().unwrap());
    let frac = (a..b).filter(|&k| stuck(k)).count() as f64 / (b - a) as f64;
    (frac, onsets.iter().map(|&k| t[k]).collect())
}

/// Baseline (Fig. 10a) over 150–400 s of `seed002_baseline.toml` (scripts/reproduce_seed002.sh;
/// an independent C transcription of the same equations and coupling gives 12.60 s and 0.224).
/// The stick fraction is taken over whole cycles (first to last stick onset of the window).
const BASE_PERIOD: f64 = 12.60;
const BASE_STICK: f64 = 0.2234;
const SETTLED: f64 = 150.0;

#[test]
fn seed002_baseline_is_a_stick_slip_limit_cycle() {
    let dir = tempfile::tempdir().unwrap();
    let s = run("seed002_baseline.toml", 400.0, &[], dir.path());
    let (t, w) = (&s.time, s.values("chain.omega").unwrap());
    let v_s = 0.02; // the scenario's bit.v_s
    let (frac, onsets) = sticks(t, w, SETTLED, v_s);
    let periods: Vec<f64> = onsets.windows(2).map(|p| p[1] - p[0]).collect();
    println!("stick fraction {frac:.4}, onsets {onsets:?}");
    assert!(
        periods.len() >= 18,
        "{} stick-slip cycles in 250 s",
        periods.len()
    );
    // One period, cycle after cycle: a limit cycle, not a decaying or irregular motion. The
    // onsets are located to the 0.01-s output grid, so two periods may differ by 0.02 s.
    let mean = periods.iter().sum::<f64>() / periods.len() as f64;
    for p in &periods {
        assert!(
            (p - mean).abs() <= 0.021,
            "period {p} vs mean {mean}: {periods:?}"
        );
    }
    // The documented period to 0.05 s (0.4 %) and stick fraction to 0.005: the settled cycle
    // repeats to the 0.01-s output grid, which gives ±0.0003 on the fraction over 23 cycles; a
    // 1 % change of T_drive moves the period by 0.06 s and the stick fraction by 0.010
    // (0.370 → 12.66 s, 0.243; 0.380 → 12.54 s, 0.204).
    assert!((mean - BASE_PERIOD).abs() < 0.05, "period {mean}");
    assert!((frac - BASE_STICK).abs() < 0.005, "stick fraction {frac}");
    // Slip phases reach speeds far above the stick band (a real stick-slip, not a creep).
    let k0 = t.partition_point(|&x| x < SETTLED);
    let wmax = w[k0..].iter().cloned().fold(f64::MIN, f64::max);
    assert!(wmax > 100.0 * v_s, "largest speed {wmax}");
}

/// The chaotic point (Fig. 10b): `seed002_lab.toml` (dp = 0.5 MPa, F_steering = 2.82 N), the
/// top-drive speed Ω — the surface signal, which never sticks, so the stuck phases do not
/// collapse the embedded cloud onto a point as the BHA speed's do — over 100–1100 s thinned to
/// 10 Hz (10,000 points), with the embedding the toolkit chooses on it (mutual information
/// τ = 53 samples = 5.3 s, Cao m = 4; `drillcosim analyze chaos … -c chain.Omega --every 10`).
/// Reference (scripts/reproduce_seed002.sh): λ = 0.0435 /s, D2 = 1.706 (scaling region
/// r = 0.023…0.074). Bands: λ within 0.01…0.1 /s — the estimates of the same attractor by
/// other routes scatter that much (the twist at its own embedding 0.028 /s; the model's own
/// exponent from twin runs started 1e-6 rad/s apart, 0.031 /s), while the cycle gives ≤ 0;
/// D2 within 1.4…1.95, i.e. non-integer and low-dimensional as the paper's 1.8 ± 0.2, and away
/// from a torus (2) and a cycle (1). Cost: two 1100-s runs (~20 s CPU in release).
/// λ (per second) and D2 of the top-drive speed over 100–1100 s of `scenario`, thinned to
/// 10 Hz, at τ = 53, m = 4 (the CLI's Theiler window τ·m and horizon 10 τ).
fn omega_metrics(scenario: &str, dir: &Path) -> (f64, Option<f64>) {
    use drillcosim_analysis::chaos as c;
    let s = run(scenario, 1100.0, &[], dir);
    let k0 = s.time.partition_point(|&x| x < 100.0 - 1e-9);
    let x: Vec<f64> = s.values("chain.Omega").unwrap()[k0..]
        .iter()
        .step_by(10)
        .copied()
        .collect();
    assert_eq!(x.len(), 10_001);
    let (tau, m) = (53, 4);
    let l = c::largest_lyapunov(
        &x,
        Some(0.1),
        &c::LyapParams {
            m,
            tau,
            theiler: tau * m,
            traj_len: 10 * tau,
            ..Default::default()
        },
    );
    let d2 = c::correlation_dimension(
        &x,
        &c::D2Params {
            m,
            tau,
            theiler: tau * m,
            ..Default::default()
        },
    );
    let lam = l.per_second.unwrap();
    let dim = d2.scaling.as_ref().map(|f| f.slope);
    println!(
        "{scenario}: λ = {lam:.5} /s (fit {}–{}), D2 = {dim:?}",
        l.fit.lo, l.fit.hi
    );
    (lam, dim)
}

#[test]
fn seed002_chaotic_point_has_a_positive_lle_and_a_fractional_d2() {
    let dir = tempfile::tempdir().unwrap();
    let (lam, dim) = omega_metrics("seed002_lab.toml", dir.path());
    assert!((0.01..=0.1).contains(&lam), "LLE {lam} /s");
    let dim = dim.expect("no D2 scaling region");
    assert!((1.4..=1.95).contains(&dim), "D2 {dim}");
    // The same estimators on the baseline limit cycle (reference −0.0040 /s, D2 1.132): λ ≤ 0
    // within the estimator's spread and D2 ≈ 1, so the bands above do separate chaos from the
    // cycle it came from.
    let (lam0, dim0) = omega_metrics("seed002_baseline.toml", dir.path());
    assert!(lam0 < 0.01, "baseline LLE {lam0} /s");
    let dim0 = dim0.expect("no D2 scaling region on the baseline");
    assert!((0.9..1.3).contains(&dim0), "baseline D2 {dim0}");
}
