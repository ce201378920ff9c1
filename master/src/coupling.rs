//! The resolved, FMI-free coupled system the algorithms run: connections, delays, constraints,
//! recorded variables, the simulation settings and the coupling method. Scenario files (and SSP
//! packages) resolve into it; the algorithms read only it, never the files.

use crate::model_description::Type;
use serde::Deserialize;

/// A quantity c · Π pᵢ^±1 over model parameters (Real or Integer), evaluated once the start
/// values and `--set` are applied ([`Delay::evaluated`]), so it follows the model.
#[derive(Clone, Debug, PartialEq)]
pub struct ParamProduct {
    pub coef: f64,
    /// (unit, value reference, type, exponent ±1).
    pub factors: Vec<(usize, u32, Type, i32)>,
    pub text: String,
}

/// Which field of a delay a [`ParamProduct`] gives.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DelayField {
    Time,
    Delta,
    Reach,
}

/// How each communication step couples the units, resolved at load from `algorithm`,
/// `iterations`, `iteration` and `tolerance` (meaningless combinations are refused there).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Method {
    /// Every unit steps from the inputs at t_k (explicit, parallel in principle).
    Jacobi,
    /// Units step in topological order, each from its sources' newest values.
    GaussSeidel,
    /// Jacobi sweeps with rollback until the coupled outputs stop changing (relative
    /// `tolerance`), at most `iterations` per step: contracts only when the loop gain over a
    /// step is below 1 (not for stiff couplings).
    FixedPoint { iterations: usize, tolerance: f64 },
    /// Newton–Broyden on the coupled inputs' end-of-step values (interface Jacobian by finite
    /// differences with rollback, then rank-one updates), at most `iterations` evaluations:
    /// stable for stiff couplings.
    Newton { iterations: usize, tolerance: f64 },
}

impl Method {
    /// Sweeps or evaluations per step at most (1 for the explicit methods).
    pub fn iterations(&self) -> usize {
        match *self {
            Method::Jacobi | Method::GaussSeidel => 1,
            Method::FixedPoint { iterations, .. } | Method::Newton { iterations, .. } => iterations,
        }
    }

    /// Whether the method rolls units back within a step (they must support FMU state).
    pub fn rolls_back(&self) -> bool {
        self.iterations() > 1
    }
}

impl std::fmt::Display for Method {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        match *self {
            Method::Jacobi => write!(f, "Jacobi"),
            Method::GaussSeidel => write!(f, "Gauss–Seidel"),
            Method::FixedPoint {
                iterations,
                tolerance,
            } => write!(
                f,
                "fixed-point iteration (≤ {iterations} sweeps, tolerance {tolerance:e})"
            ),
            Method::Newton {
                iterations,
                tolerance,
            } => write!(
                f,
                "Newton coupling (≤ {iterations} evaluations, tolerance {tolerance:e})"
            ),
        }
    }
}

#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Extrapolation {
    #[default]
    Zoh,
    Foh,
}

/// Time grid and coupling method of a run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Simulation {
    pub start: f64,
    pub stop: f64,
    pub step: f64,
    pub extrapolation: Extrapolation,
    pub method: Method,
}

impl Simulation {
    /// Communication steps from start to stop.
    pub fn steps(&self) -> usize {
        ((self.stop - self.start) / self.step).round() as usize
    }

    /// The checks of a stop time and step given in place of the scenario's (`--stop`,
    /// `--step`; `dash` = "--" names them as the CLI's flags, "" as keywords).
    pub fn check_grid(&self, dash: &str) -> Result<(), String> {
        if !(self.stop.is_finite()
            && self.step.is_finite()
            && self.step > 0.0
            && self.stop > self.start
            && self.step <= self.stop - self.start)
        {
            return Err(format!(
                "{dash}stop {} / {dash}step {}: need finite values, step > 0, stop > start ({}) and step ≤ stop − start",
                self.stop, self.step, self.start
            ));
        }
        let steps = (self.stop - self.start) / self.step;
        if steps > crate::scenario::MAX_STEPS {
            return Err(format!(
                "{dash}stop/{dash}step: {steps:.3e} steps, more than the {:e} a run may take",
                crate::scenario::MAX_STEPS
            ));
        }
        Ok(())
    }
}

/// A resolved connection: `to = gain · from + offset`.
#[derive(Clone, Debug)]
pub struct Connection {
    pub from: (usize, u32),
    pub to: (usize, u32),
    /// FMI types of the output and the input (equal, or a discrete output into a Real input).
    pub types: (Type, Type),
    pub gain: f64,
    pub offset: f64,
    pub label: String,
}

/// A resolved delay coupling.
#[derive(Clone, Debug)]
pub struct Delay {
    /// Source output, and its rate (derivative output) when the FMU has one.
    pub from: (usize, u32),
    pub from_rate: Option<u32>,
    pub to: (usize, u32),
    pub kind: DelayKind,
    pub gain: f64,
    pub offset: f64,
    pub label: String,
    /// Fields given by model parameters: the kind holds NaN there until [`Delay::evaluated`].
    pub params: Vec<(DelayField, ParamProduct)>,
}

impl Delay {
    /// The delay with its parameter fields replaced by their values (`read` gives a
    /// parameter's value, as f64, in the initialised FMU), checked like numbers at load.
    pub fn evaluated(
        &self,
        read: &mut dyn FnMut(usize, u32, Type) -> Result<f64, String>,
    ) -> Result<Delay, String> {
        let mut out = self.clone();
        for (field, p) in &self.params {
            let mut x = p.coef;
            for &(u, vr, ty, power) in &p.factors {
                let v = read(u, vr, ty)?;
                x = if power > 0 { x * v } else { x / v };
            }
            let ok = match field {
                DelayField::Reach => x.is_finite() && x >= 0.0,
                _ => x.is_finite() && x > 0.0,
            };
            let name = match field {
                DelayField::Time => "time",
                DelayField::Delta => "delta",
                DelayField::Reach => "reach",
            };
            if !ok {
                return Err(format!(
                    "{}: {name} = {:?} = {x} must be {}",
                    self.label,
                    p.text,
                    if *field == DelayField::Reach {
                        "finite and ≥ 0"
                    } else {
                        "finite and > 0"
                    }
                ));
            }
            match (&mut out.kind, field) {
                (DelayKind::Time(t), DelayField::Time) => *t = x,
                (DelayKind::Angle { delta, .. }, DelayField::Delta) => *delta = x,
                (DelayKind::Angle { reach, .. }, DelayField::Reach) => *reach = x,
                _ => unreachable!("{name} does not belong to this kind of delay"),
            }
        }
        out.params.clear();
        Ok(out)
    }

    /// How a field is given: its expression if a parameter product, else its number.
    pub fn field_text(&self, field: DelayField, value: f64) -> String {
        self.params
            .iter()
            .find(|(f, _)| *f == field)
            .map_or_else(|| value.to_string(), |(_, p)| format!("{:?}", p.text))
    }
}

#[derive(Clone, Debug)]
pub enum DelayKind {
    Time(f64),
    Angle {
        var: (usize, u32),
        rate: Option<u32>,
        delta: f64,
        reach: f64,
        rule: crate::delay::Rule,
    },
}

/// A resolved linear constraint Σ c·y + constant = 0.
#[derive(Clone, Debug)]
pub struct Constraint {
    /// (coefficient, unit, value reference, rate value reference).
    pub terms: Vec<(f64, usize, u32, Option<u32>)>,
    pub constant: f64,
    /// Parameter factors (unit, value reference) of each term's coefficient, and parameter
    /// products added to the constant: evaluated once the start values and `--set` are applied
    /// ([`Constraint::evaluated`]).
    pub factors: Vec<Vec<(usize, u32)>>,
    pub constant_terms: Vec<(f64, Vec<(usize, u32)>)>,
    /// Multiplier inputs: (gain, unit, value reference); each receives gain · λ.
    pub multipliers: Vec<(f64, usize, u32)>,
    pub tolerance: f64,
    pub label: String,
}

impl Constraint {
    /// The constraint with its parameter factors replaced by their values (`read` gives a Real
    /// parameter's value in the initialised FMU).
    pub fn evaluated(
        &self,
        read: &mut dyn FnMut(usize, u32) -> Result<f64, String>,
    ) -> Result<Constraint, String> {
        let mut product = |factors: &[(usize, u32)]| -> Result<f64, String> {
            let mut p = 1.0;
            for &(u, vr) in factors {
                p *= read(u, vr)?;
            }
            if p.is_finite() {
                Ok(p)
            } else {
                Err(format!("{}: a parameter factor is not finite", self.label))
            }
        };
        let mut out = self.clone();
        for (term, factors) in out.terms.iter_mut().zip(&self.factors) {
            term.0 *= product(factors)?;
        }
        for (c, factors) in &self.constant_terms {
            out.constant += c * product(factors)?;
        }
        out.factors = vec![Vec::new(); out.terms.len()];
        out.constant_terms.clear();
        Ok(out)
    }
}

/// A recorded variable.
#[derive(Clone, Debug)]
pub struct Recorded {
    pub instance: usize,
    pub vr: u32,
    pub ty: Type,
    pub header: String,
}

/// The coupling elements of a scenario.
pub struct Elements<'a> {
    pub connections: &'a [Connection],
    pub delays: &'a [Delay],
    pub constraints: &'a [Constraint],
    pub recorded: &'a [Recorded],
    pub order: &'a [usize],
}

/// Kahn's topological order of the instance graph; ties and cycles broken by declaration order.
/// The units of `group` (stepped together by the constraint solver) are contracted to one node,
/// their first member, and come out together: the group steps after the sources of all members.
pub fn gauss_seidel_order(n: usize, connections: &[Connection], group: &[usize]) -> Vec<usize> {
    let node = |i: usize| match group.first() {
        Some(&first) if group.contains(&i) => first,
        _ => i,
    };
    let mut indeg = vec![0usize; n];
    let edges: Vec<(usize, usize)> = connections
        .iter()
        .map(|c| (node(c.from.0), node(c.to.0)))
        .filter(|(a, b)| a != b)
        .collect();
    for &(_, b) in &edges {
        indeg[b] += 1;
    }
    // Contracted members other than the first are not nodes of their own.
    let mut done: Vec<bool> = (0..n).map(|i| node(i) != i).collect();
    let mut order = Vec::with_capacity(n);
    while order.len() < n {
        let next = (0..n)
            .find(|&i| !done[i] && indeg[i] == 0)
            .or_else(|| (0..n).find(|&i| !done[i]))
            .unwrap_or(0);
        done[next] = true;
        if group.first() == Some(&next) {
            order.extend_from_slice(group);
        } else {
            order.push(next);
        }
        for &(a, b) in &edges {
            if a == next && !done[b] {
                indeg[b] = indeg[b].saturating_sub(1);
            }
        }
    }
    order
}

#[cfg(test)]
mod tests {
    use super::*;

    fn conn(a: usize, b: usize) -> Connection {
        Connection {
            from: (a, 0),
            to: (b, 0),
            types: (Type::Real, Type::Real),
            gain: 1.0,
            offset: 0.0,
            label: String::new(),
        }
    }

    #[test]
    fn gauss_seidel_order_follows_the_graph() {
        // 2 → 0 → 1: order 2, 0, 1.
        assert_eq!(
            gauss_seidel_order(3, &[conn(2, 0), conn(0, 1)], &[]),
            vec![2, 0, 1]
        );
        // A cycle 0 ⇄ 1 with 2 → 0: 2 first (ready), then the cycle by declaration order.
        assert_eq!(
            gauss_seidel_order(3, &[conn(0, 1), conn(1, 0), conn(2, 0)], &[]),
            vec![2, 0, 1]
        );
        // A pure cycle: declaration order.
        assert_eq!(
            gauss_seidel_order(2, &[conn(1, 0), conn(0, 1)], &[]),
            vec![0, 1]
        );
    }

    #[test]
    fn a_constraint_group_is_one_node_of_the_order() {
        // Group {0, 2}, 1 → 2: unit 0 alone would be ready first and step the group before its
        // member 2 has 1's new output; contracted, the group waits for 1.
        assert_eq!(gauss_seidel_order(3, &[conn(1, 2)], &[]), vec![0, 1, 2]);
        assert_eq!(gauss_seidel_order(3, &[conn(1, 2)], &[0, 2]), vec![1, 0, 2]);
        // A group fed by 3 and feeding 1: 3, the group, then 1; edges inside the group vanish.
        assert_eq!(
            gauss_seidel_order(4, &[conn(3, 2), conn(0, 1), conn(2, 0)], &[0, 2]),
            vec![3, 0, 2, 1]
        );
    }
}
