//! Closed-form Galerkin integrals for the pinned–pinned basis φ_r(ξ) = √2 sin(λ_r ξ), λ_r = rπ
//! (seed 001 eq 7). Mode numbers `r`, `i`, `j` are 1-based, as in the paper.
//!
//! The basis is orthonormal on [0, 1], φ_r'''' = λ_r⁴ φ_r and φ_r'' = −λ_r² φ_r, so projecting
//! eq 5 onto φ_i only needs the three integrals below (derivation in README.md).

use std::f64::consts::{PI, SQRT_2};

/// λ_r = rπ, the r-th pinned–pinned wavenumber.
pub fn lambda(r: usize) -> f64 {
    r as f64 * PI
}

/// φ_r(ξ) = √2 sin(rπξ).
pub fn mode_shape(r: usize, xi: f64) -> f64 {
    SQRT_2 * (lambda(r) * xi).sin()
}

/// φ_r'(ξ) = √2 λ_r cos(rπξ).
pub fn mode_slope(r: usize, xi: f64) -> f64 {
    SQRT_2 * lambda(r) * (lambda(r) * xi).cos()
}

/// 1 − (−1)^(i+j): 2 when i + j is odd, 0 when even.
fn odd_pair(i: usize, j: usize) -> f64 {
    if (i + j) % 2 == 1 {
        2.0
    } else {
        0.0
    }
}

/// Gyroscopic (Coriolis) integral b_ij = ∫₀¹ φ_i φ_j' dξ
/// = 2λ_iλ_j[(−1)^(i+j) − 1]/(λ_j² − λ_i²) for i ≠ j, 0 for i = j (eq 11; skew-symmetric).
pub fn b(i: usize, j: usize) -> f64 {
    if i == j {
        return 0.0;
    }
    let (li, lj) = (lambda(i), lambda(j));
    -2.0 * li * lj * odd_pair(i, j) / (lj * lj - li * li)
}

/// Tension integral c_ij = ∫₀¹ φ_i φ_j'' dξ = −λ_j² δ_ij (eq 11).
pub fn c(i: usize, j: usize) -> f64 {
    if i == j {
        -lambda(i).powi(2)
    } else {
        0.0
    }
}

/// Flow-acceleration integral d_ij = ∫₀¹ ξ φ_i φ_j'' dξ
/// = 4λ_iλ_j³[1 − (−1)^(i+j)]/(λ_j² − λ_i²)² for i ≠ j and −λ_i²/2 for i = j
/// (eq 11's i = j entry is garbled in the seed; MODELS.md decision and README derivation).
pub fn d(i: usize, j: usize) -> f64 {
    let (li, lj) = (lambda(i), lambda(j));
    if i == j {
        return -0.5 * li * li;
    }
    let gap = lj * lj - li * li;
    4.0 * li * lj.powi(3) * odd_pair(i, j) / (gap * gap)
}
