//! SSP 1.0 (System Structure and Parameterization, Modelica Association): `drillcosim run
//! system.ssp` reads a package into the scenario form ([`read`]), `drillcosim export` writes
//! one ([`write`]). See the SSP section of `scenarios/README.md`.
//!
//! Master-only settings (communication step, algorithm, delays, constraints, output) travel
//! as an `ssc:Annotation` of type [`ANNOTATION_TYPE`] on the SystemStructureDescription:
//! one element holding scenario TOML with only the keys [`ANNOTATION_KEYS`]. Other tools ignore
//! it (the standard lets them); this master reads it back through the same scenario loader.

pub mod read;
pub mod write;
pub mod xml;

use crate::scenario::{self, Plan};
use std::path::Path;

/// The `type` of our annotation (reverse domain name notation, as SSP 1.0 asks).
pub const ANNOTATION_TYPE: &str = "com.drillcosim.scenario";
/// Namespace of the element inside it.
pub const ANNOTATION_NS: &str = "https://drillcosim.invalid/ssp/scenario/1";
/// Scenario keys the annotation may hold: what the SSD cannot say. `simulation` without
/// `start`/`stop` (ssd:DefaultExperiment), `output` without `file`.
pub const ANNOTATION_KEYS: &[&str] =
    &["simulation", "delay", "constraint", "constraints", "output"];

/// An `.ssp` package or a bare `.ssd` file (by extension).
pub fn is_ssp(path: &Path) -> bool {
    path.extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("ssp") || e.eq_ignore_ascii_case("ssd"))
}

/// Reads an SSP package (or a bare .ssd next to its resources) into a plan. `step` is the
/// communication step to use when the SSP names none (`run --step`); otherwise the
/// annotation's, else the smallest DefaultExperiment stepSize of the FMUs.
pub fn load(path: &Path, step: Option<f64>) -> Result<Plan, String> {
    load_sized(path, step, &[])
}

/// As [`load`], with values for structural parameters among `sizes` (`--set`).
pub fn load_sized(
    path: &Path,
    step: Option<f64>,
    sizes: &[scenario::SizeArg],
) -> Result<Plan, String> {
    let read = read::to_toml(path, step)?;
    // The loader unpacks the FMUs again into their own directories: `read` may go after it.
    scenario::load_from_sized(
        &read.text,
        path,
        path.parent().unwrap_or(Path::new(".")),
        false,
        sizes,
    )
    .map_err(|e| annotation_error(e, path, read.annotation.as_deref()))
}

/// A TOML error of the scenario text (lines the user never saw) comes from the annotation's
/// TOML (the rest is generated): named there, with the offending line's text.
fn annotation_error(e: String, path: &Path, at: Option<&str>) -> String {
    let prefix = format!("{}: ", path.display());
    let (Some(rest), Some(at)) = (e.strip_prefix(&prefix), at) else {
        return e;
    };
    if !rest.starts_with("TOML parse error") {
        return e;
    }
    let lines: Vec<&str> = rest.lines().collect();
    let last_snippet = lines
        .iter()
        .rposition(|l| l.trim_start().starts_with('|') || l.contains(" | "));
    let source = lines
        .iter()
        .find_map(|l| {
            l.split_once(" | ")
                .filter(|(n, _)| n.trim().parse::<usize>().is_ok())
        })
        .map(|(_, s)| format!(", at `{}`", s.trim()))
        .unwrap_or_default();
    let message = match last_snippet {
        Some(k) => lines[k + 1..].join(" "),
        None => rest.to_string(),
    };
    format!(
        "{at}: in the {ANNOTATION_TYPE} annotation{source}: {}",
        message.trim()
    )
}

/// A scenario file of either kind: SSP by extension, else TOML.
pub fn load_scenario(path: &Path, step: Option<f64>) -> Result<Plan, String> {
    load_scenario_sized(path, step, &[])
}

/// As [`load_scenario`], with values for FMI 3.0 structural parameters among `sizes` (the
/// `--set` arguments: a scenario valid only at the sizes they give resolves).
pub fn load_scenario_sized(
    path: &Path,
    step: Option<f64>,
    sizes: &[scenario::SizeArg],
) -> Result<Plan, String> {
    if is_ssp(path) {
        load_sized(path, step, sizes)
    } else {
        scenario::load_sized(path, sizes)
    }
}

/// Writes `scenario` (TOML) as the SSP package `out`.
pub fn export(scenario: &Path, out: &Path) -> Result<(), String> {
    write::export(scenario, out)
}

/// The scenario TOML an SSP reads as (for `drillcosim export --toml`-like inspection and tests).
pub fn to_scenario_text(path: &Path, step: Option<f64>) -> Result<String, String> {
    read::to_toml(path, step).map(|r| r.text)
}
