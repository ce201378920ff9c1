//! Energy bookkeeping: d(kinetic + potential)/dt = input_power − dissipated_power.

use crate::dynamics::{angle_index, n_bodies, speed_index};
use crate::{Inputs, Params};

/// Σ ½ J_i ω_i², J.
pub fn kinetic_energy(p: &Params, x: &[f64]) -> f64 {
    (0..n_bodies(p))
        .map(|b| 0.5 * p.inertia(b) * x[speed_index(b)].powi(2))
        .sum()
}

/// Σ ½ k_l (φ_l − φ_{l+1})² over the p+1 links, J.
pub fn potential_energy(p: &Params, x: &[f64]) -> f64 {
    (0..n_bodies(p) - 1)
        .map(|l| 0.5 * p.link(l).0 * (x[angle_index(l)] - x[angle_index(l + 1)]).powi(2))
        .sum()
}

/// Power dissipated by the link dashpots and the ground damping, W (≥ 0).
pub fn dissipated_power(p: &Params, x: &[f64]) -> f64 {
    let links: f64 = (0..n_bodies(p) - 1)
        .map(|l| p.link(l).1 * (x[speed_index(l)] - x[speed_index(l + 1)]).powi(2))
        .sum();
    let ground: f64 = (0..n_bodies(p))
        .map(|b| p.ground_damping(b) * x[speed_index(b)].powi(2))
        .sum();
    links + ground
}

/// Power delivered by the external torques, W: T_drive·Ω + (T_Y + T_bit)·ω.
pub fn input_power(p: &Params, x: &[f64], u: &Inputs) -> f64 {
    u.t_drive * x[speed_index(0)] + (u.t_y + u.t_bit) * x[speed_index(p.n_elements + 1)]
}
