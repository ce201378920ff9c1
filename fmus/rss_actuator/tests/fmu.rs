//! RssActuator through the FMU's own co-simulation step.

use fmu_runtime::instance::Instance;
use fmu_runtime::testing::cosim;
use rss_actuator::{RssActuator, V};
use std::f64::consts::{PI, TAU};

type Fmu = Instance<RssActuator>;

/// Free two-mass oscillator (no master loss, no wall contact, no pressure): the relative
/// coordinate X_a − X_p rings at f_F = (1/2π)√(K_s(M_a+M_p)/(M_a M_p)) while the centre of mass
/// stays at rest.
#[test]
fn free_two_mass_oscillation_runs_at_f_f() {
    let (m_a, m_p, k_s): (f64, f64, f64) = (1000.0, 12.5, 1e8);
    let f_f = (k_s * (m_a + m_p) / (m_a * m_p)).sqrt() / TAU;
    let set = [
        (V::c_v, 0.0),
        (V::k_w, 0.0),
        (V::c_w, 0.0),
        (V::dp, 0.0),
        (V::X_a, 1e-4),
    ];
    let mut fmu: Fmu = cosim::<RssActuator, V>(1e-10, &set).unwrap();
    assert!((fmu.value(V::f_F) - f_f).abs() < 1e-9 * f_f);
    // 20 samples per period over 100 periods; upward zero crossings of X_a − X_p.
    let h = 1.0 / (20.0 * f_f);
    let mut prev = (0.0, fmu.value(V::X_a) - fmu.value(V::X_p));
    let mut crossings = Vec::new();
    for n in 1..=2000 {
        fmu.step(h).unwrap();
        let now = (n as f64 * h, fmu.value(V::X_a) - fmu.value(V::X_p));
        if prev.1 < 0.0 && now.1 >= 0.0 {
            crossings.push(prev.0 + (now.0 - prev.0) * prev.1 / (prev.1 - now.1));
        }
        prev = now;
    }
    let periods = (crossings.len() - 1) as f64;
    let f = periods / (crossings[crossings.len() - 1] - crossings[0]);
    eprintln!(
        "f_F = {f_f:.9} Hz, measured {f:.9} Hz over {periods} periods, relative {:e}",
        (f - f_f) / f_f
    );
    assert!(periods >= 98.0, "{periods} periods");
    // Linear interpolation of a sampled cosine at its zero crossing errs by O((ωh)³) in time,
    // but the same for every crossing, so the period is exact up to the integrator error
    // (measured 1.4e-11 relative at rtol 1e-10). 1e-7 is still far below a wrong mass or
    // stiffness (the pad alone, √(K_s/M_p), would be 0.6 % higher).
    assert!((f - f_f).abs() < 1e-7 * f_f, "{f} Hz vs {f_f} Hz");
}

/// T_Y at hand-computed points, with phi_b from the input (kinematics = 1).
#[test]
fn pad_torque_equals_hand_values() {
    // Δp = 5 MPa: F_steering = 5.4275 kN/MPa · 5 MPa + 0.1057 kN = 27.2432 kN.
    // ω = 2 rad/s > v_d: μ = μ_d = 0.3; φ_b = π/6: sin(3φ_b) = 1.
    // T_Y = −27243.2 · 0.3 · 0.0841 = −687.345936 N·m.
    // ω = −0.55: d = (0.55 − 0.1)/0.9 = ½, m = 0.35 − 0.05·d²(3 − 2d) = 0.325; φ_b = π/18:
    // sin(π/6) = ½; T_Y = +27243.2 · ½ · 0.325 · 0.0841 = 372.312382 N·m (resists ω < 0).
    // φ_b = π/2: sin(3π/2) = −1, the pad is inactive: N = 0, T_Y = 0.
    for (omega, phi_b, want_n, want) in [
        (2.0, PI / 6.0, 27243.2, -687.345936),
        (-0.55, PI / 18.0, 13621.6, 372.312382),
        (2.0, PI / 2.0, 0.0, 0.0),
    ] {
        let set = [(V::kinematics, 1.0), (V::omega, omega), (V::phi_b, phi_b)];
        let mut fmu: Fmu = cosim::<RssActuator, V>(1e-8, &set).unwrap();
        let (t_y, n) = (fmu.value(V::T_Y), fmu.value(V::N));
        eprintln!("omega {omega}, phi_b {phi_b:.6}: T_Y = {t_y:.9} N.m, N = {n:.6} N");
        assert!((fmu.value(V::F_steering) - 27243.2).abs() < 1e-9);
        // Rounding only (sin of a rounded π/6 etc.): 1e-9 relative to the force scale.
        assert!((n - want_n).abs() < 1e-9 * 27243.2, "N = {n} vs {want_n}");
        assert!((t_y - want).abs() < 1e-9 * 700.0, "T_Y = {t_y} vs {want}");
    }
}

/// Standalone (kinematics = 0): φ_b is integrated from the input ω, so the pads cycle at
/// n_pads·ω/(2π) and T_Y follows −N·μ_d·R at the integrated angle.
#[test]
fn standalone_pads_cycle_with_the_integrated_angle() {
    let mut fmu: Fmu = cosim::<RssActuator, V>(1e-8, &[]).unwrap();
    let omega = fmu.value(V::omega);
    assert!((omega - TAU).abs() < 1e-15, "default omega {omega}");
    let t = 0.45;
    for _ in 0..450 {
        fmu.step(t / 450.0).unwrap();
    }
    // φ = ω t = 0.9π, phase = 3φ = 2.7π, sin = 0.809017; T_Y = −27243.2·0.809017·0.3·0.0841.
    let want = -27243.2 * (2.7 * PI).sin() * 0.3 * 0.0841;
    let got = fmu.value(V::T_Y);
    eprintln!(
        "standalone t = {t}: phase {:.9}, T_Y {got:.9} (hand {want:.9})",
        fmu.value(V::phase)
    );
    // The angle is integrated by DP5 from a constant rate: exact up to rounding.
    assert!((fmu.value(V::phase) - 2.7 * PI).abs() < 1e-9);
    assert!((got - want).abs() < 1e-6, "T_Y = {got} vs {want}");
    // The actuator has settled onto the wall: X_p = A_p Δp / k_w = 0.271375 mm. The slowest
    // mode (master on K_s and k_w in series, 35.6 Hz) decays at c_v/2M_a = 50 /s: at 0.1 s X_p
    // is still 0.55 % high, at 0.45 s the transient is e^-22 (measured 1.0e-10 relative).
    let x_p = fmu.value(V::X_p);
    let static_x_p = 5.4275e-3 * 5e6 / 1e8;
    eprintln!("X_p = {x_p:e} m, static {static_x_p:e} m");
    assert!((x_p - static_x_p).abs() < 1e-4 * static_x_p, "X_p = {x_p}");
}
