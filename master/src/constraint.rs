//! Holonomic-constraint coupling: a linear constraint g = Σ cᵢ·yᵢ + g₀ = 0 over outputs of one
//! or more units, enforced by multiplier inputs that the master solves at every communication
//! step. With rates (ẏᵢ from the FMUs' derivative outputs) and units that interpolate inputs,
//! each multiplier varies linearly over the step, λ(t) = λ₀ + λ̇·(t − t_k): two unknowns per
//! constraint meet g = 0 and ġ = 0 at the step's end, so neither position nor velocity drifts.
//! Without rates, λ is held and meets g = 0 alone.
//!
//! The unknowns are found by Newton's method on the step map (each evaluation restores the FMU
//! states and redoes the step), with a finite-difference Jacobian at the first step and Broyden
//! updates after it (the Jacobian of a step changes slowly, so most steps take one or two
//! evaluations).

use nalgebra::{DMatrix, DVector};

/// Redoes a communication step for the given unknowns and returns the residuals at its end.
pub type StepMap<'a> = dyn FnMut(&[f64]) -> Result<Vec<f64>, String> + 'a;

/// The Newton–Broyden solver of one group of constraints; keeps its Jacobian between steps.
#[derive(Clone, Debug)]
pub struct Solver {
    /// Unknowns of the last accepted step.
    p: Vec<f64>,
    jacobian: Option<DMatrix<f64>>,
    pub max_iterations: usize,
    /// Steps that ended without meeting the tolerance (reported, the run goes on).
    pub unconverged: usize,
    pub evaluations: usize,
}

impl Solver {
    pub fn new(n: usize) -> Self {
        Solver {
            p: vec![0.0; n],
            jacobian: None,
            max_iterations: 20,
            unconverged: 0,
            evaluations: 0,
        }
    }

    /// The unknowns accepted last.
    pub fn unknowns(&self) -> &[f64] {
        &self.p
    }

    /// Sets the starting guess of the next solve (without the rate-mode continuation).
    pub fn set_unknowns(&mut self, p: &[f64]) {
        self.p.copy_from_slice(p);
    }

    /// Solves r(p) = 0 to |rᵢ| ≤ tolᵢ. `rate_mode`: unknowns come in (λ₀, λ̇) pairs and the
    /// guess continues the last step's line to its end. `eval` redoes the step for p.
    pub fn solve(
        &mut self,
        h: f64,
        rate_mode: bool,
        tol: &[f64],
        eval: &mut StepMap,
    ) -> Result<(), String> {
        let n = self.p.len();
        let mut p = self.p.clone();
        if rate_mode {
            for c in 0..n / 2 {
                p[2 * c] += p[2 * c + 1] * h;
            }
        }
        let mut r = self.eval(eval, &p)?;
        if converged(&r, tol) {
            self.p = p;
            return Ok(());
        }
        // The iterate with the smallest scaled residual so far (kept if the cap is reached).
        let mut best = (scaled(&r, tol), p.clone());
        if self.jacobian.is_none() {
            let mut j = DMatrix::zeros(n, n);
            for k in 0..n {
                // Perturbations large against the in-step integrator's noise, small against
                // the unknown: the step map is near-affine in the multipliers.
                let d = 1e-3
                    * p[k].abs().max(1.0)
                    * if rate_mode && k % 2 == 1 {
                        1.0 / h
                    } else {
                        1.0
                    };
                let mut q = p.clone();
                q[k] += d;
                let rk = self.eval(eval, &q)?;
                for i in 0..n {
                    j[(i, k)] = (rk[i] - r[i]) / d;
                }
            }
            self.jacobian = Some(j);
        }
        for _ in 0..self.max_iterations {
            let j = self.jacobian.as_ref().expect("set above");
            let dp = match j.clone().lu().solve(&DVector::from_column_slice(&r)) {
                Some(x) => x,
                None => {
                    self.jacobian = None;
                    return Err("the constraint Jacobian is singular: does the multiplier act on the constrained outputs?".into());
                }
            };
            let q: Vec<f64> = p.iter().zip(dp.iter()).map(|(a, b)| a - b).collect();
            let rq = self.eval(eval, &q)?;
            // Broyden's rank-one update with the step actually taken.
            let s = DVector::from_iterator(n, q.iter().zip(&p).map(|(a, b)| a - b));
            let y = DVector::from_iterator(n, rq.iter().zip(&r).map(|(a, b)| a - b));
            let ss = s.dot(&s);
            if ss > 0.0 {
                let jm = self.jacobian.as_mut().expect("set above");
                let u = (&y - &*jm * &s) / ss;
                *jm += u * s.transpose();
            }
            p = q;
            r = rq;
            if converged(&r, tol) {
                self.p = p;
                return Ok(());
            }
            let e = scaled(&r, tol);
            if e < best.0 {
                best = (e, p.clone());
            }
        }
        self.unconverged += 1;
        // At the cap the last iterate may be far worse than an earlier one (a secant step that
        // overshot): redo the step at the best one, so the units end in its state.
        if best.1 != p {
            self.eval(eval, &best.1)?;
            p = best.1;
        }
        self.p = p;
        // A regime change (stick to slip, loss of contact) can leave the carried secant
        // Jacobian stale for every later step: rebuild it by finite differences next time.
        self.jacobian = None;
        Ok(())
    }

    fn eval(&mut self, eval: &mut StepMap, p: &[f64]) -> Result<Vec<f64>, String> {
        self.evaluations += 1;
        eval(p)
    }
}

fn converged(r: &[f64], tol: &[f64]) -> bool {
    r.iter().zip(tol).all(|(r, t)| r.abs() <= *t)
}

/// The largest residual in units of its tolerance.
fn scaled(r: &[f64], tol: &[f64]) -> f64 {
    r.iter()
        .zip(tol)
        .map(|(r, t)| r.abs() / t)
        .fold(0.0, f64::max)
}

/// A term: a number times the named factors (`instance.variable`s).
pub type Term = (f64, Vec<String>);

/// A sum of products Σ cᵢ·Πⱼ nameᵢⱼ + constant, parsed from text like
/// `"tool.x2 - tool.x1 - 0.001*tool.phi2 + tool.d * tool.phi1 + 0.5"`: each term is numbers and
/// names joined by `*` (the scenario decides which names are parameters, evaluated once, and
/// which is the term's variable).
pub fn parse_linear(text: &str) -> Result<(Vec<Term>, f64), String> {
    let mut terms = Vec::new();
    let mut constant = 0.0;
    let chars: Vec<char> = text.chars().collect();
    let mut i = 0;
    let mut sign = 1.0;
    let mut expect_term = true;
    while i < chars.len() {
        let ch = chars[i];
        if ch.is_whitespace() {
            i += 1;
            continue;
        }
        if ch == '+' || ch == '-' {
            if !expect_term {
                expect_term = true;
                sign = if ch == '-' { -1.0 } else { 1.0 };
            } else {
                sign *= if ch == '-' { -1.0 } else { 1.0 };
            }
            i += 1;
            continue;
        }
        if !expect_term {
            return Err(format!(
                "expected + or - at {:?} in {text:?}",
                chars[i..].iter().collect::<String>()
            ));
        }
        // A term runs to the next + or - that is not an exponent sign.
        let start = i;
        while i < chars.len() {
            let c = chars[i];
            if (c == '+' || c == '-') && i > start {
                let prev = chars[i - 1];
                let before = if i >= 2 { chars[i - 2] } else { ' ' };
                let exponent =
                    (prev == 'e' || prev == 'E') && (before.is_ascii_digit() || before == '.');
                if !exponent {
                    break;
                }
            }
            i += 1;
        }
        let term: String = chars[start..i]
            .iter()
            .collect::<String>()
            .trim()
            .to_string();
        let mut coef = 1.0;
        let mut names = Vec::new();
        for factor in term.split('*').map(str::trim) {
            match factor.parse::<f64>() {
                Ok(c) => coef *= c,
                Err(_) if factor.contains('.') && !factor.contains(char::is_whitespace) => {
                    if factor.starts_with('.') || factor.ends_with('.') {
                        return Err(format!("bad name {factor:?} in {text:?}"));
                    }
                    names.push(factor.to_string())
                }
                Err(_) => {
                    return Err(format!(
                        "term {term:?} in {text:?} must be numbers and instance.variable names \
                         joined by *"
                    ))
                }
            }
        }
        if !coef.is_finite() {
            return Err(format!("coefficient of {term:?} in {text:?} is not finite"));
        }
        expect_term = false;
        if names.is_empty() {
            constant += sign * coef;
            sign = 1.0;
            continue;
        }
        terms.push((sign * coef, names));
        expect_term = false;
        sign = 1.0;
    }
    if expect_term {
        return Err(format!("{text:?} ends without a term"));
    }
    if terms.is_empty() {
        return Err(format!("{text:?} has no variable"));
    }
    Ok((terms, constant))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn linear_expressions_parse() {
        let (t, c) =
            parse_linear("tool.x2 - tool.x1 - 0.001*tool.phi2 + 1e-3 * tool.phi1 + 0.5").unwrap();
        let one = |c: f64, n: &str| (c, vec![n.to_string()]);
        assert_eq!(
            t,
            vec![
                one(1.0, "tool.x2"),
                one(-1.0, "tool.x1"),
                one(-0.001, "tool.phi2"),
                one(0.001, "tool.phi1")
            ]
        );
        assert_eq!(c, 0.5);
        let (t, _) = parse_linear("-2.5e-3*a.x - -b.y").unwrap();
        assert_eq!(t, vec![one(-2.5e-3, "a.x"), one(1.0, "b.y")]);
        // Products with parameters, and numeric products into the constant.
        let (t, c) = parse_linear("- tool.d * 2 * tool.phi1 + 3 * 4 - 1e-3").unwrap();
        assert_eq!(t, vec![(-2.0, vec!["tool.d".into(), "tool.phi1".into()])]);
        assert_eq!(c, 12.0 - 1e-3);
        assert!(parse_linear("a.x +").is_err());
        assert!(parse_linear("3 * 4").is_err(), "no variable");
        assert!(parse_linear("a.x b.y").is_err());
        assert!(parse_linear("a.x * ").is_err());
        assert!(parse_linear("2 * .x").is_err());
    }

    #[test]
    fn newton_broyden_solves_an_affine_step_map_in_one_update() {
        // r(p) = A p − b, as a step map of a linear system is.
        let a = DMatrix::from_row_slice(2, 2, &[2.0, 1.0, 0.5, 3.0]);
        let b = DVector::from_column_slice(&[1.0, -2.0]);
        let mut s = Solver::new(2);
        let mut f = |p: &[f64]| -> Result<Vec<f64>, String> {
            let r = &a * DVector::from_column_slice(p) - &b;
            Ok(r.iter().copied().collect())
        };
        s.solve(0.1, false, &[1e-12, 1e-12], &mut f).unwrap();
        let exact = a.clone().lu().solve(&b).unwrap();
        assert!(
            (s.unknowns()[0] - exact[0]).abs() < 1e-9 && (s.unknowns()[1] - exact[1]).abs() < 1e-9
        );
        assert_eq!(s.unconverged, 0);
        // 1 guess + 2 finite differences + 1 Newton step.
        assert_eq!(s.evaluations, 4);
    }

    #[test]
    fn at_the_cap_the_best_iterate_is_kept_and_the_step_redone_there() {
        // r(p) = atan(p − 3) from p = 0: the Newton step (slope 0.1 there) overshoots to
        // p ≈ 12.5, where |r| = 1.47 exceeds the guess's 1.25. With one iteration allowed the
        // solver must end at the guess, and its last evaluation (the units' state) be there.
        let mut s = Solver::new(1);
        s.max_iterations = 1;
        let mut last = f64::NAN;
        let mut f = |p: &[f64]| -> Result<Vec<f64>, String> {
            last = p[0];
            Ok(vec![(p[0] - 3.0).atan()])
        };
        s.solve(0.1, false, &[1e-12], &mut f).unwrap();
        assert_eq!(s.unconverged, 1);
        assert_eq!(s.unknowns(), &[0.0]);
        assert_eq!(last, 0.0);
        // Guess, one finite difference, the overshooting step, the redo at the guess.
        assert_eq!(s.evaluations, 4);
    }
}
