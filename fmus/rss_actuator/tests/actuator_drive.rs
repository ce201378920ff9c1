//! The actuator drives the pads (`PadDrive::Actuator`): the valve-modulated hydraulic force
//! reaches the wall through eqs 15–16, so N and X_p are the actuator's states. Energy balance,
//! quasi-static force balance against eq 18, the unilateral contact and the forcing frequency.

use rss_actuator::actuator::{V_P, X_P};
use rss_actuator::{
    derivatives, energy, pad_load, power, steering_force, valve_opening, FrictionLaw, Inputs,
    PadDrive, PadPhase, Params,
};
use std::f64::consts::TAU;

fn driven(omega_f: f64) -> Params {
    Params {
        drive: PadDrive::Actuator,
        phase: PadPhase::Forcing,
        omega_f,
        friction_law: FrictionLaw::StickStep,
        v_s: 0.02,
        v_d: 6.0,
        ..Params::default()
    }
}

/// Classical RK4 of the actuator plus one extra state: ∫(P_hyd − P_loss) dt.
fn run(
    p: &Params,
    u: &Inputs,
    h: f64,
    n: usize,
    mut each: impl FnMut(f64, &[f64]),
) -> (Vec<f64>, f64) {
    let f = |t: f64, y: &[f64]| -> [f64; 5] {
        let mut dx = [0.0; 4];
        derivatives(p, t, &y[..4], u, &mut dx);
        let (pin, ploss) = power(p, t, &y[..4], u);
        [dx[0], dx[1], dx[2], dx[3], pin - ploss]
    };
    let mut y = [0.0; 5];
    let mut t = 0.0;
    for _ in 0..n {
        let k1 = f(t, &y);
        let a: Vec<f64> = (0..5).map(|i| y[i] + 0.5 * h * k1[i]).collect();
        let k2 = f(t + 0.5 * h, &a);
        let b: Vec<f64> = (0..5).map(|i| y[i] + 0.5 * h * k2[i]).collect();
        let k3 = f(t + 0.5 * h, &b);
        let c: Vec<f64> = (0..5).map(|i| y[i] + h * k3[i]).collect();
        let k4 = f(t + h, &c);
        for i in 0..5 {
            y[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
        t += h;
        each(t, &y[..4]);
    }
    (y[..4].to_vec(), y[4])
}

#[test]
fn energy_balance_under_the_valve_forcing() {
    // dE/dt = F_a V_a − c_v V_a² − c_w V_p² holds exactly for eqs 15–16 with the contact;
    // integrated by the same RK4 as the states, the two sides differ by the method's error only.
    // 0.5 s at h = 1e-5 s (≥ 200 steps per period of the fastest mode, 640 Hz) with a kink of
    // F_a twice per forcing period (half-wave valve), where RK4 drops to a local O(h²) error:
    // the mismatch measured is ~1e-9 of the energy throughput; the bound 1e-6 leaves room for
    // rounding on other platforms and no more than that (a missing or doubled term is O(1)).
    let p = driven(TAU * 3.0);
    let u = Inputs {
        dp: 5e6,
        ..Inputs::default()
    };
    let mut throughput: f64 = 0.0;
    let mut last = 0.0;
    let (x, net_in) = run(&p, &u, 1e-5, 50_000, |t, x| {
        let (pin, ploss) = power(&p, t, x, &u);
        throughput += (pin.abs() + ploss) * (t - last);
        last = t;
    });
    let e = energy(&p, &x);
    println!("E = {e:.6e} J, ∫(P_in − P_loss) = {net_in:.6e} J, throughput {throughput:.3e} J");
    assert!(throughput > 1.0, "the valve did work: {throughput}");
    assert!((e - net_in).abs() < 1e-6 * throughput, "{e} vs {net_in}");
}

#[test]
fn pad_force_follows_eq18_quasi_statically_through_the_actuator() {
    // At Ω_F = 2π rad/s, far below the hydraulic modes (≈ 2850 and 4000 rad/s), the wall force
    // is the valve force less the master's viscous lag: N = F_a − c_v Ẋ_a − M_a Ẍ_a − M_p Ẍ_p
    // (sum of eqs 15–16), and quasi-statically X_a ≈ C F_a with C = 1/K_s + 1/k_w, so
    // N ≈ F_a − c_v C Ḟ_a to first order (c_v C Ω_F = 1.3e-2 here). The second-order terms are
    // (M_a C + M_p/k_w + (c_v C)²) Ω_F² ≈ 8e-4 of F_a; each kink of the half-wave valve rings
    // the slow mode with ≈ 1.3e-2 F_steering, damped at c_v/2M_a = 50 /s, so after 0.1 s of
    // the open half (phase ≥ 0.2π) < 1e-4 is left. Bound 2e-3 F_steering over phases
    // 0.2π…0.8π; the static gain (N = F_steering at sin = 1) is checked to the same bound. A
    // wrong gain (F_a on both masses, 2×) or a missing lag term (1.3e-2) would fail.
    let p = driven(TAU);
    let u = Inputs {
        dp: 5e6,
        ..Inputs::default()
    };
    let f_steer = steering_force(&p, u.dp);
    let c = 1.0 / p.k_s + 1.0 / p.k_w;
    let mut worst: f64 = 0.0;
    let mut worst_static: f64 = 0.0;
    let mut n_max: f64 = 0.0;
    run(&p, &u, 2e-5, 100_000, |t, x| {
        let load = pad_load(&p, t, x, &u);
        assert!(load.normal_force >= 0.0);
        let ph = (p.omega_f * t) % TAU;
        if t > 0.1 && ph > 0.2 * std::f64::consts::PI && ph < 0.8 * std::f64::consts::PI {
            let g = valve_opening(&p, t, 0.0);
            let target = f_steer * (g - p.c_v * c * p.omega_f * (p.omega_f * t).cos());
            worst = worst.max((load.normal_force - target).abs());
            worst_static = worst_static.max((load.normal_force - f_steer * g).abs());
            n_max = n_max.max(load.normal_force);
        }
    });
    println!(
        "F_steering {f_steer:.1} N, max N {n_max:.1} N, |N − quasi-static| ≤ {worst:.3e} N, \
         |N − F_steering g| ≤ {worst_static:.3e} N"
    );
    assert!(worst < 2e-3 * f_steer, "{worst}");
    assert!((n_max - f_steer).abs() < 2e-3 * f_steer);
    // The lag is real (the actuator's dynamics are in N, not a static formula).
    assert!(worst_static > 5e-3 * f_steer, "{worst_static}");
}

#[test]
fn contact_is_unilateral_and_the_pad_retracts_when_the_valve_closes() {
    // In the closed half of the cycle F_a = 0: the pad returns to the wall's rest position
    // and N = max(0, k_w X_p + c_w V_p) never pulls (the bilateral force does go negative
    // while the modes ring, which is why the clamp exists).
    let p = driven(TAU * 5.0);
    let u = Inputs {
        dp: 2e6,
        ..Inputs::default()
    };
    let mut saw_negative_wall_force = false;
    let mut retracted = false;
    run(&p, &u, 1e-5, 40_000, |t, x| {
        let wall = p.k_w * x[X_P] + p.c_w * x[V_P];
        saw_negative_wall_force |= wall < 0.0;
        let load = pad_load(&p, t, x, &u);
        assert!(load.normal_force >= 0.0 && load.normal_force >= wall);
        // t = 0.15 s: phase 1.5π of the first 0.2-s cycle, the middle of the closed half,
        // 0.05 s (2.5 decay times of the slow mode) after the valve closed.
        if (t - 0.15).abs() < 5e-6 {
            retracted = x[X_P].abs() < 0.01 * steering_force(&p, u.dp) / p.k_w;
        }
    });
    assert!(saw_negative_wall_force);
    assert!(retracted);
}

#[test]
fn torque_resists_and_the_stick_step_holds() {
    // T_Y·ω ≤ 0, and with the stick step the pad friction at |ω| < v_s is linear in ω with slope
    // 1.5 μ_s R N/v_s (a stop), at v_s it is the static value μ_s R N.
    let p = driven(TAU);
    let x = [2e-4, 0.0, 1e-4, 0.0];
    for w in [-3.0, -0.01, -1e-4, 0.0, 1e-4, 0.01, 0.5, 10.0] {
        let u = Inputs {
            dp: 5e6,
            omega: w,
            phi_b: 0.0,
        };
        let load = pad_load(&p, 0.0, &x, &u);
        assert!(load.t_y * w <= 0.0);
        assert_eq!(load.normal_force, p.k_w * 1e-4);
    }
    let n = p.k_w * 1e-4;
    let at = |w: f64| {
        pad_load(
            &p,
            0.0,
            &x,
            &Inputs {
                dp: 5e6,
                omega: w,
                phi_b: 0.0,
            },
        )
        .t_y
    };
    assert!((at(p.v_s) + p.mu_s * p.pad_radius * n).abs() < 1e-9 * n);
    // Slope at 0 by a central quotient over 1e-7 (cubic term 1.5 μ_s dx²/v_s³ relative ≈ 4e-11).
    let slope = (at(1e-7) - at(-1e-7)) / 2e-7;
    let expect = -1.5 * p.mu_s * p.pad_radius * n / p.v_s;
    assert!(
        (slope - expect).abs() < 1e-6 * expect.abs(),
        "{slope} vs {expect}"
    );
}
