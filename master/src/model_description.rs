//! Typed modelDescription.xml (the parts an importer needs), parsed with serde + quick-xml: FMI
//! 2.0 here, FMI 3.0 in [`crate::fmi3::model_description`], both into this version-neutral shape.
//! Errors name the file and what is wrong.

use serde::Deserialize;
use std::path::Path;

#[derive(Clone, Debug, Deserialize)]
pub struct ModelDescription {
    #[serde(rename = "@fmiVersion")]
    pub fmi_version: String,
    #[serde(rename = "@modelName")]
    pub model_name: String,
    #[serde(rename = "@guid")]
    pub guid: String,
    #[serde(rename = "@description", default)]
    pub description: String,
    #[serde(rename = "CoSimulation")]
    pub co_simulation: Option<Interface>,
    #[serde(rename = "ModelExchange")]
    pub model_exchange: Option<Interface>,
    #[serde(rename = "DefaultExperiment")]
    pub default_experiment: Option<DefaultExperiment>,
    #[serde(rename = "ModelVariables")]
    pub model_variables: ModelVariables,
    /// FMI 3.0 variables of types this master does not read, described for error messages.
    #[serde(skip)]
    pub unsupported: Vec<String>,
    /// FMI 3.0 structural parameters (UInt64, `causality="structuralParameter"`) with the
    /// values the arrays of this description are flattened with.
    #[serde(skip)]
    pub structural: Vec<StructuralParameter>,
    /// FMI 3.0 array variables, with their dimensions as declared (for `drillcosim info`).
    #[serde(skip)]
    pub arrays: Vec<ArrayVariable>,
    /// The FMI 3.0 description's text and origin, to flatten it again with other sizes
    /// ([`ModelDescription::resized`]); `None` for FMI 2.0.
    #[serde(skip)]
    pub source: Option<std::sync::Arc<(String, String)>>,
}

/// An FMI 3.0 structural parameter (UInt64) that sizes arrays.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct StructuralParameter {
    pub name: String,
    pub value_reference: u32,
    pub description: String,
    /// The description's start value.
    pub start: u64,
    pub min: Option<u64>,
    pub max: Option<u64>,
    /// The value the arrays are sized with: `start` unless the scenario gives one.
    pub value: u64,
    /// The scenario gives the value: the instance sets it in configuration mode.
    pub given: bool,
}

/// One extent of an FMI 3.0 array: fixed, or a structural parameter's value.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Extent {
    Fixed(u64),
    /// The parameter's value reference, name and the value used.
    Parameter(u32, String, u64),
}

/// An FMI 3.0 array variable as declared (its elements are scalars in `model_variables`).
#[derive(Clone, Debug)]
pub struct ArrayVariable {
    pub name: String,
    pub value_reference: u32,
    pub extents: Vec<Extent>,
}

impl ArrayVariable {
    /// `phi_elem[p]`, `m[2,3]`: the dimensions as declared, a structural parameter by name.
    pub fn symbolic(&self) -> String {
        let dims: Vec<String> = self
            .extents
            .iter()
            .map(|e| match e {
                Extent::Fixed(n) => n.to_string(),
                Extent::Parameter(_, name, _) => name.clone(),
            })
            .collect();
        format!("{}[{}]", self.name, dims.join(","))
    }

    /// The number of elements with the sizes used.
    pub fn len(&self) -> u64 {
        self.extents
            .iter()
            .map(|e| match e {
                Extent::Fixed(n) | Extent::Parameter(_, _, n) => *n,
            })
            .product()
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

#[derive(Clone, Debug, Deserialize)]
pub struct Interface {
    #[serde(rename = "@modelIdentifier")]
    pub model_identifier: String,
    #[serde(rename = "@canGetAndSetFMUstate", default)]
    pub can_get_and_set_fmu_state: bool,
    #[serde(rename = "@canSerializeFMUstate", default)]
    pub can_serialize_fmu_state: bool,
    #[serde(rename = "@canInterpolateInputs", default)]
    pub can_interpolate_inputs: bool,
    #[serde(rename = "@maxOutputDerivativeOrder", default)]
    pub max_output_derivative_order: u32,
}

#[derive(Clone, Debug, Default, Deserialize)]
pub struct DefaultExperiment {
    #[serde(rename = "@startTime")]
    pub start_time: Option<f64>,
    #[serde(rename = "@stopTime")]
    pub stop_time: Option<f64>,
    #[serde(rename = "@tolerance")]
    pub tolerance: Option<f64>,
    #[serde(rename = "@stepSize")]
    pub step_size: Option<f64>,
}

#[derive(Clone, Debug, Default, Deserialize)]
pub struct ModelVariables {
    #[serde(rename = "ScalarVariable", default)]
    pub variables: Vec<ScalarVariable>,
}

#[derive(Clone, Debug, Deserialize)]
pub struct ScalarVariable {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "@valueReference")]
    pub value_reference: u32,
    #[serde(rename = "@description", default)]
    pub description: String,
    #[serde(rename = "@causality", default = "local")]
    pub causality: String,
    #[serde(rename = "@variability", default = "continuous")]
    pub variability: String,
    #[serde(rename = "@initial")]
    pub initial: Option<String>,
    #[serde(rename = "Real")]
    pub real: Option<TypeAttrs>,
    #[serde(rename = "Integer")]
    pub integer: Option<TypeAttrs>,
    #[serde(rename = "Boolean")]
    pub boolean: Option<TypeAttrs>,
    #[serde(rename = "String")]
    pub string: Option<TypeAttrs>,
    #[serde(rename = "Enumeration")]
    pub enumeration: Option<TypeAttrs>,
    /// FMI 3.0: the array variable (its own value reference) and the element (row-major,
    /// 0-based) this scalar is; `None` for a scalar variable. `value_reference` is then the
    /// master's own reference for the element (see [`crate::fmi3::model_description`]).
    #[serde(skip)]
    pub element: Option<(u32, usize)>,
    /// FMI 3.0: the numeric type the version-neutral [`Type`] stands for (Real is Float64 or
    /// Float32, Integer one of the eight integer types, an Enumeration's values are Int64);
    /// `None` for FMI 2.0 and for Boolean and String.
    #[serde(skip)]
    pub width: Option<Width>,
}

/// An FMI 3.0 numeric type. The master carries every number as f64: exact for all of them
/// except 64-bit integers beyond ±2^53, which are refused (start values, values written, outputs
/// read) rather than rounded.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Width {
    Float64,
    Float32,
    Int8,
    UInt8,
    Int16,
    UInt16,
    Int32,
    UInt32,
    Int64,
    UInt64,
}

/// The largest integer every f64 below it represents exactly.
pub const EXACT_INTEGER: f64 = 9_007_199_254_740_992.0; // 2^53

impl Width {
    /// The FMI 3.0 type name (`Float32`, `Int8`, …).
    pub fn name(self) -> &'static str {
        match self {
            Width::Float64 => "Float64",
            Width::Float32 => "Float32",
            Width::Int8 => "Int8",
            Width::UInt8 => "UInt8",
            Width::Int16 => "Int16",
            Width::UInt16 => "UInt16",
            Width::Int32 => "Int32",
            Width::UInt32 => "UInt32",
            Width::Int64 => "Int64",
            Width::UInt64 => "UInt64",
        }
    }

    /// The integer values the type holds that the master carries exactly; `None` for floats.
    pub fn integer_range(self) -> Option<(f64, f64)> {
        Some(match self {
            Width::Float64 | Width::Float32 => return None,
            Width::Int8 => (i8::MIN as f64, i8::MAX as f64),
            Width::UInt8 => (0.0, u8::MAX as f64),
            Width::Int16 => (i16::MIN as f64, i16::MAX as f64),
            Width::UInt16 => (0.0, u16::MAX as f64),
            Width::Int32 => (i32::MIN as f64, i32::MAX as f64),
            Width::UInt32 => (0.0, u32::MAX as f64),
            Width::Int64 => (-EXACT_INTEGER, EXACT_INTEGER),
            Width::UInt64 => (0.0, EXACT_INTEGER),
        })
    }
}

fn local() -> String {
    "local".into()
}
fn continuous() -> String {
    "continuous".into()
}

/// Attributes of the type element; `start` is kept as text (its meaning depends on the type).
#[derive(Clone, Debug, Default, Deserialize)]
pub struct TypeAttrs {
    #[serde(rename = "@start")]
    pub start: Option<String>,
    #[serde(rename = "@unit")]
    pub unit: Option<String>,
    #[serde(rename = "@min")]
    pub min: Option<f64>,
    #[serde(rename = "@max")]
    pub max: Option<f64>,
    #[serde(rename = "@derivative")]
    pub derivative: Option<u32>,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Type {
    Real,
    Integer,
    Boolean,
    String,
    Enumeration,
}

impl ScalarVariable {
    pub fn ty(&self) -> Type {
        if self.real.is_some() {
            Type::Real
        } else if self.integer.is_some() {
            Type::Integer
        } else if self.boolean.is_some() {
            Type::Boolean
        } else if self.enumeration.is_some() {
            Type::Enumeration
        } else {
            Type::String
        }
    }

    pub fn attrs(&self) -> &TypeAttrs {
        const NONE: &TypeAttrs = &TypeAttrs {
            start: None,
            unit: None,
            min: None,
            max: None,
            derivative: None,
        };
        [
            &self.real,
            &self.integer,
            &self.boolean,
            &self.string,
            &self.enumeration,
        ]
        .into_iter()
        .find_map(|a| a.as_ref())
        .unwrap_or(NONE)
    }

    /// FMI 3.0 input derivatives are inputs with a `derivative` attribute (`der(u)`), not
    /// state derivatives.
    pub fn is_input_derivative(&self) -> bool {
        self.causality == "input" && self.real.as_ref().is_some_and(|r| r.derivative.is_some())
    }

    pub fn unit(&self) -> &str {
        self.attrs().unit.as_deref().unwrap_or("")
    }

    /// The type's name as its modelDescription spells it (`Real`, `Float32`, `UInt8`, …).
    pub fn type_name(&self) -> &'static str {
        match (self.ty(), self.width) {
            (Type::Real | Type::Integer, Some(w)) => w.name(),
            (Type::Real, None) => "Real",
            (Type::Integer, None) => "Integer",
            (Type::Boolean, _) => "Boolean",
            (Type::String, _) => "String",
            (Type::Enumeration, _) => "Enumeration",
        }
    }

    /// The integers an Integer or Enumeration variable holds (that the master carries
    /// exactly): its FMI 3.0 width's, else FMI 2.0's 32 bits; `None` for the other types.
    pub fn integer_range(&self) -> Option<(f64, f64)> {
        match (self.ty(), self.width) {
            (Type::Integer | Type::Enumeration, Some(w)) => w.integer_range(),
            (Type::Integer | Type::Enumeration, None) => Some(Width::Int32.integer_range()?),
            _ => None,
        }
    }
}

const CAUSALITIES: [&str; 7] = [
    "parameter",
    "structuralParameter",
    "calculatedParameter",
    "input",
    "output",
    "local",
    "independent",
];
const VARIABILITIES: [&str; 5] = ["constant", "fixed", "tunable", "discrete", "continuous"];

/// A C identifier: what FMI requires of a modelIdentifier, which becomes a file name.
pub fn is_c_identifier(s: &str) -> bool {
    let mut chars = s.chars();
    chars
        .next()
        .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_')
}

impl ModelDescription {
    /// Parses description text; `origin` names the file in errors.
    pub fn parse(xml: &str, origin: &str) -> Result<Self, String> {
        #[derive(Deserialize)]
        struct Version {
            #[serde(rename = "@fmiVersion")]
            fmi_version: String,
        }
        let version: Version = quick_xml::de::from_str(xml)
            .map_err(|e| format!("{origin}: invalid modelDescription.xml: {e}"))?;
        let md = match version.fmi_version.as_str() {
            "2.0" => Self::parse2(xml, origin)?,
            v if v.starts_with("3.") => crate::fmi3::model_description::parse(xml, origin)?,
            v => {
                return Err(format!(
                    "{origin}: fmiVersion=\"{v}\" is not supported (FMI 2.0 and 3.0)"
                ))
            }
        };
        md.validate(origin)?;
        Ok(md)
    }

    fn parse2(xml: &str, origin: &str) -> Result<Self, String> {
        let md: ModelDescription = quick_xml::de::from_str(xml)
            .map_err(|e| format!("{origin}: invalid modelDescription.xml: {e}"))?;
        // serde fills a missing element with its default: ask whether it was there at all.
        #[derive(Deserialize)]
        struct Presence {
            #[serde(rename = "ModelVariables")]
            model_variables: Option<serde::de::IgnoredAny>,
        }
        let presence: Presence = quick_xml::de::from_str(xml)
            .map_err(|e| format!("{origin}: invalid modelDescription.xml: {e}"))?;
        if presence.model_variables.is_none() {
            return Err(format!("{origin}: no <ModelVariables> element"));
        }
        Ok(md)
    }

    /// The checks common to both versions, on the neutral form.
    fn validate(&self, origin: &str) -> Result<(), String> {
        let md = self;
        if md.co_simulation.is_none() && md.model_exchange.is_none() {
            return Err(format!(
                "{origin}: neither <CoSimulation> nor <ModelExchange> is declared"
            ));
        }
        if md.guid.trim().is_empty() {
            return Err(format!(
                "{origin}: the guid (FMI 3.0: instantiationToken) attribute is empty"
            ));
        }
        for (tag, i) in [
            ("CoSimulation", &md.co_simulation),
            ("ModelExchange", &md.model_exchange),
        ] {
            if let Some(i) = i {
                if !is_c_identifier(&i.model_identifier) {
                    return Err(format!(
                        "{origin}: <{tag} modelIdentifier=\"{}\">: not a C identifier (FMI 2.0 §2.2.1: letters, digits and '_', not starting with a digit); it names the binary",
                        i.model_identifier
                    ));
                }
            }
        }
        let n = md.model_variables.variables.len();
        let mut seen = std::collections::HashSet::new();
        for (k, v) in md.model_variables.variables.iter().enumerate() {
            let at = format!("{origin}: variable {:?} (#{})", v.name, k + 1);
            if v.name.is_empty() || !seen.insert(v.name.as_str()) {
                return Err(format!("{at}: the name is empty or declared twice"));
            }
            if !CAUSALITIES.contains(&v.causality.as_str()) {
                return Err(format!("{at}: unknown causality {:?}", v.causality));
            }
            if !VARIABILITIES.contains(&v.variability.as_str()) {
                return Err(format!("{at}: unknown variability {:?}", v.variability));
            }
            let kinds = [&v.real, &v.integer, &v.boolean, &v.string, &v.enumeration];
            if kinds.iter().filter(|a| a.is_some()).count() != 1 {
                return Err(format!(
                    "{at}: needs exactly one type element (Real, Integer, Boolean, String or Enumeration)"
                ));
            }
            let a = v.attrs();
            if let (Some(lo), Some(hi)) = (a.min, a.max) {
                if lo > hi || lo.is_nan() || hi.is_nan() {
                    return Err(format!("{at}: min = {lo} exceeds max = {hi}"));
                }
            }
            if let Some(d) = a.derivative {
                if d == 0 || d as usize > n || d as usize == k + 1 {
                    return Err(format!(
                        "{at}: derivative=\"{d}\" does not index another variable (1…{n})"
                    ));
                }
            }
            if let (Some(text), Type::Real | Type::Integer) = (&a.start, v.ty()) {
                let x: f64 = text
                    .trim()
                    .parse()
                    .map_err(|_| format!("{at}: start {text:?} is not a number"))?;
                if let Some((lo, hi)) = v.integer_range() {
                    // Integers as integers: "9007199254740993" must not round into range.
                    let exact = text.trim().parse::<i128>().ok();
                    let inside = match exact {
                        Some(n) => (lo as i128..=hi as i128).contains(&n),
                        None => x.fract() == 0.0 && x >= lo && x <= hi,
                    };
                    if !inside {
                        return Err(format!(
                            "{at}: start {text:?} is not an integer of {} (from {lo} to {hi})",
                            v.type_name()
                        ));
                    }
                }
                if a.min.is_some_and(|lo| x < lo) || a.max.is_some_and(|hi| x > hi) {
                    return Err(format!(
                        "{at}: start {x} is outside [{}, {}]",
                        a.min.unwrap_or(f64::NEG_INFINITY),
                        a.max.unwrap_or(f64::INFINITY)
                    ));
                }
            }
        }
        Ok(())
    }

    /// This FMI 3.0 description flattened with the structural parameters `sizes` (value
    /// reference, value) on top of those already given; each given parameter is then set by
    /// the instance in configuration mode.
    pub fn resized(&self, sizes: &[(u32, u64)]) -> Result<Self, String> {
        let Some(source) = &self.source else {
            return Err(format!(
                "{:?} (FMI {}) has no structural parameters",
                self.model_name, self.fmi_version
            ));
        };
        let mut all: Vec<(u32, u64)> = self
            .structural
            .iter()
            .filter(|p| p.given)
            .map(|p| (p.value_reference, p.value))
            .collect();
        for &(vr, x) in sizes {
            all.retain(|(r, _)| *r != vr);
            all.push((vr, x));
        }
        let md = crate::fmi3::model_description::parse_sized(&source.0, &source.1, &all)?;
        md.validate(&source.1)?;
        Ok(md)
    }

    /// The structural parameter `name`, if this is one.
    pub fn structural_parameter(&self, name: &str) -> Option<&StructuralParameter> {
        self.structural.iter().find(|p| p.name == name)
    }

    /// Why this description has no (usable) variable `name`: for messages.
    pub fn no_variable(&self, name: &str) -> String {
        let quoted = format!("{name:?} (");
        match self.unsupported.iter().find(|u| u.starts_with(&quoted)) {
            Some(u) => format!(
                "{:?}: variable {u} is of a type this master does not read (of the FMI 3.0 \
                 UInt64 variables only structural parameters are supported)",
                self.model_name
            ),
            None => format!("{:?} has no variable {name:?}", self.model_name),
        }
    }

    pub fn read(path: &Path) -> Result<Self, String> {
        let xml = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
        Self::parse(&xml, &path.display().to_string())
    }

    pub fn variable(&self, name: &str) -> Option<&ScalarVariable> {
        self.model_variables
            .variables
            .iter()
            .find(|v| v.name == name)
    }

    /// The continuous states: the variables that `derivative` attributes name (1-based
    /// indices into the variable list), in the order of their derivatives.
    pub fn state_variables(&self) -> Vec<&ScalarVariable> {
        let vars = &self.model_variables.variables;
        vars.iter()
            .filter(|v| !v.is_input_derivative())
            .filter_map(|v| v.real.as_ref().and_then(|r| r.derivative))
            .filter_map(|i| vars.get((i as usize).checked_sub(1)?))
            .collect()
    }

    /// The ModelExchange states: the variables referenced by `derivative` attributes, in order.
    pub fn n_states(&self) -> usize {
        self.model_variables
            .variables
            .iter()
            .filter(|v| !v.is_input_derivative())
            .filter(|v| v.real.as_ref().is_some_and(|r| r.derivative.is_some()))
            .count()
    }
}
