//! RssActuator: push-the-bit RSS pad actuator and pad friction torque, seed 002 eqs 13–18.
//!
//! Two parts:
//! - [`actuator`]: the hydraulic master/slave oscillator of eqs 15–17 (states
//!   `[X_a, Ẋ_a, X_p, Ẋ_p]`), which gives the pad shift X_p;
//! - [`pads`]: the steering force of eq 18 and the pad friction torque T_Y of eq 13 as
//!   settled in MODELS.md: T_Y = −N·m(|ω|)·R·sgn(ω), N = F_steering·max(0, sin(phase)).
//!
//! Sign convention: T_Y is positive in the direction of positive rotation, so it is
//! negative for ω > 0 (it resists rotation).

pub mod actuator;
pub mod model;
pub mod pads;
mod params;

pub use actuator::{
    derivatives, energy, f_f_consistent, f_f_literal, initial_state, n_states, power, state_names,
};
pub use model::{RssActuator, V};
pub use pads::{
    hydraulic_force, pad_friction, pad_load, pad_phase, pad_torque, steering_force, valve_opening,
    wall_force,
};
pub use params::{FrictionLaw, PadDrive, PadPhase, Params};

/// Inputs, SI.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Inputs {
    /// Δp, drilling-fluid pressure drop across the actuator, Pa (eq 18 is in MPa; converted).
    pub dp: f64,
    /// ω, BHA angular speed, rad/s (argument of the pad friction).
    pub omega: f64,
    /// φ_b, BHA angle, rad (pad phase in `PadPhase::Rotation`).
    pub phi_b: f64,
}

impl Default for Inputs {
    /// Start values: Δp = 5 MPa (a typical RSS pressure drop; the paper's Fig. 8 record is
    /// not legible in the copy), BHA at rest at angle 0.
    fn default() -> Self {
        Self {
            dp: 5.0e6,
            omega: 0.0,
            phi_b: 0.0,
        }
    }
}

/// Outputs at one instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Outputs {
    /// T_Y, pad friction torque on the BHA, N·m (positive in the direction of rotation).
    pub t_y: f64,
    /// F_steering of eq 18, N (the fit gives kN for Δp in MPa; here converted to N).
    pub f_steering: f64,
    /// N, normal force of the active pad on the wall, N.
    pub normal_force: f64,
    /// X_p, pad (slave) shift, m.
    pub x_p: f64,
    /// X_a, master displacement, m.
    pub x_a: f64,
    /// Pad phase used for N, rad.
    pub phase: f64,
}

/// Outputs at state `x` (pure).
pub fn outputs(p: &Params, t: f64, x: &[f64], u: &Inputs) -> Outputs {
    let pad = pad_load(p, t, x, u);
    Outputs {
        t_y: pad.t_y,
        f_steering: pad.f_steering,
        normal_force: pad.normal_force,
        x_p: x[actuator::X_P],
        x_a: x[actuator::X_A],
        phase: pad.phase,
    }
}
