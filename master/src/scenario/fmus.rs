//! `[fmus.<name>]`: the instances, each FMU opened and its start values checked against its
//! model description.

use super::{clean, Ctx, Instance, SizeArg, StructuralSet};
use crate::fmi3::model_description::MAX_ELEMENTS;
use crate::model_description::{Extent, ScalarVariable, StructuralParameter, Type};
use crate::slave::Fmu;
use serde::Deserialize;
use std::path::{Path, PathBuf};

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct FmuEntry {
    path: PathBuf,
    #[serde(default)]
    start: toml::Table,
}

/// Resolves the instances, and the structural parameters `sizes` gives. `reuse`: FMUs already
/// opened, by instance name (a plan resolved again, [`super::Plan::resized`]); `sizes`: values
/// on top of the scenario's (`--set`, a sweep point), those naming no structural parameter left
/// for the start-value overrides.
pub(super) fn resolve(
    ctx: &Ctx,
    fmus: &toml::Table,
    base: &Path,
    reuse: &[(String, Fmu)],
    sizes: &[SizeArg],
) -> Result<(Vec<Instance>, Vec<StructuralSet>), String> {
    let mut instances = Vec::new();
    let mut applied = Vec::new();
    for (name, value) in fmus {
        let at = format!("fmus.{name}");
        let fine = |c: char| c.is_alphanumeric() || c == '_' || c == '-';
        if name.is_empty() || !name.chars().all(fine) {
            return Err(ctx.err(
                &at,
                format!("instance name {name:?} must be non-empty letters, digits, '_' or '-'"),
            ));
        }
        let entry: FmuEntry = value
            .clone()
            .try_into()
            .map_err(|e| ctx.err(&at, format!("[fmus.{name}]: {e}")))?;
        let fmu_path = clean(&base.join(&entry.path));
        let reused = reuse
            .iter()
            .find(|(n, f)| n == name && f.file.path == fmu_path)
            .map(|(_, f)| f.share());
        let mut fmu = match reused {
            Some(f) => f,
            None => Fmu::open(&fmu_path)
                .map_err(|e| ctx.err(&format!("{at}.path"), format!("fmus.{name}: {e}")))?,
        };
        // FMI 3.0 structural parameters first: they size the arrays the other start values
        // (and the connections, the recording) name.
        let mut given: Vec<(u32, u64)> = Vec::new();
        for (var, val) in &entry.start {
            let Some(p) = fmu.md().structural_parameter(var) else {
                continue;
            };
            let key = format!("{at}.start.{var}");
            let x = match val {
                toml::Value::Integer(x) => *x as f64,
                other => {
                    return Err(ctx.err(
                        &key,
                        format!(
                            "fmus.{name}.start.{var}: a structural parameter takes a whole number, not {other}"
                        ),
                    ))
                }
            };
            let x = structural_value(p, x)
                .map_err(|e| ctx.err(&key, format!("fmus.{name}.start.{var}: {e}")))?;
            given.push((p.value_reference, x));
        }
        for s in sizes {
            let Some(var) = s
                .name
                .split_once('.')
                .filter(|(i, _)| i == name)
                .map(|(_, v)| v)
            else {
                continue;
            };
            let Some(p) = fmu.md().structural_parameter(var) else {
                continue;
            };
            let x = structural_value(p, s.value).map_err(|e| format!("{}: {e}", s.label))?;
            given.retain(|(r, _)| *r != p.value_reference);
            given.push((p.value_reference, x));
            applied.retain(|a: &StructuralSet| (&a.instance, &a.parameter) != (name, &p.name));
            applied.push(StructuralSet {
                instance: name.clone(),
                parameter: p.name.clone(),
                value: x,
            });
        }
        if !given.is_empty() {
            fmu.resize(&given)
                .map_err(|e| ctx.err(&at, format!("fmus.{name}: {e}")))?;
        }
        let mut starts = Vec::new();
        let mut text_starts = Vec::new();
        for (var, val) in &entry.start {
            if fmu.md().structural_parameter(var).is_some() {
                continue;
            }
            let key = format!("{at}.start.{var}");
            // A whole array: `k = [1.0, 2.0, 3.0]`, as many values as it has elements.
            if let (toml::Value::Array(list), Some(a)) =
                (val, fmu.md().arrays.iter().find(|a| a.name == *var))
            {
                let elements: Vec<&ScalarVariable> = fmu
                    .md()
                    .model_variables
                    .variables
                    .iter()
                    .filter(|v| v.element.is_some_and(|e| e.0 == a.value_reference))
                    .collect();
                if list.len() != elements.len() {
                    return Err(ctx.err(
                        &key,
                        format!(
                            "fmus.{name}.start.{var}: {} values for the {} elements of {}{}",
                            list.len(),
                            elements.len(),
                            a.symbolic(),
                            sizes_text(a)
                        ),
                    ));
                }
                for (v, x) in elements.into_iter().zip(list) {
                    settable(ctx, &key, name, v)?;
                    let x = start_value(v, x)
                        .and_then(|x| within_bounds(v, x).map(|_| x))
                        .map_err(|e| ctx.err(&key, format!("fmus.{name}.start.{}: {e}", v.name)))?;
                    starts.push((v.clone(), x));
                }
                continue;
            }
            let v = fmu.md().variable(var).ok_or_else(|| {
                ctx.err(
                    &key,
                    format!("fmus.{name}.start: {}", fmu.md().no_variable(var)),
                )
            })?;

            settable(ctx, &key, name, v)?;
            if v.ty() == Type::String {
                let text = match val {
                    toml::Value::String(t) if !t.contains('\0') => t.clone(),
                    other => {
                        return Err(ctx.err(
                            &key,
                            format!(
                                "fmus.{name}.start.{var}: a String variable takes a string without NUL, not {other}"
                            ),
                        ))
                    }
                };
                text_starts.push((v.clone(), text));
                continue;
            }
            let x = start_value(v, val)
                .map_err(|e| ctx.err(&key, format!("fmus.{name}.start.{var}: {e}")))?;
            within_bounds(v, x)
                .map_err(|e| ctx.err(&key, format!("fmus.{name}.start.{var}: {e}")))?;
            starts.push((v.clone(), x));
        }
        instances.push(Instance {
            name: name.clone(),
            fmu,
            starts,
            text_starts,
        });
    }
    if instances.is_empty() {
        return Err(ctx.err(
            "fmus",
            "the scenario declares no FMU ([fmus.<name>] tables)",
        ));
    }

    Ok((instances, applied))
}

/// A structural parameter's value given as `x` (TOML, `--set`, a sweep point): a whole number
/// within the parameter's declared range and the master's array limit.
pub fn structural_value(p: &StructuralParameter, x: f64) -> Result<u64, String> {
    if !x.is_finite() || x.fract() != 0.0 {
        return Err(format!(
            "{x} is not a whole number (structural parameter {:?} sizes arrays)",
            p.name
        ));
    }
    if x < 0.0 {
        return Err(format!(
            "{x} is negative (structural parameter {:?} is a UInt64)",
            p.name
        ));
    }
    let lo = p.min.unwrap_or(0);
    let hi = p.max.unwrap_or(MAX_ELEMENTS).min(MAX_ELEMENTS);
    if x < lo as f64 || x > hi as f64 {
        return Err(format!(
            "{x} is outside the declared range [{lo}, {}] of structural parameter {:?}",
            p.max.map_or("∞".to_string(), |m| m.to_string()),
            p.name
        ));
    }
    Ok(x as u64)
}

/// `" (n = 8)"`: the structural parameters an array is sized by, for messages.
fn sizes_text(a: &crate::model_description::ArrayVariable) -> String {
    let list: Vec<String> = a
        .extents
        .iter()
        .filter_map(|e| match e {
            Extent::Parameter(_, name, n) => Some(format!("{name} = {n}")),
            Extent::Fixed(_) => None,
        })
        .collect();
    if list.is_empty() {
        String::new()
    } else {
        format!(" ({})", list.join(", "))
    }
}

fn settable(ctx: &Ctx, key: &str, name: &str, v: &ScalarVariable) -> Result<(), String> {
    if !matches!(v.causality.as_str(), "parameter" | "input")
        && !matches!(v.initial.as_deref(), Some("exact") | Some("approx"))
    {
        return Err(ctx.err(
            key,
            format!(
                "{name}.{} ({}) has no settable start value",
                v.name, v.causality
            ),
        ));
    }
    Ok(())
}

/// A start value inside the variable's declared [min, max].
pub(super) fn within_bounds(v: &ScalarVariable, x: f64) -> Result<(), String> {
    let a = v.attrs();
    if a.min.is_some_and(|lo| x < lo) || a.max.is_some_and(|hi| x > hi) {
        return Err(format!(
            "{x} is outside the declared range [{}, {}]{}",
            a.min.unwrap_or(f64::NEG_INFINITY),
            a.max.unwrap_or(f64::INFINITY),
            if v.unit().is_empty() {
                String::new()
            } else {
                format!(" {}", v.unit())
            }
        ));
    }
    Ok(())
}

fn start_value(v: &ScalarVariable, val: &toml::Value) -> Result<f64, String> {
    let x = match (v.ty(), val) {
        (Type::Real, toml::Value::Float(x)) => *x,
        (Type::Real, toml::Value::Integer(x)) => *x as f64,
        (Type::Integer | Type::Enumeration, toml::Value::Integer(x)) => {
            let (lo, hi) = v.integer_range().expect("an integer type");
            let y = *x as f64;
            if y < lo || y > hi || y as i64 != *x {
                return Err(format!(
                    "{x} does not fit its type {} (integers from {lo} to {hi})",
                    v.type_name()
                ));
            }
            y
        }
        (Type::Boolean, toml::Value::Boolean(b)) => *b as i32 as f64,
        (t, other) => return Err(format!("a {t:?} variable cannot take the value {other}")),
    };
    if !x.is_finite() {
        return Err(format!("{x} is not finite"));
    }
    Ok(x)
}
