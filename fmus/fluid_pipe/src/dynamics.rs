//! The Galerkin equations of motion (seed 001 eqs 8–13, re-derived from eq 5):
//!
//! q̈_i + αλ_i⁴ q̇_i + λ_i⁴ q_i + 2√β u Σ_j b_ij q̇_j + Σ_j [u² c_ij + √β u̇ (c_ij − d_ij)] q_j
//!     + κ λ_i² q_i (S + α Ṡ) + k_a η(ξ_a)³ φ_i(ξ_a) + k_b η(ξ_b)³ φ_i(ξ_b) = 0,
//!
//! with S = ∫(η')² dξ = Σ λ_r² q_r², so Ṡ = 2∫η' η̇' dξ = 2Σ λ_r² q_r q̇_r.
//! State x = [q_1..q_N, q̇_1..q̇_N].

use crate::flow::{flow, Flow, Inputs};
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

/// The right-hand side of [`derivatives`] with every Galerkin integral, mode shape and
/// parameter product evaluated once for one parameter set: the FMU's inner loop, called at every
/// integrator stage. [`derivatives`] is the reference it is tested against (same sums, same
/// order of terms up to the factoring of the constant products).
#[derive(Clone, Debug, PartialEq)]
pub struct Compiled {
    n: usize,
    alpha: f64,
    kappa: f64,
    k_a: f64,
    k_b: f64,
    /// λ_r², λ_r⁴.
    l2: Vec<f64>,
    l4: Vec<f64>,
    /// N×N row-major: 2√β b_ij, c_ij, √β (c_ij − d_ij).
    gyro: Vec<f64>,
    stiff: Vec<f64>,
    rate: Vec<f64>,
    /// φ_r(ξ_a), φ_r(ξ_b).
    phi_a: Vec<f64>,
    phi_b: Vec<f64>,
}

impl Compiled {
    pub fn new(p: &Params) -> Self {
        let n = p.n_modes;
        let sb = sqrt_beta(p);
        let l2: Vec<f64> = (1..=n).map(|r| lambda(r).powi(2)).collect();
        let l4 = l2.iter().map(|v| v * v).collect();
        let table = |f: &dyn Fn(usize, usize) -> f64| -> Vec<f64> {
            (1..=n)
                .flat_map(|i| (1..=n).map(move |j| (i, j)))
                .map(|(i, j)| f(i, j))
                .collect()
        };
        Compiled {
            n,
            alpha: p.alpha,
            kappa: p.kappa,
            k_a: p.k_a,
            k_b: p.k_b,
            l2,
            l4,
            gyro: table(&|i, j| 2.0 * sb * b(i, j)),
            stiff: table(&|i, j| c(i, j)),
            rate: table(&|i, j| sb * (c(i, j) - d(i, j))),
            phi_a: shapes(n, p.xi_a),
            phi_b: shapes(n, p.xi_b),
        }
    }

    /// dx/dτ for the flow `fl` (see [`flow`]); `x`, `dx` of length 2N (panics otherwise).
    #[inline]
    pub fn derivatives(&self, fl: Flow, x: &[f64], dx: &mut [f64]) {
        let n = self.n;
        assert!(
            x.len() == 2 * n && dx.len() == 2 * n,
            "state length must be 2N"
        );
        let (q, qd) = x.split_at(n);
        let (mut s, mut s_half_rate) = (0.0, 0.0);
        for r in 0..n {
            s += self.l2[r] * q[r] * q[r];
            s_half_rate += self.l2[r] * q[r] * qd[r];
        }
        let membrane = self.kappa * (s + 2.0 * self.alpha * s_half_rate);
        let springs = self.k_a != 0.0 || self.k_b != 0.0;
        let (spring_a, spring_b) = if springs {
            (
                self.k_a * dot(&self.phi_a, q).powi(3),
                self.k_b * dot(&self.phi_b, q).powi(3),
            )
        } else {
            (0.0, 0.0)
        };
        let (u2, ud) = (fl.u * fl.u, fl.u_dot);
        for i in 0..n {
            let row = i * n..(i + 1) * n;
            let mut force = self.alpha * self.l4[i] * qd[i] + self.l4[i] * q[i];
            for ((j, g), (k, r)) in self.gyro[row.clone()]
                .iter()
                .enumerate()
                .zip(self.stiff[row.clone()].iter().zip(&self.rate[row]))
            {
                force += fl.u * g * qd[j] + (u2 * k + ud * r) * q[j];
            }
            force += membrane * self.l2[i] * q[i];
            if springs {
                force += spring_a * self.phi_a[i] + spring_b * self.phi_b[i];
            }
            dx[i] = qd[i];
            dx[n + i] = -force;
        }
    }
}

/// φ_1(ξ), …, φ_n(ξ).
pub fn shapes(n: usize, xi: f64) -> Vec<f64> {
    (1..=n).map(|r| mode_shape(r, xi)).collect()
}

/// Σ a_r b_r.
#[inline]
pub(crate) fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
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
