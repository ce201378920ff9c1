//! Typed FMI 2.0 modelDescription.xml (the parts an importer needs), parsed with serde +
//! quick-xml. Errors name the file and what is wrong.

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

    pub fn unit(&self) -> &str {
        self.attrs().unit.as_deref().unwrap_or("")
    }
}

impl ModelDescription {
    /// Parses description text; `origin` names the file in errors.
    pub fn parse(xml: &str, origin: &str) -> Result<Self, String> {
        let md: ModelDescription = quick_xml::de::from_str(xml)
            .map_err(|e| format!("{origin}: invalid modelDescription.xml: {e}"))?;
        if md.fmi_version != "2.0" {
            return Err(format!(
                "{origin}: fmiVersion=\"{}\" is not supported (FMI 2.0 only)",
                md.fmi_version
            ));
        }
        if md.co_simulation.is_none() && md.model_exchange.is_none() {
            return Err(format!(
                "{origin}: neither <CoSimulation> nor <ModelExchange> is declared"
            ));
        }
        let mut seen = std::collections::HashMap::new();
        for v in &md.model_variables.variables {
            if let Some(other) = seen.insert(v.name.as_str(), v.value_reference) {
                let _ = other;
                return Err(format!(
                    "{origin}: variable name {:?} is declared twice",
                    v.name
                ));
            }
        }
        Ok(md)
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
            .filter_map(|v| v.real.as_ref().and_then(|r| r.derivative))
            .filter_map(|i| vars.get((i as usize).checked_sub(1)?))
            .collect()
    }

    /// The ModelExchange states: the variables referenced by `derivative` attributes, in order.
    pub fn n_states(&self) -> usize {
        self.model_variables
            .variables
            .iter()
            .filter(|v| v.real.as_ref().is_some_and(|r| r.derivative.is_some()))
            .count()
    }
}
