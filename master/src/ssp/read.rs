//! Reading an SSP 1.0 package (or a bare .ssd) into scenario TOML, which
//! [`crate::scenario::load_from`] then resolves like any scenario file: every check of the
//! scenario format (variables, causalities, types, bounds, the driven-twice rule, the
//! master-only couplings) is the same for both.
//!
//! What an SSD element becomes:
//! * `ssd:Component` (FMU, `source` a file in the package) → `[fmus.<name>]`;
//! * `ssd:Connector` → checked against the FMU variable (name, kind = causality, type, unit);
//! * `ssd:Connection` → `[[connection]]`, with the `ssc:LinearTransformation` as gain/offset,
//!   or the unit conversion between the connectors' units (`ssd:Units`);
//! * `ssd:ParameterBinding` (.ssv in the package, or inline `ssv:ParameterSet`; on a component,
//!   or on the system with `component.variable` names) → `[fmus.<name>.start]`;
//! * `ssd:DefaultExperiment` → `simulation.start`/`stop`;
//! * the `com.drillcosim.scenario` annotation (TOML text) → step, algorithm, delays,
//!   constraints, output.
//!
//! Anything else that changes what runs is refused with its element and `file:line`.

use super::xml::{self, Element, SSB, SSC, SSD, SSM, SSV};
use super::ANNOTATION_TYPE;
use crate::model_description::{ScalarVariable, Type};
use std::io::Read;
use std::path::{Path, PathBuf};

/// The SSD's file name inside a package.
pub const SSD_NAME: &str = "SystemStructure.ssd";

/// Where the package's files are: a zip (.ssp) or the directory of a bare .ssd.
enum Source {
    Zip(zip::ZipArchive<std::fs::File>),
    Dir(PathBuf),
}

struct Package {
    source: Source,
    origin: String,
    tmp: tempfile::TempDir,
}

impl Package {
    fn open(path: &Path) -> Result<(Package, String), String> {
        crate::fmu_file::check_regular_file(path)?;
        let origin = path.display().to_string();
        let tmp = tempfile::Builder::new()
            .prefix("drillcosim-ssp-")
            .tempdir()
            .map_err(|e| format!("{origin}: cannot create a temporary directory: {e}"))?;
        let is_ssd = path
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("ssd"));
        if is_ssd {
            let text = std::fs::read_to_string(path).map_err(|e| format!("{origin}: {e}"))?;
            let dir = path.parent().unwrap_or(Path::new(".")).to_path_buf();
            return Ok((
                Package {
                    source: Source::Dir(dir),
                    origin: origin.clone(),
                    tmp,
                },
                text,
            ));
        }
        let file = std::fs::File::open(path).map_err(|e| format!("{origin}: {e}"))?;
        let zip = zip::ZipArchive::new(file)
            .map_err(|e| format!("{origin}: not a valid SSP package (zip archive): {e}"))?;
        let mut p = Package {
            source: Source::Zip(zip),
            origin,
            tmp,
        };
        let bytes = p.read(SSD_NAME).map_err(|e| {
            format!("{e} (an SSP package holds its system in {SSD_NAME} at the top level)")
        })?;
        let text = String::from_utf8(bytes)
            .map_err(|_| format!("{}: {SSD_NAME} is not UTF-8 text", p.origin))?;
        Ok((p, text))
    }

    fn is_dir(&self) -> bool {
        matches!(self.source, Source::Dir(_))
    }

    /// A file of the package by its path relative to the SSD.
    fn read(&mut self, name: &str) -> Result<Vec<u8>, String> {
        match &mut self.source {
            Source::Dir(dir) => {
                let path = dir.join(name);
                crate::fmu_file::check_regular_file(&path)?;
                std::fs::read(&path).map_err(|e| format!("{}: {e}", path.display()))
            }
            Source::Zip(zip) => {
                let entry = zip
                    .by_name(name)
                    .map_err(|_| format!("{}: the package has no file {name:?}", self.origin))?;
                let mut out = Vec::new();
                entry
                    .take(crate::fmu_file::MAX_UNPACKED_BYTES + 1)
                    .read_to_end(&mut out)
                    .map_err(|e| format!("{}: {name}: {e}", self.origin))?;
                if out.len() as u64 > crate::fmu_file::MAX_UNPACKED_BYTES {
                    return Err(format!(
                        "{}: {name} inflates beyond {} bytes",
                        self.origin,
                        crate::fmu_file::MAX_UNPACKED_BYTES
                    ));
                }
                Ok(out)
            }
        }
    }

    /// A file of the package on disk (extracted into the private directory from a zip).
    fn file(&mut self, name: &str) -> Result<PathBuf, String> {
        if let Source::Dir(dir) = &self.source {
            return Ok(dir.join(name));
        }
        let bytes = self.read(name)?;
        let flat: String = name
            .chars()
            .map(|c| if c == '/' || c == '\\' { '_' } else { c })
            .collect();
        let path = self.tmp.path().join(flat);
        std::fs::write(&path, bytes).map_err(|e| format!("{}: {e}", path.display()))?;
        Ok(path)
    }

    /// `file:line` of an element of the SSD.
    fn at(&self, el: &Element) -> String {
        let ssd = match self.source {
            Source::Zip(_) => format!("{}/{SSD_NAME}", self.origin),
            Source::Dir(_) => self.origin.clone(),
        };
        format!("{ssd}:{}", el.line)
    }
}

/// A relative URI of the package (`resources/x.fmu`) as a path inside it; refuses absolute
/// paths, schemes (`file:`, `http:`), and `..` out of the top (`outside`: a bare .ssd may
/// name files beside or above its directory, as libcosim's examples do).
fn resource_path(uri: &str, outside: bool) -> Result<String, String> {
    if uri.contains(':') || uri.starts_with('/') || uri.starts_with('\\') {
        return Err(format!(
            "{uri:?}: only relative paths inside the package are supported (no URI scheme, no absolute path)"
        ));
    }
    let mut bytes = Vec::new();
    let raw = uri.as_bytes();
    let mut i = 0;
    while i < raw.len() {
        if raw[i] == b'%' {
            let b = raw
                .get(i + 1..i + 3)
                .and_then(|h| std::str::from_utf8(h).ok())
                .and_then(|h| u8::from_str_radix(h, 16).ok())
                .ok_or_else(|| format!("{uri:?}: bad percent escape"))?;
            bytes.push(b);
            i += 3;
        } else {
            bytes.push(raw[i]);
            i += 1;
        }
    }
    let decoded = String::from_utf8(bytes).map_err(|_| format!("{uri:?}: not UTF-8"))?;
    let mut parts = Vec::new();
    for p in decoded.split('/') {
        match p {
            "" | "." => {}
            ".." if parts.last().is_some_and(|p| *p != "..") => {
                parts.pop();
            }
            ".." if outside => parts.push(".."),
            ".." => return Err(format!("{uri:?}: `..` would leave the package")),
            p => parts.push(p),
        }
    }
    if parts.is_empty() {
        return Err(format!("{uri:?}: empty path"));
    }
    Ok(parts.join("/"))
}

/// An SI unit definition: value_SI = factor · value + offset, with base-unit exponents.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Unit {
    exponents: [i64; 8],
    factor: f64,
    offset: f64,
}

const BASE_UNITS: [&str; 8] = ["kg", "m", "s", "A", "K", "mol", "cd", "rad"];

/// The `ssc:Unit`s of `units` into `into`; `at` gives an element's `file:line`.
fn read_units(
    at: &dyn Fn(&Element) -> String,
    units: &Element,
    into: &mut Vec<(String, Unit)>,
) -> Result<(), String> {
    for u in &units.children {
        if !u.is(SSC, "Unit") {
            continue;
        }
        let name = u
            .attr("name")
            .ok_or_else(|| format!("{}: ssc:Unit without a name", at(u)))?;
        let base = u
            .child(SSC, "BaseUnit")
            .ok_or_else(|| format!("{}: ssc:Unit {name:?} has no ssc:BaseUnit", at(u)))?;
        let mut exponents = [0i64; 8];
        for (k, b) in BASE_UNITS.iter().enumerate() {
            if let Some(v) = base.attr(b) {
                exponents[k] = v.trim().parse().map_err(|_| {
                    format!("{}: ssc:BaseUnit {b}={v:?} is not an integer", at(base))
                })?;
            }
        }
        let num = |key: &str, default: f64| -> Result<f64, String> {
            match base.attr(key) {
                None => Ok(default),
                Some(v) => v
                    .trim()
                    .parse::<f64>()
                    .ok()
                    .filter(|x| x.is_finite())
                    .ok_or_else(|| {
                        format!("{}: ssc:BaseUnit {key}={v:?} is not a number", at(base))
                    }),
            }
        };
        let unit = Unit {
            exponents,
            factor: num("factor", 1.0)?,
            offset: num("offset", 0.0)?,
        };
        if unit.factor == 0.0 {
            return Err(format!("{}: ssc:Unit {name:?} has factor 0", at(base)));
        }
        into.retain(|(n, _)| n != name);
        into.push((name.to_string(), unit));
    }
    Ok(())
}

/// (gain, offset) taking a value in unit `from` to unit `to`, both defined in `units`.
fn conversion(units: &[(String, Unit)], from: &str, to: &str) -> Result<(f64, f64), String> {
    let find = |n: &str| {
        units
            .iter()
            .find(|(k, _)| k == n)
            .map(|(_, u)| *u)
            .ok_or_else(|| format!("unit {n:?} is not defined in ssd:Units"))
    };
    let (a, b) = (find(from)?, find(to)?);
    if a.exponents != b.exponents {
        return Err(format!(
            "units {from:?} and {to:?} are of different dimensions (ssd:Units base units)"
        ));
    }
    // value_SI = f_a x + o_a = f_b y + o_b  ⇒  y = (f_a / f_b) x + (o_a − o_b) / f_b.
    Ok((a.factor / b.factor, (a.offset - b.offset) / b.factor))
}

/// Elements that change the meaning of a system and that this master does not implement.
fn unsupported(pkg: &Package, el: &Element, why: &str) -> String {
    format!("{}: <{}> is not supported: {why}", pkg.at(el), el.qname())
}

/// A connector as the SSD declares it.
struct Connector {
    kind: String,
    /// The unit the system sees (the connector's, else the FMU variable's).
    unit: String,
}

struct Component {
    name: String,
    fmu_path: PathBuf,
    /// The FMU's description, flattened with the structural parameters bound so far.
    md: crate::model_description::ModelDescription,
    variables: Vec<ScalarVariable>,
    step_size: Option<f64>,
    connectors: Vec<(String, Connector)>,
    /// Start values in order of first binding: (variable, TOML value).
    starts: Vec<(String, toml::Value)>,
}

/// One parameter of a parameter set.
struct Param {
    name: String,
    value: ParamValue,
    at: String,
}

enum ParamValue {
    Real(f64, Option<String>),
    Integer(i64),
    Boolean(bool),
    Text(String),
}

/// The parameters of an `ssv:ParameterSet` (`file` names it in messages), and its own units.
fn parameter_set(
    set: &Element,
    file: &str,
    units: &mut Vec<(String, Unit)>,
) -> Result<Vec<Param>, String> {
    let at = |el: &Element| format!("{file}:{}", el.line);
    if !set.is(SSV, "ParameterSet") {
        return Err(format!(
            "{}: expected an ssv:ParameterSet, found <{}>",
            at(set),
            set.qname()
        ));
    }
    if let Some(u) = set.child(SSV, "Units") {
        read_units(&at, u, units)?;
    }
    let mut out = Vec::new();
    let Some(params) = set.child(SSV, "Parameters") else {
        return Ok(out);
    };
    for p in params.children.iter().filter(|c| c.is(SSV, "Parameter")) {
        let name = p
            .attr("name")
            .ok_or_else(|| format!("{}: ssv:Parameter without a name", at(p)))?
            .to_string();
        let v = p
            .children
            .iter()
            .find(|c| c.ns == SSV)
            .ok_or_else(|| format!("{}: ssv:Parameter {name:?} has no value", at(p)))?;
        let text = v.attr("value").unwrap_or("").trim();
        let bad = |what: &str| format!("{}: ssv:Parameter {name:?}: {text:?} is not {what}", at(v));
        let value = match v.local.as_str() {
            "Real" => ParamValue::Real(
                text.parse::<f64>()
                    .ok()
                    .filter(|x| x.is_finite())
                    .ok_or_else(|| bad("a finite number"))?,
                v.attr("unit").map(str::to_string),
            ),
            "Integer" => ParamValue::Integer(text.parse().map_err(|_| bad("an integer"))?),
            "Boolean" => ParamValue::Boolean(match text {
                "true" | "1" => true,
                "false" | "0" => false,
                _ => return Err(bad("a boolean (true, false, 1, 0)")),
            }),
            // The text as written: no trimming.
            "String" => ParamValue::Text(v.attr("value").unwrap_or("").to_string()),
            "Enumeration" | "Binary" => {
                return Err(format!(
                    "{}: <ssv:{}> parameter {name:?} is not supported: this master sets Real, Integer, Boolean and String start values",
                    at(v),
                    v.local
                ))
            }
            other => {
                return Err(format!(
                    "{}: unknown parameter type <ssv:{other}> of {name:?}",
                    at(v)
                ))
            }
        };
        out.push(Param {
            name,
            value,
            at: at(p),
        });
    }
    Ok(out)
}

/// Reads the parameter sets of an `ssd:ParameterBindings` element, prefixes applied.
fn bindings(
    pkg: &mut Package,
    el: &Element,
    units: &mut Vec<(String, Unit)>,
) -> Result<Vec<Param>, String> {
    let mut out = Vec::new();
    for b in &el.children {
        if !b.is(SSD, "ParameterBinding") {
            continue;
        }
        let ty = b.attr("type").unwrap_or("application/x-ssp-parameter-set");
        if ty != "application/x-ssp-parameter-set" {
            return Err(unsupported(
                pkg,
                b,
                &format!("type {ty:?} (only application/x-ssp-parameter-set)"),
            ));
        }
        if b.attr("sourceBase").is_some_and(|s| s != "SSD") {
            return Err(unsupported(
                pkg,
                b,
                "sourceBase=\"component\" (parameter files inside an FMU)",
            ));
        }
        if let Some(m) = b.child(SSD, "ParameterMapping") {
            return Err(unsupported(
                pkg,
                m,
                "parameter mappings (ssm): name the FMU variables in the parameter set",
            ));
        }
        let prefix = b.attr("prefix").unwrap_or("").to_string();
        let inline = b.child(SSD, "ParameterValues");
        let mut params = match (b.attr("source"), inline) {
            (Some(_), Some(_)) => {
                return Err(format!(
                    "{}: ssd:ParameterBinding has both a source and inline ssd:ParameterValues",
                    pkg.at(b)
                ))
            }
            (None, None) => {
                return Err(format!(
                    "{}: ssd:ParameterBinding has neither a source nor ssd:ParameterValues",
                    pkg.at(b)
                ))
            }
            (Some(src), None) => {
                let name =
                    resource_path(src, pkg.is_dir()).map_err(|e| format!("{}: {e}", pkg.at(b)))?;
                let bytes = pkg.read(&name).map_err(|e| format!("{}: {e}", pkg.at(b)))?;
                let file = format!("{}/{name}", pkg.origin);
                let text =
                    String::from_utf8(bytes).map_err(|_| format!("{file}: not UTF-8 text"))?;
                let root = xml::parse(&text, &file)?;
                parameter_set(&root, &file, units)?
            }
            (None, Some(values)) => {
                let set = values
                    .children
                    .iter()
                    .find(|c| c.ns == SSV || c.ns == SSD || c.ns == SSC)
                    .ok_or_else(|| {
                        format!(
                            "{}: ssd:ParameterValues holds no ssv:ParameterSet",
                            pkg.at(values)
                        )
                    })?;
                let file = pkg.at(set);
                let file = file
                    .rsplit_once(':')
                    .map_or(file.clone(), |(f, _)| f.to_string());
                parameter_set(set, &file, units)?
            }
        };
        for p in &mut params {
            p.name = format!("{prefix}{}", p.name);
        }
        out.extend(params);
    }
    Ok(out)
}

/// Applies parameters to a component's start values (later ones override earlier ones).
fn apply(
    c: &mut Component,
    params: &[Param],
    name_of: &dyn Fn(&str) -> String,
    units: &[(String, Unit)],
) -> Result<(), String> {
    // FMI 3.0 structural parameters first (ssv:Integer, or an ssv:Real of a whole number):
    // they size the arrays whose elements the other parameters and the connectors name.
    let mut sizes = Vec::new();
    for p in params {
        let var_name = name_of(&p.name);
        let Some(sp) = c.md.structural_parameter(&var_name) else {
            continue;
        };
        let x = match &p.value {
            ParamValue::Integer(n) => *n as f64,
            ParamValue::Real(x, None) => *x,
            _ => {
                return Err(format!(
                    "{}: parameter {:?}: {}.{var_name} is a structural parameter (FMI 3.0 UInt64): \
                     give it as ssv:Integer",
                    p.at, p.name, c.name
                ))
            }
        };
        let n = crate::scenario::structural_value(sp, x).map_err(|e| {
            format!(
                "{}: parameter {:?}: {}.{var_name}: {e}",
                p.at, p.name, c.name
            )
        })?;
        sizes.push((sp.value_reference, n));
        let value = toml::Value::Integer(n as i64);
        match c.starts.iter_mut().find(|(k, _)| *k == var_name) {
            Some(slot) => slot.1 = value,
            None => c.starts.push((var_name.clone(), value)),
        }
    }
    if !sizes.is_empty() {
        c.md =
            c.md.resized(&sizes)
                .map_err(|e| format!("component {:?}: {e}", c.name))?;
        c.variables = c.md.model_variables.variables.clone();
    }
    for p in params {
        let var_name = name_of(&p.name);
        if c.md.structural_parameter(&var_name).is_some() {
            continue;
        }
        let var = c
            .variables
            .iter()
            .find(|v| v.name == var_name)
            .ok_or_else(|| {
                let why = c.md.no_variable(&var_name);
                let plain = format!("{:?} has no variable {var_name:?}", c.md.model_name);
                if why == plain {
                    format!(
                        "{}: parameter {:?}: component {:?} has no variable {var_name:?}",
                        p.at, p.name, c.name
                    )
                } else {
                    format!(
                        "{}: parameter {:?}: component {:?}: {why}",
                        p.at, p.name, c.name
                    )
                }
            })?;
        let value = match &p.value {
            ParamValue::Real(x, unit) => {
                let x = match unit {
                    Some(u) if !var.unit().is_empty() && u != var.unit() => {
                        let (g, o) = conversion(units, u, var.unit()).map_err(|e| {
                            format!(
                                "{}: parameter {:?} in {u:?} for {}.{} in {:?}: {e}",
                                p.at,
                                p.name,
                                c.name,
                                var.name,
                                var.unit()
                            )
                        })?;
                        g * x + o
                    }
                    _ => *x,
                };
                if var.ty() == Type::Real {
                    toml::Value::Float(x)
                } else if x.fract() == 0.0 && x.abs() < 2f64.powi(53) {
                    // ssv:Real for an Integer variable: the scenario loader checks the range.
                    toml::Value::Integer(x as i64)
                } else {
                    toml::Value::Float(x)
                }
            }
            ParamValue::Integer(n) => toml::Value::Integer(*n),
            ParamValue::Boolean(b) => toml::Value::Boolean(*b),
            ParamValue::Text(t) => toml::Value::String(t.clone()),
        };
        match c.starts.iter_mut().find(|(n, _)| *n == var.name) {
            Some(slot) => slot.1 = value,
            None => c.starts.push((var.name.clone(), value)),
        }
    }
    Ok(())
}

fn model_variables(
    path: &Path,
) -> Result<(crate::model_description::ModelDescription, Option<f64>), String> {
    let file = crate::fmu_file::FmuFile::open(path)?;
    let step = file
        .description
        .default_experiment
        .as_ref()
        .and_then(|e| e.step_size);
    Ok((file.description, step))
}

/// An SSD read as scenario TOML.
pub(super) struct ReadSsd {
    pub text: String,
    /// `file:line` of the com.drillcosim.scenario annotation, if any.
    pub annotation: Option<String>,
    /// The FMUs unpacked from the zip, until the scenario loader has opened them.
    pub _unpacked: tempfile::TempDir,
}

/// The SSD → scenario TOML text (and the SSD's own step size, if it names one). The FMUs are
/// extracted into `dir` (kept by the caller until the plan is loaded).
pub(super) fn to_toml(path: &Path, step_hint: Option<f64>) -> Result<ReadSsd, String> {
    let (mut pkg, text) = Package::open(path)?;
    let ssd_file = match pkg.source {
        Source::Zip(_) => format!("{}/{SSD_NAME}", pkg.origin),
        Source::Dir(_) => pkg.origin.clone(),
    };
    let root = xml::parse(&text, &ssd_file)?;
    if !root.is(SSD, "SystemStructureDescription") {
        return Err(format!(
            "{}: the root element is <{}>, not ssd:SystemStructureDescription (namespace {SSD})",
            pkg.at(&root),
            root.qname()
        ));
    }
    match root.attr("version") {
        Some("1.0") => {}
        v => {
            return Err(format!(
                "{}: ssd:SystemStructureDescription version \"{}\": this master reads SSP 1.0",
                pkg.at(&root),
                v.unwrap_or("")
            ))
        }
    }
    // Units first: the parameter sets inside ssd:System convert with them.
    let mut units = Vec::new();
    for c in root.children.iter().filter(|c| c.is(SSD, "Units")) {
        read_units(&|e: &Element| pkg.at(e), c, &mut units)?;
    }
    let mut system = None;
    let mut experiment = None;
    let mut annotation: Option<&Element> = None;
    for c in &root.children {
        match (c.ns.as_str(), c.local.as_str()) {
            (SSD, "System") => system = Some(c),
            (SSD, "Units" | "Enumerations") => {}
            (SSD, "DefaultExperiment") => experiment = Some(c),
            (SSD, "Annotations") => {
                for a in &c.children {
                    if a.is(SSC, "Annotation") && a.attr("type") == Some(ANNOTATION_TYPE) {
                        if annotation.is_some() {
                            return Err(format!(
                                "{}: a second {ANNOTATION_TYPE} annotation",
                                pkg.at(a)
                            ));
                        }
                        annotation = Some(a);
                    }
                }
            }
            (SSD | SSC, _) => return Err(unsupported(&pkg, c, "not an SSP 1.0 element here")),
            _ => {}
        }
    }
    let system = system.ok_or_else(|| format!("{}: no ssd:System", pkg.at(&root)))?;

    let mut components: Vec<Component> = Vec::new();
    let mut system_params = Vec::new();
    let mut connections = Vec::new();
    for c in &system.children {
        match (c.ns.as_str(), c.local.as_str()) {
            (SSD, "Connectors") => {
                if let Some(k) = c.children.iter().find(|k| k.is(SSD, "Connector")) {
                    return Err(unsupported(
                        &pkg,
                        k,
                        "connectors of the system itself (inputs and outputs of the whole system): connect the components directly",
                    ));
                }
            }
            (SSD, "ElementGeometry" | "SystemGeometry" | "GraphicalElements" | "Annotations") => {}
            (SSD, "ParameterBindings") => system_params = bindings(&mut pkg, c, &mut units)?,
            (SSD, "SignalDictionaries") => {
                return Err(unsupported(&pkg, c, "signal dictionaries (ssb)"))
            }
            (SSD, "Elements") => {
                for e in &c.children {
                    match (e.ns.as_str(), e.local.as_str()) {
                        (SSD, "Component") => {
                            components.push(component(&mut pkg, e, &mut units)?)
                        }
                        (SSD, "System") => {
                            return Err(unsupported(
                                &pkg,
                                e,
                                "nested systems (a hierarchical ssd:System inside ssd:Elements): flatten the system",
                            ))
                        }
                        (SSD, "SignalDictionaryReference") => {
                            return Err(unsupported(&pkg, e, "signal dictionaries (ssb)"))
                        }
                        (SSD | SSC | SSB, _) => {
                            return Err(unsupported(&pkg, e, "not an SSP 1.0 element here"))
                        }
                        _ => {}
                    }
                }
            }
            (SSD, "Connections") => {
                connections = c
                    .children
                    .iter()
                    .filter(|k| k.is(SSD, "Connection"))
                    .collect()
            }
            (SSD | SSC | SSM | SSB, _) => {
                return Err(unsupported(&pkg, c, "not an SSP 1.0 element here"))
            }
            _ => {}
        }
    }
    if components.is_empty() {
        return Err(format!(
            "{}: the system has no ssd:Component",
            pkg.at(system)
        ));
    }
    for (i, c) in components.iter().enumerate() {
        if components[..i].iter().any(|o| o.name == c.name) {
            return Err(format!(
                "{}: two components named {:?}",
                pkg.at(system),
                c.name
            ));
        }
    }
    // Component bindings, then the system's (which take precedence, SSP 1.0 §ParameterBinding).
    for p in &system_params {
        let (comp, _) = p.name.split_once('.').ok_or_else(|| {
            format!(
                "{}: system parameter {:?} must be named component.variable",
                p.at, p.name
            )
        })?;
        let c = components
            .iter_mut()
            .find(|c| c.name == comp)
            .ok_or_else(|| format!("{}: parameter {:?}: no component {comp:?}", p.at, p.name))?;
        let skip = comp.len() + 1;
        apply(
            c,
            std::slice::from_ref(p),
            &|n: &str| n[skip..].to_string(),
            &units,
        )?;
    }

    let mut table = toml::Table::new();
    if let Some(d) = system.attr("description") {
        table.insert("description".into(), d.into());
    }
    // The annotation: master-only settings as TOML text.
    let mut extra = toml::Table::new();
    if let Some(a) = annotation {
        let body = a
            .children
            .first()
            .map_or(a.text.as_str(), |e| e.text.as_str());
        extra = toml::from_str(body).map_err(|e| {
            format!(
                "{}: the {ANNOTATION_TYPE} annotation is not valid TOML: {e}",
                pkg.at(a)
            )
        })?;
        for key in extra.keys() {
            if !super::ANNOTATION_KEYS.contains(&key.as_str()) {
                return Err(format!(
                    "{}: the {ANNOTATION_TYPE} annotation may hold {:?}, not {key:?} (the SSD itself gives the rest)",
                    pkg.at(a),
                    super::ANNOTATION_KEYS
                ));
            }
        }
        if let Some(toml::Value::Table(s)) = extra.get("simulation") {
            for k in ["start", "stop"] {
                if s.contains_key(k) {
                    return Err(format!(
                        "{}: simulation.{k} belongs in ssd:DefaultExperiment, not in the {ANNOTATION_TYPE} annotation",
                        pkg.at(a)
                    ));
                }
            }
        }
        if let Some(toml::Value::Table(o)) = extra.get("output") {
            if o.contains_key("file") {
                return Err(format!(
                    "{}: output.file is not read from an SSP (give run --out)",
                    pkg.at(a)
                ));
            }
        }
    }

    let mut sim = toml::Table::new();
    let (start, stop) = match experiment {
        Some(e) => {
            let num = |k: &str| -> Result<Option<f64>, String> {
                e.attr(k)
                    .map(|v| {
                        v.trim().parse::<f64>().map_err(|_| {
                            format!(
                                "{}: ssd:DefaultExperiment {k}={v:?} is not a number",
                                pkg.at(e)
                            )
                        })
                    })
                    .transpose()
            };
            (num("startTime")?, num("stopTime")?)
        }
        None => (None, None),
    };
    let stop = stop.ok_or_else(|| {
        format!(
            "{}: no ssd:DefaultExperiment stopTime: the SSD must say how long to run",
            pkg.at(experiment.unwrap_or(&root))
        )
    })?;
    sim.insert("start".into(), start.unwrap_or(0.0).into());
    sim.insert("stop".into(), stop.into());
    let mut annotated = match extra.remove("simulation") {
        Some(toml::Value::Table(t)) => t,
        Some(_) => {
            return Err(format!(
                "{ssd_file}: annotation: simulation must be a table"
            ))
        }
        None => toml::Table::new(),
    };
    let step = match (step_hint, annotated.remove("step")) {
        (Some(h), _) => toml::Value::Float(h),
        (None, Some(s)) => s,
        (None, None) => {
            let fmu_step = components
                .iter()
                .filter_map(|c| c.step_size)
                .fold(None, |m: Option<f64>, x| Some(m.map_or(x, |m| m.min(x))));
            toml::Value::Float(fmu_step.ok_or_else(|| {
                format!(
                    "{ssd_file}: no communication step: SSP 1.0 has none, the {ANNOTATION_TYPE} annotation gives none, and no FMU has a DefaultExperiment stepSize; run with --step"
                )
            })?)
        }
    };
    sim.insert("step".into(), step);
    sim.extend(annotated);
    table.insert("simulation".into(), toml::Value::Table(sim));

    let mut fmus = toml::Table::new();
    for c in &components {
        let mut entry = toml::Table::new();
        entry.insert(
            "path".into(),
            c.fmu_path.to_string_lossy().into_owned().into(),
        );
        if !c.starts.is_empty() {
            entry.insert(
                "start".into(),
                toml::Value::Table(c.starts.iter().cloned().collect()),
            );
        }
        fmus.insert(c.name.clone(), toml::Value::Table(entry));
    }
    table.insert("fmus".into(), toml::Value::Table(fmus));

    let mut conns = Vec::new();
    for k in connections {
        conns.push(toml::Value::Table(connection(
            &pkg,
            k,
            &components,
            &units,
        )?));
    }
    if !conns.is_empty() {
        table.insert("connection".into(), toml::Value::Array(conns));
    }
    for (k, v) in extra {
        table.insert(k, v);
    }
    let text = toml::to_string(&table)
        .map_err(|e| format!("{ssd_file}: cannot write the scenario: {e}"))?;
    Ok(ReadSsd {
        text,
        annotation: annotation.map(|a| pkg.at(a)),
        _unpacked: pkg.tmp,
    })
}

fn component(
    pkg: &mut Package,
    e: &Element,
    units: &mut Vec<(String, Unit)>,
) -> Result<Component, String> {
    let name = e
        .attr("name")
        .ok_or_else(|| format!("{}: ssd:Component without a name", pkg.at(e)))?
        .to_string();
    let ty = e.attr("type").unwrap_or("application/x-fmu-sharedlibrary");
    if ty != "application/x-fmu-sharedlibrary" {
        return Err(unsupported(
            pkg,
            e,
            &format!("component {name:?} of type {ty:?}: only FMUs (application/x-fmu-sharedlibrary), no nested SSPs"),
        ));
    }
    if e.attr("implementation") == Some("ModelExchange") {
        return Err(unsupported(
            pkg,
            e,
            &format!("component {name:?} with implementation=\"ModelExchange\": this master runs Co-Simulation FMUs"),
        ));
    }
    let source = e
        .attr("source")
        .ok_or_else(|| format!("{}: ssd:Component {name:?} has no source", pkg.at(e)))?;
    let rel = resource_path(source, pkg.is_dir())
        .map_err(|err| format!("{}: component {name:?}: {err}", pkg.at(e)))?;
    let fmu_path = pkg
        .file(&rel)
        .map_err(|err| format!("{}: component {name:?}: {err}", pkg.at(e)))?;
    let (md, step_size) = model_variables(&fmu_path)
        .map_err(|err| format!("{}: component {name:?}: {err}", pkg.at(e)))?;
    let mut c = Component {
        name,
        fmu_path,
        variables: md.model_variables.variables.clone(),
        md,
        step_size,
        connectors: Vec::new(),
        starts: Vec::new(),
    };
    // The parameter bindings before the connectors: a structural parameter bound here sizes
    // the arrays whose elements the connectors name.
    for part in &e.children {
        if part.is(SSD, "ParameterBindings") {
            let params = bindings(pkg, part, units)?;
            apply(&mut c, &params, &|n: &str| n.to_string(), units)?;
        }
    }
    for part in &e.children {
        match (part.ns.as_str(), part.local.as_str()) {
            (SSD, "Connectors") => {
                for k in part.children.iter().filter(|k| k.is(SSD, "Connector")) {
                    let conn = connector(pkg, &c, k)?;
                    let kname = k.attr("name").unwrap_or_default().to_string();
                    if c.connectors.iter().any(|(n, _)| *n == kname) {
                        return Err(format!(
                            "{}: component {:?} declares connector {kname:?} twice",
                            pkg.at(k),
                            c.name
                        ));
                    }
                    c.connectors.push((kname, conn));
                }
            }
            (SSD, "ParameterBindings" | "ElementGeometry" | "Annotations") => {}
            (SSD | SSC, _) => return Err(unsupported(pkg, part, "not an SSP 1.0 element here")),
            _ => {}
        }
    }
    Ok(c)
}

fn connector(pkg: &Package, c: &Component, k: &Element) -> Result<Connector, String> {
    let at = pkg.at(k);
    let name = k
        .attr("name")
        .ok_or_else(|| format!("{at}: ssd:Connector without a name"))?;
    let kind = k
        .attr("kind")
        .ok_or_else(|| format!("{at}: ssd:Connector {name:?} has no kind"))?;
    let var = c.variables.iter().find(|v| v.name == name).ok_or_else(|| {
        format!(
            "{at}: connector {:?}.{name:?}: the FMU has no variable {name:?}",
            c.name
        )
    })?;
    match kind {
        "input" | "output" | "parameter" | "calculatedParameter" => {
            if var.causality != kind {
                return Err(format!(
                    "{at}: connector {}.{name} has kind {kind:?} but the FMU variable is a {}",
                    c.name, var.causality
                ));
            }
        }
        other => {
            return Err(unsupported(
                pkg,
                k,
                &format!("connector {}.{name} of kind {other:?} (input, output, parameter, calculatedParameter)", c.name),
            ))
        }
    }
    let mut unit = var.unit().to_string();
    if let Some(t) = k.children.iter().find(|t| t.ns == SSC) {
        let declared = match t.local.as_str() {
            "Real" => Type::Real,
            "Integer" => Type::Integer,
            "Boolean" => Type::Boolean,
            "String" => Type::String,
            "Enumeration" => Type::Enumeration,
            other => {
                return Err(unsupported(
                    pkg,
                    t,
                    &format!("connector {}.{name} of type ssc:{other}", c.name),
                ))
            }
        };
        if declared != var.ty() {
            return Err(format!(
                "{}: connector {}.{name} is declared {:?} but the FMU variable is {:?}",
                pkg.at(t),
                c.name,
                declared,
                var.ty()
            ));
        }
        if let Some(u) = t.attr("unit") {
            if !var.unit().is_empty() && u != var.unit() {
                return Err(format!(
                    "{}: connector {}.{name} has unit {u:?} but the FMU variable has {:?}: give the FMU's unit on its connector and convert on the connection",
                    pkg.at(t),
                    c.name,
                    var.unit()
                ));
            }
            unit = u.to_string();
        }
    }
    Ok(Connector {
        kind: kind.to_string(),
        unit,
    })
}

fn connection(
    pkg: &Package,
    k: &Element,
    components: &[Component],
    units: &[(String, Unit)],
) -> Result<toml::Table, String> {
    let at = pkg.at(k);
    let end = |el: &str, conn: &str| -> Result<(&Component, &Connector, String), String> {
        let cname = k
            .attr(conn)
            .ok_or_else(|| format!("{at}: ssd:Connection without {conn}"))?;
        let ename = k.attr(el).ok_or_else(|| {
            format!(
                "{at}: ssd:Connection to the system's own connector {cname:?} (no {el}) is not supported: connect the components directly"
            )
        })?;
        let comp = components
            .iter()
            .find(|c| c.name == ename)
            .ok_or_else(|| format!("{at}: ssd:Connection {el}={ename:?}: no such component"))?;
        let connector = comp
            .connectors
            .iter()
            .find(|(n, _)| n == cname)
            .map(|(_, c)| c)
            .ok_or_else(|| {
                format!("{at}: ssd:Connection {conn}={cname:?}: component {ename:?} declares no such ssd:Connector")
            })?;
        Ok((comp, connector, format!("{ename}.{cname}")))
    };
    let (fc, fk, from) = end("startElement", "startConnector")?;
    let (tc, tk, to) = end("endElement", "endConnector")?;
    if fk.kind == "input" || tk.kind == "output" {
        return Err(format!(
            "{at}: ssd:Connection {from} -> {to} runs from a {} to a {}: connections run from an output to an input",
            fk.kind, tk.kind
        ));
    }
    let mut t = toml::Table::new();
    t.insert("from".into(), from.clone().into());
    t.insert("to".into(), to.clone().into());
    let suppress = matches!(k.attr("suppressUnitConversion"), Some("true" | "1"));
    let mut transform = None;
    for x in &k.children {
        match (x.ns.as_str(), x.local.as_str()) {
            (SSC, "LinearTransformation") => {
                let num = |key: &str, default: f64| -> Result<f64, String> {
                    x.attr(key).map_or(Ok(default), |v| {
                        v.trim().parse::<f64>().map_err(|_| {
                            format!(
                                "{}: ssc:LinearTransformation {key}={v:?} is not a number",
                                pkg.at(x)
                            )
                        })
                    })
                };
                transform = Some((num("factor", 1.0)?, num("offset", 0.0)?));
            }
            (SSC, other) if other.ends_with("Transformation") => {
                return Err(unsupported(
                    pkg,
                    x,
                    &format!("connection {from} -> {to}: only ssc:LinearTransformation"),
                ))
            }
            _ => {}
        }
    }
    let fvar = fc
        .variables
        .iter()
        .find(|v| v.name == from[fc.name.len() + 1..]);
    let tvar = tc
        .variables
        .iter()
        .find(|v| v.name == to[tc.name.len() + 1..]);
    let fmu_units_differ = fvar.map(|v| v.unit()) != tvar.map(|v| v.unit());
    match transform {
        Some((g, o)) => {
            if fk.unit != tk.unit && !suppress {
                return Err(format!(
                    "{at}: connection {from} -> {to} has an ssc:LinearTransformation between different units ({:?} -> {:?}): add suppressUnitConversion=\"true\" if the factor includes the unit conversion",
                    fk.unit, tk.unit
                ));
            }
            t.insert("gain".into(), g.into());
            t.insert("offset".into(), o.into());
        }
        None if fk.unit != tk.unit && !suppress => {
            let (g, o) = conversion(units, &fk.unit, &tk.unit).map_err(|e| {
                format!(
                    "{at}: connection {from} -> {to} from {:?} to {:?}: {e}",
                    fk.unit, tk.unit
                )
            })?;
            t.insert("gain".into(), g.into());
            t.insert("offset".into(), o.into());
        }
        // Equal units in the SSD's view (or conversion suppressed): values pass as they are.
        None if fmu_units_differ || suppress => {
            t.insert("gain".into(), 1.0.into());
        }
        None => {}
    }
    Ok(t)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn resource_paths() {
        assert_eq!(
            resource_path("resources/a.fmu", false).unwrap(),
            "resources/a.fmu"
        );
        assert_eq!(
            resource_path("./resources//a%20b.fmu", false).unwrap(),
            "resources/a b.fmu"
        );
        assert!(resource_path("../a.fmu", false).is_err());
        assert!(resource_path("resources/../../a.fmu", false).is_err());
        assert_eq!(resource_path("resources/../a.fmu", false).unwrap(), "a.fmu");
        assert_eq!(
            resource_path("../../fmus/a.fmu", true).unwrap(),
            "../../fmus/a.fmu"
        );
        assert!(resource_path("/tmp/a.fmu", true).is_err());
        assert!(resource_path("/tmp/a.fmu", false).is_err());
        assert!(resource_path("file:///tmp/a.fmu", false).is_err());
        assert!(resource_path("resources/%zz", false).is_err());
    }

    #[test]
    fn unit_conversions() {
        let u = |exponents: [i64; 8], factor, offset| Unit {
            exponents,
            factor,
            offset,
        };
        let units = vec![
            ("rad/s".to_string(), u([0, 0, -1, 0, 0, 0, 0, 1], 1.0, 0.0)),
            (
                "rpm".to_string(),
                u([0, 0, -1, 0, 0, 0, 0, 1], std::f64::consts::PI / 30.0, 0.0),
            ),
            ("K".to_string(), u([0, 0, 0, 0, 1, 0, 0, 0], 1.0, 0.0)),
            ("degC".to_string(), u([0, 0, 0, 0, 1, 0, 0, 0], 1.0, 273.15)),
        ];
        let (g, o) = conversion(&units, "rpm", "rad/s").unwrap();
        assert_eq!((g, o), (std::f64::consts::PI / 30.0, 0.0));
        let (g, o) = conversion(&units, "degC", "K").unwrap();
        assert_eq!(g * 20.0 + o, 293.15);
        assert!(conversion(&units, "K", "rpm")
            .unwrap_err()
            .contains("dimensions"));
        assert!(conversion(&units, "N", "rpm")
            .unwrap_err()
            .contains("\"N\""));
    }
}
