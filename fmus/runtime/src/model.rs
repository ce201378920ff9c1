//! The trait a model implements to become an FMU. A model is parameters + states + a
//! right-hand side: everything FMI (state machine, value references, integration, FMU state)
//! lives in this crate, once.

use crate::{Values, Variable};
use serde::{de::DeserializeOwned, Serialize};

/// The default experiment written into the modelDescription.
#[derive(Clone, Copy, Debug)]
pub struct Experiment {
    pub start: f64,
    pub stop: f64,
    pub step: f64,
    pub tolerance: f64,
}

/// Static facts about a model.
#[derive(Clone, Copy, Debug)]
pub struct ModelInfo {
    /// modelName and modelIdentifier (the shared library's name).
    pub name: &'static str,
    pub description: &'static str,
    /// The variable table (value reference = index). A function so that models whose variable
    /// count depends on a structural constant can build their table once at run time.
    pub variables: fn() -> &'static [Variable],
    pub experiment: Experiment,
    /// Largest internal step of the co-simulation integrator, s (resolves the fastest dynamics).
    pub max_step: f64,
}

impl ModelInfo {
    pub fn vars(&self) -> &'static [Variable] {
        (self.variables)()
    }
}

pub trait Model: Clone + Send + Serialize + DeserializeOwned + 'static {
    const INFO: ModelInfo;

    /// Checks the parameters beyond their declared bounds and builds the model's internal state
    /// from the values. May overwrite values (e.g. make initial states consistent). Called when
    /// initialisation ends, and also whenever an importer reads values during initialisation
    /// mode (the states and outputs it computes are shown then): so it must be idempotent,
    /// `initialize` applied to its own result changes nothing. An `Err` names the variable and
    /// value at fault.
    fn initialize(v: &mut Values) -> Result<Self, String>;

    /// Computes every state derivative and every calculated output/local from the parameters,
    /// inputs and states in `v` at time `t`. Must be a pure function of `v`, `t` and `self`
    /// (integrators call it at trial points).
    fn evaluate(&self, v: &mut Values, t: f64) -> Result<(), String>;

    /// An integrator step was accepted at `t`; `v` was just evaluated there. Models with a
    /// history memory record it here (never at trial points).
    fn step_accepted(&mut self, _v: &Values, _t: f64) {}

    /// Checks model data restored from an FMU state (fmi2SetFMUstate, fmi2DeSerializeFMUstate)
    /// against the restored values: the runtime has already checked the values, the mode and
    /// the integrator. The default rebuilds the model from the values, which refuses parameters
    /// that `initialize` would refuse. Models with a history memory also check that memory.
    fn check_restored(&self, v: &Values) -> Result<(), String> {
        Self::initialize(&mut v.clone()).map(|_| ())
    }
}
