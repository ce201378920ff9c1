//! `constraints = [...]` and `[[constraint]]`: linear holonomic constraints Σ c·y + constant = 0
//! (coefficients may carry model parameters) enforced through multiplier inputs.

use super::{rate_of, resolve, variable, Ctx, Driven, Instance};
use crate::coupling::Constraint;
use crate::model_description::Type;
use serde::Deserialize;

/// `[[constraint]]`: `expression = 0` enforced through the multiplier inputs.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct ConstraintTable {
    expression: String,
    multiplier: Vec<String>,
    tolerance: Option<f64>,
}

pub(super) fn resolve_all(
    ctx: &Ctx,
    instances: &[Instance],
    lines: &[String],
    tables: &[ConstraintTable],
    driven: &mut Driven,
) -> Result<Vec<Constraint>, String> {
    let mut constraints = Vec::new();
    // (expression, multipliers, tolerance, where the expression and each multiplier are written)
    let mut specs = Vec::new();
    for (k, l) in lines.iter().enumerate() {
        let at = format!("constraints.{k}");
        let (e, m, tol) = parse_constraint_line(l).map_err(|e| ctx.err(&at, e))?;
        let m_at = vec![at.clone(); m.len()];
        specs.push((e, m, tol, at, m_at));
    }
    for (k, t) in tables.iter().enumerate() {
        let m_at = (0..t.multiplier.len())
            .map(|j| format!("constraint.{k}.multiplier.{j}"))
            .collect();
        let at = format!("constraint.{k}.expression");
        specs.push((
            t.expression.clone(),
            t.multiplier.clone(),
            t.tolerance,
            at,
            m_at,
        ));
    }
    for (expr, mults, tol, expr_at, mult_at) in specs {
        let label = format!("constraint {expr} = 0");
        let (terms, constant) =
            crate::constraint::parse_linear(&expr).map_err(|e| ctx.err(&expr_at, e))?;
        let mut resolved = Vec::new();
        let mut factors = Vec::new();
        let mut constant_terms = Vec::new();
        for (c, names) in terms {
            // In each product: Real parameters (values taken after --set) and at most one
            // variable, a Real output (or local) the constraint is linear in.
            let mut params = Vec::new();
            let mut var_of_term = None;
            for name in &names {
                let (i, v) = resolve(ctx, instances, name, &expr_at)?;
                let var = variable(instances, i, v);
                let parameter =
                    matches!(var.causality.as_str(), "parameter" | "calculatedParameter")
                        || var.variability == "constant";
                if var.ty() != Type::Real {
                    return Err(ctx.err(&expr_at, format!("{label}: {name} is not a Real")));
                }
                if parameter {
                    params.push((i, var.value_reference));
                } else if !matches!(var.causality.as_str(), "output" | "local") {
                    return Err(ctx.err(
                        &expr_at,
                        format!("{label}: {name} must be a Real output or a parameter"),
                    ));
                } else if var_of_term.replace((i, v)).is_some() {
                    return Err(ctx.err(
                        &expr_at,
                        format!("{label}: {} multiplies two variables (the constraint must be linear in them)", names.join(" * ")),
                    ));
                }
            }
            match var_of_term {
                Some((i, v)) => {
                    let var = variable(instances, i, v);
                    resolved.push((c, i, var.value_reference, rate_of(instances, i, v)));
                    factors.push(params);
                }
                None => constant_terms.push((c, params)),
            }
        }
        if resolved.is_empty() {
            return Err(ctx.err(&expr_at, format!("{label}: no output variable")));
        }
        let mut multipliers = Vec::new();
        for (m, m_at) in mults.iter().zip(&mult_at) {
            let (gain, name) = match crate::constraint::parse_linear(m) {
                Ok((t, c)) if t.len() == 1 && t[0].1.len() == 1 && c == 0.0 => {
                    (t[0].0, t[0].1[0].clone())
                }
                _ => {
                    return Err(ctx.err(
                        m_at,
                        format!("{label}: multiplier {m:?} must be [±][gain *] instance.input"),
                    ))
                }
            };
            let (i, v) = resolve(ctx, instances, &name, m_at)?;
            let var = variable(instances, i, v);
            if var.ty() != Type::Real || var.causality != "input" {
                return Err(ctx.err(
                    m_at,
                    format!("{label}: multiplier {name} must be a Real input"),
                ));
            }
            driven.drive(ctx, (i, var.value_reference), &label, m_at)?;
            multipliers.push((gain, i, var.value_reference));
        }
        if multipliers.is_empty() {
            return Err(ctx.err(&expr_at, format!("{label}: no multiplier input")));
        }
        let tolerance = tol.unwrap_or(1e-10);
        if !(tolerance.is_finite() && tolerance > 0.0) {
            return Err(ctx.err(&expr_at, format!("{label}: tolerance must be > 0")));
        }
        constraints.push(Constraint {
            terms: resolved,
            constant,
            factors,
            constant_terms,
            multipliers,
            tolerance,
            label,
        });
    }
    Ok(constraints)
}

/// `"expression = 0 by m1, -m2"` → (expression, multipliers, no tolerance).
fn parse_constraint_line(line: &str) -> Result<(String, Vec<String>, Option<f64>), String> {
    let (expr, rest) = line.split_once('=').ok_or_else(|| {
        format!("constraint {line:?} must read \"<linear expression> = 0 by instance.input\"")
    })?;
    let rest = rest.trim();
    let mults = rest
        .strip_prefix('0')
        .map(str::trim_start)
        .and_then(|r| r.strip_prefix("by "))
        .ok_or_else(|| {
            format!("constraint {line:?} must read \"<linear expression> = 0 by instance.input\"")
        })?;
    let list: Vec<String> = mults
        .split(',')
        .map(|m| m.trim().to_string())
        .filter(|m| !m.is_empty())
        .collect();
    Ok((expr.trim().to_string(), list, None))
}
