//! Scenario files (TOML, see `scenarios/README.md`): parsed with serde, then resolved against
//! the FMUs' model descriptions into a [`Plan`]: the instances and the FMI-free coupled system
//! of [`crate::coupling`]. One module per section; every error names the file, the line where
//! it can be found, and the instance/variable at fault.

mod connections;
mod constraints;
mod delays;
mod fmus;
mod output;
mod simulation;

pub use delays::parse_product;
pub use fmus::structural_value;
use fmus::within_bounds;

use crate::coupling::{
    gauss_seidel_order, Connection, Constraint, Delay, Elements, Recorded, Simulation,
};
use crate::model_description::{ScalarVariable, Type};
use crate::slave::Fmu;
use serde::Deserialize;
use std::path::{Path, PathBuf};

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct File {
    #[serde(default)]
    description: String,
    #[serde(default)]
    connections: Vec<String>,
    #[serde(default, rename = "connection")]
    connection_tables: Vec<connections::ConnectionTable>,
    #[serde(default, rename = "delay")]
    delays: Vec<delays::DelayTable>,
    #[serde(default)]
    constraints: Vec<String>,
    #[serde(default, rename = "constraint")]
    constraint_tables: Vec<constraints::ConstraintTable>,
    simulation: simulation::Table,
    fmus: toml::Table,
    #[serde(default)]
    output: output::Output,
}

/// One FMU instance of the plan.
pub struct Instance {
    pub name: String,
    pub fmu: Fmu,
    pub starts: Vec<(ScalarVariable, f64)>,
    /// Start values of String variables.
    pub text_starts: Vec<(ScalarVariable, String)>,
}

/// A start value set on top of the scenario's (a sweep's parameter point).
#[derive(Clone, Debug)]
pub struct Override {
    pub instance: usize,
    pub variable: ScalarVariable,
    pub value: f64,
    /// A String variable's value (`value` is NaN then).
    pub text: Option<String>,
}

/// An FMI 3.0 structural parameter given a value on top of the scenario's (`--set`, a sweep
/// point): the plan is resolved again with it ([`Plan::resized`]).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct StructuralSet {
    pub instance: String,
    pub parameter: String,
    pub value: u64,
}

/// A value that may be for a structural parameter, given before the plan is resolved
/// (`--set a.n=8`): applied where `name` is one (else left to the start-value overrides), so
/// that a scenario valid only at that size resolves. `label` names it in messages.
#[derive(Clone, Debug)]
pub struct SizeArg {
    pub name: String,
    pub value: f64,
    pub label: String,
}

impl SizeArg {
    /// The numeric `--set` arguments, as candidates.
    pub fn from_cli(kvs: &[String]) -> Vec<SizeArg> {
        kvs.iter()
            .filter_map(|kv| {
                let (k, v) = kv.split_once('=')?;
                Some(SizeArg {
                    name: k.trim().to_string(),
                    value: v.trim().parse().ok()?,
                    label: format!("--set {kv}"),
                })
            })
            .collect()
    }
}

pub struct Plan {
    pub source: PathBuf,
    pub description: String,
    pub sim: Simulation,
    pub instances: Vec<Instance>,
    pub connections: Vec<Connection>,
    pub delays: Vec<Delay>,
    pub constraints: Vec<Constraint>,
    /// Gauss–Seidel order of the instances (indices).
    pub order: Vec<usize>,
    pub recorded: Vec<Recorded>,
    pub output_file: PathBuf,
    pub every: usize,
    /// What the plan was resolved from, to resolve it again with other structural parameters.
    text: String,
    base: PathBuf,
    cite: bool,
    /// The structural parameters given on top of the scenario's.
    pub sizes: Vec<StructuralSet>,
}

impl Plan {
    /// The coupling elements, for the algorithms.
    pub fn elements(&self) -> Elements<'_> {
        Elements {
            connections: &self.connections,
            delays: &self.delays,
            constraints: &self.constraints,
            recorded: &self.recorded,
            order: &self.order,
        }
    }

    /// The plan with FMI 3.0 structural parameters `sizes` on top of those given so far: every
    /// array they size, and with it the connections, recorded columns and start values that
    /// name its elements, resolved again (the FMUs are not unpacked again). Taken before the
    /// other overrides, which may name elements that exist only at the new size.
    pub fn resized(&self, sizes: &[StructuralSet]) -> Result<Plan, String> {
        let mut all = self.sizes.clone();
        for s in sizes {
            all.retain(|o| (&o.instance, &o.parameter) != (&s.instance, &s.parameter));
            all.push(s.clone());
        }
        let reuse: Vec<(String, Fmu)> = self
            .instances
            .iter()
            .map(|i| (i.name.clone(), i.fmu.share()))
            .collect();
        let args: Vec<SizeArg> = all
            .iter()
            .map(|s| SizeArg {
                name: format!("{}.{}", s.instance, s.parameter),
                value: s.value as f64,
                label: format!("{}.{}", s.instance, s.parameter),
            })
            .collect();
        let mut plan = resolve_text(
            &self.text,
            &self.source,
            &self.base,
            self.cite,
            &reuse,
            &args,
        )?;
        plan.sim = self.sim;
        Ok(plan)
    }

    /// `instance.parameter = value` for an FMI 3.0 structural parameter: `None` when `name` is
    /// not one, else the checked value (a whole number in the parameter's range).
    pub fn structural_set(&self, name: &str, value: f64) -> Result<Option<StructuralSet>, String> {
        let Some((inst, var)) = name.split_once('.') else {
            return Ok(None);
        };
        let Some(i) = self.instances.iter().find(|x| x.name == inst) else {
            return Ok(None);
        };
        let Some(p) = i.fmu.md().structural_parameter(var) else {
            return Ok(None);
        };
        let value = fmus::structural_value(p, value).map_err(|e| format!("{name}: {e}"))?;
        Ok(Some(StructuralSet {
            instance: inst.to_string(),
            parameter: var.to_string(),
            value,
        }))
    }

    /// `--set` arguments: structural parameters first (the plan resized with them), then the
    /// start values, resolved against the resized plan. Errors name the argument.
    pub fn with_cli_sets(self, kvs: &[String]) -> Result<(Plan, Vec<Override>), String> {
        let mut sizes = Vec::new();
        let mut rest = Vec::new();
        for kv in kvs {
            let (k, v) = kv
                .split_once('=')
                .ok_or_else(|| format!("--set {kv}: expected instance.variable=value"))?;
            if !self.is_structural(k.trim()) {
                rest.push(kv);
                continue;
            }
            let x: f64 = v
                .trim()
                .parse()
                .map_err(|_| format!("--set {kv}: {v:?} is not a number"))?;
            let s = self
                .structural_set(k.trim(), x)
                .map_err(|e| format!("--set {kv}: {e}"))?;
            // Applied already when the plan was loaded with these arguments.
            sizes.extend(s.filter(|s| !self.sizes.contains(s)));
        }
        let plan = if sizes.is_empty() {
            self
        } else {
            self.resized(&sizes)?
        };
        let overrides = rest
            .iter()
            .map(|kv| plan.parse_set(kv))
            .collect::<Result<Vec<_>, String>>()?;
        Ok((plan, overrides))
    }

    /// Whether `instance.variable` names an FMI 3.0 structural parameter.
    pub fn is_structural(&self, name: &str) -> bool {
        name.split_once('.').is_some_and(|(inst, var)| {
            self.instances
                .iter()
                .any(|x| x.name == inst && x.fmu.md().structural_parameter(var).is_some())
        })
    }

    /// Resolves `instance.variable = value` as a start-value override, checked like the
    /// scenario's own `[fmus.<name>.start]` entries.
    pub fn override_start(&self, name: &str, value: f64) -> Result<Override, String> {
        if self.is_structural(name) {
            return Err(format!(
                "{name} is a structural parameter: it sizes arrays, so it is given before \
                 the scenario is resolved (in [fmus.<name>.start], --set, Python's set= or as a \
                 sweep's parameter), not drawn or carried as a start value"
            ));
        }
        let (instance, v) = self.settable(name)?;
        if v.ty() == Type::String {
            return Err(format!(
                "{name} is a String: give text (--set {name}=text), not a number"
            ));
        }
        if v.ty() == Type::Boolean && value != 0.0 && value != 1.0 {
            return Err(format!("{name} is a Boolean: give 0 or 1, not {value}"));
        }
        if v.ty() != Type::Real && value.fract() != 0.0 {
            return Err(format!(
                "{name} is a {:?}: {value} is not an integer",
                v.ty()
            ));
        }
        if !value.is_finite() {
            return Err(format!("{name} = {value} is not finite"));
        }
        if let Some((lo, hi)) = v.integer_range() {
            if value < lo || value > hi {
                return Err(format!(
                    "{name} = {value} does not fit its type {} (integers from {lo} to {hi})",
                    v.type_name()
                ));
            }
        }
        within_bounds(v, value).map_err(|e| format!("{name}: {e}"))?;
        Ok(Override {
            instance,
            variable: v.clone(),
            value,
            text: None,
        })
    }

    /// Resolves `instance.variable = text` for a String variable.
    pub fn override_text(&self, name: &str, text: &str) -> Result<Override, String> {
        let (instance, v) = self.settable(name)?;
        if v.ty() != Type::String {
            return Err(format!("{name} is a {:?}, not a String", v.ty()));
        }
        if text.contains('\0') {
            return Err(format!("{name}: the text contains NUL"));
        }
        Ok(Override {
            instance,
            variable: v.clone(),
            value: f64::NAN,
            text: Some(text.to_string()),
        })
    }

    /// `--set instance.variable=value`: a number, or text for a String variable.
    pub fn parse_set(&self, kv: &str) -> Result<Override, String> {
        let (k, v) = kv
            .split_once('=')
            .ok_or_else(|| format!("--set {kv}: expected instance.variable=value"))?;
        let name = k.trim();
        if self.settable(name)?.1.ty() == Type::String {
            return self.override_text(name, v);
        }
        let x: f64 = v
            .trim()
            .parse()
            .map_err(|_| format!("--set {kv}: {v:?} is not a number"))?;
        self.override_start(name, x)
    }

    /// The instance and variable `name` names, if it has a settable start value.
    fn settable(&self, name: &str) -> Result<(usize, &ScalarVariable), String> {
        let (inst, var) = name
            .split_once('.')
            .ok_or_else(|| format!("{name:?} must be \"instance.variable\""))?;
        let instance = self
            .instances
            .iter()
            .position(|x| x.name == inst)
            .ok_or_else(|| format!("{name}: no instance named {inst:?}"))?;
        let md = self.instances[instance].fmu.md();
        let v = md
            .variable(var)
            .ok_or_else(|| format!("{name}: {}", md.no_variable(var)))?;
        if !matches!(v.causality.as_str(), "parameter" | "input")
            && !matches!(v.initial.as_deref(), Some("exact") | Some("approx"))
        {
            return Err(format!(
                "{name} ({}) has no settable start value",
                v.causality
            ));
        }
        Ok((instance, v))
    }

    /// Instance `i`'s variable of type `ty` with value reference `vr`.
    pub fn variable_of(&self, i: usize, vr: u32, ty: Type) -> Option<&ScalarVariable> {
        self.instances[i]
            .fmu
            .md()
            .model_variables
            .variables
            .iter()
            .find(|v| v.value_reference == vr && v.ty() == ty)
    }

    /// `instance.variable` of a Real value reference, for messages.
    pub fn variable_name(&self, i: usize, vr: u32) -> String {
        let var = self.variable_of(i, vr, Type::Real);
        format!(
            "{}.{}",
            self.instances[i].name,
            var.map_or("?", |v| v.name.as_str())
        )
    }

    pub fn steps(&self) -> usize {
        ((self.sim.stop - self.sim.start) / self.sim.step).round() as usize
    }
}

/// `a/b/../c` → `a/c`: paths relative to the scenario read as a user would write them.
fn clean(p: &Path) -> PathBuf {
    let mut out = PathBuf::new();
    for c in p.components() {
        match c {
            std::path::Component::CurDir => {}
            std::path::Component::ParentDir
                if matches!(
                    out.components().next_back(),
                    Some(std::path::Component::Normal(_))
                ) =>
            {
                out.pop();
            }
            other => out.push(other),
        }
    }
    out
}

/// Longest run a scenario may ask for: beyond it a typo (`step = 5e-324`), not a study.
pub const MAX_STEPS: f64 = 1e9;
/// Most coupling iterations per step: more never converges where fewer did not.
pub const MAX_ITERATIONS: usize = 1000;

struct Ctx<'a> {
    path: &'a Path,
    lines: crate::toml_lines::TomlLines,
    /// Messages cite lines of the text (false for a text generated from another format, whose
    /// lines the user never saw).
    cite: bool,
}

impl Ctx<'_> {
    /// `file:line: msg`, the line of the key or array item at `at` (a dotted path such as
    /// `simulation.step` or `connections.2`); a path the file lacks (a default) falls back to
    /// its nearest enclosing table.
    fn err(&self, at: &str, msg: impl std::fmt::Display) -> String {
        let mut p = at;
        loop {
            if let Some(l) = self.lines.key(p).filter(|_| self.cite) {
                return format!("{}:{l}: {msg}", self.path.display());
            }
            match p.rsplit_once('.') {
                Some((parent, _)) => p = parent,
                None => return format!("{}: {msg}", self.path.display()),
            }
        }
    }
}

/// Reads, parses and resolves a scenario (opening every FMU it names).
pub fn load(path: &Path) -> Result<Plan, String> {
    crate::fmu_file::check_regular_file(path)?;
    let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
    load_from(&text, path, path.parent().unwrap_or(Path::new(".")), true)
}

/// Resolves scenario `text` that does not come from a TOML file of its own (an SSP package,
/// [`crate::ssp`]): `path` names it in messages (with the text's lines if `cite_lines`) and
/// gives the default output name; relative paths are relative to `base`.
pub fn load_from(text: &str, path: &Path, base: &Path, cite_lines: bool) -> Result<Plan, String> {
    resolve_text(text, path, base, cite_lines, &[], &[])
}

/// As [`load_from`], with values for structural parameters among `sizes` (see [`SizeArg`]).
pub fn load_from_sized(
    text: &str,
    path: &Path,
    base: &Path,
    cite_lines: bool,
    sizes: &[SizeArg],
) -> Result<Plan, String> {
    resolve_text(text, path, base, cite_lines, &[], sizes)
}

/// As [`load`], with values for structural parameters among `sizes` (see [`SizeArg`]).
pub fn load_sized(path: &Path, sizes: &[SizeArg]) -> Result<Plan, String> {
    crate::fmu_file::check_regular_file(path)?;
    let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
    load_from_sized(
        &text,
        path,
        path.parent().unwrap_or(Path::new(".")),
        true,
        sizes,
    )
}

fn resolve_text(
    text: &str,
    path: &Path,
    base: &Path,
    cite_lines: bool,
    reuse: &[(String, Fmu)],
    sizes: &[SizeArg],
) -> Result<Plan, String> {
    let file: File = toml::from_str(text).map_err(|e| format!("{}: {e}", path.display()))?;
    let ctx = Ctx {
        path,
        lines: crate::toml_lines::TomlLines::new(text),
        cite: cite_lines,
    };
    let sim = simulation::resolve(&ctx, &file.simulation)?;
    let (instances, sizes) = fmus::resolve(&ctx, &file.fmus, base, reuse, sizes)?;
    let connections =
        connections::resolve_all(&ctx, &instances, &file.connections, &file.connection_tables)?;
    let mut driven = Driven::new(&connections);
    let delays = delays::resolve_all(&ctx, &instances, &file.delays, &mut driven)?;
    let constraints = constraints::resolve_all(
        &ctx,
        &instances,
        &file.constraints,
        &file.constraint_tables,
        &mut driven,
    )?;
    // Iterative, Newton and constraint couplings roll FMUs back: they must support FMU state.
    if sim.method.rolls_back() || !constraints.is_empty() {
        for inst in &instances {
            let cs = inst.fmu.md().co_simulation.as_ref();
            if !cs.is_some_and(|c| c.can_get_and_set_fmu_state) {
                return Err(ctx.err(
                    &format!("fmus.{}", inst.name),
                    format!(
                        "fmus.{}: {:?} cannot save and restore its state (canGetAndSetFMUstate), which iterative coupling and constraints need",
                        inst.name,
                        inst.fmu.md().model_name
                    ),
                ));
            }
        }
    }
    let (recorded, output_file, every) =
        output::resolve_all(&ctx, &instances, &file.output, path, base)?;
    // The constraint group (multiplier and term units) is stepped as one: one node in the order.
    let mut group: Vec<usize> = constraints
        .iter()
        .flat_map(|k| {
            k.multipliers
                .iter()
                .map(|m| m.1)
                .chain(k.terms.iter().map(|t| t.1))
        })
        .collect();
    group.sort_unstable();
    group.dedup();
    let order = gauss_seidel_order(instances.len(), &connections, &group);
    Ok(Plan {
        source: path.to_path_buf(),
        description: file.description,
        sim,
        instances,
        connections,
        delays,
        constraints,
        order,
        recorded,
        output_file,
        every,
        text: text.to_string(),
        base: base.to_path_buf(),
        cite: cite_lines,
        sizes,
    })
}

/// The inputs driven so far, by what: an input takes one source. Delays and multipliers drive
/// Real inputs only.
struct Driven(Vec<((usize, u32), String)>);

impl Driven {
    fn new(connections: &[Connection]) -> Self {
        Driven(
            connections
                .iter()
                .filter(|c| c.types.1 == Type::Real)
                .map(|c| (c.to, c.label.clone()))
                .collect(),
        )
    }

    fn drive(
        &mut self,
        ctx: &Ctx,
        key: (usize, u32),
        label: &str,
        near: &str,
    ) -> Result<(), String> {
        if let Some((_, other)) = self.0.iter().find(|(k, _)| *k == key) {
            return Err(ctx.err(
                near,
                format!("{label}: the input is already driven by {other}"),
            ));
        }
        self.0.push((key, label.to_string()));
        Ok(())
    }
}

fn variable(instances: &[Instance], i: usize, v: usize) -> &ScalarVariable {
    &instances[i].fmu.md().model_variables.variables[v]
}

/// The value reference of the derivative of variable `v` (the variable whose `derivative`
/// attribute points at it), if the FMU declares one.
fn rate_of(instances: &[Instance], i: usize, v: usize) -> Option<u32> {
    let vars = &instances[i].fmu.md().model_variables.variables;
    let index = v as u32 + 1;
    vars.iter()
        .find(|w| w.real.as_ref().and_then(|r| r.derivative) == Some(index))
        .map(|w| w.value_reference)
}

/// `"instance.variable"` → (instance index, variable index).
fn resolve(
    ctx: &Ctx,
    instances: &[Instance],
    full: &str,
    near: &str,
) -> Result<(usize, usize), String> {
    let (inst, var) = full
        .split_once('.')
        .ok_or_else(|| ctx.err(near, format!("{full:?} must be \"instance.variable\"")))?;
    let i = instances
        .iter()
        .position(|x| x.name == inst)
        .ok_or_else(|| ctx.err(near, format!("{full}: no instance named {inst:?}")))?;
    let vars = &instances[i].fmu.md().model_variables.variables;
    let v = vars.iter().position(|v| v.name == var).ok_or_else(|| {
        ctx.err(
            near,
            format!("{full}: {}", instances[i].fmu.md().no_variable(var)),
        )
    })?;
    Ok((i, v))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn arrows_parse_and_errors_name_the_line() {
        assert_eq!(
            connections::parse_arrow(" a.x ->b.u ").unwrap(),
            ("a.x".into(), "b.u".into())
        );
        assert!(connections::parse_arrow("a.x => b.u").is_err());
        // The line of the key, not of a comment that mentions it; a missing key falls back to
        // its table.
        let text =
            "# connections = [] was here\nx = 1\n\nconnections = [\"a.y -> b.u\"]\n[output]\n";
        let ctx = Ctx {
            path: Path::new("s.toml"),
            lines: crate::toml_lines::TomlLines::new(text),
            cite: true,
        };
        assert_eq!(ctx.err("connections.0", "bad"), "s.toml:4: bad");
        assert_eq!(ctx.err("output.every", "bad"), "s.toml:5: bad");
        assert_eq!(ctx.err("simulation.step", "bad"), "s.toml: bad");
    }
}
