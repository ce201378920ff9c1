//! Steering force (eq 18), pad phase and pad friction torque (eq 13 as settled in MODELS.md).

use crate::actuator::{f_f_consistent, f_f_literal};
use crate::actuator::{V_P, X_P};
use crate::{FrictionLaw, Inputs, PadDrive, PadPhase, Params};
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
        PadPhase::Forcing => p.omega_f * t,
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
///
/// With `FrictionLaw::StickStep` the branch below v_s is the single step
/// s(x, −v_s, −μ_s, v_s, μ_s) (odd in x, through m(0) = 0 and m(v_s) = μ_s, slope 1.5 μ_s/v_s at
/// 0): the same law as BitRock's, so pads and bit stick together.
pub fn pad_friction(p: &Params, speed_abs: f64) -> f64 {
    if speed_abs < p.v_s {
        match p.friction_law {
            FrictionLaw::CubicOnset => cubic_step(speed_abs, 0.0, 0.0, p.v_s, p.mu_s),
            FrictionLaw::StickStep => cubic_step(speed_abs, -p.v_s, -p.mu_s, p.v_s, p.mu_s),
        }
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

/// Valve opening max(0, sin(phase)) of the active pad, 0…1.
pub fn valve_opening(p: &Params, t: f64, phi_b: f64) -> f64 {
    pad_phase(p, t, phi_b).sin().max(0.0)
}

/// Hydraulic force on the master, N: A_p Δp with `PadDrive::Static`; with
/// `PadDrive::Actuator` the valve-modulated eq-18 force F_steering(Δp)·max(0, sin(phase)).
pub fn hydraulic_force(p: &Params, t: f64, u: &Inputs) -> f64 {
    match p.drive {
        PadDrive::Static => p.a_p * u.dp,
        PadDrive::Actuator => steering_force(p, u.dp) * valve_opening(p, t, u.phi_b),
    }
}

/// Pad–wall contact force k_w X_p + c_w Ẋ_p, N (bilateral, as the actuator's equations use it).
pub fn wall_force(p: &Params, x: &[f64]) -> f64 {
    p.k_w * x[X_P] + p.c_w * x[V_P]
}

/// Pad load at state `x`: [`pad_torque`] with `PadDrive::Static`; with `PadDrive::Actuator`
/// N = max(0, wall force) — the pad pushes, never pulls — and T_Y = −N·m(|ω|)·R·sgn(ω).
pub fn pad_load(p: &Params, t: f64, x: &[f64], u: &Inputs) -> PadLoad {
    match p.drive {
        PadDrive::Static => pad_torque(p, t, u),
        PadDrive::Actuator => {
            let normal_force = wall_force(p, x).max(0.0);
            PadLoad {
                f_steering: steering_force(p, u.dp),
                phase: pad_phase(p, t, u.phi_b),
                normal_force,
                t_y: friction_torque(p, normal_force, u.omega),
            }
        }
    }
}

/// −N·m(|ω|)·R·sgn(ω), N·m.
fn friction_torque(p: &Params, normal_force: f64, omega: f64) -> f64 {
    let sign = if omega > 0.0 {
        1.0
    } else if omega < 0.0 {
        -1.0
    } else {
        0.0
    };
    -normal_force * pad_friction(p, omega.abs()) * p.pad_radius * sign
}

/// Pad normal force and friction torque. The exact sign is used: since m(0) = 0 and
/// m'(0) = 0, m(|ω|)·sgn(ω) is already a C¹ odd function of ω, so no extra regularisation is
/// needed and ω = 0 gives T_Y = 0 (no NaN, no division).
pub fn pad_torque(p: &Params, t: f64, u: &Inputs) -> PadLoad {
    let f_steering = steering_force(p, u.dp);
    let phase = pad_phase(p, t, u.phi_b);
    let normal_force = f_steering * phase.sin().max(0.0);
    let t_y = friction_torque(p, normal_force, u.omega);
    PadLoad {
        f_steering,
        phase,
        normal_force,
        t_y,
    }
}
