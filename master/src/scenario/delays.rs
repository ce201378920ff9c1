//! `[[delay]]`: a delayed output into an input, by a fixed time or by an angle (the bit's
//! position one cutter passage ago); fields may be products of model parameters.

use super::{rate_of, resolve, variable, Ctx, Driven, Instance};
use crate::coupling::{Delay, DelayField, DelayKind, ParamProduct};
use crate::model_description::Type;
use serde::Deserialize;

/// `[[delay]]`: `to = gain · from(t*) + offset`, t* = t − time, or the latest past time at
/// which `angle` was angle(t) − delta (`rule = "latest"`), or the extremum of `from` over every
/// earlier pass at angle(t) modulo delta (`rule = "extremum"`, `extremum = "max"|"min"`).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct DelayTable {
    from: String,
    to: String,
    time: Option<Quantity>,
    angle: Option<String>,
    delta: Option<Quantity>,
    reach: Option<Quantity>,
    /// Angle delays: "latest" (default) or "extremum" (every earlier pass at a(t) mod delta).
    rule: Option<String>,
    /// With rule = "extremum": "max" (default) or "min".
    extremum: Option<String>,
    /// With rule = "extremum": cells per period of the folded old history (default 512).
    bins: Option<usize>,
    #[serde(default = "unit_gain")]
    gain: f64,
    #[serde(default)]
    offset: f64,
}

fn unit_gain() -> f64 {
    1.0
}

/// A delay's `time`, `delta` or `reach` as written: a number, or a product such as
/// `"2 * pi / bit.z"` of numbers, `pi` and model parameters ([`ParamProduct`]).
#[derive(Clone, Debug, Deserialize)]
#[serde(untagged)]
enum Quantity {
    Number(f64),
    Text(String),
}

/// `"2 * pi / bit.z"` → (2π, [("bit.z", −1)]): numbers, `pi` and `instance.variable` names
/// joined by `*` and `/`.
pub fn parse_product(text: &str) -> Result<(f64, Vec<(String, i32)>), String> {
    let mut coef = 1.0;
    let mut names = Vec::new();
    let mut power = 1;
    let mut rest = text.trim();
    loop {
        let end = rest.find(['*', '/']).unwrap_or(rest.len());
        let factor = rest[..end].trim();
        let value = match factor {
            "pi" => Some(std::f64::consts::PI),
            _ => factor.parse::<f64>().ok(),
        };
        match value {
            Some(x) if power > 0 => coef *= x,
            Some(x) => coef /= x,
            None if factor.contains('.')
                && !factor.starts_with('.')
                && !factor.ends_with('.')
                && !factor.contains(char::is_whitespace) =>
            {
                names.push((factor.to_string(), power))
            }
            None => {
                return Err(format!(
                    "{text:?}: {factor:?} is not a number, pi or instance.parameter (products and quotients only)"
                ))
            }
        }
        if end == rest.len() {
            break;
        }
        power = if rest.as_bytes()[end] == b'*' { 1 } else { -1 };
        rest = &rest[end + 1..];
    }
    Ok((coef, names))
}

pub(super) fn resolve_all(
    ctx: &Ctx,
    instances: &[Instance],
    tables: &[DelayTable],
    driven: &mut Driven,
) -> Result<Vec<Delay>, String> {
    let mut delays = Vec::new();
    for (k, d) in tables.iter().enumerate() {
        let at = |key: &str| format!("delay.{k}.{key}");
        let label = format!("delay {} -> {}", d.from, d.to);
        let (fi, fv) = resolve(ctx, instances, &d.from, &at("from"))?;
        let (ti, tv) = resolve(ctx, instances, &d.to, &at("to"))?;
        let fvar = variable(instances, fi, fv);
        let tvar = variable(instances, ti, tv);
        if fvar.ty() != Type::Real || !matches!(fvar.causality.as_str(), "output" | "local") {
            return Err(ctx.err(
                &at("from"),
                format!("{label}: {} must be a Real output", d.from),
            ));
        }
        if tvar.ty() != Type::Real || tvar.causality != "input" {
            return Err(ctx.err(&at("to"), format!("{label}: {} must be a Real input", d.to)));
        }
        // A field given by parameters holds NaN here and its product in `params`.
        let mut params = Vec::new();
        let mut quantity =
            |q: &Option<Quantity>, field: DelayField, key: &str| -> Result<Option<f64>, String> {
                let text = match q {
                    None => return Ok(None),
                    Some(Quantity::Number(x)) => return Ok(Some(*x)),
                    Some(Quantity::Text(t)) => t,
                };
                let (coef, names) = parse_product(text)
                    .map_err(|e| ctx.err(&at(key), format!("{label}: {key} = {e}")))?;
                let mut factors = Vec::new();
                for (name, power) in names {
                    let (i, v) = resolve(ctx, instances, &name, &at(key))?;
                    let var = variable(instances, i, v);
                    let parameter =
                        matches!(var.causality.as_str(), "parameter" | "calculatedParameter")
                            || var.variability == "constant";
                    if !parameter || !matches!(var.ty(), Type::Real | Type::Integer) {
                        return Err(ctx.err(
                            &at(key),
                            format!("{label}: {key}: {name} must be a Real or Integer parameter"),
                        ));
                    }
                    factors.push((i, var.value_reference, var.ty(), power));
                }
                if factors.is_empty() {
                    return Ok(Some(coef));
                }
                params.push((
                    field,
                    ParamProduct {
                        coef,
                        factors,
                        text: text.clone(),
                    },
                ));
                Ok(Some(f64::NAN))
            };
        let time = quantity(&d.time, DelayField::Time, "time")?;
        let delta_q = quantity(&d.delta, DelayField::Delta, "delta")?;
        let reach_q = quantity(&d.reach, DelayField::Reach, "reach")?;
        // NaN (a parameter product) passes here and is checked when evaluated.
        let positive = |x: f64| x.is_nan() || (x.is_finite() && x > 0.0);
        let kind = match (time, &d.angle, delta_q) {
            (Some(tau), None, None) if positive(tau) => DelayKind::Time(tau),
            (None, Some(a), Some(delta)) if positive(delta) => {
                let (ai, av) = resolve(ctx, instances, a, &at("angle"))?;
                let avar = variable(instances, ai, av);
                if avar.ty() != Type::Real {
                    return Err(ctx.err(&at("angle"), format!("{label}: angle {a} must be a Real")));
                }
                let reach = match reach_q {
                    Some(r) => r,
                    None => {
                        // The default reach is delta, parameters included.
                        if let Some((_, p)) = params.iter().find(|(f, _)| *f == DelayField::Delta) {
                            let p = p.clone();
                            params.push((DelayField::Reach, p));
                        }
                        delta
                    }
                };
                if !(reach.is_nan() || (reach.is_finite() && reach >= 0.0)) {
                    return Err(ctx.err(&at("reach"), format!("{label}: reach = {reach} must be ≥ 0")));
                }
                let rule = match (d.rule.as_deref(), d.extremum.as_deref(), d.bins) {
                    (None | Some("latest"), None, None) => crate::delay::Rule::Latest,
                    (Some("extremum"), ext, bins) => {
                        let max = match ext {
                            None | Some("max") => true,
                            Some("min") => false,
                            Some(other) => return Err(ctx.err(&d.to, format!("{label}: extremum = \"{other}\" must be \"max\" or \"min\""))),
                        };
                        let bins = bins.unwrap_or(512);
                        if bins < 2 {
                            return Err(ctx.err(&d.to, format!("{label}: bins = {bins} must be ≥ 2")));
                        }
                        crate::delay::Rule::Extremum { max, bins }
                    }
                    (Some(r), _, _) if r != "latest" && r != "extremum" => {
                        return Err(ctx.err(&d.to, format!("{label}: rule = \"{r}\" must be \"latest\" or \"extremum\"")))
                    }
                    _ => return Err(ctx.err(&d.to, format!("{label}: extremum and bins need rule = \"extremum\""))),
                };
                DelayKind::Angle { var: (ai, avar.value_reference), rate: rate_of(instances, ai, av), delta, reach, rule }
            }
            _ => {
                return Err(ctx.err(
                    &format!("delay.{k}"),
                    format!("{label}: give either time = τ > 0 (fixed delay) or angle = \"instance.variable\" with delta > 0"),
                ))
            }
        };
        for (key, x) in [("gain", d.gain), ("offset", d.offset)] {
            if !x.is_finite() {
                return Err(ctx.err(&at(key), format!("{label}: {key} = {x} must be finite")));
            }
        }
        driven.drive(ctx, (ti, tvar.value_reference), &label, &at("to"))?;
        delays.push(Delay {
            from: (fi, fvar.value_reference),
            from_rate: rate_of(instances, fi, fv),
            to: (ti, tvar.value_reference),
            kind,
            gain: d.gain,
            offset: d.offset,
            label,
            params,
        });
    }
    Ok(delays)
}
