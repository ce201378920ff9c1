//! spindle_mode = 3, the constant hook load: the spindle pushes the pipe top with the set force
//! W_set through k2 (x3 = x2 + W_set/k2), the angle still comes from the input phi3.

use fmu_runtime::testing::cosim;
use two_mass_tool::{TwoMassTool, V};

const W_SET: f64 = 5.0e3;

/// Mode 3 with the spindle held still in rotation (phi3 = w3 = 0) and the torsional mode
/// critically damped (c_d = 2 sqrt(c1 (J1 + J2)) = 40.5 N m s/rad), so that the axial balance
/// settles within the run.
fn hook_load() -> Vec<(V, f64)> {
    vec![
        (V::spindle_mode, 3.0),
        (V::W_set, W_SET),
        (V::w3, 0.0),
        (V::phi3, 0.0),
        (V::c_d, 40.5),
    ]
}

/// Steps the tool with the bit load `rock(x1, v1)` set before each step (explicit coupling; the
/// fixed point of the coupled step is the coupled steady state), for `t` seconds at step `h`.
fn run_with_rock(
    rock: impl Fn(f64, f64) -> f64,
    t: f64,
    h: f64,
) -> fmu_runtime::instance::Instance<TwoMassTool> {
    let mut set = hook_load();
    set.push((V::T_bit, -20.0));
    let mut fmu = cosim::<TwoMassTool, V>(1e-10, &set).unwrap();
    for _ in 0..(t / h).round() as usize {
        let f = rock(fmu.value(V::x1), fmu.value(V::v1));
        fmu.set_real(V::F_bit, f).unwrap();
        fmu.step(h).unwrap();
    }
    fmu
}

#[test]
fn a_rock_that_does_not_yield_carries_the_set_force() {
    // The bit on a rock that only deforms elastically (6e6 N/m, the order of the full string's
    // cutting stiffness): at rest the pipe's balance is W_set = WOB exactly (no damper force).
    let k_rock = 6.0e6;
    let mut fmu = run_with_rock(|x1, _| -k_rock * x1.max(0.0), 3.0, 1e-4);
    let wob = k_rock * fmu.value(V::x1);
    let (v1, f_top) = (fmu.value(V::v1), fmu.value(V::F_top));
    eprintln!("static: WOB = {wob} N, v1 = {v1:e} m/s, F_top = {f_top} N");
    // The torsional mode (critically damped, 9.9 rad/s) has decayed by e^-30 in 3 s: 1e-9 of
    // W_set is far above what is left and far below any wrong balance (a missing or doubled
    // feed force is an error of order W_set).
    assert!(
        (wob - W_SET).abs() < 1e-9 * W_SET,
        "WOB {wob} vs W_set {W_SET}"
    );
    // The spring transmits W_set at any pipe position: F_top = k2 (x2 - x3) = -W_set.
    assert!((f_top + W_SET).abs() < 1e-9 * W_SET, "F_top {f_top}");
    assert!(v1.abs() < 1e-9, "v1 {v1}");
}

#[test]
fn steady_drilling_balances_the_set_force_against_bit_and_mud_drag() {
    // Seed 000's law at a fixed 60 rpm is linear in the rate of penetration: with
    // h = 2 pi v/(z omega), WOB = z r zeta eps h + z r l sigma = C v + W_f, C = 2 pi r zeta eps/omega
    // (r = 0.05 m, zeta = 0.6, eps = sigma = 50 MPa, l = 0.1 mm, omega = 2 pi rad/s).
    let (r, zeta, eps, l, sigma, z) = (0.05, 0.6, 50e6, 1e-4, 50e6, 4.0);
    let omega = std::f64::consts::TAU;
    let c = std::f64::consts::TAU * r * zeta * eps / omega;
    let w_f = z * r * l * sigma;
    let alpha2 = 2.0e5; // the default pipe damping (mud and wall)
                        // Steady state: every acceleration zero, v1 = v2 = v; the pipe's and the bit's axial balances
                        // add up to W_set - alpha2 v - (C v + W_f) = 0 (the joint force and lambda are internal).
    let v = (W_SET - w_f) / (c + alpha2);
    let wob_expect = W_SET - alpha2 * v;
    let mut fmu = run_with_rock(|_, v1| -(c * v1.max(0.0) + w_f), 2.0, 1e-4);
    let (v1, v2) = (fmu.value(V::v1), fmu.value(V::v2));
    let wob = c * v1 + w_f;
    eprintln!("drilling: v = {v1:e} (expect {v:e}) m/s, WOB = {wob} N (expect {wob_expect} N)");
    // Axial time constant (m1 + m2)/(C + alpha2) = 0.3 ms, torsion critically damped at
    // 9.9 rad/s: after 2 s the transient is below 1e-8 of the values; 1e-9 relative on WOB and
    // 1e-8 on v fail on any error in the feed force (alpha2 v alone is 9.4 % of W_set here).
    assert!(
        (wob - wob_expect).abs() < 1e-9 * W_SET,
        "WOB {wob} vs {wob_expect}"
    );
    assert!((v1 - v).abs() < 1e-8 * v, "v1 {v1} vs {v}");
    assert!((v2 - v).abs() < 1e-8 * v, "v2 {v2} vs {v}");
    assert!((fmu.value(V::F_top) + W_SET).abs() < 1e-9 * W_SET);
}

#[test]
fn energy_balance_includes_the_hook_load_work() {
    // Conservative tool (no dampers), constant bit loads that do not balance W_set, so the tool
    // accelerates down and oscillates: E(t) - E(0) = W_set dx2 + F_bit dx1 + T_bit dphi1, every
    // force constant, so the work is exact from the positions. (E_pot holds the spring's fixed
    // W_set^2/(2 k2).)
    let (f_bit, t_bit) = (-4.0e3, -20.0);
    let mut set = hook_load();
    set.extend([
        (V::alpha1, 0.0),
        (V::alpha2, 0.0),
        (V::c_d, 0.0),
        (V::F_bit, f_bit),
        (V::T_bit, t_bit),
        (V::x2, 1e-5),
        (V::phi2, 0.5),
    ]);
    let mut fmu = cosim::<TwoMassTool, V>(1e-12, &set).unwrap();
    let q = |f: &mut fmu_runtime::instance::Instance<TwoMassTool>| {
        [
            f.value(V::E_kin) + f.value(V::E_pot),
            f.value(V::x1),
            f.value(V::x2),
            f.value(V::phi1),
        ]
    };
    let s0 = q(&mut fmu);
    let (mut worst, mut scale): (f64, f64) = (0.0, 0.0);
    for _ in 0..1000 {
        fmu.step(0.01).unwrap();
        let s = q(&mut fmu);
        let work = W_SET * (s[2] - s0[2]) + f_bit * (s[1] - s0[1]) + t_bit * (s[3] - s0[3]);
        worst = worst.max((s[0] - s0[0] - work).abs());
        scale = scale.max(s[0].abs()).max(work.abs());
    }
    let travel = fmu.value(V::x2) - s0[2];
    eprintln!("hook-load energy: worst imbalance {worst:e} J of {scale:e} J, travel {travel} m");
    // The net 1 kN accelerates the 515-kg tool 97 m in 10 s (E ~ 1e5 J): the balance is the
    // integrator's error (tolerance 1e-12), measured 7e-12 of the energy; 1e-7 as the
    // conservative test of tests/physics.rs. Without the W_set dx2 term it misses by ~W_set dx2.
    assert!(
        travel > 1.0,
        "the tool must have been pushed down, travel {travel} m"
    );
    assert!(
        worst < 1e-7 * scale,
        "energy imbalance {worst:e} J of {scale:e} J"
    );
}
