//! Parameters with their sources, and validation.

use serde::{Deserialize, Serialize};

/// How the pad phase in N = F_steering·max(0, sin(phase)) is obtained.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum PadPhase {
    /// phase = n_pads·φ_b: the pads push in turn as the string rotates (text of §3.2). Default.
    Rotation,
    /// phase = t/(2π f_F) with eq 17 as printed (dimensionally inconsistent; see README).
    Eq13Literal,
    /// phase = 2π f_F t with the two-mass frequency f_F = (1/2π)√(K_s(M_a+M_p)/(M_a M_p)).
    Eq13Consistent,
    /// phase = Ω_F t with Ω_F a parameter: eq 13's explicit time forcing at a chosen frequency
    /// (eq 17 with Table 2's K_s gives no usable one; MODELS.md).
    Forcing,
}

/// Where the pad normal force N comes from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum PadDrive {
    /// N = F_steering·max(0, sin(phase)) from eq 18 directly; the actuator runs beside it
    /// (F_a = A_p Δp) and does not feed back. The earlier model.
    Static,
    /// The pad valve opens with the phase: the hydraulic force on the master is
    /// F_a = F_steering(Δp)·max(0, sin(phase)) (eq 18 the force the open valve delivers), the
    /// actuator (eqs 15–16) carries it through the fluid spring to the pad, and N is the
    /// pad–wall contact force max(0, k_w X_p + c_w Ẋ_p) — out of the actuator's states.
    Actuator,
}

/// Shape of the pad friction curve below v_s (the same two laws as BitRock's Spanos curve).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum FrictionLaw {
    /// m(x) = s(x, 0, 0, v_s, μ_s): zero slope at 0, a loaded BHA creeps.
    CubicOnset,
    /// μ(v) = s(v, −v_s, μ_s, v_s, −μ_s) below v_s: linear at 0, slope 1.5 μ_s/v_s (a stop).
    StickStep,
}

/// All parameters, SI units.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Params {
    /// M_a, master inertia, kg. Table 2 "M_1" = 1000.
    pub m_a: f64,
    /// M_p, slave (pad) inertia, kg. Table 2 "M_2" = 12.5.
    pub m_p: f64,
    /// A_p, piston area, m²: F_a = A_p·Δp. Default 5.4275e-3 m², the slope of eq 18
    /// (5.4275 kN/MPa), so the static pad force equals eq 18's pressure term.
    pub a_p: f64,
    /// c_v, viscous loss on the master, N·s/m: F_v = c_v·Ẋ_a. Not in the paper; 1e5 gives the
    /// slow (master) mode ≈ 20 % of critical damping.
    pub c_v: f64,
    /// K_s, equivalent (fluid) stiffness, N/m: F_s = K_s(X_a − X_p). Table 2's 1.2e-4 ("N m/rad")
    /// gives f_F = 5.0e-4 Hz, a 34-min period, not a hydraulic actuator; default 1e8 N/m, the
    /// order of β_e·A_p²/V (β_e = 1.5 GPa, A_p = 5.43e-3 m², V ≈ 0.44 L): f_F ≈ 453 Hz.
    pub k_s: f64,
    /// k_w, pad–wall contact stiffness, N/m (not in the paper: holds the pad at the wall so
    /// X_p stays bounded under constant Δp). Default 1e8 N/m (rock/pad contact, ~mm travel).
    pub k_w: f64,
    /// c_w, pad–wall contact damping, N·s/m. Default 1e4 (≈ 10 % of critical for the pad mode).
    pub c_w: f64,
    /// Eq 18 slope, N/Pa: F_steering = gain·Δp + offset. 5.4275 kN/MPa = 5.4275e-3 N/Pa.
    pub steering_gain: f64,
    /// Eq 18 intercept, N: 0.1057 kN = 105.7 N.
    pub steering_offset: f64,
    /// R, pad radius (lever arm of the pad friction), m. Text of eq 13: 0.0841 m.
    pub pad_radius: f64,
    /// Number of pads (phase = n_pads·φ_b in `Rotation`). Fig. 4c: 3.
    pub n_pads: usize,
    /// Pad phase mode. Default `Rotation` (MODELS.md).
    pub phase: PadPhase,
    /// μ_s, static pad friction coefficient. Table 2: 0.35.
    pub mu_s: f64,
    /// μ_d, dynamic pad friction coefficient. Table 2: 0.3.
    pub mu_d: f64,
    /// v_s, stiction transition speed of the friction curve, rad/s (BHA speed, as eq 13's
    /// μ(ω)). Not given by the paper; 0.1 rad/s ≈ 1 rpm.
    pub v_s: f64,
    /// v_d, friction transition speed, rad/s (> v_s). Not given; 1 rad/s ≈ 10 rpm.
    pub v_d: f64,
    /// Ω_F, pad forcing frequency of `PadPhase::Forcing`, rad/s. Default 2π (1 Hz).
    pub omega_f: f64,
    /// Source of the pad normal force. Default `Static`.
    pub drive: PadDrive,
    /// Friction curve below v_s. Default `CubicOnset`.
    pub friction_law: FrictionLaw,
}

impl Default for Params {
    fn default() -> Self {
        Self {
            m_a: 1000.0,
            m_p: 12.5,
            a_p: 5.4275e-3,
            c_v: 1e5,
            k_s: 1e8,
            k_w: 1e8,
            c_w: 1e4,
            steering_gain: 5.4275e-3,
            steering_offset: 105.7,
            pad_radius: 0.0841,
            n_pads: 3,
            phase: PadPhase::Rotation,
            mu_s: 0.35,
            mu_d: 0.3,
            v_s: 0.1,
            v_d: 1.0,
            omega_f: std::f64::consts::TAU,
            drive: PadDrive::Static,
            friction_law: FrictionLaw::CubicOnset,
        }
    }
}

impl Params {
    /// Err names the parameter and the offending value.
    pub fn validate(&self) -> Result<(), String> {
        for (name, v) in [
            ("M_a", self.m_a),
            ("M_p", self.m_p),
            ("K_s", self.k_s),
            ("pad_radius", self.pad_radius),
            ("v_s", self.v_s),
            ("Omega_F", self.omega_f),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(format!("{name} = {v} must be finite and > 0"));
            }
        }
        for (name, v) in [
            ("A_p", self.a_p),
            ("c_v", self.c_v),
            ("k_w", self.k_w),
            ("c_w", self.c_w),
            ("steering_gain", self.steering_gain),
            ("mu_s", self.mu_s),
            ("mu_d", self.mu_d),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(format!("{name} = {v} must be finite and >= 0"));
            }
        }
        if !self.steering_offset.is_finite() {
            return Err(format!(
                "steering_offset = {} must be finite",
                self.steering_offset
            ));
        }
        if !(self.v_d.is_finite() && self.v_d > self.v_s) {
            return Err(format!(
                "v_d = {} must be finite and > v_s = {}",
                self.v_d, self.v_s
            ));
        }
        if self.n_pads == 0 {
            return Err("n_pads = 0 must be >= 1".to_string());
        }
        Ok(())
    }
}
