//! Duffing: the forced, damped Duffing oscillator
//!
//! x'' + δ x' + α x + β x³ = F cos φ,  φ' = ω,
//!
//! the textbook bistable system (a hardening spring bends the resonance peak to the right, so
//! over a band of ω a large- and a small-amplitude periodic response coexist and a frequency
//! sweep jumps at different ω up and down). It is the master's reference for continuation
//! sweeps: the forcing phase φ is a state, so a sweep that continues each point from the
//! previous point's end state carries the phase too, and the one-term harmonic balance
//! ([`harmonic_balance`]) gives the amplitudes to compare with. Dimensionless; see README.md.

use fmu_runtime::{variables, Experiment, Model, ModelInfo, Values, Variable};
use serde::{Deserialize, Serialize};

/// Parameters.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Params {
    pub delta: f64,
    pub alpha: f64,
    pub beta: f64,
    pub force: f64,
}

/// Right-hand side for the state [x, v, φ] with forcing frequency `omega`.
pub fn derivatives(p: &Params, omega: f64, s: &[f64; 3]) -> [f64; 3] {
    let [x, v, phi] = *s;
    [
        v,
        p.force * phi.cos() - p.delta * v - p.alpha * x - p.beta * x * x * x,
        omega,
    ]
}

/// One-term harmonic balance x ≈ A cos(ωt − θ): the amplitudes A > 0 solving
/// A² [(α − ω² + ¾ β A²)² + (δ ω)²] = F², ascending (one, or three inside the bistable band,
/// the middle one unstable). A cubic in A², solved by bisection on sign changes over a fine
/// grid, then Newton-polished.
pub fn harmonic_balance(p: &Params, omega: f64) -> Vec<f64> {
    let g = |z: f64| {
        let d = p.alpha - omega * omega + 0.75 * p.beta * z;
        z * (d * d + (p.delta * omega).powi(2)) - p.force * p.force
    };
    // A² is bounded by F²/(δω)² (the damping term alone).
    let zmax = (p.force / (p.delta * omega)).powi(2) * 1.01 + 1e-12;
    let n = 20_000;
    let mut roots = Vec::new();
    let mut z0 = 0.0;
    let mut g0 = g(z0);
    for k in 1..=n {
        let z1 = zmax * k as f64 / n as f64;
        let g1 = g(z1);
        if g0 == 0.0 || g0.signum() != g1.signum() {
            let (mut a, mut b) = (z0, z1);
            for _ in 0..200 {
                let m = 0.5 * (a + b);
                if g(a).signum() == g(m).signum() {
                    a = m
                } else {
                    b = m
                }
            }
            roots.push((0.5 * (a + b)).sqrt());
        }
        z0 = z1;
        g0 = g1;
    }
    roots
}

variables! {
    pub enum V {
        delta => Variable::parameter(0.1, "", "Damping delta (x'' + delta x' + ...). Default 0.1: a 5 % damping ratio, a wide bistable band").range(0.0, 1e3),
        alpha => Variable::parameter(1.0, "", "Linear stiffness alpha (natural frequency sqrt(alpha)). Default 1").range(-1e3, 1e3),
        beta => Variable::parameter(1.0, "", "Cubic stiffness beta (> 0 hardening). Default 1").range(-1e3, 1e3),
        F => Variable::parameter(0.5, "", "Forcing amplitude F. Default 0.5: bistable for omega in about 1.44-2.20 (harmonic balance)").range(0.0, 1e3),
        omega => Variable::input(1.2, "", "Forcing frequency omega (rate of the phase state phi). Default 1.2: one periodic response"),
        x => Variable::state(0.0, "", "Displacement x"),
        v => Variable::state(0.0, "", "Velocity dx/dt"),
        phi => Variable::state(0.0, "", "Forcing phase phi (d phi/dt = omega): a state so that a continuation sweep carries it"),
        der_x => Variable::derivative(V::x as usize, "", "dx/dt"),
        der_v => Variable::derivative(V::v as usize, "", "Acceleration d2x/dt2"),
        der_phi => Variable::derivative(V::phi as usize, "", "d phi/dt = omega"),
        forcing => Variable::output("", "Forcing F cos(phi)"),
        E => Variable::output("", "Energy v^2/2 + alpha x^2/2 + beta x^4/4"),
    }
}

/// The FMU model.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Duffing {
    p: Params,
}

impl Model for Duffing {
    const INFO: ModelInfo = ModelInfo {
        name: "Duffing",
        description: "Forced damped Duffing oscillator x'' + delta x' + alpha x + beta x^3 = F cos(phi), phi' = omega: the bistable reference of continuation sweeps",
        variables: || V::TABLE,
        experiment: Experiment {
            start: 0.0,
            stop: 100.0,
            step: 0.05,
            tolerance: 1e-8,
        },
        // About 60 internal steps per natural period at most.
        max_step: 0.1,
        structural: None,
    };

    fn initialize(v: &mut Values) -> Result<Self, String> {
        let p = Params {
            delta: v[V::delta],
            alpha: v[V::alpha],
            beta: v[V::beta],
            force: v[V::F],
        };
        Ok(Duffing { p })
    }

    fn evaluate(&self, v: &mut Values, _t: f64) -> Result<(), String> {
        let s = [v[V::x], v[V::v], v[V::phi]];
        let d = derivatives(&self.p, v[V::omega], &s);
        [v[V::der_x], v[V::der_v], v[V::der_phi]] = d;
        v[V::forcing] = self.p.force * s[2].cos();
        v[V::E] = 0.5 * s[1] * s[1]
            + 0.5 * self.p.alpha * s[0] * s[0]
            + 0.25 * self.p.beta * s[0].powi(4);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const P: Params = Params {
        delta: 0.1,
        alpha: 1.0,
        beta: 1.0,
        force: 0.5,
    };

    /// Classical RK4 on the physics alone; returns the max |x| over the last `keep` time units.
    fn amplitude(omega: f64, x0: [f64; 3], t_end: f64, keep: f64) -> f64 {
        let h = 2.0 * std::f64::consts::PI / omega / 200.0;
        let mut s = x0;
        let mut t = 0.0;
        let mut amp: f64 = 0.0;
        let add =
            |a: [f64; 3], b: [f64; 3], c: f64| [a[0] + c * b[0], a[1] + c * b[1], a[2] + c * b[2]];
        while t < t_end {
            let k1 = derivatives(&P, omega, &s);
            let k2 = derivatives(&P, omega, &add(s, k1, h / 2.0));
            let k3 = derivatives(&P, omega, &add(s, k2, h / 2.0));
            let k4 = derivatives(&P, omega, &add(s, k3, h));
            for d in 0..3 {
                s[d] += h / 6.0 * (k1[d] + 2.0 * k2[d] + 2.0 * k3[d] + k4[d]);
            }
            t += h;
            if t > t_end - keep {
                amp = amp.max(s[0].abs());
            }
        }
        amp
    }

    #[test]
    fn harmonic_balance_roots_solve_the_frequency_response() {
        for omega in [0.8, 1.2, 1.6, 1.9, 2.5] {
            for a in harmonic_balance(&P, omega) {
                let d = P.alpha - omega * omega + 0.75 * P.beta * a * a;
                let r = a * a * (d * d + (P.delta * omega).powi(2)) - P.force * P.force;
                assert!(r.abs() < 1e-10, "omega {omega}: A {a} residual {r}");
            }
        }
        // Bistable inside the band, single outside it.
        assert_eq!(harmonic_balance(&P, 1.2).len(), 1);
        assert_eq!(harmonic_balance(&P, 1.8).len(), 3);
        assert_eq!(harmonic_balance(&P, 2.5).len(), 1);
    }

    #[test]
    fn both_stable_responses_exist_at_omega_1_8() {
        // From rest: the small response; from a large swing: the large one. The one-term
        // harmonic balance neglects the 3ω harmonic, whose relative size is about
        // βA²/(32 ω²) (≈ 2 % at the large root): amplitudes within 4 %.
        let hb = harmonic_balance(&P, 1.8);
        let small = amplitude(1.8, [0.0, 0.0, 0.0], 300.0, 30.0);
        let large = amplitude(1.8, [2.0, 0.0, 0.0], 300.0, 30.0);
        eprintln!("hb {hb:?} small {small} large {large}");
        assert!(
            (small - hb[0]).abs() < 0.04 * hb[0],
            "small {small} vs {}",
            hb[0]
        );
        assert!(
            (large - hb[2]).abs() < 0.04 * hb[2],
            "large {large} vs {}",
            hb[2]
        );
    }
}
