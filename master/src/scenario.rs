//! Scenario files (TOML, see `scenarios/README.md`): parsed with serde, then resolved against
//! the FMUs' model descriptions into a [`Plan`] the algorithms run. Every error names the file,
//! the line where it can be found, and the instance/variable at fault.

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
    connection_tables: Vec<ConnectionTable>,
    #[serde(default, rename = "delay")]
    delays: Vec<DelayTable>,
    #[serde(default)]
    constraints: Vec<String>,
    #[serde(default, rename = "constraint")]
    constraint_tables: Vec<ConstraintTable>,
    simulation: Simulation,
    fmus: toml::Table,
    #[serde(default)]
    output: Output,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct ConnectionTable {
    from: String,
    to: String,
    gain: Option<f64>,
    #[serde(default)]
    offset: f64,
}

/// `[[delay]]`: `to = gain · from(t*) + offset`, t* = t − time, or the latest past time at
/// which `angle` was angle(t) − delta (`rule = "latest"`), or the extremum of `from` over every
/// earlier pass at angle(t) modulo delta (`rule = "extremum"`, `extremum = "max"|"min"`).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct DelayTable {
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

/// `[[constraint]]`: `expression = 0` enforced through the multiplier inputs.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct ConstraintTable {
    expression: String,
    multiplier: Vec<String>,
    tolerance: Option<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct FmuEntry {
    path: PathBuf,
    #[serde(default)]
    start: toml::Table,
}

#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Algorithm {
    #[default]
    GaussSeidel,
    Jacobi,
}

#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Extrapolation {
    #[default]
    Zoh,
    Foh,
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Simulation {
    #[serde(default)]
    pub start: f64,
    pub stop: f64,
    pub step: f64,
    #[serde(default)]
    pub algorithm: Algorithm,
    #[serde(default)]
    pub extrapolation: Extrapolation,
    #[serde(default = "one")]
    pub iterations: usize,
    #[serde(default = "tolerance")]
    pub tolerance: f64,
    /// How iterations solve the coupling: fixed-point sweeps, or Newton on the coupled inputs.
    #[serde(default)]
    pub iteration: Iteration,
}

/// The iterative coupling's method (with `iterations` > 1).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Iteration {
    /// Jacobi sweeps until the coupled outputs stop changing: contracts only when the loop gain
    /// over a step is below 1 (not for stiff couplings).
    #[default]
    FixedPoint,
    /// Newton–Broyden on the coupled inputs' end-of-step values (interface Jacobian by finite
    /// differences with rollback, then rank-one updates): stable for stiff couplings.
    Newton,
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
fn tolerance() -> f64 {
    1e-8
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Output {
    file: Option<PathBuf>,
    #[serde(default = "one")]
    every: usize,
    variables: Option<Vec<String>>,
}

/// One FMU instance of the plan.
pub struct Instance {
    pub name: String,
    pub fmu: Fmu,
    pub starts: Vec<(ScalarVariable, f64)>,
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

/// A start value set on top of the scenario's (a sweep's parameter point).
#[derive(Clone, Debug)]
pub struct Override {
    pub instance: usize,
    pub variable: ScalarVariable,
    pub value: f64,
}

/// A recorded variable.
#[derive(Clone, Debug)]
pub struct Recorded {
    pub instance: usize,
    pub vr: u32,
    pub ty: Type,
    pub header: String,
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
}

impl Plan {
    /// The coupling elements, for the algorithms.
    pub fn elements(&self) -> crate::algorithm::Elements<'_> {
        crate::algorithm::Elements {
            connections: &self.connections,
            delays: &self.delays,
            constraints: &self.constraints,
            recorded: &self.recorded,
            order: &self.order,
        }
    }

    /// Resolves `instance.variable = value` as a start-value override, checked like the
    /// scenario's own `[fmus.<name>.start]` entries.
    pub fn override_start(&self, name: &str, value: f64) -> Result<Override, String> {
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
            .ok_or_else(|| format!("{name}: {:?} has no variable {var:?}", md.model_name))?;
        if !matches!(v.causality.as_str(), "parameter" | "input")
            && !matches!(v.initial.as_deref(), Some("exact") | Some("approx"))
        {
            return Err(format!(
                "{name} ({}) has no settable start value",
                v.causality
            ));
        }
        if v.ty() == Type::String {
            return Err(format!(
                "{name} is a String: only numbers can be set this way"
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
        if v.ty() != Type::Real && value.abs() > i32::MAX as f64 {
            return Err(format!("{name} = {value} does not fit an FMI Integer"));
        }
        within_bounds(v, value).map_err(|e| format!("{name}: {e}"))?;
        Ok(Override {
            instance,
            variable: v.clone(),
            value,
        })
    }

    /// `instance.variable` of a Real value reference, for messages.
    pub fn variable_name(&self, i: usize, vr: u32) -> String {
        let inst = &self.instances[i];
        let var = inst
            .fmu
            .md()
            .model_variables
            .variables
            .iter()
            .find(|v| v.value_reference == vr && v.ty() == Type::Real);
        format!("{}.{}", inst.name, var.map_or("?", |v| v.name.as_str()))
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
    let file: File = toml::from_str(text).map_err(|e| format!("{}: {e}", path.display()))?;
    let ctx = Ctx {
        path,
        lines: crate::toml_lines::TomlLines::new(text),
        cite: cite_lines,
    };
    check_simulation(&ctx, &file.simulation)?;

    let mut instances = Vec::new();
    for (name, value) in &file.fmus {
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
            let x = start_value(v, val)
                .map_err(|e| ctx.err(&key, format!("fmus.{name}.start.{var}: {e}")))?;
            if !matches!(v.causality.as_str(), "parameter" | "input")
                && !matches!(v.initial.as_deref(), Some("exact") | Some("approx"))
            {
                return Err(ctx.err(
                    &key,
                    format!("{name}.{var} ({}) has no settable start value", v.causality),
                ));
            }
            within_bounds(v, x)
                .map_err(|e| ctx.err(&key, format!("fmus.{name}.start.{var}: {e}")))?;
            starts.push((v.clone(), x));
        }
        instances.push(Instance {
            name: name.clone(),
            fmu,
            starts,
        });
    }
    if instances.is_empty() {
        return Err(ctx.err(
            "fmus",
            "the scenario declares no FMU ([fmus.<name>] tables)",
        ));
    }

    let mut connections = Vec::new();
    // (from, to, gain, offset, where from is written, where to is written)
    let mut specs = Vec::new();
    for (k, c) in file.connections.iter().enumerate() {
        let at = format!("connections.{k}");
        let (f, t) = parse_arrow(c).map_err(|e| ctx.err(&at, e))?;
        specs.push((f, t, None, 0.0, at.clone(), at));
    }
    for (k, c) in file.connection_tables.iter().enumerate() {
        let (f, t) = (c.from.clone(), c.to.clone());
        specs.push((
            f,
            t,
            c.gain,
            c.offset,
            format!("connection.{k}.from"),
            format!("connection.{k}.to"),
        ));
    }
    for (from, to, gain, offset, from_at, to_at) in specs {
        let label = format!("{from} -> {to}");
        let (fi, fv) = resolve(&ctx, &instances, &from, &from_at)?;
        let (ti, tv) = resolve(&ctx, &instances, &to, &to_at)?;
        let fvar = &instances[fi].fmu.md().model_variables.variables[fv];
        let tvar = &instances[ti].fmu.md().model_variables.variables[tv];
        if !matches!(fvar.causality.as_str(), "output") {
            return Err(ctx.err(
                &from_at,
                format!("{label}: {from} is a {}, not an output", fvar.causality),
            ));
        }
        if tvar.causality != "input" {
            return Err(ctx.err(
                &to_at,
                format!("{label}: {to} is a {}, not an input", tvar.causality),
            ));
        }
        let types = (fvar.ty(), tvar.ty());
        let discrete = |t: Type| matches!(t, Type::Integer | Type::Boolean | Type::Enumeration);
        if types.0 == Type::String || types.1 == Type::String {
            return Err(ctx.err(
                &to_at,
                format!("{label}: String variables cannot be connected by this master"),
            ));
        }
        if types.0 != types.1 && !(discrete(types.0) && types.1 == Type::Real) {
            return Err(ctx.err(
                &to_at,
                format!(
                    "{label}: type mismatch ({:?} -> {:?}); connect equal types, or an Integer, \
                     Boolean or Enumeration output to a Real input",
                    types.0, types.1
                ),
            ));
        }
        if types.1 != Type::Real && (gain.is_some_and(|g| g != 1.0) || offset != 0.0) {
            return Err(ctx.err(
                &to_at,
                format!(
                    "{label}: a {:?} input takes its source's value as it is (no gain or offset)",
                    types.1
                ),
            ));
        }
        if gain.is_none() && fvar.unit() != tvar.unit() {
            return Err(ctx.err(
                &to_at,
                format!("{label}: unit mismatch ({:?} -> {:?}); give an explicit conversion with a [[connection]] gain", fvar.unit(), tvar.unit()),
            ));
        }
        let (gain, offset) = (gain.unwrap_or(1.0), offset);
        if !gain.is_finite() || !offset.is_finite() {
            return Err(ctx.err(&to_at, format!("{label}: gain and offset must be finite")));
        }
        let to_key = (ti, tvar.value_reference);
        if let Some(other) = connections
            .iter()
            .find(|c: &&Connection| c.to == to_key && c.types.1 == types.1)
        {
            return Err(ctx.err(
                &to_at,
                format!("{to} is driven twice: by {} and by {from}", other.label),
            ));
        }
        connections.push(Connection {
            from: (fi, fvar.value_reference),
            to: to_key,
            types,
            gain,
            offset,
            label,
        });
    }

    // Inputs driven so far; delays and multipliers drive Real inputs only.
    let mut driven: Vec<((usize, u32), String)> = connections
        .iter()
        .filter(|c| c.types.1 == Type::Real)
        .map(|c| (c.to, c.label.clone()))
        .collect();
    let mut drive = |key: (usize, u32), label: &str, near: &str| -> Result<(), String> {
        if let Some((_, other)) = driven.iter().find(|(k, _)| *k == key) {
            return Err(ctx.err(
                near,
                format!("{label}: the input is already driven by {other}"),
            ));
        }
        driven.push((key, label.to_string()));
        Ok(())
    };

    let mut delays = Vec::new();
    for (k, d) in file.delays.iter().enumerate() {
        let at = |key: &str| format!("delay.{k}.{key}");
        let label = format!("delay {} -> {}", d.from, d.to);
        let (fi, fv) = resolve(&ctx, &instances, &d.from, &at("from"))?;
        let (ti, tv) = resolve(&ctx, &instances, &d.to, &at("to"))?;
        let fvar = variable(&instances, fi, fv);
        let tvar = variable(&instances, ti, tv);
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
                    let (i, v) = resolve(&ctx, &instances, &name, &at(key))?;
                    let var = variable(&instances, i, v);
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
                let (ai, av) = resolve(&ctx, &instances, a, &at("angle"))?;
                let avar = variable(&instances, ai, av);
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
                DelayKind::Angle { var: (ai, avar.value_reference), rate: rate_of(&instances, ai, av), delta, reach, rule }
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
        drive((ti, tvar.value_reference), &label, &at("to"))?;
        delays.push(Delay {
            from: (fi, fvar.value_reference),
            from_rate: rate_of(&instances, fi, fv),
            to: (ti, tvar.value_reference),
            kind,
            gain: d.gain,
            offset: d.offset,
            label,
            params,
        });
    }

    let mut constraints = Vec::new();
    // (expression, multipliers, tolerance, where the expression and each multiplier are written)
    let mut specs = Vec::new();
    for (k, l) in file.constraints.iter().enumerate() {
        let at = format!("constraints.{k}");
        let (e, m, tol) = parse_constraint_line(l).map_err(|e| ctx.err(&at, e))?;
        let m_at = vec![at.clone(); m.len()];
        specs.push((e, m, tol, at, m_at));
    }
    for (k, t) in file.constraint_tables.iter().enumerate() {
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
                let (i, v) = resolve(&ctx, &instances, name, &expr_at)?;
                let var = variable(&instances, i, v);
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
                    let var = variable(&instances, i, v);
                    resolved.push((c, i, var.value_reference, rate_of(&instances, i, v)));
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
            let (i, v) = resolve(&ctx, &instances, &name, m_at)?;
            let var = variable(&instances, i, v);
            if var.ty() != Type::Real || var.causality != "input" {
                return Err(ctx.err(
                    m_at,
                    format!("{label}: multiplier {name} must be a Real input"),
                ));
            }
            drive((i, var.value_reference), &label, m_at)?;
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

    // Iterative, Newton and constraint couplings roll FMUs back: they must support FMU state.
    let rollback = file.simulation.iterations > 1 || !constraints.is_empty();
    if rollback {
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

    let recorded = match &file.output.variables {
        Some(list) => list
            .iter()
            .enumerate()
            .map(|(k, full)| {
                let at = format!("output.variables.{k}");
                let (i, v) = resolve(&ctx, &instances, full, &at)?;
                let var = &instances[i].fmu.md().model_variables.variables[v];
                if var.ty() == Type::String {
                    return Err(ctx.err(
                        &at,
                        format!("output.variables: {full} is a String, which cannot be recorded"),
                    ));
                }
                Ok(recorded(&instances[i].name, i, var))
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
                    .filter(|v| v.causality == "output" && v.ty() != Type::String)
                    .map(move |v| recorded(&inst.name, i, v))
            })
            .collect(),
    };
    if file.output.every == 0 {
        return Err(ctx.err("output.every", "output.every must be ≥ 1"));
    }
    let stem = path
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or("run".into());
    let output_file = match &file.output.file {
        Some(f) => clean(&base.join(f)),
        None => PathBuf::from("results").join(format!("{stem}.csv")),
    };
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
        sim: file.simulation,
        instances,
        connections,
        delays,
        constraints,
        order,
        recorded,
        output_file,
        every: file.output.every,
    })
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

fn recorded(instance: &str, i: usize, v: &ScalarVariable) -> Recorded {
    let unit = if v.unit().is_empty() { "1" } else { v.unit() };
    Recorded {
        instance: i,
        vr: v.value_reference,
        ty: v.ty(),
        header: format!("{instance}.{} [{unit}]", v.name),
    }
}

fn check_simulation(ctx: &Ctx, s: &Simulation) -> Result<(), String> {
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
    Ok(())
}

/// `"a.x -> b.u"` → ("a.x", "b.u").
fn parse_arrow(s: &str) -> Result<(String, String), String> {
    let (a, b) = s.split_once("->").ok_or_else(|| {
        format!("connection {s:?} is not of the form \"instance.output -> instance.input\"")
    })?;
    Ok((a.trim().to_string(), b.trim().to_string()))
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
            format!(
                "{full}: {:?} has no variable {var:?}",
                instances[i].fmu.md().model_name
            ),
        )
    })?;
    Ok((i, v))
}

/// A start value inside the variable's declared [min, max].
fn within_bounds(v: &ScalarVariable, x: f64) -> Result<(), String> {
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

    #[test]
    fn arrows_parse_and_errors_name_the_line() {
        assert_eq!(
            parse_arrow(" a.x ->b.u ").unwrap(),
            ("a.x".into(), "b.u".into())
        );
        assert!(parse_arrow("a.x => b.u").is_err());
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
