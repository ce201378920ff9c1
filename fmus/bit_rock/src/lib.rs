//! BitRock: the bit–rock interaction of the drill string, two laws behind one parameter.
//!
//! * [`Law::CuttingFriction`] — seed 000 eqs 1–4 with the regenerative depth of cut of eq 6,
//!   h(t) = x1(t) − x1(t − t_n), φ1(t) − φ1(t − t_n) = 2π/z ([`ProfileMemory`]).
//! * [`Law::Spanos`] — seed 002 eqs 19–25: torque from weight on bit, bit and top speeds.
//!
//! The model has **no continuous states**: it is an algebraic map from bit kinematics to bit
//! loads plus a history (the bottom-hole profile), recorded at accepted steps with
//! [`ProfileMemory::record`]. The FMU ([`BitRock`], in `model`) adds two hidden states only for
//! its standalone "prescribed kinematics" mode, which integrates x1 and φ1 from the speeds.
//!
//! Sign convention (MODELS.md): x positive into the rock, φ positive in the drilling rotation;
//! `force_bit` and `torque_bit` are the loads *on the bit* along +x and +φ, so they are
//! negative while drilling. `wob` (= P of seed 000) and `m_reactive` (= M) are the loads in
//! the seed's own convention, as TwoMassTool's equations take them (−P, −M).

mod cutting_friction;
mod hermite;
mod model;
mod params;
mod profile_memory;
mod smooth;
mod spanos;

pub use model::{params_from, BitRock, Kinematics, V};
pub use params::{DelaySource, DepthRule, FrictionLaw, Law, Params};
pub use profile_memory::{MemoryConfig, ProfileMemory, Sample};
pub use smooth::{friction_magnitude, smooth_sign, step, stick_friction_magnitude};
pub use spanos::{cut_depth, mu, rate_of_penetration};

/// Seed-000 loads for a given raw depth of cut (exposed for the master's own delay path).
pub use cutting_friction::loads as cutting_friction_loads;
/// Spanos loads (no history needed).
pub use spanos::loads as spanos_loads;

/// Bit kinematics and loads from outside, SI. `Default` gives the start values of the
/// standalone experiment: drilling at 3.6 m/h and 10 rad/s under 100 kN.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Inputs {
    /// x1, bit axial position, m (positive into the rock). Default 0.
    pub x1: f64,
    /// ẋ1, bit axial speed, m/s. Default 1e-3.
    pub v1: f64,
    /// φ1, bit angle, rad (unwrapped). Default 0.
    pub phi1: f64,
    /// ω = φ̇1, bit angular speed, rad/s (both laws). Default 10.
    pub omega: f64,
    /// Ω, top-drive (rotary-table) speed, rad/s (Spanos eqs 20–21 only). Default 10.
    pub omega_top: f64,
    /// F_w, weight on bit, N (Spanos only). Default 1e5.
    pub f_w: f64,
    /// x1(t − t_n) from the master's delay buffer, m (`DelaySource::External`). Default 0.
    pub x_delayed: f64,
}

impl Default for Inputs {
    fn default() -> Self {
        Self {
            x1: 0.0,
            v1: 1e-3,
            phi1: 0.0,
            omega: 10.0,
            omega_top: 10.0,
            f_w: 1e5,
            x_delayed: 0.0,
        }
    }
}

impl Inputs {
    /// The bit state as a history sample at time `t`.
    pub fn sample(&self, t: f64) -> Sample {
        Sample {
            t,
            phi: self.phi1,
            x: self.x1,
            omega: self.omega,
            v: self.v1,
        }
    }
}

/// Everything the model reports at one instant.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Outputs {
    /// P = WOB ≥ 0, axial load of the rock on the bit (magnitude), N.
    pub wob: f64,
    /// M, reactive moment of the rock, N·m, positive when resisting forward rotation.
    pub m_reactive: f64,
    /// Force on the bit along +x, N (= −P).
    pub force_bit: f64,
    /// Torque on the bit along +φ, N·m (= −M; T_bit of seed 002).
    pub torque_bit: f64,
    /// |M|, torque-on-bit magnitude, N·m.
    pub tob: f64,
    /// P_c (eq 1), N.
    pub p_cut: f64,
    /// P_fr (eq 3) × contact factor, N.
    pub p_fric: f64,
    /// M_c (eq 2) or the Spanos cutting-torque magnitude, N·m.
    pub m_cut: f64,
    /// M_fr (eq 4) × contact or the Spanos friction-torque magnitude, N·m.
    pub m_fric: f64,
    /// Depth of cut per cutter used, max(h_raw, 0), m (seed 000).
    pub h: f64,
    /// x1(t) − x1(t − t_n) before clamping, m (negative: off bottom).
    pub h_raw: f64,
    /// Contact factor 0…1 of the friction terms (Spanos: 1 if F_w > 0).
    pub contact: f64,
    /// δ_c, Spanos cut depth per revolution (eq 20), m.
    pub delta_c: f64,
    /// r_p, Spanos rate of penetration (eq 21), m/s.
    pub rop: f64,
}

/// No continuous states.
pub fn n_states(_p: &Params) -> usize {
    0
}

/// Nothing to integrate: the history lives in [`ProfileMemory`].
pub fn derivatives(_p: &Params, _t: f64, _x: &[f64], _u: &Inputs, _dx: &mut [f64]) {}

/// Empty: no continuous states.
pub fn initial_state(_p: &Params) -> Vec<f64> {
    Vec::new()
}

/// Raw depth of cut h = x1(t) − x1(t − t_n) (eq 6) for the configured delay source.
pub fn depth_of_cut(p: &Params, t: f64, u: &Inputs, mem: &ProfileMemory) -> f64 {
    let x_ref = match p.delay_source {
        DelaySource::External => u.x_delayed,
        _ => mem.reference_x(p, &u.sample(t)),
    };
    u.x1 - x_ref
}

/// Loads at time `t`. `x` is the (empty) state vector; `mem` the profile memory (unused by the
/// Spanos law and by `DelaySource::External`). Pure: recording is the caller's job.
pub fn outputs(p: &Params, t: f64, _x: &[f64], u: &Inputs, mem: &ProfileMemory) -> Outputs {
    match p.law {
        Law::Spanos => spanos::loads(p, u),
        Law::CuttingFriction => cutting_friction::loads(p, u, depth_of_cut(p, t, u, mem)),
    }
}

#[cfg(test)]
mod tests;
