//! Seed 000, eqs 5–13: the bit (1) and pipe (2) as lumped masses and inertias, connected by a
//! threaded joint (k1, α1) and the Morse cone x2 − x1 = d(φ2 − φ1); the pipe hangs from the
//! rotator spindle (3) through k2 (axial) and c1 (torsional, eq 9 / eq 13: c1 acts on φ2 − φ3).
//! Plain Rust, no FMI.
//!
//! Generalised coordinates q = [x1, x2, φ1, φ2] (eq 11). Equations of motion (eq 13 with the
//! bit loads written as forces along +x and torques along +φ):
//!   m1 ẍ1 = α1(ẋ2−ẋ1) + k1(x2−x1) + F_bit + λ
//!   m2 ẍ2 = −α2 ẋ2 − α1(ẋ2−ẋ1) − k2(x2−x3) − k1(x2−x1) − λ
//!   J1 φ̈1 = T_bit − dλ
//!   J2 φ̈2 = −c1(φ2−φ3) + dλ
//! The seed's P and M (loads resisting drilling) are F_bit = −P, T_bit = −M.

use serde::{Deserialize, Serialize};

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Params {
    /// Bit mass m1, kg.
    pub m1: f64,
    /// Pipe (tool body) mass m2, kg.
    pub m2: f64,
    /// Bit moment of inertia J1, kg·m².
    pub j1: f64,
    /// Pipe moment of inertia J2, kg·m².
    pub j2: f64,
    /// Axial stiffness of the bit–pipe thread k1, N/m.
    pub k1: f64,
    /// Axial stiffness between pipe and spindle k2, N/m.
    pub k2: f64,
    /// Torsional stiffness between pipe and spindle c1, N·m/rad.
    pub c1: f64,
    /// Structural torsional damping of the pipe c_d, N·m·s/rad: a torque c_d (φ̇2 − ω3) in
    /// parallel with c1 (Kelvin–Voigt). Not in seed 000: 0 reproduces eq 10 exactly.
    pub c_d: f64,
    /// Relative axial damping bit–pipe α1, N·s/m.
    pub alpha1: f64,
    /// Absolute axial damping of the pipe α2, N·s/m.
    pub alpha2: f64,
    /// Morse-cone parameter d: relative axial travel per relative rotation, m/rad.
    pub d: f64,
    /// Natural frequency of the Baumgarte drift control of the internal constraint, rad/s.
    pub baumgarte: f64,
}

impl Default for Params {
    /// A small PDC bit on a short tool (the seed gives no numbers). Masses, inertias, c1 and d
    /// put the constrained modes in the bands the seed reports (axial 1–10 Hz, torsional
    /// ≈ 1–5 Hz); k1, k2, α1, α2 and c_d are physical values (README: a threaded pin's EA/L,
    /// WOB settling in milliseconds, 5 % structural damping of the torsional mode).
    /// [`Params::paper`] keeps the printed set of the first release.
    fn default() -> Self {
        Params {
            m1: 15.0,
            m2: 500.0,
            j1: 0.05,
            j2: 2.0,
            k1: 1.0e9,
            k2: 5.0e6,
            c1: 200.0,
            c_d: 2.0,
            alpha1: 5.0e6,
            alpha2: 2.0e5,
            d: 1.0e-3,
            baumgarte: 50.0,
        }
    }
}

impl Params {
    /// The first release's set (k1 = 2e7, k2 = 5e5, α1 = 5e3, α2 = 2e3, no structural damping),
    /// kept for comparison (`scenarios/seed000_paper.toml`): no stable cutting exists with it.
    pub fn paper() -> Self {
        Params {
            k1: 2.0e7,
            k2: 5.0e5,
            c_d: 0.0,
            alpha1: 5.0e3,
            alpha2: 2.0e3,
            ..Params::default()
        }
    }
}

/// Positions and velocities of the spindle (the boundary condition at the top).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Spindle {
    pub x3: f64,
    pub v3: f64,
    pub phi3: f64,
    pub w3: f64,
}

/// Loads on the bit from the rock, along +x and +φ.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct BitLoads {
    pub force: f64,
    pub torque: f64,
}

/// The mechanical state: q and q̇.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct State {
    pub q: [f64; 4],
    pub v: [f64; 4],
}

impl Params {
    pub fn masses(&self) -> [f64; 4] {
        [self.m1, self.m2, self.j1, self.j2]
    }

    /// Gradient of the constraint g = x1 − x2 + d(φ2 − φ1) (eq 11).
    pub fn gradient(&self) -> [f64; 4] {
        [1.0, -1.0, -self.d, self.d]
    }

    /// G M⁻¹ Gᵀ, the constraint's effective inverse mass.
    pub fn inverse_mass(&self) -> f64 {
        let g = self.gradient();
        let m = self.masses();
        (0..4).map(|i| g[i] * g[i] / m[i]).sum()
    }

    /// Generalised forces other than the constraint reaction.
    pub fn forces(&self, s: &State, top: &Spindle, load: &BitLoads) -> [f64; 4] {
        let [x1, x2, _, f2] = s.q;
        let [v1, v2, _, w2] = s.v;
        let joint = self.alpha1 * (v2 - v1) + self.k1 * (x2 - x1);
        [
            joint + load.force,
            -self.alpha2 * v2 - joint - self.k2 * (x2 - top.x3),
            load.torque,
            -self.c1 * (f2 - top.phi3) - self.c_d * (w2 - top.w3),
        ]
    }

    /// Accelerations M⁻¹(F + Gᵀλ).
    pub fn accelerations(&self, f: &[f64; 4], lambda: f64) -> [f64; 4] {
        let g = self.gradient();
        let m = self.masses();
        std::array::from_fn(|i| (f[i] + g[i] * lambda) / m[i])
    }

    /// Constraint residual g and its rate ġ.
    pub fn residual(&self, s: &State) -> (f64, f64) {
        let g = self.gradient();
        let dot = |a: &[f64; 4]| (0..4).map(|i| g[i] * a[i]).sum::<f64>();
        (dot(&s.q), dot(&s.v))
    }

    /// The multiplier that makes g̈ + 2ω_b ġ + ω_b² g = 0 (index reduction of eq 5 with
    /// critically damped Baumgarte stabilisation), so drift decays instead of growing.
    pub fn lambda(&self, s: &State, f: &[f64; 4]) -> f64 {
        let g = self.gradient();
        let m = self.masses();
        let (r, rdot) = self.residual(s);
        let free: f64 = (0..4).map(|i| g[i] * f[i] / m[i]).sum();
        let w = self.baumgarte;
        -(free + 2.0 * w * rdot + w * w * r) / self.inverse_mass()
    }

    /// Kinetic and potential energy (eqs 8–9).
    pub fn energy(&self, s: &State, top: &Spindle) -> (f64, f64) {
        let m = self.masses();
        let kinetic = 0.5 * (0..4).map(|i| m[i] * s.v[i] * s.v[i]).sum::<f64>();
        let [x1, x2, _, f2] = s.q;
        let potential = 0.5 * self.k1 * (x2 - x1).powi(2)
            + 0.5 * self.k2 * (x2 - top.x3).powi(2)
            + 0.5 * self.c1 * (f2 - top.phi3).powi(2);
        (kinetic, potential)
    }

    /// Power dissipated by the dampers, W (the structural damping on φ̇2 − ω3).
    pub fn dissipation(&self, s: &State, top: &Spindle) -> f64 {
        let [v1, v2, _, w2] = s.v;
        self.alpha1 * (v2 - v1).powi(2) + self.alpha2 * v2 * v2 + self.c_d * (w2 - top.w3).powi(2)
    }

    /// Torque of the tool on the spindle along +φ, c1 (φ2 − φ3) + c_d (φ̇2 − ω3), N·m.
    pub fn top_torque(&self, s: &State, top: &Spindle) -> f64 {
        self.c1 * (s.q[3] - top.phi3) + self.c_d * (s.v[3] - top.w3)
    }

    /// Mass-weighted projection of q (and q̇) onto the constraint manifold: the smallest kinetic-
    /// metric change that makes g = 0 and ġ = 0. Used to make initial conditions consistent.
    pub fn project(&self, s: &mut State) {
        let g = self.gradient();
        let m = self.masses();
        let (r, rdot) = self.residual(s);
        let w = self.inverse_mass();
        for i in 0..4 {
            s.q[i] -= g[i] / m[i] * r / w;
            s.v[i] -= g[i] / m[i] * rdot / w;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rk4(p: &Params, s: &mut State, top: &Spindle, h: f64) {
        let f = |s: &State| -> State {
            let force = p.forces(s, top, &BitLoads::default());
            let a = p.accelerations(&force, p.lambda(s, &force));
            State { q: s.v, v: a }
        };
        let add = |s: &State, k: &State, c: f64| State {
            q: std::array::from_fn(|i| s.q[i] + c * k.q[i]),
            v: std::array::from_fn(|i| s.v[i] + c * k.v[i]),
        };
        let k1 = f(s);
        let k2 = f(&add(s, &k1, h / 2.0));
        let k3 = f(&add(s, &k2, h / 2.0));
        let k4 = f(&add(s, &k3, h));
        for i in 0..4 {
            s.q[i] += h / 6.0 * (k1.q[i] + 2.0 * k2.q[i] + 2.0 * k3.q[i] + k4.q[i]);
            s.v[i] += h / 6.0 * (k1.v[i] + 2.0 * k2.v[i] + 2.0 * k3.v[i] + k4.v[i]);
        }
    }

    #[test]
    fn constraint_force_keeps_acceleration_on_the_manifold() {
        let p = Params::default();
        let s = State {
            q: [0.001, 0.003, 0.5, 2.5],
            v: [0.1, -0.2, 3.0, -1.0],
        };
        // On the manifold (g = ġ = 0 after projection) the multiplier gives g̈ = 0 exactly.
        let mut s = s;
        p.project(&mut s);
        let (r, rdot) = p.residual(&s);
        assert!(r.abs() < 1e-15 && rdot.abs() < 1e-13, "{r} {rdot}");
        let top = Spindle {
            x3: 0.01,
            phi3: 1.0,
            ..Default::default()
        };
        let f = p.forces(
            &s,
            &top,
            &BitLoads {
                force: -1e4,
                torque: -50.0,
            },
        );
        let a = p.accelerations(&f, p.lambda(&s, &f));
        let gdd: f64 = (0..4).map(|i| p.gradient()[i] * a[i]).sum();
        assert!(
            gdd.abs() < 1e-9 * a.iter().fold(0.0f64, |m, x| m.max(x.abs())),
            "{gdd}"
        );
    }

    #[test]
    fn baumgarte_pulls_drift_back() {
        let p = Params {
            alpha1: 0.0,
            alpha2: 0.0,
            ..Params::paper()
        };
        let mut s = State {
            q: [1e-4, 0.0, 0.0, 0.0],
            v: [0.0; 4],
        };
        let (r0, _) = p.residual(&s);
        let top = Spindle::default();
        for _ in 0..2000 {
            rk4(&p, &mut s, &top, 1e-5);
        }
        // Critically damped at ω_b = 50 rad/s: after 0.02 s, g ≈ g0 (1 + ω t) e^{−ω t} = 0.74 g0.
        let (r, _) = p.residual(&s);
        let expect = r0 * (1.0 + 50.0 * 0.02) * (-50.0f64 * 0.02).exp();
        assert!((r - expect).abs() < 1e-3 * r0.abs(), "{r} vs {expect}");
    }
}
