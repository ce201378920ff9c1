//! Steering force (eq 18), pad phase and pad friction torque (eq 13 as settled in MODELS.md).

use crate::actuator::{f_f_consistent, f_f_literal};
use crate::{Inputs, PadPhase, Params};
use std::f64::consts::TAU;

/// Eq 18, N: F_steering = gain·Δp + offset (5.4275 kN/MPa·Δp + 0.1057 kN), clamped at ≥ 0 so
/// a negative Δp (outside the fit) cannot make the pads pull.
pub fn steering_force(p: &Params, dp: f64) -> f64 {
    (p.steering_gain * dp + p.steering_offset).max(0.0)
}

/// Pad phase, rad, per [`PadPhase`].
pub fn pad_phase(p: &Params, t: f64, phi_b: f64) -> f64 {
    match p.phase {
        PadPhase::Rotation => p.n_pads as f64 * phi_b,
        // f_f_literal > 0 because validate() demands K_s, M_a, M_p > 0.
        PadPhase::Eq13Literal => t / (TAU * f_f_literal(p)),
        PadPhase::Eq13Consistent => TAU * f_f_consistent(p) * t,
    }
}

/// Cubic step s(x, x0, h0, x1, h1) of eq 25 (C¹, flat at both ends).
fn cubic_step(x: f64, x0: f64, h0: f64, x1: f64, h1: f64) -> f64 {
    if x <= x0 {
        h0
    } else if x >= x1 {
        h1
    } else {
        let d = (x - x0) / (x1 - x0);
        h0 + (h1 - h0) * d * d * (3.0 - 2.0 * d)
    }
}

/// Friction magnitude m(|ω|) of the Spanos curve (eqs 22–25 as settled in MODELS.md):
/// 0 → μ_s over [0, v_s], μ_s → μ_d over [v_s, v_d], μ_d beyond. m(0) = 0 and m'(0) = 0.
pub fn pad_friction(p: &Params, speed_abs: f64) -> f64 {
    if speed_abs < p.v_s {
        cubic_step(speed_abs, 0.0, 0.0, p.v_s, p.mu_s)
    } else {
        cubic_step(speed_abs, p.v_s, p.mu_s, p.v_d, p.mu_d)
    }
}

/// Pad load and torque at one instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PadLoad {
    /// F_steering, N.
    pub f_steering: f64,
    /// Pad phase, rad.
    pub phase: f64,
    /// N = F_steering·max(0, sin(phase)), N.
    pub normal_force: f64,
    /// T_Y = −N·m(|ω|)·R·sgn(ω), N·m.
    pub t_y: f64,
}

/// Pad normal force and friction torque. The exact sign is used: since m(0) = 0 and
/// m'(0) = 0, m(|ω|)·sgn(ω) is already a C¹ odd function of ω, so no extra regularisation is
/// needed and ω = 0 gives T_Y = 0 (no NaN, no division).
pub fn pad_torque(p: &Params, t: f64, u: &Inputs) -> PadLoad {
    let f_steering = steering_force(p, u.dp);
    let phase = pad_phase(p, t, u.phi_b);
    let normal_force = f_steering * phase.sin().max(0.0);
    let sign = if u.omega > 0.0 {
        1.0
    } else if u.omega < 0.0 {
        -1.0
    } else {
        0.0
    };
    let t_y = -normal_force * pad_friction(p, u.omega.abs()) * p.pad_radius * sign;
    PadLoad {
        f_steering,
        phase,
        normal_force,
        t_y,
    }
}
