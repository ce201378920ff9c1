//! `[fmus.<name>]`: the instances, each FMU opened and its start values checked against its
//! model description.

use super::{clean, Ctx, Instance};
use crate::model_description::{ScalarVariable, Type};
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

pub(super) fn resolve(ctx: &Ctx, fmus: &toml::Table, base: &Path) -> Result<Vec<Instance>, String> {
    let mut instances = Vec::new();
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
        let fmu = Fmu::open(&fmu_path)
            .map_err(|e| ctx.err(&format!("{at}.path"), format!("fmus.{name}: {e}")))?;
        let mut starts = Vec::new();
        let mut text_starts = Vec::new();
        for (var, val) in &entry.start {
            let key = format!("{at}.start.{var}");
            let v = fmu.md().variable(var).ok_or_else(|| {
                ctx.err(
                    &key,
                    format!(
                        "fmus.{name}.start: {:?} has no variable {var:?}",
                        fmu.md().model_name
                    ),
                )
            })?;
            if !matches!(v.causality.as_str(), "parameter" | "input")
                && !matches!(v.initial.as_deref(), Some("exact") | Some("approx"))
            {
                return Err(ctx.err(
                    &key,
                    format!("{name}.{var} ({}) has no settable start value", v.causality),
                ));
            }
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

    Ok(instances)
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
            i32::try_from(*x).map_err(|_| format!("{x} does not fit an FMI Integer"))? as f64
        }
        (Type::Boolean, toml::Value::Boolean(b)) => *b as i32 as f64,
        (t, other) => return Err(format!("a {t:?} variable cannot take the value {other}")),
    };
    if !x.is_finite() {
        return Err(format!("{x} is not finite"));
    }
    Ok(x)
}
