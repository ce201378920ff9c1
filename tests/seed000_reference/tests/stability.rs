//! The stability map's root finder against known roots, and its verdicts against co-simulation.

use nalgebra::{Complex, DMatrix};
use seed000_reference::stability::{lambert_w0, rightmost_roots};

/// x' = −x(t − 1): characteristic s + e^{−s} = 0, roots s = W_k(−1); the rightmost is
/// W0(−1) = −0.318131505 + 1.337235701i.
#[test]
fn rightmost_root_of_a_delay_equation_is_lambert_w() {
    let w = lambert_w0(Complex::new(-1.0, 0.0));
    // W e^W = −1 to rounding.
    assert!((w * w.exp() + 1.0).norm() < 1e-14, "{w}");
    assert!(
        (w.re + 0.318_131_505).abs() < 1e-9 && (w.im - 1.337_235_701).abs() < 1e-9,
        "{w}"
    );
    let a0 = DMatrix::from_element(1, 1, 0.0);
    let a1 = DMatrix::from_element(1, 1, -1.0);
    for (n, tol) in [(8, 1e-8), (16, 1e-13), (24, 1e-13)] {
        let s = rightmost_roots(&a0, &a1, 1.0, n)[0];
        eprintln!("N = {n}: rightmost root {s}, error {:e}", (s - w).norm());
        // Spectral convergence in N: measured 1.8e-9 at N = 8, 8e-15 at 16 and 1.1e-14 at 24
        // (rounding); bounds 1e-8 and 1e-13.
        assert!((s - w).norm() < tol, "N = {n}: {s} vs {w}");
    }
    // x' = −a x(t − τ) with a τ = 2: unstable (a τ > π/2), the root W0(−aτ)/τ.
    let (a, tau) = (4.0, 0.5);
    let a1 = DMatrix::from_element(1, 1, -a);
    let s = rightmost_roots(&a0, &a1, tau, 24)[0];
    let exact = lambert_w0(Complex::new(-a * tau, 0.0)) / tau;
    assert!(s.re > 0.0 && (s - exact).norm() < 1e-9, "{s} vs {exact}");
}

/// At high spindle speed (short delay) the pseudospectral method with many points resolves
/// the axial roots itself: the default roots (N = 24 + Newton above the resolved limit) must
/// give the same rightmost roots as N = 64 alone, for the physical and for the paper set.
#[test]
fn newton_roots_match_a_fine_pseudospectral_discretisation() {
    use seed000_reference::stability::Linear;
    for tool in [
        two_mass_tool::physics::Params::default(),
        two_mass_tool::physics::Params::paper(),
    ] {
        let bit = bit_rock::Params::default();
        let lin = Linear::new(&tool, &bit, 10.0 / 3600.0, 32.0);
        let coarse = lin.roots(24);
        let fine = lin.roots(64);
        let limit = 0.5 * 64.0 / lin.tau;
        // Compare the rightmost roots the fine discretisation resolves well (|Im s| < limit/2).
        let fine: Vec<Complex<f64>> = fine
            .into_iter()
            .filter(|s| s.im < 0.5 * limit && s.re > -20.0)
            .collect();
        assert!(fine.len() >= 3, "{fine:?}");
        for r in fine.iter().take(4) {
            let near = coarse
                .iter()
                .map(|q| (q - r).norm())
                .fold(f64::INFINITY, f64::min);
            eprintln!("root {r}: nearest default-method root at {near:e}");
            // Both converge spectrally/quadratically: 1e-6 of |s| is far above either error.
            assert!(near < 1e-6 * r.norm().max(1.0), "{r}: nearest {near}");
        }
    }
}

/// The map against co-simulation (needs dist/fmi2): the physical set (seed000_external.toml)
/// at a stable-cutting point (20 rad/s, 5 m/h) and at the shipped torsional point (2π rad/s,
/// 10 m/h), 30 s from rest, judged over 20-30 s; the paper set (seed000_paper.toml) at an
/// axial-chatter point (20 rad/s, 5 m/h) over 1-4 s. The co-simulation must show the map's
/// regime, and for the first two the line of the bit speed must sit at the rightmost root's
/// frequency (the decaying resp. the growing mode; measured 1.55 vs 1.55 Hz and 1.34 vs
/// 1.34 Hz; bound 10 %, twice the spectral resolution 0.1 Hz over 10 s).
#[test]
fn map_verdicts_match_co_simulation() {
    use seed000_reference::stability::{measure, Linear, Regime};
    use seed000_reference::Setup;
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    assert!(
        root.join("dist/fmi2/TwoMassTool.fmu").is_file(),
        "dist/fmi2 missing: run scripts/build_fmus.sh"
    );
    let tmp = tempfile::Builder::new()
        .prefix("seed000_stability_")
        .tempdir()
        .unwrap();
    let dir = tmp.path();
    let cases = [
        (
            "seed000_external.toml",
            20.0,
            5.0,
            30.0,
            10.0,
            Regime::Stable,
            true,
        ),
        (
            "seed000_external.toml",
            std::f64::consts::TAU,
            10.0,
            30.0,
            10.0,
            Regime::Torsional,
            true,
        ),
        (
            "seed000_paper.toml",
            20.0,
            5.0,
            4.0,
            3.0,
            Regime::Axial,
            false,
        ),
    ];
    for (name, w, v, stop, window, expect, freq) in cases {
        let scenario = root.join("scenarios").join(name);
        let plan = drillcosim::scenario::load(&scenario).unwrap();
        let setup = Setup::from_plan(&plan).unwrap();
        let lin = Linear::new(&setup.tool, &setup.bit, v / 3600.0, w);
        let (regime, s) = lin.regime(24);
        let m = measure(&scenario, &[], (w, v / 3600.0), (stop, window), dir).unwrap();
        let f_root = s.im / std::f64::consts::TAU;
        eprintln!(
            "{name} at {w:.3} rad/s, {v} m/h: map {} (s = {s:.3}, {f_root:.3} Hz); co-sim {} (std w1/w3 {:.2e}, line {:.3} Hz, torsional share {:.2})",
            regime.name(),
            m.regime().name(),
            m.w_osc,
            m.w_freq,
            m.torsional_share
        );
        assert_eq!(regime, expect, "{name}: map");
        assert_eq!(m.regime(), expect, "{name}: co-simulation {m:?}");
        if freq {
            assert!(
                (m.w_freq / f_root - 1.0).abs() < 0.1,
                "{name}: line {} Hz vs root {f_root} Hz",
                m.w_freq
            );
        }
    }
}
