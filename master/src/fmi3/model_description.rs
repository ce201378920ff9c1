//! FMI 3.0 modelDescription.xml, read into the master's version-neutral [`ModelDescription`]:
//! the master works on scalars, so an array variable becomes one scalar per element, named as
//! FMI 3.0's structured naming convention does (`x[1]`, `x[2]`, …, row-major, 1-based). Each
//! element gets a value reference of its own above the FMU's (the master's variable lists stay
//! one reference per scalar) and carries the array's value reference and its index in
//! [`ScalarVariable::element`]; the FMI 3.0 importer reads and writes whole arrays and picks
//! the elements.
//!
//! Float64 and Float32 map to the version-neutral Real, the eight integer types to Integer,
//! Boolean, String and Enumeration (Int64-valued in FMI 3.0) to themselves; the FMI 3.0 type is
//! kept in [`ScalarVariable::width`] for the importer's calls and the range checks. UInt64
//! structural parameters, which size arrays (`<Dimension valueReference>`), are
//! [`ModelDescription::structural`]: flattened at their start values by [`parse`], at given
//! values by [`parse_sized`] (a scenario's `p = 8`, which the instance then sets in
//! configuration mode). Binary and Clock variables are listed in
//! [`ModelDescription::unsupported`] (for `drillcosim info`) and left out of the variables: a
//! scenario that names one gets "has no variable" and why.

use crate::model_description::{
    ArrayVariable, DefaultExperiment, Extent, Interface, ModelDescription, ModelVariables,
    ScalarVariable, StructuralParameter, TypeAttrs, Width,
};
use serde::Deserialize;
use std::collections::HashMap;

#[derive(Debug, Deserialize)]
struct Md3 {
    #[serde(rename = "@modelName")]
    model_name: String,
    #[serde(rename = "@instantiationToken")]
    token: String,
    #[serde(rename = "@description", default)]
    description: String,
    #[serde(rename = "CoSimulation")]
    co_simulation: Option<Interface3>,
    #[serde(rename = "ModelExchange")]
    model_exchange: Option<Interface3>,
    #[serde(rename = "ScheduledExecution")]
    scheduled_execution: Option<serde::de::IgnoredAny>,
    #[serde(rename = "DefaultExperiment")]
    default_experiment: Option<DefaultExperiment>,
    #[serde(rename = "TypeDefinitions")]
    type_definitions: Option<Types3>,
    #[serde(rename = "ModelVariables")]
    model_variables: Option<Vars3>,
}

#[derive(Debug, Default, Deserialize)]
struct Types3 {
    #[serde(rename = "$value", default)]
    list: Vec<Type3>,
}

/// A type definition: its name and unit (the other attributes are not needed).
#[derive(Debug, Deserialize)]
struct Type3 {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "@unit")]
    unit: Option<String>,
}

#[derive(Debug, Deserialize)]
struct Interface3 {
    #[serde(rename = "@modelIdentifier")]
    model_identifier: String,
    #[serde(rename = "@canGetAndSetFMUState", default)]
    can_get_and_set_fmu_state: bool,
    #[serde(rename = "@canSerializeFMUState", default)]
    can_serialize_fmu_state: bool,
    #[serde(rename = "@maxOutputDerivativeOrder", default)]
    max_output_derivative_order: u32,
}

#[derive(Debug, Default, Deserialize)]
struct Vars3 {
    #[serde(rename = "$value", default)]
    list: Vec<Var3>,
}

/// One typed variable element; the element name is the type.
#[derive(Debug, Deserialize)]
enum Var3 {
    Float64(Attrs3),
    Float32(Attrs3),
    Int8(Attrs3),
    UInt8(Attrs3),
    Int16(Attrs3),
    UInt16(Attrs3),
    Int32(Attrs3),
    UInt32(Attrs3),
    Int64(Attrs3),
    /// A structural parameter (FMI 3.0 sizes arrays with UInt64 ones) or a plain UInt64.
    UInt64(Attrs3),
    Boolean(Attrs3),
    String(Attrs3),
    Enumeration(Attrs3),
    Binary(Named),
    Clock(Named),
    #[serde(other)]
    Other,
}

/// A variable of a type the master does not carry: its name, for messages.
#[derive(Debug, Deserialize)]
struct Named {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "@valueReference")]
    value_reference: u32,
}

impl Var3 {
    /// The attributes, the version-neutral type slot (Real, Integer, Boolean, String,
    /// Enumeration = 0…4) and the FMI 3.0 width of a variable the master carries.
    fn carried(&self) -> Option<(&Attrs3, usize, Option<Width>)> {
        Some(match self {
            Var3::Float64(a) => (a, 0, Some(Width::Float64)),
            Var3::Float32(a) => (a, 0, Some(Width::Float32)),
            Var3::Int8(a) => (a, 1, Some(Width::Int8)),
            Var3::UInt8(a) => (a, 1, Some(Width::UInt8)),
            Var3::Int16(a) => (a, 1, Some(Width::Int16)),
            Var3::UInt16(a) => (a, 1, Some(Width::UInt16)),
            Var3::Int32(a) => (a, 1, Some(Width::Int32)),
            Var3::UInt32(a) => (a, 1, Some(Width::UInt32)),
            Var3::Int64(a) => (a, 1, Some(Width::Int64)),
            Var3::UInt64(a) => (a, 1, Some(Width::UInt64)),
            Var3::Boolean(a) => (a, 2, None),
            Var3::String(a) => (a, 3, None),
            Var3::Enumeration(a) => (a, 4, Some(Width::Int64)),
            Var3::Binary(_) | Var3::Clock(_) | Var3::Other => return None,
        })
    }

    fn value_reference(&self) -> Option<u32> {
        match self {
            Var3::Binary(n) | Var3::Clock(n) => Some(n.value_reference),
            Var3::Other => None,
            v => v.carried().map(|(a, _, _)| a.value_reference),
        }
    }
}

#[derive(Debug, Deserialize)]
struct Attrs3 {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "@valueReference")]
    value_reference: u32,
    #[serde(rename = "@description", default)]
    description: String,
    #[serde(rename = "@causality", default = "local")]
    causality: String,
    #[serde(rename = "@variability")]
    variability: Option<String>,
    #[serde(rename = "@initial")]
    initial: Option<String>,
    #[serde(rename = "@start")]
    start: Option<String>,
    #[serde(rename = "@unit")]
    unit: Option<String>,
    #[serde(rename = "@declaredType")]
    declared_type: Option<String>,
    #[serde(rename = "@min")]
    min_text: Option<String>,
    #[serde(rename = "@max")]
    max_text: Option<String>,
    #[serde(rename = "@derivative")]
    derivative: Option<u32>,
    #[serde(rename = "Dimension", default)]
    dimensions: Vec<Dimension>,
    /// A String variable's start is a child element in FMI 3.0.
    #[serde(rename = "Start", default)]
    string_start: Vec<StringStart>,
}

#[derive(Debug, Deserialize)]
struct Dimension {
    #[serde(rename = "@start")]
    start: Option<u64>,
    #[serde(rename = "@valueReference")]
    value_reference: Option<u32>,
}

#[derive(Debug, Deserialize)]
struct StringStart {
    #[serde(rename = "@value", default)]
    value: String,
}

fn local() -> String {
    "local".into()
}

/// The largest array the master flattens (elements per variable): beyond it a description is
/// more likely corrupt than meant for connection by name.
pub const MAX_ELEMENTS: u64 = 1 << 20;

/// The row-major element names of an array of the given extents, 1-based: `x[1,2]`.
fn element_names(name: &str, extents: &[u64]) -> Vec<String> {
    let total: u64 = extents.iter().product();
    (0..total)
        .map(|mut k| {
            let mut idx = vec![0; extents.len()];
            for (d, &n) in extents.iter().enumerate().rev() {
                idx[d] = k % n + 1;
                k /= n;
            }
            let list: Vec<String> = idx.iter().map(u64::to_string).collect();
            format!("{name}[{}]", list.join(","))
        })
        .collect()
}

pub fn parse(xml: &str, origin: &str) -> Result<ModelDescription, String> {
    parse_sized(xml, origin, &[])
}

/// As [`parse`], with the UInt64 structural parameters `sizes` (value reference, value) in place
/// of their start values: the arrays they size are flattened with those. The element start
/// values of an array so resized are unknown unless the description gives one for all (the FMU
/// resets a resized array to its own defaults).
pub fn parse_sized(
    xml: &str,
    origin: &str,
    sizes: &[(u32, u64)],
) -> Result<ModelDescription, String> {
    let md: Md3 = quick_xml::de::from_str(xml)
        .map_err(|e| format!("{origin}: invalid FMI 3.0 modelDescription.xml: {e}"))?;
    if md.co_simulation.is_none() && md.model_exchange.is_none() && md.scheduled_execution.is_some()
    {
        return Err(format!(
            "{origin}: the FMU declares only <ScheduledExecution>, which this master does not \
             run (it imports Co-Simulation)"
        ));
    }
    let vars = md
        .model_variables
        .ok_or_else(|| format!("{origin}: no <ModelVariables> element"))?;
    // Sizes set by structural parameters: the given value, else the start value. Int32
    // structural parameters (not FMI 3.0's kind for sizes) are read at their start.
    let mut structural_params = Vec::new();
    let mut dims: HashMap<u32, (String, u64, u64)> = HashMap::new();
    for v in &vars.list {
        let (a, uint) = match v {
            Var3::UInt64(a) => (a, true),
            Var3::Int32(a) => (a, false),
            _ => continue,
        };
        if a.causality != "structuralParameter" {
            continue;
        }
        let at = format!("{origin}: structural parameter {:?}", a.name);
        let whole = |what: &str, t: &str| -> Result<u64, String> {
            t.trim()
                .parse::<u64>()
                .map_err(|_| format!("{at}: {what} {t:?} is not a whole number ≥ 0"))
        };
        let Some(start) = a.start.as_deref() else {
            if uint {
                return Err(format!("{at}: no start value"));
            }
            continue;
        };
        let start = whole("start", start)?;
        if !uint {
            dims.insert(a.value_reference, (a.name.clone(), start, start));
            continue;
        }
        let bound = |b: &Option<String>, what: &str| -> Result<Option<u64>, String> {
            b.as_deref().map(|t| whole(what, t)).transpose()
        };
        let (min, max) = (bound(&a.min_text, "min")?, bound(&a.max_text, "max")?);
        let given = sizes
            .iter()
            .find(|(r, _)| *r == a.value_reference)
            .map(|s| s.1);
        let value = given.unwrap_or(start);
        dims.insert(a.value_reference, (a.name.clone(), start, value));
        structural_params.push(StructuralParameter {
            name: a.name.clone(),
            value_reference: a.value_reference,
            description: a.description.clone(),
            start,
            min,
            max,
            value,
            given: given.is_some(),
        });
    }
    for (vr, _) in sizes {
        if !structural_params.iter().any(|p| p.value_reference == *vr) {
            return Err(format!(
                "{origin}: value reference {vr} is not a UInt64 structural parameter"
            ));
        }
    }
    // A variable's unit is its own or its declared type's.
    let type_units: HashMap<String, String> = md
        .type_definitions
        .map(|t| t.list)
        .unwrap_or_default()
        .into_iter()
        .filter_map(|t| Some((t.name, t.unit?)))
        .collect();
    let mut out = Vec::new();
    let mut arrays = Vec::new();
    let mut unsupported = Vec::new();
    // (value reference, element) → 1-based index in `out`, for the derivative attributes.
    let mut index: HashMap<(u32, usize), usize> = HashMap::new();
    let mut pending_derivatives = Vec::new();
    let mut next_ref = vars
        .list
        .iter()
        .filter_map(Var3::value_reference)
        .max()
        .unwrap_or(0)
        .checked_add(1)
        .ok_or_else(|| {
            format!(
                "{origin}: value reference {} leaves none for array elements",
                u32::MAX
            )
        })?;
    for v in &vars.list {
        let Some((a, slot, width)) = v.carried() else {
            unsupported.push(match v {
                Var3::Binary(n) => format!("{:?} (Binary)", n.name),
                Var3::Clock(n) => format!("{:?} (Clock)", n.name),
                _ => "a variable of a type FMI 3.0 does not define".to_string(),
            });
            continue;
        };
        if a.causality == "structuralParameter" && matches!(v, Var3::UInt64(_)) {
            continue;
        }
        // A 64-bit start value beyond what an f64 holds exactly: the variable cannot be carried
        // (its FMU still loads; naming the variable says why).
        if let Some((lo, hi)) = width.filter(|_| slot == 1).and_then(Width::integer_range) {
            let beyond = a
                .start
                .as_deref()
                .unwrap_or("")
                .split_whitespace()
                .any(|t| {
                    t.parse::<i128>()
                        .is_ok_and(|n| !(lo as i128..=hi as i128).contains(&n))
                });
            if beyond && matches!(width, Some(Width::Int64 | Width::UInt64)) {
                unsupported.push(format!(
                    "{:?} ({}: its start is beyond the ±2^53 the master carries exactly)",
                    a.name,
                    width.map_or("", Width::name)
                ));
                continue;
            }
        }
        let at = format!("{origin}: variable {:?}", a.name);
        let number = |b: &Option<String>, what: &str| -> Result<Option<f64>, String> {
            b.as_deref()
                .map(|t| {
                    t.trim()
                        .parse::<f64>()
                        .map_err(|_| format!("{at}: {what} {t:?} is not a number"))
                })
                .transpose()
        };
        let (min, max) = (number(&a.min_text, "min")?, number(&a.max_text, "max")?);
        let mut extents = Vec::new();
        let mut declared = Vec::new();
        // Sized as the description's start values say: its start values must fit.
        let mut as_described = true;
        for d in &a.dimensions {
            let n = match (d.start, d.value_reference) {
                (Some(n), None) => {
                    declared.push(Extent::Fixed(n));
                    n
                }
                (None, Some(vr)) => {
                    let (name, start, value) = dims.get(&vr).cloned().ok_or_else(|| {
                        format!("{at}: <Dimension valueReference=\"{vr}\"> names no structural parameter with a start value")
                    })?;
                    as_described &= start == value;
                    declared.push(Extent::Parameter(vr, name, value));
                    value
                }
                _ => {
                    return Err(format!(
                        "{at}: a <Dimension> needs exactly one of start and valueReference"
                    ))
                }
            };
            extents.push(n);
        }
        let total = extents
            .iter()
            .try_fold(1u64, |p, &n| p.checked_mul(n))
            .unwrap_or(u64::MAX);
        if total > MAX_ELEMENTS {
            return Err(format!(
                "{at}: {total} elements, more than this master flattens ({MAX_ELEMENTS})"
            ));
        }
        if !extents.is_empty() {
            arrays.push(ArrayVariable {
                name: a.name.clone(),
                value_reference: a.value_reference,
                extents: declared,
            });
        }
        let starts: Vec<String> = if slot == 3 {
            a.string_start.iter().map(|s| s.value.clone()).collect()
        } else {
            a.start
                .as_deref()
                .map(|s| s.split_whitespace().map(str::to_owned).collect())
                .unwrap_or_default()
        };
        let names = if extents.is_empty() {
            vec![a.name.clone()]
        } else {
            element_names(&a.name, &extents)
        };
        let starts = if !as_described && starts.len() != 1 && starts.len() != names.len() {
            // Resized: the FMU's own start values, which the description does not list.
            Vec::new()
        } else {
            starts
        };
        if !starts.is_empty() && starts.len() != 1 && starts.len() != names.len() {
            return Err(format!(
                "{at}: {} start values for {} elements",
                starts.len(),
                names.len()
            ));
        }
        let variability = a.variability.clone().unwrap_or_else(|| {
            // FMI 3.0's default: continuous for Float64, discrete for the others.
            if slot == 0 { "continuous" } else { "discrete" }.to_string()
        });
        for (k, name) in names.into_iter().enumerate() {
            let start = starts.get(k).or(starts.first()).cloned();
            let attrs = TypeAttrs {
                start,
                unit: a.unit.clone().or_else(|| {
                    a.declared_type
                        .as_ref()
                        .and_then(|d| type_units.get(d).cloned())
                }),
                min,
                max,
                derivative: None,
            };
            let value_reference = if extents.is_empty() {
                a.value_reference
            } else {
                next_ref = next_ref.checked_add(1).ok_or_else(|| {
                    format!("{at}: no value references left for the array's elements")
                })?;
                next_ref - 1
            };
            let mut sv = ScalarVariable {
                name,
                value_reference,
                description: a.description.clone(),
                causality: a.causality.clone(),
                variability: variability.clone(),
                initial: a.initial.clone(),
                real: None,
                integer: None,
                boolean: None,
                string: None,
                enumeration: None,
                element: (!extents.is_empty()).then_some((a.value_reference, k)),
                width,
            };
            *[
                &mut sv.real,
                &mut sv.integer,
                &mut sv.boolean,
                &mut sv.string,
                &mut sv.enumeration,
            ][slot] = Some(attrs);
            out.push(sv);
            index.insert((a.value_reference, k), out.len());
            if let Some(d) = a.derivative {
                pending_derivatives.push((out.len() - 1, d, k));
            }
        }
    }
    for (i, vr, k) in pending_derivatives {
        let target = index.get(&(vr, k)).or_else(|| index.get(&(vr, 0)));
        let Some(&t) = target else {
            return Err(format!(
                "{origin}: variable {:?}: derivative=\"{vr}\" is not the value reference of a variable",
                out[i].name
            ));
        };
        if let Some(r) = out[i].real.as_mut() {
            r.derivative = Some(t as u32);
        }
    }
    // FMI 3.0 has no canInterpolateInputs: input derivatives are input variables `der(u)` whose
    // `derivative` names the input. An FMU interpolates when every Real input has one.
    let real_inputs: Vec<usize> = (0..out.len())
        .filter(|&i| out[i].causality == "input" && out[i].real.is_some())
        .filter(|&i| !out[i].is_input_derivative())
        .collect();
    let interpolates = !real_inputs.is_empty()
        && real_inputs.iter().all(|&i| {
            out.iter().any(|d| {
                d.is_input_derivative()
                    && d.real.as_ref().and_then(|r| r.derivative) == Some(i as u32 + 1)
            })
        });
    let interface = |i: Option<Interface3>| {
        i.map(|i| Interface {
            model_identifier: i.model_identifier,
            can_get_and_set_fmu_state: i.can_get_and_set_fmu_state,
            can_serialize_fmu_state: i.can_serialize_fmu_state,
            can_interpolate_inputs: interpolates,
            max_output_derivative_order: i.max_output_derivative_order,
        })
    };
    Ok(ModelDescription {
        fmi_version: "3.0".into(),
        model_name: md.model_name,
        guid: md.token,
        description: md.description,
        co_simulation: interface(md.co_simulation),
        model_exchange: interface(md.model_exchange),
        default_experiment: md.default_experiment,
        model_variables: ModelVariables { variables: out },
        unsupported,
        structural: structural_params,
        arrays,
        source: Some(std::sync::Arc::new((xml.to_string(), origin.to_string()))),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model_description::Type;

    const XML: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="A" instantiationToken="{t}">
  <CoSimulation modelIdentifier="A" canGetAndSetFMUState="true"/>
  <TypeDefinitions><Float64Type name="Speed" unit="m/s"/></TypeDefinitions>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous"/>
    <UInt64 name="n" valueReference="1" causality="structuralParameter" variability="fixed" start="3"/>
    <Float64 name="x" valueReference="2" causality="output" start="1 2 3" unit="m">
      <Dimension valueReference="1"/>
    </Float64>
    <Float64 name="der(x)" valueReference="3" derivative="2" start="0" declaredType="Speed">
      <Dimension valueReference="1"/>
    </Float64>
    <Float64 name="m" valueReference="4" causality="parameter" variability="fixed" start="0 1 2 3 4 5">
      <Dimension start="2"/><Dimension start="3"/>
    </Float64>
    <UInt8 name="u8" valueReference="5" causality="output"/>
    <Boolean name="on" valueReference="6" causality="input" start="true"/>
    <String name="label" valueReference="7" causality="parameter" variability="fixed"><Start value="hi"/></String>
    <Binary name="blob" valueReference="8" causality="output"/>
    <Float32 name="f" valueReference="9" causality="input" start="0.5"/>
    <UInt64 name="seed" valueReference="10" causality="parameter" variability="fixed" start="18446744073709551615"/>
    <Int64 name="i64" valueReference="11" causality="parameter" variability="fixed" start="-9007199254740992"/>
  </ModelVariables>
</fmiModelDescription>"#;

    #[test]
    fn arrays_become_elements_and_derivatives_follow_them() {
        let md = parse(XML, "t.xml").unwrap();
        let names: Vec<&str> = md
            .model_variables
            .variables
            .iter()
            .map(|v| v.name.as_str())
            .collect();
        assert_eq!(
            names,
            [
                "time",
                "x[1]",
                "x[2]",
                "x[3]",
                "der(x)[1]",
                "der(x)[2]",
                "der(x)[3]",
                "m[1,1]",
                "m[1,2]",
                "m[1,3]",
                "m[2,1]",
                "m[2,2]",
                "m[2,3]",
                "u8",
                "on",
                "label",
                "f",
                "i64"
            ]
        );
        let x2 = md.variable("x[2]").unwrap();
        // Element references start above the FMU's largest (11).
        assert_eq!((x2.value_reference, x2.element), (13, Some((2, 1))));
        assert_eq!(md.variable("time").unwrap().element, None);
        assert_eq!(x2.attrs().start.as_deref(), Some("2"));
        assert_eq!(x2.unit(), "m");
        assert_eq!(
            md.variable("der(x)[3]").unwrap().unit(),
            "m/s",
            "from the declared type"
        );
        assert_eq!(
            md.variable("m[2,1]").unwrap().attrs().start.as_deref(),
            Some("3")
        );
        // der(x)[k] names x[k] by its 1-based position.
        let states: Vec<&str> = md
            .state_variables()
            .iter()
            .map(|v| v.name.as_str())
            .collect();
        assert_eq!(states, ["x[1]", "x[2]", "x[3]"]);
        assert_eq!(
            md.unsupported,
            [
                "\"blob\" (Binary)",
                "\"seed\" (UInt64: its start is beyond the ±2^53 the master carries exactly)"
            ],
            "n is a structural parameter"
        );
        assert_eq!(md.variable("i64").unwrap().type_name(), "Int64");
        let (u8, f) = (md.variable("u8").unwrap(), md.variable("f").unwrap());
        assert_eq!((u8.ty(), u8.type_name()), (Type::Integer, "UInt8"));
        assert_eq!(u8.integer_range(), Some((0.0, 255.0)));
        assert_eq!(
            (f.ty(), f.type_name(), f.variability.as_str()),
            (Type::Real, "Float32", "continuous")
        );
        assert_eq!(md.variable("x[1]").unwrap().type_name(), "Float64");
        assert_eq!(md.structural.len(), 1);
        assert_eq!((md.structural[0].start, md.structural[0].value), (3, 3));
        assert_eq!(
            md.variable("label").unwrap().attrs().start.as_deref(),
            Some("hi")
        );
        assert_eq!(md.variable("on").unwrap().variability, "discrete");
    }

    #[test]
    fn a_structural_parameter_given_resizes_its_arrays() {
        let md = parse_sized(XML, "t.xml", &[(1, 5)]).unwrap();
        let p = &md.structural[0];
        assert_eq!((p.start, p.value, p.given), (3, 5, true));
        let x: Vec<&ScalarVariable> = md
            .model_variables
            .variables
            .iter()
            .filter(|v| v.element.is_some_and(|e| e.0 == 2))
            .collect();
        assert_eq!(x.len(), 5);
        assert_eq!(x[4].name, "x[5]");
        // "1 2 3" is for n = 3: at n = 5 the FMU's own defaults, unknown to the master.
        assert!(x.iter().all(|v| v.attrs().start.is_none()));
        // A single start value holds for every size.
        assert_eq!(
            md.variable("der(x)[5]").unwrap().attrs().start.as_deref(),
            Some("0")
        );
        assert_eq!(md.state_variables().len(), 5);
        // Fixed extents stay, and the arrays keep their symbolic form.
        assert_eq!(
            md.variable("m[2,3]").unwrap().attrs().start.as_deref(),
            Some("5")
        );
        let symbolic: Vec<String> = md.arrays.iter().map(|a| a.symbolic()).collect();
        assert_eq!(symbolic, ["x[n]", "der(x)[n]", "m[2,3]"]);
        assert_eq!(md.arrays[0].len(), 5);
        // Resizing again composes; only UInt64 structural parameters can be given.
        let md3 = parse(XML, "t.xml").unwrap().resized(&[(1, 2)]).unwrap();
        assert_eq!(md3.state_variables().len(), 2);
        let e = parse_sized(XML, "t.xml", &[(4, 2)]).unwrap_err();
        assert!(
            e.contains("value reference 4 is not a UInt64 structural parameter"),
            "{e}"
        );
    }

    #[test]
    fn a_dimension_without_a_size_is_refused() {
        let bad = XML.replace(
            r#"<Dimension start="2"/>"#,
            r#"<Dimension valueReference="9"/>"#,
        );
        let e = parse(&bad, "t.xml").unwrap_err();
        assert!(
            e.contains("\"m\"") && e.contains("valueReference=\"9\""),
            "{e}"
        );
        let bad = XML.replace(r#"start="1 2 3""#, r#"start="1 2""#);
        let e = parse(&bad, "t.xml").unwrap_err();
        assert!(e.contains("2 start values for 3 elements"), "{e}");
    }
}
