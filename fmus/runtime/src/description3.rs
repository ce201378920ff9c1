//! The FMI 3.0 modelDescription.xml, generated from the same variable table as the FMI 2.0 one
//! (`description`): the same variables with the same value references, names, units, starts and
//! bounds, in FMI 3.0's schema (typed variable elements, `derivative` and the model structure
//! by value reference, `instantiationToken`).
//!
//! Every variable is a scalar, as in the FMI 2.0 build: the chain's elements and the pipe's modes
//! keep one variable each, so one scenario connects either build by the same names, and the
//! sizes p and N stay compile-time constants of the model crates (a structural parameter would
//! need the physics crates to size their state at run time in configuration mode, which they do
//! not). FMI 3.0 sets input derivatives as variables: every Real input `u` gets a Float64 input
//! `der(u)` (value references after the table, in input order) that the core uses for its linear
//! input interpolation, as fmi2SetRealInputDerivatives does in FMI 2.0.

use crate::description::{base_unit, causality, escape, guid_of, initial, num, variability};
use crate::variables::{fmi_name, Causality, Initial, VarType};
use crate::ModelInfo;
use std::fmt::Write;

const BASE: [&str; 8] = ["kg", "m", "s", "A", "K", "mol", "cd", "rad"];

/// SI exponents and factor of a unit, from the table shared with FMI 2.0.
fn exponents(unit: &str) -> Option<([i32; 8], f64)> {
    let (attrs, factor) = base_unit(unit)?;
    let mut e = [0; 8];
    for a in attrs.split_whitespace() {
        let (k, v) = a.split_once('=')?;
        let i = BASE.iter().position(|b| *b == k)?;
        e[i] = v.trim_matches('"').parse().ok()?;
    }
    Some((e, factor))
}

/// The unit of the time derivative of a quantity in `unit`.
fn per_second(unit: &str) -> String {
    format!("{unit}/s")
}

fn unit_element(name: &str, e: [i32; 8], factor: f64) -> String {
    let mut attrs = String::new();
    for (b, x) in BASE.iter().zip(e) {
        if x != 0 {
            let _ = write!(attrs, r#" {b}="{x}""#);
        }
    }
    if factor != 1.0 {
        let _ = write!(attrs, r#" factor="{}""#, num(factor));
    }
    format!(
        r#"    <Unit name="{}"><BaseUnit{attrs}/></Unit>"#,
        escape(name)
    )
}

/// Value reference of each Real input's derivative variable, with the input's: after the
/// table, in input order (the FMI 3.0 layer uses the same rule).
pub fn input_derivatives(info: &ModelInfo) -> Vec<(usize, usize)> {
    let vars = info.vars();
    (0..vars.len())
        .filter(|&i| vars[i].causality == Causality::Input && vars[i].ty == VarType::Real)
        .enumerate()
        .map(|(k, i)| (vars.len() + k, i))
        .collect()
}

/// The instantiationToken an instance expects at fmi3Instantiate*.
pub fn token(info: &ModelInfo) -> String {
    guid_of(&body(info))
}

/// The complete FMI 3.0 modelDescription.xml.
pub fn model_description(info: &ModelInfo) -> String {
    let body = body(info);
    let token = guid_of(&body);
    body.replacen("{TOKEN}", &token, 1)
}

fn body(info: &ModelInfo) -> String {
    let vars = info.vars();
    let ders = input_derivatives(info);
    let mut x = String::new();
    let e = info.experiment;
    let _ = writeln!(x, r#"<?xml version="1.0" encoding="UTF-8"?>"#);
    let _ = writeln!(
        x,
        r#"<fmiModelDescription fmiVersion="3.0" modelName="{n}" instantiationToken="{{TOKEN}}" description="{d}" generationTool="drillcosim fmu_runtime {ver}" variableNamingConvention="structured">"#,
        n = info.name,
        d = escape(info.description),
        ver = env!("CARGO_PKG_VERSION"),
    );
    let caps = r#"canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true""#;
    let _ = writeln!(
        x,
        r#"  <ModelExchange modelIdentifier="{}" needsCompletedIntegratorStep="true" {caps}/>"#,
        info.name
    );
    let _ = writeln!(
        x,
        r#"  <CoSimulation modelIdentifier="{}" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" hasEventMode="false" providesIntermediateUpdate="false" recommendedIntermediateInputSmoothness="1" {caps}/>"#,
        info.name
    );
    let mut units: Vec<String> = vars
        .iter()
        .map(|v| v.unit.to_string())
        .filter(|u| !u.is_empty())
        .collect();
    units.extend(
        ders.iter()
            .filter(|d| !vars[d.1].unit.is_empty())
            .map(|d| per_second(vars[d.1].unit)),
    );
    units.sort_unstable();
    units.dedup();
    if !units.is_empty() {
        let _ = writeln!(x, "  <UnitDefinitions>");
        for u in &units {
            let (ex, factor) = match u.strip_suffix("/s").and_then(|b| {
                // A derivative's unit: one more 1/s than its quantity's (unless the table itself
                // has the unit, e.g. "m/s").
                base_unit(u).is_none().then(|| exponents(b)).flatten()
            }) {
                Some((mut ex, f)) => {
                    ex[2] -= 1;
                    (ex, f)
                }
                None => exponents(u).unwrap_or_else(|| panic!("unit {u:?} has no SI definition")),
            };
            let _ = writeln!(x, "{}", unit_element(u, ex, factor));
        }
        let _ = writeln!(x, "  </UnitDefinitions>");
        // One Float64 type per unit, which the variables declare: the unit reaches every
        // importer, also those whose schema reads units only from type definitions (fmi-rs).
        let _ = writeln!(x, "  <TypeDefinitions>");
        for u in &units {
            let _ = writeln!(
                x,
                r#"    <Float64Type name="{u}" unit="{u}"/>"#,
                u = escape(u)
            );
        }
        let _ = writeln!(x, "  </TypeDefinitions>");
    }
    let _ = writeln!(
        x,
        r#"  <LogCategories>
    <Category name="logStatusError" description="Errors: illegal calls, bad values, solver failures"/>
    <Category name="logStatusWarning" description="Warnings"/>
    <Category name="logEvents" description="Initialisation and mode changes"/>
    <Category name="logCalls" description="Every FMI function call"/>
  </LogCategories>"#
    );
    let _ = writeln!(
        x,
        r#"  <DefaultExperiment startTime="{}" stopTime="{}" tolerance="{}" stepSize="{}"/>"#,
        num(e.start),
        num(e.stop),
        num(e.tolerance),
        num(e.step)
    );
    let _ = writeln!(x, "  <ModelVariables>");
    for (vr, v) in vars.iter().enumerate() {
        let element = match v.ty {
            VarType::Real => "Float64",
            VarType::Integer => "Int32",
            VarType::Boolean => "Boolean",
        };
        let _ = write!(
            x,
            r#"    <{element} name="{}" valueReference="{vr}" description="{}" causality="{}""#,
            escape(&fmi_name(vars, vr)),
            escape(v.description),
            causality(v.causality)
        );
        let _ = write!(x, r#" variability="{}""#, variability(v.variability));
        if let Some(i) = v.initial {
            if !matches!(v.causality, Causality::Input | Causality::Parameter) {
                let _ = write!(x, r#" initial="{}""#, initial(i));
            }
        }
        if v.has_start() {
            let s = match v.ty {
                VarType::Real => num(v.start),
                VarType::Integer => format!("{}", v.start as i64),
                VarType::Boolean => (v.start != 0.0).to_string(),
            };
            let _ = write!(x, r#" start="{s}""#);
        }
        if v.ty != VarType::Boolean {
            if let Some(d) = v.derivative_of {
                let _ = write!(x, r#" derivative="{d}""#);
            }
            if !v.unit.is_empty() && v.ty == VarType::Real {
                let _ = write!(x, r#" declaredType="{}""#, escape(v.unit));
            }
            let bound = |b: f64| match v.ty {
                VarType::Real => num(b),
                _ => format!("{}", b as i64),
            };
            if v.min.is_finite() {
                let _ = write!(x, r#" min="{}""#, bound(v.min));
            }
            if v.max.is_finite() {
                let _ = write!(x, r#" max="{}""#, bound(v.max));
            }
        }
        let _ = writeln!(x, "/>");
    }
    for &(vr, input) in &ders {
        let u = &vars[input];
        let unit = if u.unit.is_empty() {
            String::new()
        } else {
            format!(r#" declaredType="{}""#, escape(&per_second(u.unit)))
        };
        let _ = writeln!(
            x,
            r#"    <Float64 name="der({})" valueReference="{vr}" description="Time derivative of {} over the communication step (linear input interpolation; 0 holds the input)" causality="input" variability="continuous" start="0.0" derivative="{input}"{unit}/>"#,
            escape(u.ident),
            escape(u.ident),
        );
    }
    let _ = writeln!(x, "  </ModelVariables>");
    let _ = writeln!(x, "  <ModelStructure>");
    for (i, v) in vars.iter().enumerate() {
        if v.causality == Causality::Output {
            let _ = writeln!(x, r#"    <Output valueReference="{i}"/>"#);
        }
    }
    for (i, v) in vars.iter().enumerate() {
        if v.derivative_of.is_some() {
            let _ = writeln!(
                x,
                r#"    <ContinuousStateDerivative valueReference="{i}"/>"#
            );
        }
    }
    // Initial unknowns, as in FMI 2.0: outputs, states and derivatives computed at
    // initialisation, and calculated parameters.
    for (i, v) in vars.iter().enumerate() {
        let computed = matches!(v.initial, Some(Initial::Approx | Initial::Calculated));
        let is_deriv = v.derivative_of.is_some();
        let is_state = vars.iter().any(|w| w.derivative_of == Some(i));
        if (v.causality == Causality::Output && computed)
            || v.causality == Causality::CalculatedParameter
            || ((is_deriv || is_state) && computed)
        {
            let _ = writeln!(x, r#"    <InitialUnknown valueReference="{i}"/>"#);
        }
    }
    let _ = writeln!(x, "  </ModelStructure>");
    let _ = writeln!(x, "</fmiModelDescription>");
    x
}
