//! `[simulation]`: the time grid and the coupling method, resolved into one [`Method`] with
//! meaningless combinations refused.

use super::{Ctx, MAX_ITERATIONS, MAX_STEPS};
use crate::coupling::{Extrapolation, Method, Simulation};
use serde::Deserialize;

/// `algorithm` as written (with `iterations` = 1).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "kebab-case")]
enum Algorithm {
    #[default]
    GaussSeidel,
    Jacobi,
}

/// `iteration` as written (with `iterations` > 1).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "kebab-case")]
enum Iteration {
    #[default]
    FixedPoint,
    Newton,
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct Table {
    #[serde(default)]
    start: f64,
    stop: f64,
    step: f64,
    #[serde(default)]
    algorithm: Algorithm,
    #[serde(default)]
    extrapolation: Extrapolation,
    #[serde(default = "one")]
    iterations: usize,
    #[serde(default = "tolerance")]
    tolerance: f64,
    /// How iterations solve the coupling: fixed-point sweeps, or Newton on the coupled inputs.
    #[serde(default)]
    iteration: Iteration,
}

fn one() -> usize {
    1
}
fn tolerance() -> f64 {
    1e-8
}

/// Checks the table and resolves the coupling method.
pub(super) fn resolve(ctx: &Ctx, s: &Table) -> Result<Simulation, String> {
    if !(s.start.is_finite() && s.stop.is_finite() && s.stop > s.start) {
        return Err(ctx.err(
            "simulation.stop",
            format!(
                "simulation: stop = {} must be after start = {}",
                s.stop, s.start
            ),
        ));
    }
    if !(s.step.is_finite() && s.step > 0.0 && s.step <= s.stop - s.start) {
        return Err(ctx.err(
            "simulation.step",
            format!(
                "simulation: step = {} must be > 0 and ≤ stop − start",
                s.step
            ),
        ));
    }
    let steps = (s.stop - s.start) / s.step;
    if steps > MAX_STEPS {
        return Err(ctx.err(
        "simulation.step",
        format!(
            "simulation: step = {} s makes {steps:.3e} steps from {} to {} s, more than the {MAX_STEPS:e} a run may take",
            s.step, s.start, s.stop
        ),
    ));
    }
    if s.iterations == 0 || s.iterations > MAX_ITERATIONS {
        return Err(ctx.err(
            "simulation.iterations",
            format!(
                "simulation: iterations = {} must be between 1 and {MAX_ITERATIONS}",
                s.iterations
            ),
        ));
    }
    if !(s.tolerance.is_finite() && s.tolerance > 0.0) {
        return Err(ctx.err(
            "simulation.tolerance",
            format!("simulation: tolerance = {} must be > 0", s.tolerance),
        ));
    }
    // Meaningless combinations, refused rather than silently run as something else.
    if s.iterations > 1
        && ctx.lines.key("simulation.algorithm").is_some()
        && s.algorithm == Algorithm::GaussSeidel
    {
        return Err(ctx.err(
        "simulation.algorithm",
        format!(
            "simulation: algorithm = \"gauss-seidel\" with iterations = {}: iterated steps are Jacobi sweeps (contract step 6); write algorithm = \"jacobi\" or iterations = 1",
            s.iterations
        ),
    ));
    }
    if s.iterations == 1
        && ctx.lines.key("simulation.iteration").is_some()
        && s.iteration == Iteration::Newton
    {
        return Err(ctx.err(
        "simulation.iteration",
        "simulation: iteration = \"newton\" needs iterations > 1 (the most Newton evaluations per step)",
    ));
    }
    let method = match (s.iterations, s.algorithm, s.iteration) {
        (1, Algorithm::GaussSeidel, _) => Method::GaussSeidel,
        (1, Algorithm::Jacobi, _) => Method::Jacobi,
        (iterations, _, Iteration::FixedPoint) => Method::FixedPoint {
            iterations,
            tolerance: s.tolerance,
        },
        (iterations, _, Iteration::Newton) => Method::Newton {
            iterations,
            tolerance: s.tolerance,
        },
    };
    Ok(Simulation {
        start: s.start,
        stop: s.stop,
        step: s.step,
        extrapolation: s.extrapolation,
        method,
    })
}
