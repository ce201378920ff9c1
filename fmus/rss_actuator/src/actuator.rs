//! Hydraulic master/slave oscillator, eqs 15–17 with the forces of MODELS.md.
//!
//! M_a Ẍ_a = F_a − F_v − F_s          (eq 15 plus the spring's reaction −F_s)
//! M_p Ẍ_p = F_s − F_w                 (eq 16 without F_a, plus the pad–wall contact F_w)
//! F_a = A_p Δp, F_v = c_v Ẋ_a, F_s = K_s (X_a − X_p), F_w = k_w X_p + c_w Ẋ_p.
//!
//! Why the two changes: eq 17's two-mass frequency exists only if the spring acts on both
//! masses (as printed, eq 15 has no spring, so the slave alone would ring at √(K_s/M_p)); and
//! with the hydraulic force reaching the pad through the fluid spring only, the static wall
//! force equals A_p Δp, i.e. eq 18's pressure term. With F_a also on the slave it would be
//! 2 A_p Δp.

use crate::{Inputs, Params};
use std::f64::consts::TAU;

/// State indices.
pub const X_A: usize = 0;
pub const V_A: usize = 1;
pub const X_P: usize = 2;
pub const V_P: usize = 3;

/// Number of continuous states (fixed): X_a, Ẋ_a, X_p, Ẋ_p.
pub fn n_states(_p: &Params) -> usize {
    4
}

/// State names in order.
pub fn state_names(_p: &Params) -> Vec<String> {
    ["X_a", "V_a", "X_p", "V_p"].map(String::from).to_vec()
}

/// Default experiment: actuator at rest, unloaded (with the default Δp input it extends onto
/// the wall and settles to X_p = A_pΔp/k_w).
pub fn initial_state(_p: &Params) -> Vec<f64> {
    vec![0.0; 4]
}

/// ẋ = f(t, x, u). Pure. With `PadDrive::Static` it does not depend on t, ω or φ_b; with
/// `PadDrive::Actuator` F_a follows the pad valve (phase from t or φ_b).
pub fn derivatives(p: &Params, t: f64, x: &[f64], u: &Inputs, dx: &mut [f64]) {
    let f_a = crate::pads::hydraulic_force(p, t, u);
    let f_v = p.c_v * x[V_A];
    let f_s = p.k_s * (x[X_A] - x[X_P]);
    let f_w = p.k_w * x[X_P] + p.c_w * x[V_P];
    dx[X_A] = x[V_A];
    dx[V_A] = (f_a - f_v - f_s) / p.m_a;
    dx[X_P] = x[V_P];
    dx[V_P] = (f_s - f_w) / p.m_p;
}

/// Mechanical energy of the actuator, J: ½M_a Ẋ_a² + ½M_p Ẋ_p² + ½K_s(X_a − X_p)² + ½k_w X_p².
pub fn energy(p: &Params, x: &[f64]) -> f64 {
    let d = x[X_A] - x[X_P];
    0.5 * (p.m_a * x[V_A] * x[V_A]
        + p.m_p * x[V_P] * x[V_P]
        + p.k_s * d * d
        + p.k_w * x[X_P] * x[X_P])
}

/// Power balance terms, W: (hydraulic input F_a Ẋ_a, dissipation c_v Ẋ_a² + c_w Ẋ_p²).
/// dE/dt = input − dissipation exactly.
pub fn power(p: &Params, t: f64, x: &[f64], u: &Inputs) -> (f64, f64) {
    let f_a = crate::pads::hydraulic_force(p, t, u);
    (
        f_a * x[V_A],
        p.c_v * x[V_A] * x[V_A] + p.c_w * x[V_P] * x[V_P],
    )
}

/// Eq 17 made consistent: f_F = (1/2π)√(K_s(M_a+M_p)/(M_a M_p)), Hz — the free two-mass
/// frequency (c_v = k_w = c_w = 0).
pub fn f_f_consistent(p: &Params) -> f64 {
    (p.k_s * (p.m_a + p.m_p) / (p.m_a * p.m_p)).sqrt() / TAU
}

/// Eq 17 as printed: f_F = (1/2π)·K_s(M_a+M_p)/(M_a M_p) (units 1/s² for K_s in N/m).
pub fn f_f_literal(p: &Params) -> f64 {
    p.k_s * (p.m_a + p.m_p) / (p.m_a * p.m_p) / TAU
}
