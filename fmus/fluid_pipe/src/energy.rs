//! Mechanical energy of the discretised pipe and its dissipation rate.
//!
//! With constant flow u (μ = 0) and α = 0 the total below is conserved: the Coriolis term
//! 2√β u b q̇ does no work because b is skew-symmetric, and u² c q derives from the flow
//! potential −½u² Σ λ_r² q_r² (the "centrifugal" destabilising term).

use crate::dynamics::modal_sum;
use crate::galerkin::lambda;
use crate::params::Params;

/// Energy terms (dimensionless).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Energy {
    /// ½ Σ q̇_r² (the Galerkin mass matrix is the identity).
    pub kinetic: f64,
    /// Bending, ½ ∫(η'')² dξ = ½ Σ λ_r⁴ q_r².
    pub bending: f64,
    /// Mid-plane stretching, ¼ κ S², S = Σ λ_r² q_r².
    pub membrane: f64,
    /// Cubic constraints, ¼ k_a η(ξ_a)⁴ + ¼ k_b η(ξ_b)⁴.
    pub constraints: f64,
    /// Flow potential −½ u² S for the given (steady) flow speed u.
    pub flow: f64,
    /// Sum of all the above.
    pub total: f64,
}

/// Energy of state `x` at flow speed `u` (pass u = 0 for the purely structural energy).
pub fn energy(p: &Params, x: &[f64], u: f64) -> Energy {
    let q = &x[..p.n_modes];
    energy_at(p, x, u, modal_sum(q, p.xi_a), modal_sum(q, p.xi_b))
}

#[inline]
/// [`energy`] given the displacements η(ξ_a), η(ξ_b) at the constraints (the FMU has them
/// from its precomputed mode shapes).
pub(crate) fn energy_at(p: &Params, x: &[f64], u: f64, eta_a: f64, eta_b: f64) -> Energy {
    let n = p.n_modes;
    let (q, qd) = x.split_at(n);
    let kinetic = 0.5 * qd.iter().map(|v| v * v).sum::<f64>();
    let (mut bending, mut s) = (0.0, 0.0);
    for (r, qr) in q.iter().enumerate() {
        let l2 = lambda(r + 1).powi(2);
        bending += 0.5 * l2 * l2 * qr * qr;
        s += l2 * qr * qr;
    }
    let membrane = 0.25 * p.kappa * s * s;
    let constraints = 0.25 * (p.k_a * eta_a.powi(4) + p.k_b * eta_b.powi(4));
    let flow = -0.5 * u * u * s;
    Energy {
        kinetic,
        bending,
        membrane,
        constraints,
        flow,
        total: kinetic + bending + membrane + constraints + flow,
    }
}

/// Power dissipated by Kelvin–Voigt damping, α Σ λ_r⁴ q̇_r² + ½ακ Ṡ² ≥ 0, so that with
/// steady flow dE/dτ = −dissipation (E from `energy` with the same u).
#[inline]
pub fn dissipation(p: &Params, x: &[f64]) -> f64 {
    let n = p.n_modes;
    let (q, qd) = x.split_at(n);
    let (mut bending, mut s_rate) = (0.0, 0.0);
    for r in 0..n {
        let l2 = lambda(r + 1).powi(2);
        bending += l2 * l2 * qd[r] * qd[r];
        s_rate += 2.0 * l2 * q[r] * qd[r];
    }
    p.alpha * (bending + 0.5 * p.kappa * s_rate * s_rate)
}
