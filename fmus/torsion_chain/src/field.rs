//! Field-scale parameter set: a 12¼-in hole drilled with 5-in drill pipe and 8-in collars.
//!
//! Seed 002's Table 2 chain is laboratory scale (K_t = 0.073 N·m/rad), while its bit law at
//! field loads gives kN·m torques (MODELS.md "Parameter scale"). This set is computed from
//! the string's geometry so every number can be traced:
//! - drill pipe 5 in, 19.5 lb/ft: OD 127.0 mm, ID 108.6 mm, 3000 m, steel G = 79.3 GPa,
//!   ρ = 7850 kg/m³ (mud inside and outside ignored);
//! - BHA: 8 in × 2 13/16 in drill collars, OD 203.2 mm, ID 71.4 mm, 200 m;
//! - top drive inertia 930 kg·m² (the literature uses 500–2000 kg·m²; 930 as in
//!   Navarro-López & Cortés 2007);
//! - BHA viscous (mud) damping 50 N·m·s/rad (same source);
//! - link damping stiffness-proportional, C = β·K with β = 0.0125 s: together with the BHA
//!   mud damping (which alone gives ≈ 4.3 %) the first torsional mode of the p = 4 chain has
//!   about 5 % of critical damping (tested).
//!
//! The pipe is split into p segments of length L/p: each link K_t = G·I_p·p/L, each element
//! carries its segment's inertia J = ρ·I_p·L/p (lumped at the segment's lower end). Element p
//! sits at the top of the collars; K_b = G·I_c/L_c is the collars' torsional stiffness and
//! J_b = ρ·I_c·L_c their inertia, lumped at the bit.

use crate::Params;
use std::f64::consts::PI;

const SHEAR_MODULUS: f64 = 79.3e9;
const DENSITY: f64 = 7850.0;
const PIPE_OD: f64 = 0.1270;
const PIPE_ID: f64 = 0.1086;
const PIPE_LENGTH: f64 = 3000.0;
const COLLAR_OD: f64 = 0.2032;
const COLLAR_ID: f64 = 0.0714;
const COLLAR_LENGTH: f64 = 200.0;
const TOP_DRIVE_INERTIA: f64 = 930.0;
const BHA_MUD_DAMPING: f64 = 50.0;
/// β of the stiffness-proportional link damping, s.
const DAMPING_PER_STIFFNESS: f64 = 0.0125;

/// Polar second moment of area of a tube, m⁴.
fn polar_moment(od: f64, id: f64) -> f64 {
    PI / 32.0 * (od.powi(4) - id.powi(4))
}

impl Params {
    /// Field scale with the paper's p = 4 (see module docs for how every value is obtained).
    pub fn field_scale() -> Self {
        Self::field_scale_lumped(4)
    }

    /// The same field string lumped into `p` elements (total pipe stiffness and inertia are
    /// independent of p). `p` is not checked here; call [`Params::validate`].
    pub fn field_scale_lumped(p: usize) -> Self {
        let pipe = polar_moment(PIPE_OD, PIPE_ID);
        let collar = polar_moment(COLLAR_OD, COLLAR_ID);
        let segments = p.max(1) as f64;
        let k_t = SHEAR_MODULUS * pipe * segments / PIPE_LENGTH;
        let k_b = SHEAR_MODULUS * collar / COLLAR_LENGTH;
        Self {
            n_elements: p,
            j_s: TOP_DRIVE_INERTIA,
            j: DENSITY * pipe * PIPE_LENGTH / segments,
            k_t,
            c_t: DAMPING_PER_STIFFNESS * k_t,
            j_b: DENSITY * collar * COLLAR_LENGTH,
            k_b,
            c_b: DAMPING_PER_STIFFNESS * k_b,
            c_bha: BHA_MUD_DAMPING,
            c_top: 0.0,
            initial_twist: 2.0 * PI,
            initial_speed: 0.0,
        }
    }
}
