//! The Galerkin equations of motion (seed 001 eqs 8–13, re-derived from eq 5):
//!
//! q̈_i + αλ_i⁴ q̇_i + λ_i⁴ q_i + 2√β u Σ_j b_ij q̇_j + Σ_j [u² c_ij + √β u̇ (c_ij − d_ij)] q_j
//!     + κ λ_i² q_i (S + α Ṡ) + k_a η(ξ_a)³ φ_i(ξ_a) + k_b η(ξ_b)³ φ_i(ξ_b) = 0,
//!
//! with S = ∫(η')² dξ = Σ λ_r² q_r², so Ṡ = 2∫η' η̇' dξ = 2Σ λ_r² q_r q̇_r.
//! State x = [q_1..q_N, q̇_1..q̇_N].

use crate::flow::{flow, Inputs};
use crate::galerkin::{b, c, d, lambda, mode_shape};
use crate::params::Params;

/// Number of continuous states, 2N.
pub fn n_states(p: &Params) -> usize {
    2 * p.n_modes
}

/// The default experiment's initial state: q_1 = `q1_init`, everything else 0.
pub fn initial_state(p: &Params) -> Vec<f64> {
    let mut x = vec![0.0; n_states(p)];
    if let Some(q1) = x.first_mut() {
        *q1 = p.q1_init;
    }
    x
}

/// η(ξ) = Σ φ_r(ξ) q_r for the modal coordinates `q`.
pub(crate) fn modal_sum(q: &[f64], xi: f64) -> f64 {
    q.iter()
        .enumerate()
        .map(|(k, qk)| mode_shape(k + 1, xi) * qk)
        .sum()
}

/// √β, guarded against a (validated-out) negative β so it never yields NaN.
fn sqrt_beta(p: &Params) -> f64 {
    p.beta.max(0.0).sqrt()
}

/// Right-hand side dx/dτ. `x` and `dx` have length `n_states(p)` (panics otherwise).
pub fn derivatives(p: &Params, t: f64, x: &[f64], inp: &Inputs, dx: &mut [f64]) {
    let n = p.n_modes;
    assert!(
        x.len() == 2 * n && dx.len() == 2 * n,
        "state length must be 2N"
    );
    let (q, qd) = x.split_at(n);
    let fl = flow(p, t, inp);
    let sb = sqrt_beta(p);

    // Mid-plane stretching: S = ∫η'², and ½dS/dτ = ∫η'η̇'.
    let (mut s, mut s_half_rate) = (0.0, 0.0);
    for r in 0..n {
        let l2 = lambda(r + 1).powi(2);
        s += l2 * q[r] * q[r];
        s_half_rate += l2 * q[r] * qd[r];
    }
    let membrane = p.kappa * (s + 2.0 * p.alpha * s_half_rate);
    let eta_a = modal_sum(q, p.xi_a);
    let eta_b = modal_sum(q, p.xi_b);
    let (spring_a, spring_b) = (p.k_a * eta_a.powi(3), p.k_b * eta_b.powi(3));

    for i in 0..n {
        let mi = i + 1;
        let l2 = lambda(mi).powi(2);
        let l4 = l2 * l2;
        let mut force = p.alpha * l4 * qd[i] + l4 * q[i];
        for j in 0..n {
            let mj = j + 1;
            let cij = c(mi, mj);
            force += 2.0 * sb * fl.u * b(mi, mj) * qd[j]
                + (fl.u * fl.u * cij + sb * fl.u_dot * (cij - d(mi, mj))) * q[j];
        }
        force += membrane * l2 * q[i];
        force += spring_a * mode_shape(mi, p.xi_a) + spring_b * mode_shape(mi, p.xi_b);
        dx[i] = qd[i];
        dx[n + i] = -force;
    }
}

/// Linearised damping C and stiffness K (about q = 0) at flow speed u and rate u̇:
/// q̈ + C q̇ + K q = 0, both N×N row-major (eqs 9–10 with the derived b, c, d).
/// C = αΛ⁴ + 2√β u b (b skew), K = Λ⁴ + u² c + √β u̇ (c − d).
pub fn linear_matrices(p: &Params, u: f64, u_dot: f64) -> (Vec<f64>, Vec<f64>) {
    let n = p.n_modes;
    let sb = sqrt_beta(p);
    let mut cm = vec![0.0; n * n];
    let mut km = vec![0.0; n * n];
    for i in 0..n {
        for j in 0..n {
            let (mi, mj) = (i + 1, j + 1);
            let diag = if i == j { lambda(mi).powi(4) } else { 0.0 };
            cm[i * n + j] = p.alpha * diag + 2.0 * sb * u * b(mi, mj);
            km[i * n + j] = diag + u * u * c(mi, mj) + sb * u_dot * (c(mi, mj) - d(mi, mj));
        }
    }
    (cm, km)
}
