//! The stability map's root finder against known roots, and its verdicts against co-simulation.

use nalgebra::{Complex, DMatrix};
use seed000_reference::stability::{lambert_w0, rightmost_roots};

/// x' = −x(t − 1): characteristic s + e^{−s} = 0, roots s = W_k(−1); the rightmost is
/// W0(−1) = −0.318131505 + 1.337235701i.
#[test]
fn rightmost_root_of_a_delay_equation_is_lambert_w() {
    let w = lambert_w0(Complex::new(-1.0, 0.0));
    // W e^W = −1 to rounding.
    assert!((w * w.exp() + 1.0).norm() < 1e-14, "{w}");
    assert!(
        (w.re + 0.318_131_505).abs() < 1e-9 && (w.im - 1.337_235_701).abs() < 1e-9,
        "{w}"
    );
    let a0 = DMatrix::from_element(1, 1, 0.0);
    let a1 = DMatrix::from_element(1, 1, -1.0);
    for (n, tol) in [(8, 1e-8), (16, 1e-13), (24, 1e-13)] {
        let s = rightmost_roots(&a0, &a1, 1.0, n)[0];
        eprintln!("N = {n}: rightmost root {s}, error {:e}", (s - w).norm());
        // Spectral convergence in N: measured 1.8e-9 at N = 8, 8e-15 at 16 and 1.1e-14 at 24
        // (rounding); bounds 1e-8 and 1e-13.
        assert!((s - w).norm() < tol, "N = {n}: {s} vs {w}");
    }
    // x' = −a x(t − τ) with a τ = 2: unstable (a τ > π/2), the root W0(−aτ)/τ.
    let (a, tau) = (4.0, 0.5);
    let a1 = DMatrix::from_element(1, 1, -a);
    let s = rightmost_roots(&a0, &a1, tau, 24)[0];
    let exact = lambert_w0(Complex::new(-a * tau, 0.0)) / tau;
    assert!(s.re > 0.0 && (s - exact).norm() < 1e-9, "{s} vs {exact}");
}
