//! `[output]`: what is recorded, how often, and where.

use super::{clean, resolve, Ctx, Instance};
use crate::coupling::Recorded;
use crate::model_description::ScalarVariable;
use serde::Deserialize;
use std::path::{Path, PathBuf};

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct Output {
    file: Option<PathBuf>,
    #[serde(default = "one")]
    every: usize,
    variables: Option<Vec<String>>,
}

impl Default for Output {
    fn default() -> Self {
        Output {
            file: None,
            every: 1,
            variables: None,
        }
    }
}

fn one() -> usize {
    1
}

/// The recorded variables, the results file and the recording interval.
pub(super) fn resolve_all(
    ctx: &Ctx,
    instances: &[Instance],
    out: &Output,
    path: &Path,
    base: &Path,
) -> Result<(Vec<Recorded>, PathBuf, usize), String> {
    let recorded = match &out.variables {
        Some(list) => list
            .iter()
            .enumerate()
            .map(|(k, full)| {
                let at = format!("output.variables.{k}");
                let (i, v) = resolve(ctx, instances, full, &at)?;
                let var = &instances[i].fmu.md().model_variables.variables[v];
                Ok::<_, String>(recorded(&instances[i].name, i, var))
            })
            .collect::<Result<Vec<_>, _>>()?,
        None => instances
            .iter()
            .enumerate()
            .flat_map(|(i, inst)| {
                inst.fmu
                    .md()
                    .model_variables
                    .variables
                    .iter()
                    .filter(|v| v.causality == "output")
                    .map(move |v| recorded(&inst.name, i, v))
            })
            .collect(),
    };
    if out.every == 0 {
        return Err(ctx.err("output.every", "output.every must be ≥ 1"));
    }
    let stem = path
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or("run".into());
    let output_file = match &out.file {
        Some(f) => clean(&base.join(f)),
        None => PathBuf::from("results").join(format!("{stem}.csv")),
    };
    Ok((recorded, output_file, out.every))
}

fn recorded(instance: &str, i: usize, v: &ScalarVariable) -> Recorded {
    let unit = if v.unit().is_empty() { "1" } else { v.unit() };
    Recorded {
        instance: i,
        vr: v.value_reference,
        ty: v.ty(),
        header: format!("{instance}.{} [{unit}]", v.name),
    }
}
