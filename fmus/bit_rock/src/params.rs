//! Parameters of both bit–rock laws and of the bottom-hole profile memory.

use serde::{Deserialize, Serialize};

/// Which bit–rock law computes the loads.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum Law {
    /// Seed 000 eqs 1–4: cutting + wear-flat friction, depth of cut from eq 6.
    #[default]
    CuttingFriction,
    /// Seed 002 eqs 19–25 (Spanos et al.): torque from weight on bit and rotation speeds.
    Spanos,
}

/// Where the delayed bit position `x1(t − t_n)` of eq 6 comes from (seed-000 law only).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum DelaySource {
    /// The FMU's own bottom-hole profile, state-dependent delay φ1(t) − φ1(t − t_n) = 2π/z.
    #[default]
    ProfileAngle,
    /// The FMU's own history at a fixed delay `t_delay` (the special case of eq 6).
    FixedDelay,
    /// The input `x_delayed`, fed by the master's delay buffer.
    External,
}

/// Which past cutter passage defines the rock surface ahead of the cutter.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum DepthRule {
    /// x1 at the latest time φ1 had the value φ1(t) − 2π/z (the paper's eq 6 read literally;
    /// the master's `[[delay]]` with `rule = "latest"`). Kept for comparison with the paper:
    /// it takes the rock surface from the previous pass even when that pass was in the air.
    Latest,
    /// The deepest x1 of every earlier passage at this angle modulo 2π/z: rock removed once
    /// stays removed, so bit bounce and back-rotation do not cut air (the default; the
    /// master's `[[delay]]` with `rule = "extremum"`, `extremum = "max"`).
    #[default]
    Deepest,
}

/// Shape of the Spanos friction curve μ(v) below the stiction speed v_s (eqs 22–25).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum FrictionLaw {
    /// MODELS.md's first reading: m(x) = s(x, 0, 0, v_s, μ_s) below v_s. Zero slope at v = 0,
    /// so a loaded BHA creeps (at up to ~0.8 v_s) instead of stopping.
    #[default]
    CubicOnset,
    /// One cubic step of eq 25 across zero, μ(v) = s(v, −v_s, μ_s, v_s, −μ_s) for |v| < v_s,
    /// through every point eq 24 fixes (μ(0) = 0, μ(∓v_s) = ±μ_s). Its slope at 0 is
    /// −1.5 μ_s/v_s: a stiff viscous stop that holds any torque below the static limit at a
    /// speed below (2/3) v_s·(torque/static limit), i.e. a stick phase, not a creep.
    StickStep,
}

/// All parameters, SI units.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Params {
    /// Law selection.
    pub law: Law,

    // ---- seed-000 law (eqs 1–4). The paper gives no numbers: defaults describe a small
    // (≈ 3⅞-in) worn PDC bit in a medium-strength rock, in the range of the
    // Richard–Germay–Detournay cutting model that eqs 1–4 come from.
    /// z, number of cutters (blades), -. Default 4.
    pub z: usize,
    /// r, bit radius, m. Default 0.05 (≈ 98 mm bit, "small-sized bit" of seed 000).
    pub r: f64,
    /// ζ, cutter-orientation factor (ratio of normal to tangential cutting force), -.
    /// Default 0.6 (typical 0.5–0.8 for PDC cutters).
    pub zeta: f64,
    /// ε, intrinsic specific energy of the rock, Pa. Default 50e6 (medium sandstone).
    pub epsilon: f64,
    /// l, length of the worn (active) flat of one cutter, m. Default 0.5e-3.
    pub l: f64,
    /// σ, contact stress under the wear flat, Pa. Default 50e6 (of the order of ε).
    pub sigma: f64,
    /// μ, friction coefficient of the wear-flat contact, -. Default 0.6.
    pub mu: f64,
    /// ξ, cutter-arrangement (intensity) factor, -. Default 1.0.
    pub xi: f64,
    /// Half-width of the smooth sign(ẋ1) in eqs 3–4, m/s. Default 1e-4 (0.36 m/h, a tenth of
    /// the 3.6 m/h default feed, so steady drilling sees the full friction).
    pub v_eps_axial: f64,
    /// Half-width of the smooth sign(φ̇1) that makes the torque resist rotation, rad/s.
    /// Default 0.1 (≈ 1 rpm, 1 % of a 10 rad/s operating speed).
    pub omega_eps: f64,
    /// Contact ramp: the friction terms rise from 0 at h = 0 to full at h = h_contact, m.
    /// Default 1e-5 (10 µm, a few % of the default 0.16 mm depth of cut).
    pub h_contact: f64,
    /// Source of x1(t − t_n).
    pub delay_source: DelaySource,
    /// Rule for the surface ahead of the cutter (profile memory with `ProfileAngle`).
    pub depth_rule: DepthRule,
    /// Fixed delay t_n for `DelaySource::FixedDelay`, s. Default 0.157 (= 2π/(zω) at the
    /// default z = 4, ω = 10 rad/s).
    pub t_delay: f64,
    /// Angle bins per cutter pitch 2π/z of the long-term surface, -. Default 512.
    pub profile_bins: usize,
    /// Extra angle kept exactly in the sample history beyond one pitch, for back-rotation, rad.
    /// Default π/2 (one pitch at z = 4).
    pub back_reach: f64,
    /// Hard cap on stored samples (bounded memory when the bit sticks for long), -.
    /// Default 200 000.
    pub max_samples: usize,

    // ---- Spanos law (seed 002 eqs 19–25, Table 2 and MODELS.md decisions).
    /// r_h, bit radius, m. Table 2 0.1555 "mm" read as m (a 12¼-in bit).
    pub r_h: f64,
    /// ζ of eq 19 (rock cutting factor), -. Table 2: 0.01.
    pub zeta_spanos: f64,
    /// e1 of eq 21, (m/h)/(N·(rad/s)^½). Table 2: 1.57e-5.
    pub e1: f64,
    /// e2 of eq 21, m/h. Table 2: −0.658.
    pub e2: f64,
    /// μ_s, static friction coefficient, -. Table 2: 0.35.
    pub mu_s: f64,
    /// μ_d, dynamic friction coefficient, -. Table 2: 0.3.
    pub mu_d: f64,
    /// v_s, stiction transition speed of μ(ω), rad/s. Not in seed 002; default 0.1 (≈ 1 rpm).
    pub v_s: f64,
    /// v_d, friction transition speed of μ(ω), rad/s. Not in seed 002; default 1.0 (≈ 10 rpm).
    pub v_d: f64,
    /// Below this top speed Ω the cut depth δ_c of eq 20 is taken as 0, rad/s. Default 1e-3.
    pub omega_min: f64,
    /// Shape of μ(v) below v_s. Default `CubicOnset` (the earlier law; seed-002 scenarios
    /// select `StickStep`).
    pub friction_law: FrictionLaw,
}

impl Default for Params {
    fn default() -> Self {
        Self {
            law: Law::CuttingFriction,
            z: 4,
            r: 0.05,
            zeta: 0.6,
            epsilon: 50e6,
            l: 0.5e-3,
            sigma: 50e6,
            mu: 0.6,
            xi: 1.0,
            v_eps_axial: 1e-4,
            omega_eps: 0.1,
            h_contact: 1e-5,
            delay_source: DelaySource::ProfileAngle,
            depth_rule: DepthRule::Deepest,
            t_delay: 2.0 * std::f64::consts::PI / (4.0 * 10.0),
            profile_bins: 512,
            back_reach: std::f64::consts::FRAC_PI_2,
            max_samples: 200_000,
            r_h: 0.1555,
            zeta_spanos: 0.01,
            e1: 1.57e-5,
            e2: -0.658,
            mu_s: 0.35,
            mu_d: 0.3,
            v_s: 0.1,
            v_d: 1.0,
            omega_min: 1e-3,
            friction_law: FrictionLaw::CubicOnset,
        }
    }
}

impl Params {
    /// The defaults with the Spanos law selected (field scale, 12¼-in bit).
    pub fn spanos() -> Self {
        Self {
            law: Law::Spanos,
            ..Self::default()
        }
    }

    /// Angle between neighbouring cutters, 2π/z, rad.
    pub fn pitch(&self) -> f64 {
        2.0 * std::f64::consts::PI / self.z.max(1) as f64
    }

    /// Err names the parameter and the offending value.
    pub fn validate(&self) -> Result<(), String> {
        fn check(name: &str, v: f64, ok: bool, rule: &str) -> Result<(), String> {
            if v.is_finite() && ok {
                Ok(())
            } else {
                Err(format!("{name} = {v} must be {rule}"))
            }
        }
        let pos = |name: &str, v: f64| check(name, v, v > 0.0, "> 0");
        let nonneg = |name: &str, v: f64| check(name, v, v >= 0.0, ">= 0");
        if self.z == 0 {
            return Err("z = 0 must be >= 1".into());
        }
        pos("r", self.r)?;
        nonneg("zeta", self.zeta)?;
        nonneg("epsilon", self.epsilon)?;
        nonneg("l", self.l)?;
        nonneg("sigma", self.sigma)?;
        nonneg("mu", self.mu)?;
        nonneg("xi", self.xi)?;
        pos("v_eps_axial", self.v_eps_axial)?;
        pos("omega_eps", self.omega_eps)?;
        pos("h_contact", self.h_contact)?;
        pos("t_delay", self.t_delay)?;
        if self.profile_bins < 2 {
            return Err(format!("profile_bins = {} must be >= 2", self.profile_bins));
        }
        nonneg("back_reach", self.back_reach)?;
        if self.max_samples < 16 {
            return Err(format!("max_samples = {} must be >= 16", self.max_samples));
        }
        pos("r_h", self.r_h)?;
        nonneg("zeta_spanos", self.zeta_spanos)?;
        check("e1", self.e1, true, "finite")?;
        check("e2", self.e2, true, "finite")?;
        nonneg("mu_s", self.mu_s)?;
        nonneg("mu_d", self.mu_d)?;
        pos("v_s", self.v_s)?;
        check("v_d", self.v_d, self.v_d > self.v_s, "> v_s")?;
        pos("omega_min", self.omega_min)?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_validate_and_errors_name_the_parameter() {
        Params::default().validate().unwrap();
        Params::spanos().validate().unwrap();
        let p = Params {
            r: -1.0,
            ..Params::default()
        };
        assert_eq!(p.validate().unwrap_err(), "r = -1 must be > 0");
        let p = Params {
            v_d: 0.05,
            ..Params::default()
        };
        assert_eq!(p.validate().unwrap_err(), "v_d = 0.05 must be > v_s");
        let p = Params {
            epsilon: f64::NAN,
            ..Params::default()
        };
        assert!(p.validate().unwrap_err().starts_with("epsilon = NaN"));
        let p = Params {
            z: 0,
            ..Params::default()
        };
        assert!(p.validate().is_err());
    }
}
