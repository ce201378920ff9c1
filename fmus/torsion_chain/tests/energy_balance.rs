//! Energy balance over an RK4 run: ∫P_in dt = ∫P_diss dt + ΔE_stored.

mod common;

use torsion_chain::{
    derivatives, dissipated_power, initial_state, input_power, kinetic_energy, n_states,
    potential_energy, speed_index, Inputs, Params,
};

/// Inputs of the run: constant drive, linear bit resistance and a periodic pad torque, so all
/// three input channels carry power.
fn inputs(p: &Params, t: f64, x: &[f64]) -> Inputs {
    let w = x[speed_index(p.n_elements + 1)];
    Inputs {
        t_drive: 0.01,
        t_bit: -0.02 * w,
        t_y: 0.003 * (1.7 * t).sin(),
    }
}

/// Residual |E(T) − E(0) − ∫(P_in − P_diss)| relative to the stored energy scale, with the two
/// power integrals carried as extra states in the same RK4 run.
fn residual(h: f64) -> f64 {
    let p = Params::default();
    let n = n_states(&p);
    let mut x0 = initial_state(&p);
    x0.extend([0.0, 0.0]);
    let t_end = 60.0;
    let steps = (t_end / h).round() as usize;
    let rhs = |t: f64, x: &[f64], dx: &mut [f64]| {
        let u = inputs(&p, t, &x[..n]);
        derivatives(&p, t, &x[..n], &u, &mut dx[..n]);
        dx[n] = input_power(&p, &x[..n], &u);
        dx[n + 1] = dissipated_power(&p, &x[..n]);
    };
    let x = common::rk4(rhs, &x0, t_end, steps);
    let stored = |s: &[f64]| kinetic_energy(&p, s) + potential_energy(&p, s);
    let e0 = stored(&x0[..n]);
    let e1 = stored(&x[..n]);
    let r = (e1 - e0 - (x[n] - x[n + 1])).abs() / e0.max(e1);
    println!(
        "h = {h}: E0 = {e0:.6e}, E1 = {e1:.6e}, in {:.6e}, diss {:.6e}, rel residual {r:.3e}",
        x[n],
        x[n + 1]
    );
    r
}

#[test]
fn input_power_equals_dissipation_plus_stored_change() {
    let r1 = residual(0.02);
    let r2 = residual(0.01);
    // RK4 is 4th order: the residual is pure truncation error (the balance is an identity of
    // the exact flow), so halving h must cut it by ~16. Accept 10..22 (the ratio is not
    // exactly 16 at finite h); this is the check that the residual is step-size error and not
    // a missing power term (which would not shrink with h).
    let ratio = r1 / r2;
    assert!(
        (10.0..22.0).contains(&ratio),
        "ratio {ratio}: r(0.02) = {r1:e}, r(0.01) = {r2:e}"
    );
    // With ω_max·h ≈ 0.07 (ω_max ≈ 3.4 rad/s), the global RK4 error over ~200 periods is
    // ~(ω h)^4 · ω T / 120 ≈ 4e-8; allow 1e-6 relative.
    assert!(r1 < 1e-6, "relative energy residual {r1:e} at h = 0.02");
}
