//! TorsionChain: lumped torsional drill-string model of seed 002, eqs 3–10.
//!
//! Bodies, top to bottom: top drive `J_s` (body 0), `p` identical string elements `J`
//! (bodies 1..=p), BHA `J_b` (body p+1). Springs/dashpots: `K_t`, `C_t` between the top drive
//! and element 1 and between neighbouring elements, `K_b`, `C_b` between element p and the BHA.
//! Viscous damping to ground: `c_top` at the top drive, `c_bha` at the BHA.
//!
//! State order (the paper's X of eq 11): `[φ_s, Ω, φ_1, ω_1, …, φ_p, ω_p, φ_b, ω]`,
//! i.e. `x[2i]` is the angle and `x[2i+1]` the speed of body `i`.
//!
//! Sign convention: torques positive in the direction of positive rotation, so a resisting
//! bit torque is negative when ω > 0.

mod dynamics;
mod energy;
mod field;
pub mod model;
mod params;

pub use dynamics::{
    angle_index, derivatives, initial_state, n_bodies, n_states, speed_index, state_names,
};
pub use energy::{dissipated_power, input_power, kinetic_energy, potential_energy};
pub use model::{table_for, Chain, ChainSize, TorsionChain, TorsionChainP50, P4, P50, V};
pub use params::{Params, MAX_ELEMENTS};

/// External torques, N·m, positive in the direction of positive rotation.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Inputs {
    /// Top-drive torque on `J_s` (eq 3).
    pub t_drive: f64,
    /// Torque of the rock on the bit, acting on `J_b` (eq 5); resisting ⇒ negative for ω > 0.
    pub t_bit: f64,
    /// Pad friction torque of the RSS on `J_b` (eq 5, from RssActuator).
    pub t_y: f64,
}

/// Everything the model reports at one instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Outputs {
    /// Ω, top-drive speed, rad/s.
    pub top_speed: f64,
    /// ω, BHA speed, rad/s.
    pub bha_speed: f64,
    /// φ_s − φ_b, total twist of the string, rad.
    pub twist: f64,
    /// φ_b, BHA angle, rad.
    pub phi_b: f64,
    /// φ_s, top-drive angle, rad.
    pub phi_s: f64,
    /// Σ ½ J_i ω_i², J.
    pub kinetic_energy: f64,
    /// Σ ½ k_i (φ_i − φ_{i+1})², J.
    pub potential_energy: f64,
    /// Power lost in all dashpots (≥ 0), W.
    pub dissipated_power: f64,
    /// Power of the external torques, T_drive·Ω + (T_Y + T_bit)·ω, W.
    pub input_power: f64,
    /// Torque transmitted by the K_b/C_b link from the string into the BHA, N·m
    /// (the torque the string exerts on the BHA, positive in the direction of rotation).
    pub bha_link_torque: f64,
}

/// Outputs at state `x`. Pure; `t` is unused (the model is autonomous) but kept for the
/// common API shape.
pub fn outputs(p: &Params, _t: f64, x: &[f64], u: &Inputs) -> Outputs {
    let top = 0;
    let bha = p.n_elements + 1;
    let phi_s = x[angle_index(top)];
    let phi_b = x[angle_index(bha)];
    Outputs {
        top_speed: x[speed_index(top)],
        bha_speed: x[speed_index(bha)],
        twist: phi_s - phi_b,
        phi_b,
        phi_s,
        kinetic_energy: kinetic_energy(p, x),
        potential_energy: potential_energy(p, x),
        dissipated_power: dissipated_power(p, x),
        input_power: input_power(p, x, u),
        bha_link_torque: dynamics::link_torque(p, x, p.n_elements),
    }
}
