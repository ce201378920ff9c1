//! Master/slave oscillator: frequencies, damping claims and the static pad load.

mod common;

use nalgebra::DMatrix;
use rss_actuator::actuator::{V_A, X_A, X_P};
use rss_actuator::{derivatives, f_f_consistent, f_f_literal, initial_state, Inputs, Params};
use std::f64::consts::TAU;

fn free_two_mass(k_s: f64) -> Params {
    Params {
        k_s,
        c_v: 0.0,
        k_w: 0.0,
        c_w: 0.0,
        ..Params::default()
    }
}

/// Eigenvalues of the (linear) rhs Jacobian with Δp = 0, column j = f(e_j).
fn eigenvalues(p: &Params) -> Vec<nalgebra::Complex<f64>> {
    let u = Inputs {
        dp: 0.0,
        ..Inputs::default()
    };
    let a = DMatrix::from_fn(4, 4, |i, j| {
        let mut e = [0.0; 4];
        e[j] = 1.0;
        let mut dx = [0.0; 4];
        derivatives(p, 0.0, &e, &u, &mut dx);
        dx[i]
    });
    a.complex_eigenvalues().iter().copied().collect()
}

#[test]
fn two_mass_eigenfrequency_equals_consistent_eq17() {
    for k_s in [1.2e-4, 1.0e4, 1.0e8] {
        let p = free_two_mass(k_s);
        let f = f_f_consistent(&p);
        let w_max = eigenvalues(&p)
            .iter()
            .map(|z| z.im.abs())
            .fold(0.0, f64::max);
        println!(
            "K_s = {k_s:e} N/m: f_F = {f:.6e} Hz, Jacobian {:.6e} Hz",
            w_max / TAU
        );
        // 4×4 with simple nonzero eigenvalues: rounding only, 1e-10 relative.
        assert!((w_max / TAU - f).abs() < 1e-10 * f);
    }
}

#[test]
fn simulated_free_oscillation_has_period_one_over_f_f() {
    let p = free_two_mass(1e8);
    let f = f_f_consistent(&p);
    // Release a stretched spring; count sign changes of the stretch X_a − X_p over 20 periods.
    let mut x = vec![0.0, 0.0, 1e-3, 0.0];
    let u = Inputs {
        dp: 0.0,
        ..Inputs::default()
    };
    let period = 1.0 / f;
    let h = period / 400.0; // ω h = 0.016: RK4 phase error ~(ωh)^4/120 per step, negligible.
    let mut rhs = |t: f64, s: &[f64], d: &mut [f64]| derivatives(&p, t, s, &u, d);
    let mut crossings = Vec::new();
    let mut prev = x[X_A] - x[X_P];
    for n in 0..8000 {
        common::rk4_step(&mut rhs, n as f64 * h, &mut x, h);
        let now = x[X_A] - x[X_P];
        if prev.signum() != now.signum() {
            // Linear interpolation of the crossing time: error O(h²·ω²) ≈ 3e-4 of h.
            crossings.push(n as f64 * h + h * prev / (prev - now));
        }
        prev = now;
    }
    let measured =
        2.0 * (crossings[crossings.len() - 1] - crossings[0]) / (crossings.len() - 1) as f64;
    println!("f_F = {f:.4} Hz, period {period:.6e} s, simulated {measured:.6e} s");
    // Crossing interpolation error (≤ 1e-3·h per crossing) over 19 periods: < 1e-5 relative.
    assert!((measured - period).abs() < 1e-5 * period);
}

#[test]
fn table2_stiffness_gives_hand_computed_frequencies() {
    let p = Params {
        k_s: 1.2e-4,
        ..Params::default()
    };
    // (M_a+M_p)/(M_a M_p) = 1012.5/12500 = 0.081 1/kg.
    // literal: 1.2e-4·0.081/2π = 1.54698e-6; consistent: √(9.72e-6)/2π = 4.96196e-4 Hz.
    let lit = 1.2e-4 * 0.081 / TAU;
    let con = (1.2e-4f64 * 0.081).sqrt() / TAU;
    assert!((f_f_literal(&p) - lit).abs() < 1e-15 * lit.max(1.0));
    assert!((f_f_literal(&p) - 1.54698e-6).abs() < 1e-11);
    assert!((f_f_consistent(&p) - 4.96196e-4).abs() < 1e-9);
    assert!((f_f_consistent(&p) - con).abs() < 1e-18);
    // The literal phase rate 1/(2π f_F) = 1/(K_s·0.081) = 1.028807e5 rad/s (eq13_literal is very stiff).
    assert!((1.0 / (TAU * f_f_literal(&p)) - 1.028807e5).abs() < 0.1);
}

#[test]
fn default_damping_ratios_match_the_documented_values() {
    let ev = eigenvalues(&Params::default());
    let mut zetas: Vec<(f64, f64)> = ev
        .iter()
        .filter(|z| z.im > 0.0)
        .map(|z| (z.norm(), -z.re / z.norm()))
        .collect();
    zetas.sort_by(|a, b| a.0.total_cmp(&b.0));
    println!("default modes (rad/s, zeta): {zetas:?}");
    // Docs: slow (master) mode ≈ 20 %, pad mode ≈ 10 % of critical. ±5 % absolute: the
    // estimates in the docs neglect the coupling of the two modes.
    assert_eq!(zetas.len(), 2);
    assert!((zetas[0].1 - 0.2).abs() < 0.05, "{zetas:?}");
    assert!((zetas[1].1 - 0.1).abs() < 0.05, "{zetas:?}");
}

#[test]
fn constant_pressure_settles_to_static_pad_load() {
    let p = Params::default();
    let u = Inputs::default(); // Δp = 5 MPa
                               // Slowest decay: ζω of the master mode ≈ 0.22·224 ≈ 50 1/s; 0.5 s is 25 time constants.
                               // h = 2e-5 s: ω_max·h ≈ 0.08.
    let x = common::rk4(
        |t, s, d| derivatives(&p, t, s, &u, d),
        &initial_state(&p),
        0.5,
        25_000,
    );
    let f_a = p.a_p * u.dp;
    let x_p = f_a / p.k_w;
    let x_a = f_a * (1.0 / p.k_s + 1.0 / p.k_w);
    println!(
        "X_p = {:.9e} (static {x_p:.9e}), X_a = {:.9e} (static {x_a:.9e})",
        x[X_P], x[X_A]
    );
    // Transient left: e^-25 ≈ 1e-11 relative; allow 1e-8.
    assert!((x[X_P] - x_p).abs() < 1e-8 * x_p);
    assert!((x[X_A] - x_a).abs() < 1e-8 * x_a);
    assert!(x[V_A].abs() < 1e-8);
    // Wall force k_w·X_p equals eq 18's pressure term (A_p = its slope).
    assert!((p.k_w * x[X_P] - p.steering_gain * u.dp).abs() < 1e-6 * f_a);
}
