//! Parameters of the dimensionless pipe model (seed 001 eqs 4–5) and their validation.

use serde::{Deserialize, Serialize};

/// Largest number of Galerkin modes accepted. Once αλ_N² > 2 the Kelvin–Voigt term makes the
/// top mode overdamped with eigenvalue ≈ −αλ_N⁴ (α = 0.005, N = 32: ≈ −5·10⁵), so larger N
/// mostly adds stiffness.
pub const MAX_MODES: usize = 32;

/// Where the flow speed u(τ) comes from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum FlowMode {
    /// u = u0(1 + μ sin ωτ), u̇ = u0 μ ω cos ωτ from the inputs u0, μ, ω (eq 6). Default.
    Pulsating,
    /// u and u̇ are taken directly from the inputs `u` and `u_dot` (a master drives the flow).
    Direct,
}

/// All parameters. The model is dimensionless (eq 4): lengths in units of the span l, time τ
/// in units of l²√((m_f + m_d)/EI).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Params {
    /// N, number of Galerkin modes (structural: fixes the state count 2N). Default 2, as the
    /// paper (eq 8ff., "N = 2 can obtain a higher calculation accuracy").
    pub n_modes: usize,
    /// β = m_f/(m_f + m_d), mass ratio, −. Default 0.06: Table 1 densities with the diameters
    /// read as d_in = 76.8 mm, d_out = 127 mm (the table prints d1 > d2) give β = 0.0601.
    pub beta: f64,
    /// α, dimensionless Kelvin–Voigt coefficient (eq 4). Default 0.005: chosen, the seed
    /// prints no value.
    pub alpha: f64,
    /// κ = A l²/(2I), geometric (mid-plane stretching) nonlinearity (eq 4). Default 5000:
    /// chosen; Table 1's section gives A/(2I) = 363 m⁻², so κ = 5000 is a span l ≈ 3.7 m.
    pub kappa: f64,
    /// ξ_a, position of the first cubic constraint, 0..1. Default 0.3: chosen (seed's Fig. 1
    /// gives no number).
    pub xi_a: f64,
    /// ξ_b, position of the second cubic constraint, 0..1. Default 0.7: chosen, as ξ_a.
    pub xi_b: f64,
    /// k_a = K_a l⁵/(EI), cubic stiffness of constraint a (eqs 2, 4). Default 0 (Figs 3, 4a,
    /// 10b of the seed use k_a = k_b = 0; the other figures use 2·10³ … 8.6·10⁶).
    pub k_a: f64,
    /// k_b = K_b l⁵/(EI), cubic stiffness of constraint b. Default 0, as k_a.
    pub k_b: f64,
    /// Source of the flow speed. Default `Pulsating`.
    pub flow_mode: FlowMode,
    /// q_1(0), initial modal displacement of mode 1 (all other states start at 0).
    /// Default 0.01 (midspan η = 0.014, a small initial displacement).
    pub q1_init: f64,
}

impl Default for Params {
    fn default() -> Self {
        Self {
            n_modes: 2,
            beta: 0.06,
            alpha: 0.005,
            kappa: 5000.0,
            xi_a: 0.3,
            xi_b: 0.7,
            k_a: 0.0,
            k_b: 0.0,
            flow_mode: FlowMode::Pulsating,
            q1_init: 0.01,
        }
    }
}

fn check(name: &str, value: f64, ok: bool, rule: &str) -> Result<(), String> {
    if value.is_finite() && ok {
        Ok(())
    } else {
        Err(format!("{name} = {value} must be {rule}"))
    }
}

impl Params {
    /// Err names the parameter and the offending value.
    pub fn validate(&self) -> Result<(), String> {
        if !(1..=MAX_MODES).contains(&self.n_modes) {
            return Err(format!(
                "n_modes = {} must be in 1..={MAX_MODES}",
                self.n_modes
            ));
        }
        let unit = |v: f64| (0.0..=1.0).contains(&v);
        check("beta", self.beta, unit(self.beta), "in [0, 1]")?;
        check("alpha", self.alpha, self.alpha >= 0.0, ">= 0")?;
        check("kappa", self.kappa, self.kappa >= 0.0, ">= 0")?;
        check("xi_a", self.xi_a, unit(self.xi_a), "in [0, 1]")?;
        check("xi_b", self.xi_b, unit(self.xi_b), "in [0, 1]")?;
        check("k_a", self.k_a, self.k_a >= 0.0, ">= 0")?;
        check("k_b", self.k_b, self.k_b >= 0.0, ">= 0")?;
        check("q1_init", self.q1_init, true, "finite")?;
        Ok(())
    }
}
