//! Continuation sweeps and initial-state ensembles on a known bistable system: the Duffing
//! oscillator FMU (fmus/duffing; x'' + 0.1 x' + x + x³ = 0.5 cos φ, φ' = ω), whose one-term
//! harmonic balance has two stable amplitudes for ω ≈ 1.44 … 2.20.

use drillcosim::scenario;
use drillcosim::sweep::{self, Branch, Continuation, Ensemble};
use drillcosim_analysis::csv_series::Series;
use std::path::{Path, PathBuf};

fn plan() -> scenario::Plan {
    let p = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../scenarios/duffing_sweep.toml");
    scenario::load(&p).unwrap()
}

const P: duffing::Params = duffing::Params {
    delta: 0.1,
    alpha: 1.0,
    beta: 1.0,
    force: 0.5,
};

/// max |x| over the last 30 time units of a run (the transient, 120 = 6 decay times 2/δ, is
/// over by then).
fn amplitude(file: &Path) -> f64 {
    let s = Series::read(file).unwrap();
    let x = s.values("duffing.x").unwrap();
    s.time
        .iter()
        .zip(x)
        .filter(|(t, _)| **t >= 120.0)
        .map(|(_, x)| x.abs())
        .fold(0.0, f64::max)
}

#[test]
fn continuation_up_and_down_shows_the_hysteresis_loop() {
    let plan = plan();
    let dir = tempfile::tempdir().unwrap();
    let values = sweep::linspace(1.2, 2.4, 13);
    let results = sweep::run_sweep(
        &plan,
        "duffing.omega",
        &values,
        Continuation::Both,
        &Ensemble::default(),
        None,
        dir.path(),
        &|_| {},
    )
    .unwrap();
    assert_eq!(results.len(), 26);
    let amp = |b: Branch, k: usize| {
        let r = results
            .iter()
            .find(|r| r.branch == b && r.index == k)
            .unwrap();
        assert!(r.error.is_none(), "{:?}", r.error);
        amplitude(&r.file)
    };
    for (k, &w) in values.iter().enumerate() {
        let hb = duffing::harmonic_balance(&P, w);
        let (up, down) = (amp(Branch::Up, k), amp(Branch::Down, k));
        eprintln!("ω = {w:.1}: up {up:.4}, down {down:.4}, harmonic balance {hb:.4?}");
        // The one-term harmonic balance neglects the 3ω harmonic (relative size ≈ βA²/(32ω²),
        // ≤ 3 % here; measured 1.8 % at ω = 1.8 in fmus/duffing): amplitudes within 4 %.
        let near = |a: f64, b: f64| (a - b).abs() < 0.04 * b;
        if hb.len() == 1 {
            assert!(near(up, hb[0]) && near(down, hb[0]), "ω = {w}");
        } else if (1.5..=2.1).contains(&w) {
            // Inside the band (away from its edges, where a step of 0.1 may already cross a
            // shrinking basin): up stays on the large response, down on the small one.
            assert!(near(up, hb[2]), "ω = {w}: up {up} vs {}", hb[2]);
            assert!(near(down, hb[0]), "ω = {w}: down {down} vs {}", hb[0]);
        }
    }
    // Without continuation every point starts at rest and finds the small response in the band.
    let fixed = tempfile::tempdir().unwrap();
    let r = sweep::run(&plan, "duffing.omega", &[1.8], fixed.path(), &|_| {}).unwrap();
    let hb = duffing::harmonic_balance(&P, 1.8);
    assert!((amplitude(&r[0].file) - hb[0]).abs() < 0.04 * hb[0]);
    let index = std::fs::read_to_string(dir.path().join("index.csv")).unwrap();
    assert!(
        index.starts_with(
            "point,duffing.omega,branch,member,file,error\n0,1.2,up,0,up_m000_p0000.csv,\"\"\n"
        ),
        "{index}"
    );
    assert!(index.contains("\n12,2.4,down,0,down_m000_p0012.csv,\"\"\n"));
}

#[test]
fn a_seeded_ensemble_finds_both_attractors_and_is_reproducible() {
    let plan = plan();
    let ens = Ensemble {
        members: 10,
        ranges: vec![
            ("duffing.x".into(), -2.5, 2.5),
            ("duffing.v".into(), -2.5, 2.5),
        ],
        seed: 7,
    };
    let run = |dir: &Path| {
        sweep::run_sweep(
            &plan,
            "duffing.omega",
            &[1.8],
            Continuation::None,
            &ens,
            None,
            dir,
            &|_| {},
        )
        .unwrap()
    };
    let (a, b) = (tempfile::tempdir().unwrap(), tempfile::tempdir().unwrap());
    let ra = run(a.path());
    let rb = run(b.path());
    assert_eq!(ra.len(), 10);
    let hb = duffing::harmonic_balance(&P, 1.8);
    let (mut small, mut large) = (0, 0);
    for (x, y) in ra.iter().zip(&rb) {
        assert!(x.error.is_none());
        // Same seed: byte-identical runs.
        assert_eq!(
            std::fs::read(&x.file).unwrap(),
            std::fs::read(&y.file).unwrap()
        );
        let amp = amplitude(&x.file);
        if (amp - hb[0]).abs() < 0.04 * hb[0] {
            small += 1;
        } else if (amp - hb[2]).abs() < 0.04 * hb[2] {
            large += 1;
        } else {
            panic!(
                "member {}: amplitude {amp} on neither response {hb:?}",
                x.member
            );
        }
    }
    eprintln!("ensemble at ω = 1.8: {small} small, {large} large");
    // Member 0 starts at rest: the small response. Random starts in the ±2.5 box reach both.
    assert!(small >= 1 && large >= 1, "{small} small, {large} large");
    assert!((amplitude(&ra[0].file) - hb[0]).abs() < 0.04 * hb[0]);
    // The draws are the documented counter-based ones, in range, and differ between members.
    let d1 = sweep::draw(7, 1, 0, 0, -2.5, 2.5);
    let d2 = sweep::draw(7, 2, 0, 0, -2.5, 2.5);
    assert!(d1 != d2 && (-2.5..2.5).contains(&d1) && (-2.5..2.5).contains(&d2));
}
