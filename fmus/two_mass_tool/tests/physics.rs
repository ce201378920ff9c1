//! TwoMassTool against physics, through the FMU's own co-simulation step (the same code path an
//! importer drives, minus the C ABI).

use fmu_runtime::testing::cosim;
use nalgebra::{DMatrix, DVector, SymmetricEigen};
use two_mass_tool::{physics::Params, TwoMassTool, V};

/// Conservative setting: no damping (axial nor structural torsional), no bit loads, spindle
/// held still.
fn conservative() -> Vec<(V, f64)> {
    vec![
        (V::alpha1, 0.0),
        (V::alpha2, 0.0),
        (V::c_d, 0.0),
        (V::v3, 0.0),
        (V::w3, 0.0),
    ]
}

/// The first release's stiffnesses (Params::paper), as start values.
fn paper_set() -> Vec<(V, f64)> {
    let p = Params::paper();
    vec![(V::k1, p.k1), (V::k2, p.k2)]
}

#[test]
fn energy_is_conserved_over_100_s() {
    // The paper's set at tolerance 1e-10 (slowest mode 1.57 Hz, fastest 4.96 Hz), and the
    // defaults (k1 = 1e9: modes 1.57, 15.7 and 22.8 Hz, ~2300 periods of the fastest in 100 s)
    // at tolerance 1e-12, so both runs keep the integrator's error per period alike.
    for (name, stiff, tol) in [("paper", paper_set(), 1e-10), ("default", vec![], 1e-12)] {
        let mut set = conservative();
        set.extend(stiff);
        set.extend([(V::x2, 1e-3), (V::phi2, 0.5), (V::w1, 2.0)]);
        let mut fmu = cosim::<TwoMassTool, V>(tol, &set).unwrap();
        let energy = |f: &mut fmu_runtime::instance::Instance<TwoMassTool>| {
            f.value(V::E_kin) + f.value(V::E_pot)
        };
        let e0 = energy(&mut fmu);
        let mut worst: f64 = 0.0;
        for _ in 0..10_000 {
            fmu.step(0.01).unwrap();
            worst = worst.max((energy(&mut fmu) - e0).abs());
        }
        // Dormand–Prince over ~500 periods of the slowest mode: local errors add up to a
        // measured 1.1e-9 of E0 (paper set, 1e-10). 1e-7 leaves a margin of ~100 for other
        // machines' rounding, while a non-conservative slip (a wrong sign in λ, a missing
        // force) changes E by far more.
        eprintln!(
            "energy ({name}): E0 = {e0} J, worst relative drift {:e}",
            worst / e0
        );
        assert!(e0 > 1.0, "the test must start with energy, E0 = {e0}");
        assert!(
            worst / e0 < 1e-7,
            "{name}: energy drift {:e} of E0 = {e0} J",
            worst / e0
        );
    }
}

#[test]
fn constraint_residual_stays_bounded_under_loads() {
    let set = [(V::F_bit, -8e3), (V::T_bit, -30.0), (V::x2, 2e-3)];
    let mut fmu = cosim::<TwoMassTool, V>(1e-8, &set).unwrap();
    let (mut worst_g, mut worst_gdot): (f64, f64) = (0.0, 0.0);
    for _ in 0..20_000 {
        fmu.step(0.005).unwrap();
        worst_g = worst_g.max(fmu.value(V::g).abs());
        worst_gdot = worst_gdot.max(fmu.value(V::g_dot).abs());
    }
    // The tool travels ~0.3 m and turns ~600 rad; Baumgarte (50 rad/s, critical) holds the drift
    // at rounding level (measured 1.1e-15 m, 2.1e-14 m/s). Bounds of 1000× that, i.e. 1e-12 m
    // and 1e-10 m/s, still fail on any systematic drift (without stabilisation g grows ~t²).
    eprintln!("constraint: max |g| = {worst_g:e} m, max |g'| = {worst_gdot:e} m/s");
    assert!(worst_g < 1e-12, "max |g| = {worst_g:e} m");
    assert!(worst_gdot < 1e-10, "max |g'| = {worst_gdot:e} m/s");
    assert!(fmu.value(V::x1) > 0.1, "the tool must have moved");
}

/// Eigen-solution of the linearised constrained system M q̈ + K q = Gᵀλ, G q = 0, on the null
/// space of G: returns (ω_k, q-shape_k), ascending.
fn constrained_modes(p: &Params) -> Vec<(f64, [f64; 4])> {
    let m = DMatrix::from_diagonal(&DVector::from_row_slice(&p.masses()));
    #[rustfmt::skip]
    let k = DMatrix::from_row_slice(4, 4, &[
        p.k1, -p.k1, 0.0, 0.0,
        -p.k1, p.k1 + p.k2, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, p.c1,
    ]);
    // Null space of G = [1, −1, −d, d]: x1 = x2; φ1 = φ2; x1 = d φ1.
    #[rustfmt::skip]
    let n = DMatrix::from_column_slice(4, 3, &[
        1.0, 1.0, 0.0, 0.0,
        0.0, 0.0, 1.0, 1.0,
        p.d, 0.0, 1.0, 0.0,
    ]);
    let mr = n.transpose() * &m * &n;
    let kr = n.transpose() * &k * &n;
    let l = mr.cholesky().unwrap().l();
    let li = l.clone().try_inverse().unwrap();
    let a = &li * kr * li.transpose();
    let eig = SymmetricEigen::new(a);
    let mut modes: Vec<(f64, [f64; 4])> = (0..3)
        .map(|j| {
            let y = li.transpose() * eig.eigenvectors.column(j);
            let q = &n * y;
            (eig.eigenvalues[j].max(0.0).sqrt(), [q[0], q[1], q[2], q[3]])
        })
        .collect();
    modes.sort_by(|a, b| a.0.total_cmp(&b.0));
    modes
}

#[test]
fn small_oscillations_run_at_the_constrained_eigenfrequencies() {
    let p = Params::default();
    let modes = constrained_modes(&p);
    // The defaults put the modes in the bands seed 000 reports (1–10 Hz).
    let hz: Vec<f64> = modes.iter().map(|m| m.0 / std::f64::consts::TAU).collect();
    assert!(hz.iter().all(|&f| f > 0.5 && f < 50.0), "{hz:?}");
    for (omega, shape) in modes {
        let scale = 1e-3 / shape.iter().fold(0.0f64, |a, x| a.max(x.abs()));
        let q0: Vec<f64> = shape.iter().map(|x| x * scale).collect();
        let mut set = conservative();
        set.extend([
            (V::x1, q0[0]),
            (V::x2, q0[1]),
            (V::phi1, q0[2]),
            (V::phi2, q0[3]),
        ]);
        let mut fmu = cosim::<TwoMassTool, V>(1e-10, &set).unwrap();
        // A pure mode of the linear system: q(t) = q0 cos ωt exactly. Check over five periods.
        let period = std::f64::consts::TAU / omega;
        let h = period / 50.0;
        let mut worst: f64 = 0.0;
        for n in 1..=250 {
            fmu.step(h).unwrap();
            let c = (omega * h * n as f64).cos();
            let got = [
                fmu.value(V::x1),
                fmu.value(V::x2),
                fmu.value(V::phi1),
                fmu.value(V::phi2),
            ];
            for i in 0..4 {
                worst = worst.max(
                    (got[i] - q0[i] * c).abs()
                        / (scale * shape.iter().fold(0.0f64, |a, x| a.max(x.abs()))),
                );
            }
        }
        // Relative to the amplitude: a 1e-6 relative frequency error would already give ~3e-5
        // after five periods; measured 2e-12 … 2.5e-10 (integrator tolerance 1e-10).
        eprintln!(
            "mode {:.4} Hz: worst deviation {worst:e}",
            omega / std::f64::consts::TAU
        );
        assert!(
            worst < 1e-8,
            "mode at {:.4} Hz: worst deviation {worst:e}",
            omega / std::f64::consts::TAU
        );
    }
}

#[test]
fn coarse_communication_steps_match_a_fine_reference() {
    let set = [(V::F_bit, -5e3), (V::T_bit, -20.0)];
    let run = |h: f64| {
        let mut fmu = cosim::<TwoMassTool, V>(1e-9, &set).unwrap();
        let n = (10.0 / h).round() as usize;
        for _ in 0..n {
            fmu.step(h).unwrap();
        }
        [V::x1, V::v1, V::phi1, V::w1, V::x2, V::phi2, V::w2].map(|v| fmu.value(v))
    };
    let (coarse, fine) = (run(0.1), run(0.001));
    eprintln!("coarse {coarse:?}\nfine   {fine:?}");
    for (c, f) in coarse.iter().zip(fine) {
        // Inputs are constant, so the communication step only restarts the adaptive integrator:
        // both must agree to its tolerance (1e-9 relative, 1e-11 absolute) times a growth factor.
        assert!(
            (c - f).abs() <= 1e-6 * f.abs().max(1e-3),
            "coarse {c} vs fine {f}"
        );
    }
}
