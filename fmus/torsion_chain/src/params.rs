//! Parameters, the laboratory-scale defaults of seed 002 Table 2, and validation.

use serde::{Deserialize, Serialize};

/// Largest number of string elements `p` accepted by [`Params::validate`].
pub const MAX_ELEMENTS: usize = 200;

/// All parameters, SI units.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Params {
    /// p, number of identical string elements (structural: fixes the state count 2(p+2)).
    /// Default 4 (seed 002, "assume p = 4 in our simulation").
    pub n_elements: usize,
    /// J_s, top-drive (rotary table) inertia, kg·m². Table 2: 0.518.
    pub j_s: f64,
    /// J, inertia of one string element, kg·m². Table 2: 0.025.
    pub j: f64,
    /// K_t, stiffness of each top-drive/element and element/element link, N·m/rad. Table 2: 0.073.
    pub k_t: f64,
    /// C_t, damping of each K_t link, N·m·s/rad. Table 2: 1e-4.
    pub c_t: f64,
    /// J_b, BHA inertia, kg·m². Table 2: 0.0318.
    pub j_b: f64,
    /// K_b, stiffness of the element-p/BHA link, N·m/rad. Table 2: 0.073.
    pub k_b: f64,
    /// C_b, damping of the K_b link, N·m·s/rad. Table 2: 0.01.
    pub c_b: f64,
    /// Viscous damping of the BHA to ground (drilling fluid), N·m·s/rad. Not in eqs 3–10; the
    /// text's "viscous-type friction element at the bit" and eq 12 (−(C_t+C_b)/J_b with only a
    /// C_t link) put C_b = 0.01 to ground there, so the default is 0.01. Keeps a constant
    /// drive from spinning the chain up forever.
    pub c_bha: f64,
    /// Viscous damping of the top drive to ground, N·m·s/rad. Eqs 3/7 have none; eq 12's
    /// −2C_t/J_s (with one C_t link) implies C_t to ground, so the default is C_t = 1e-4.
    pub c_top: f64,
    /// Initial total twist φ_s − φ_b of the default experiment, rad (chosen: 1 rad). The
    /// twist is spread over the links as a static torque would spread it (equal link
    /// torque), φ_b = 0, all speeds equal to `initial_speed`.
    pub initial_twist: f64,
    /// Initial common speed of all bodies, rad/s (default 0: the default experiment is a free
    /// torsional oscillation).
    pub initial_speed: f64,
}

impl Default for Params {
    /// Laboratory scale: seed 002 Table 2 chain with p = 4.
    fn default() -> Self {
        Self {
            n_elements: 4,
            j_s: 0.518,
            j: 0.025,
            k_t: 0.073,
            c_t: 1e-4,
            j_b: 0.0318,
            k_b: 0.073,
            c_b: 0.01,
            c_bha: 0.01,
            c_top: 1e-4,
            initial_twist: 1.0,
            initial_speed: 0.0,
        }
    }
}

impl Params {
    /// Err names the parameter and the offending value.
    pub fn validate(&self) -> Result<(), String> {
        if !(1..=MAX_ELEMENTS).contains(&self.n_elements) {
            return Err(format!(
                "n_elements (p) = {} must be in 1..={MAX_ELEMENTS}",
                self.n_elements
            ));
        }
        let positive = [
            ("J_s", self.j_s),
            ("J", self.j),
            ("K_t", self.k_t),
            ("J_b", self.j_b),
            ("K_b", self.k_b),
        ];
        for (name, v) in positive {
            if !(v.is_finite() && v > 0.0) {
                return Err(format!("{name} = {v} must be finite and > 0"));
            }
        }
        let non_negative = [
            ("C_t", self.c_t),
            ("C_b", self.c_b),
            ("c_bha", self.c_bha),
            ("c_top", self.c_top),
        ];
        for (name, v) in non_negative {
            if !(v.is_finite() && v >= 0.0) {
                return Err(format!("{name} = {v} must be finite and >= 0"));
            }
        }
        for (name, v) in [
            ("initial_twist", self.initial_twist),
            ("initial_speed", self.initial_speed),
        ] {
            if !v.is_finite() {
                return Err(format!("{name} = {v} must be finite"));
            }
        }
        Ok(())
    }

    /// Inertia of body `i` (0 = top drive, 1..=p elements, p+1 = BHA), kg·m².
    pub fn inertia(&self, body: usize) -> f64 {
        match body {
            0 => self.j_s,
            b if b <= self.n_elements => self.j,
            _ => self.j_b,
        }
    }

    /// Stiffness and damping of link `i`, which joins body `i` and body `i+1` (i = 0..=p).
    pub fn link(&self, link: usize) -> (f64, f64) {
        if link < self.n_elements {
            (self.k_t, self.c_t)
        } else {
            (self.k_b, self.c_b)
        }
    }

    /// Viscous damping of body `i` to ground.
    pub fn ground_damping(&self, body: usize) -> f64 {
        if body == 0 {
            self.c_top
        } else if body == self.n_elements + 1 {
            self.c_bha
        } else {
            0.0
        }
    }
}
