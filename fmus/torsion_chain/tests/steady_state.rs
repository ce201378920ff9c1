//! Constant drive against a linear bit resistance T_bit = −c_lin·ω.

mod common;

use torsion_chain::{
    angle_index, derivatives, n_bodies, n_states, outputs, speed_index, Inputs, Params,
};

const T_DRIVE: f64 = 0.02;
const C_LIN: f64 = 0.03;

/// Analytic steady state: all bodies at ω_ss = T/(c_top + c_bha + c_lin); every link carries
/// T − c_top·ω_ss, so the twist is that torque times p/K_t + 1/K_b.
fn analytic(p: &Params) -> (f64, f64) {
    let w = T_DRIVE / (p.c_top + p.c_bha + C_LIN);
    let link = T_DRIVE - p.c_top * w;
    (w, link * (p.n_elements as f64 / p.k_t + 1.0 / p.k_b))
}

fn rhs(p: &Params) -> impl FnMut(f64, &[f64], &mut [f64]) + '_ {
    move |t, x, dx| {
        let w = x[speed_index(p.n_elements + 1)];
        let u = Inputs {
            t_drive: T_DRIVE,
            t_bit: -C_LIN * w,
            t_y: 0.0,
        };
        derivatives(p, t, x, &u, dx);
    }
}

#[test]
fn analytic_steady_state_is_an_equilibrium() {
    for n_elements in [1, 4, 50] {
        let p = Params {
            n_elements,
            ..Params::default()
        };
        let (w, _) = analytic(&p);
        let link = T_DRIVE - p.c_top * w;
        let mut x = vec![0.0; n_states(&p)];
        let mut angle = 0.0;
        for body in (0..n_bodies(&p)).rev() {
            if body + 1 < n_bodies(&p) {
                angle += link / p.link(body).0;
            }
            x[angle_index(body)] = angle;
            x[speed_index(body)] = w;
        }
        let mut dx = vec![0.0; x.len()];
        rhs(&p)(0.0, &x, &mut dx);
        // Accelerations are sums of O(T_DRIVE) torques divided by inertias; exact cancellation
        // leaves rounding only: 1e-12 relative to T_DRIVE/J_b.
        let scale = T_DRIVE / p.j_b;
        for b in 0..n_bodies(&p) {
            assert!(
                dx[speed_index(b)].abs() < 1e-12 * scale,
                "body {b}: {}",
                dx[speed_index(b)]
            );
        }
    }
}

#[test]
fn spin_up_from_rest_converges_to_analytic_steady_state() {
    // Heavier damping than Table 2 so the run settles in reasonable time; the steady state
    // itself does not depend on the link damping.
    let p = Params {
        c_t: 0.05,
        c_b: 0.05,
        c_bha: 0.02,
        initial_twist: 0.0,
        ..Params::default()
    };
    let (w_ss, twist_ss) = analytic(&p);
    // Slowest decay: rigid mode, τ = ΣJ/(c_top + c_bha + c_lin) ≈ 0.65/0.05 = 13 s; 400 s
    // is ~30 τ (e^-30 ≈ 1e-13). h = 0.02 s: ω_max·h ≈ 0.07, far inside RK4's stability.
    let x = common::rk4(rhs(&p), &torsion_chain::initial_state(&p), 400.0, 20_000);
    let y = outputs(&p, 400.0, &x, &Inputs::default());
    println!(
        "w_ss = {w_ss:.9}, sim {:.9} / {:.9}; twist {twist_ss:.9}, sim {:.9}",
        y.top_speed, y.bha_speed, y.twist
    );
    // 1e-8 relative: far above the residual transient (1e-13) and RK4 error at a steady
    // state (zero), far below any modelling error.
    for (got, want) in [
        (y.top_speed, w_ss),
        (y.bha_speed, w_ss),
        (y.twist, twist_ss),
    ] {
        assert!((got - want).abs() < 1e-8 * want.abs(), "{got} vs {want}");
    }
}
