//! The flow speed u(τ) and its rate u̇(τ) (seed 001 eq 6), from the inputs.

use crate::params::{FlowMode, Params};

/// Inputs. All dimensionless (eq 4: u = U l √(m_f/EI), τ as in `Params`).
/// u0, μ, ω are inputs (not parameters) so a master may drive the flow; their defaults are the
/// start values of the default experiment.
#[derive(Clone, Debug, PartialEq)]
pub struct Inputs {
    /// u0, mean flow speed (eq 6). Used in `FlowMode::Pulsating`. Default 4.0 (seed Fig. 10
    /// sweeps u0 over [1.5, 4.5]; 4.0 is supercritical, above the divergence speed π).
    pub u0: f64,
    /// μ, pulsation amplitude (eq 6). Used in `FlowMode::Pulsating`. Default 0.4 (seed Fig. 6
    /// sweeps [0.2, 0.6]).
    pub mu: f64,
    /// ω, pulsation (forcing) frequency (eq 6). Used in `FlowMode::Pulsating`. Default 8
    /// (seed Fig. 5a: chaotic motion at ω = 8; with the default parameters this model is
    /// chaotic there too, see README).
    pub omega: f64,
    /// u, flow speed. Used only in `FlowMode::Direct`. Default 0.
    pub u: f64,
    /// u̇ = du/dτ. Used only in `FlowMode::Direct` (enters through the (1 − ξ)u̇ term of eq 5).
    /// Default 0.
    pub u_dot: f64,
}

impl Default for Inputs {
    fn default() -> Self {
        Self {
            u0: 4.0,
            mu: 0.4,
            omega: 8.0,
            u: 0.0,
            u_dot: 0.0,
        }
    }
}

/// Instantaneous flow state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Flow {
    /// u(τ).
    pub u: f64,
    /// u̇(τ).
    pub u_dot: f64,
}

/// u and u̇ at time τ = `t` according to `p.flow_mode`.
/// In `Pulsating` mode the phase is ωτ with the current ω, so changing ω mid-run jumps the
/// phase; drive the flow with `Direct` mode if that matters.
#[inline]
pub fn flow(p: &Params, t: f64, inp: &Inputs) -> Flow {
    match p.flow_mode {
        FlowMode::Pulsating => {
            let (s, c) = (inp.omega * t).sin_cos();
            Flow {
                u: inp.u0 * (1.0 + inp.mu * s),
                u_dot: inp.u0 * inp.mu * inp.omega * c,
            }
        }
        FlowMode::Direct => Flow {
            u: inp.u,
            u_dot: inp.u_dot,
        },
    }
}
