//! Outputs: modal coordinates, the displacement field at fixed stations, the flow.

use crate::dynamics::modal_sum;
use crate::flow::{flow, Inputs};
use crate::params::Params;

/// Outputs (all dimensionless).
#[derive(Clone, Debug, PartialEq)]
pub struct Outputs {
    /// q_1..q_N, modal coordinates.
    pub q: Vec<f64>,
    /// q̇_1..q̇_N, modal velocities.
    pub q_dot: Vec<f64>,
    /// η(0.25, τ).
    pub eta_025: f64,
    /// η(0.5, τ), midspan displacement (the seed's bifurcation diagrams plot this).
    pub eta_050: f64,
    /// ∂η/∂τ at ξ = 0.5 (the seed's phase diagrams).
    pub eta_dot_050: f64,
    /// η(0.75, τ).
    pub eta_075: f64,
    /// η(ξ_a, τ), displacement at constraint a.
    pub eta_a: f64,
    /// η(ξ_b, τ), displacement at constraint b.
    pub eta_b: f64,
    /// Flow speed u(τ) in use.
    pub u: f64,
    /// Flow rate u̇(τ) in use.
    pub u_dot: f64,
}

/// η(ξ, τ) = Σ φ_r(ξ) q_r(τ) (eq 7) for state `x`, any ξ (0 and 1 give 0: pinned ends).
pub fn displacement(p: &Params, x: &[f64], xi: f64) -> f64 {
    modal_sum(&x[..p.n_modes], xi)
}

/// ∂η/∂τ(ξ, τ) = Σ φ_r(ξ) q̇_r(τ).
pub fn velocity(p: &Params, x: &[f64], xi: f64) -> f64 {
    let n = p.n_modes;
    modal_sum(&x[n..2 * n], xi)
}

/// All outputs at time τ = `t`.
pub fn outputs(p: &Params, t: f64, x: &[f64], inp: &Inputs) -> Outputs {
    let n = p.n_modes;
    let fl = flow(p, t, inp);
    Outputs {
        q: x[..n].to_vec(),
        q_dot: x[n..2 * n].to_vec(),
        eta_025: displacement(p, x, 0.25),
        eta_050: displacement(p, x, 0.5),
        eta_dot_050: velocity(p, x, 0.5),
        eta_075: displacement(p, x, 0.75),
        eta_a: displacement(p, x, p.xi_a),
        eta_b: displacement(p, x, p.xi_b),
        u: fl.u,
        u_dot: fl.u_dot,
    }
}
