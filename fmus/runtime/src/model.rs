//! The trait a model implements to become an FMU. A model is parameters + states + a
//! right-hand side: everything FMI (state machine, value references, integration, FMU state)
//! lives in this crate, once.

use crate::{Values, Variable};
use serde::{de::DeserializeOwned, Serialize};
use std::collections::BTreeMap;
use std::sync::Mutex;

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
    /// The parameter that sizes the model's arrays, if it has one (TorsionChain's p,
    /// FluidPipe's N): a structural parameter of the FMI 3.0 FMU. FMI 2.0 fixes it to its
    /// start value (the number of states is part of an FMI 2.0 description).
    pub structural: Option<Structural>,
}

impl ModelInfo {
    pub fn vars(&self) -> &'static [Variable] {
        (self.variables)()
    }

    /// The variable table and the integrator's largest step for size `n` of the structural
    /// parameter (the binary's own table when the model has none).
    pub fn sized(&self, n: usize) -> (&'static [Variable], f64) {
        match self.structural {
            Some(s) => ((s.table)(n), (s.max_step)(n)),
            None => (self.vars(), self.max_step),
        }
    }
}

/// An Integer parameter that sets the size of every array of the model (each array has exactly
/// that many elements). FMI 3.0 declares it a UInt64 `structuralParameter` referenced by the
/// arrays' `<Dimension>`, settable in Configuration Mode within `[min, max]`; resizing builds the
/// variable table for the new size. `min` ≥ 1: an array of the table has at least one element
/// (the standard would allow empty arrays; the models need at least one element or mode).
#[derive(Clone, Copy, Debug)]
pub struct Structural {
    /// Its value reference, the same in every size's table (a named variable before the arrays).
    pub vr: usize,
    pub min: usize,
    pub max: usize,
    /// The table for size n: [`ModelInfo::variables`] is the table of the binary's default size.
    /// Built once per size and kept ([`Tables`]).
    pub table: fn(usize) -> &'static [Variable],
    /// Largest internal Co-Simulation step for size n, s (more modes are faster).
    pub max_step: fn(usize) -> f64,
    /// Its description in FMI 3.0 (the table's says how FMI 2.0 fixes it).
    pub description: &'static str,
}

/// Variable tables built at run time, one per size: each is built and leaked once per process
/// (so a table is `&'static` like a compile-time one), at most `max - min + 1` of them.
pub struct Tables(Mutex<BTreeMap<usize, &'static [Variable]>>);

impl Tables {
    pub const fn new() -> Self {
        Tables(Mutex::new(BTreeMap::new()))
    }

    /// The table for size `n`, built by `build` the first time it is asked for.
    pub fn get(&self, n: usize, build: fn(usize) -> Vec<Variable>) -> &'static [Variable] {
        let mut built = self.0.lock().unwrap_or_else(|e| e.into_inner());
        built
            .entry(n)
            .or_insert_with(|| Box::leak(build(n).into_boxed_slice()))
    }
}

impl Default for Tables {
    fn default() -> Self {
        Self::new()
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
