//! Right-hand side of eqs 7–10 for any p, the state layout, and the default initial state.

use crate::{Inputs, Params};

/// Number of rigid bodies: top drive, p elements, BHA.
pub fn n_bodies(p: &Params) -> usize {
    p.n_elements + 2
}

/// Number of continuous states, 2(p+2): an angle and a speed per body.
pub fn n_states(p: &Params) -> usize {
    2 * n_bodies(p)
}

/// Index of body `body`'s angle in the state vector.
pub fn angle_index(body: usize) -> usize {
    2 * body
}

/// Index of body `body`'s speed in the state vector.
pub fn speed_index(body: usize) -> usize {
    2 * body + 1
}

/// Names of the states in order: `phi_s, Omega, phi_1, omega_1, …, phi_b, omega`.
pub fn state_names(p: &Params) -> Vec<String> {
    let mut names = vec!["phi_s".to_string(), "Omega".to_string()];
    for j in 1..=p.n_elements {
        names.push(format!("phi_{j}"));
        names.push(format!("omega_{j}"));
    }
    names.push("phi_b".to_string());
    names.push("omega".to_string());
    names
}

/// Torque carried by link `i` (body i → body i+1): k(φ_i − φ_{i+1}) + c(ω_i − ω_{i+1}).
/// Positive when the upper body drives the lower one forward.
pub(crate) fn link_torque(p: &Params, x: &[f64], link: usize) -> f64 {
    let (k, c) = p.link(link);
    let twist = x[angle_index(link)] - x[angle_index(link + 1)];
    let rate = x[speed_index(link)] - x[speed_index(link + 1)];
    k * twist + c * rate
}

/// ẋ = f(x, u), eqs 7–10 generalised to p elements (eq 8/9 merge for p = 1), plus the ground
/// damping `c_top`, `c_bha`. Pure; `t` unused (autonomous). `x`, `dx` have length
/// [`n_states`].
pub fn derivatives(p: &Params, _t: f64, x: &[f64], u: &Inputs, dx: &mut [f64]) {
    let bodies = n_bodies(p);
    debug_assert_eq!(x.len(), 2 * bodies);
    debug_assert_eq!(dx.len(), 2 * bodies);
    // Torque arriving from the link above the current body (none above the top drive).
    let mut from_above = 0.0;
    for body in 0..bodies {
        let below = if body + 1 < bodies {
            link_torque(p, x, body)
        } else {
            0.0
        };
        let external = if body == 0 {
            u.t_drive
        } else if body == bodies - 1 {
            u.t_y + u.t_bit
        } else {
            0.0
        };
        let speed = x[speed_index(body)];
        let net = external + from_above - below - p.ground_damping(body) * speed;
        dx[angle_index(body)] = speed;
        dx[speed_index(body)] = net / p.inertia(body);
        from_above = below;
    }
}

/// Default experiment: total twist `initial_twist` spread so every link carries the same
/// torque (the static shape under a torque held between the ends), φ_b = 0, every body at
/// `initial_speed`. With zero inputs this rings down at the chain's natural frequencies.
pub fn initial_state(p: &Params) -> Vec<f64> {
    let bodies = n_bodies(p);
    let compliance: f64 = (0..bodies - 1).map(|l| 1.0 / p.link(l).0).sum();
    let torque = p.initial_twist / compliance;
    let mut x = vec![0.0; 2 * bodies];
    // Walk up from the BHA (φ_b = 0), adding each link's share of the twist.
    let mut angle = 0.0;
    for body in (0..bodies).rev() {
        if body + 1 < bodies {
            angle += torque / p.link(body).0;
        }
        x[angle_index(body)] = angle;
        x[speed_index(body)] = p.initial_speed;
    }
    x
}
