//! FluidPipe against physics, through the FMU's own co-simulation step (the code path an
//! importer drives, minus the C ABI). Time is the dimensionless τ throughout.

use fluid_pipe::{FluidPipe, Id, Modal, N, V};
use fmu_runtime::instance::Instance;
use fmu_runtime::testing::cosim;
use fmu_runtime::{Model, VarId};
use std::f64::consts::PI;

fn fmu(tol: f64, set: &[(Id, f64)]) -> Instance<FluidPipe> {
    cosim::<FluidPipe, Id>(tol, set).unwrap()
}

/// Start values: `named` for the variables of V, `q` for the modal displacements q[1..].
fn with(named: &[(V, f64)], q: &[f64]) -> Vec<(Id, f64)> {
    let mut s: Vec<(Id, f64)> = named.iter().map(|&(v, x)| (v.into(), x)).collect();
    s.extend(
        q.iter()
            .enumerate()
            .map(|(k, &x)| (Modal::Q(k + 1).into(), x)),
    );
    s
}

/// Times at which `y` crosses zero upwards, linearly interpolated between communication points.
fn upward_zero_crossings(f: &mut Instance<FluidPipe>, y: Modal, h: f64, steps: usize) -> Vec<f64> {
    let mut out = Vec::new();
    let (mut t, mut prev) = (0.0, f.value(y));
    for _ in 0..steps {
        f.step(h).unwrap();
        let now = f.value(y);
        if prev < 0.0 && now >= 0.0 {
            out.push(t + h * prev / (prev - now));
        }
        t += h;
        prev = now;
    }
    out
}

#[test]
fn table_layout_and_structural_n() {
    let table = FluidPipe::INFO.vars();
    assert_eq!(table.len(), V::P_diss as usize + 1 + 4 * N);
    assert_eq!(table[Modal::Q(1).vr()].ident, "q[1]");
    assert_eq!(table[Modal::QDot(N).vr()].ident, format!("q_dot[{N}]"));
    assert_eq!(
        fmu_runtime::fmi_name(table, Modal::DerQDot(2).vr()),
        "der(q_dot[2])"
    );
    assert_eq!(
        table[Modal::DerQ(1).vr()].derivative_of,
        Some(Modal::Q(1).vr())
    );
    // N is structural: another value is refused when initialisation ends.
    let err = cosim::<FluidPipe, V>(1e-8, &[(V::n_modes, 3.0)]).map(|_| ());
    assert!(err.is_err(), "n_modes = 3 must be refused");
}

#[test]
fn free_vibration_without_flow_at_r_pi_squared() {
    // u0 = 0, α = 0: the modes decouple and vibrate at ω_r = λ_r² = (rπ)². The only nonlinear
    // term left on a single mode is the stretching κλ_r⁴q_r³ (k_a = k_b = 0), a Duffing term
    // whose backbone shift is (3/8)κA² = 1.9e-7 at κ = 5000, A = 1e-5: negligible against the
    // 1e-6 bound below. Zero crossings are found between steps of period/200 by linear
    // interpolation (the curvature vanishes at a crossing, error ~1e-9 of the period) over
    // 11 periods.
    let a = 1e-5;
    for r in 1..=N {
        let mut q = vec![0.0; N];
        q[r - 1] = a;
        let set = with(&[(V::u0, 0.0), (V::alpha, 0.0)], &q);
        let mut f = fmu(1e-10, &set);
        let w = (r as f64 * PI).powi(2);
        let period = 2.0 * PI / w;
        let h = period / 200.0;
        let z = upward_zero_crossings(&mut f, Modal::Q(r), h, 200 * 12);
        assert!(z.len() >= 10, "mode {r}: {} crossings", z.len());
        let measured = 2.0 * PI * (z.len() - 1) as f64 / (z[z.len() - 1] - z[0]);
        let rel = (measured / w - 1.0).abs();
        // The other mode stays exactly at rest (no linear or κ coupling without flow).
        let other = Modal::Q(if r == 1 { 2 } else { 1 });
        let rest = f.value(other);
        eprintln!(
            "mode {r}: omega = {measured:.9}, (r pi)^2 = {w:.9}, rel. error {rel:e}, other {rest:e}"
        );
        // Measured: 1.875e-7 for both modes, which is exactly the Duffing shift: the linear
        // frequency is right to well below it (residual below).
        assert!(rel < 1e-6, "mode {r}: omega {measured} vs {w}");
        let duffing = w * (1.0 + 0.375 * 5000.0 * a * a);
        let residual = (measured / duffing - 1.0).abs();
        eprintln!("mode {r}: residual after the (3/8) kappa A^2 backbone shift {residual:e}");
        assert!(residual < 1e-9, "mode {r}: residual {residual:e}");
        assert_eq!(rest, 0.0, "mode {r} excites the other mode");
    }
}

#[test]
fn period_two_response_at_omega_21() {
    // Seed Fig. 5b: period-2 motion at ω = 21 (u0 = 4, μ = 0.4, the defaults otherwise).
    let omega = 21.0;
    let mut f = fmu(1e-10, &with(&[(V::omega, omega)], &[]));
    let period = 2.0 * PI / omega;
    let sub = 60;
    let mut strobe = Vec::new();
    for k in 0..320 {
        for _ in 0..sub {
            f.step(period / sub as f64).unwrap();
        }
        if k >= 300 {
            strobe.push(f.value(V::eta_050));
        }
    }
    eprintln!("stroboscopic eta_050 after 300 periods: {strobe:?}");
    let worst_repeat = (2..strobe.len())
        .map(|k| (strobe[k] - strobe[k - 2]).abs())
        .fold(0.0, f64::max);
    eprintln!("max |s_k - s_(k-2)| = {worst_repeat:e}");
    // Every other sample repeats; consecutive ones differ by the full ±0.027 swing, so it is
    // neither period 1 nor quasi-periodic/chaotic.
    // Measured 1.4e-13 (the decaying transient after 90 τ plus integrator error at rtol 1e-10);
    // 1e-10 leaves a margin of ~700 and still fails for any non-period-2 motion.
    assert!(worst_repeat < 1e-10, "{strobe:?}");
    for k in 1..strobe.len() {
        assert!((strobe[k] - strobe[k - 1]).abs() > 1e-2, "{strobe:?}");
    }
    // The physics crate's own RK4 Poincaré section gives ±0.02694 (4 digits, independent
    // integrator); measured here ±0.0269377, so 1e-5 covers the rounding of that figure.
    for s in &strobe {
        assert!((s.abs() - 0.02694).abs() < 1e-5, "{strobe:?}");
    }
}

#[test]
fn energy_is_conserved_without_damping_and_flow() {
    // α = 0, u0 = 0, all nonlinearities on and stretching-dominated (membrane ≈ 2.0 vs bending
    // ≈ 0.4 at τ = 0), so a wrong nonlinear term would show.
    let set = with(
        &[(V::u0, 0.0), (V::alpha, 0.0), (V::k_a, 2e5), (V::k_b, 5e4)],
        &[0.05, -0.02],
    );
    let mut f = fmu(1e-10, &set);
    let e0 = f.value(V::E);
    let (mut worst, mut swing) = (0.0_f64, 0.0_f64);
    for _ in 0..1000 {
        f.step(0.01).unwrap();
        worst = worst.max((f.value(V::E) - e0).abs() / e0);
        swing = swing.max(f.value(Modal::QDot(1)).abs());
        assert_eq!(f.value(V::P_diss), 0.0);
    }
    eprintln!(
        "energy: E0 = {e0}, worst relative drift over 10 tau = {worst:e}, max |q_dot1| = {swing}"
    );
    assert!(e0 > 2.0, "E0 = {e0}");
    assert!(swing > 1.0, "the pipe must move: max |q_dot1| = {swing}");
    // Dormand–Prince at rtol 1e-10 over 10 τ (tens of periods of the κ-stiffened modes):
    // measured 1.1e-8. 1e-7 leaves a margin of ~9 while a non-conservative term (wrong sign in
    // the stretching or constraint force, a non-skew b) shows at the 1e-2 level.
    assert!(worst < 1e-7, "relative energy drift {worst:e}");
}

#[test]
fn direct_flow_mode_follows_its_inputs() {
    // Steady subcritical flow u = 2 from the pulsating source (μ = 0) and from u_in: the same
    // right-hand side, so the same trajectory.
    let pulsating = with(&[(V::u0, 2.0), (V::mu, 0.0)], &[]);
    let direct = with(&[(V::flow_mode, 1.0), (V::u_in, 2.0)], &[]);
    let (mut a, mut b) = (fmu(1e-8, &pulsating), fmu(1e-8, &direct));
    for _ in 0..100 {
        a.step(0.02).unwrap();
        b.step(0.02).unwrap();
    }
    assert_eq!(b.value(V::u), 2.0);
    assert_eq!(a.value(V::eta_050), b.value(V::eta_050));
    assert!(a.value(V::eta_050).abs() > 1e-4, "the pipe must move");
}

/// Every output of the FMU equals the physics crate's functions at the same state (the FMU
/// evaluates them from precomputed mode shapes): supports active so η(ξ_a), η(ξ_b) and the
/// constraint energy matter. Rounding only: 1e-13 relative.
#[test]
fn outputs_equal_the_physics_functions() {
    use fluid_pipe::{displacement, dissipation, energy, flow, velocity, Inputs, Params};
    let x = [0.013, -0.006, 0.21, -0.4];
    let named = [
        (V::u0, 4.0),
        (V::mu, 0.4),
        (V::omega, 21.0),
        (V::beta, 0.35),
        (V::alpha, 0.002),
        (V::k_a, 2e5),
        (V::k_b, 3e3),
        (V::xi_a, 0.27),
        (V::xi_b, 0.81),
    ];
    let mut set = with(&named, &x[..N]);
    for r in 1..=N {
        set.push((Modal::QDot(r).into(), x[N + r - 1]));
    }
    let mut f = fmu(1e-10, &set);
    let p = Params {
        n_modes: N,
        beta: 0.35,
        alpha: 0.002,
        k_a: 2e5,
        k_b: 3e3,
        xi_a: 0.27,
        xi_b: 0.81,
        q1_init: x[0],
        ..Params::default()
    };
    let inp = Inputs {
        u0: 4.0,
        mu: 0.4,
        omega: 21.0,
        u: 0.0,
        u_dot: 0.0,
    };
    let fl = flow(&p, 0.0, &inp);
    let mut close = |v: V, want: f64| {
        let got = f.value(v);
        assert!(
            (got - want).abs() <= 1e-13 * want.abs().max(1e-3),
            "{v:?}: {got} vs {want}"
        );
    };
    close(V::eta_025, displacement(&p, &x, 0.25));
    close(V::eta_050, displacement(&p, &x, 0.5));
    close(V::eta_075, displacement(&p, &x, 0.75));
    close(V::eta_dot_050, velocity(&p, &x, 0.5));
    close(V::eta_a, displacement(&p, &x, 0.27));
    close(V::eta_b, displacement(&p, &x, 0.81));
    close(V::u, fl.u);
    close(V::u_dot, fl.u_dot);
    close(V::E, energy(&p, &x, fl.u).total);
    close(V::P_diss, dissipation(&p, &x));
    assert!(f.step(0.01).is_ok());
}
