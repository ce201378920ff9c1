//! One FMU instance: the version-neutral core of the FMI 2.0 and FMI 3.0 layers. The state
//! machine around a [`Model`], values and their checks, logging, the Co-Simulation integrator
//! with input interpolation, Model Exchange and the FMU state live here once; the C ABIs
//! (`ffi` for FMI 2.0, `ffi3` for FMI 3.0) only convert pointers, catch panics and name the
//! function. Messages name the function of the version the instance was created by.

use crate::abi::*;
use crate::abi3::{fmi3InstanceEnvironment, fmi3LogMessageCallback};
use crate::description3::Layout;
use crate::integrator::{Dopri5, OdeSystem};
use crate::variables::{fmi_name, Causality, VarType, Variability, Variable};
use crate::{Model, Values};
use std::collections::HashMap;
use std::ffi::CString;
use std::sync::Arc;

/// The FMI version of the C ABI an instance was created through.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Fmi {
    V2,
    V3,
}

/// The importer's callbacks: FMI 2.0's struct, or FMI 3.0's environment and log callback.
#[derive(Clone, Copy)]
pub enum Callbacks {
    V2(fmi2CallbackFunctions),
    V3 {
        environment: fmi3InstanceEnvironment,
        log: fmi3LogMessageCallback,
    },
}

impl Callbacks {
    pub fn version(&self) -> Fmi {
        match self {
            Callbacks::V2(_) => Fmi::V2,
            Callbacks::V3 { .. } => Fmi::V3,
        }
    }
}

/// Model states (FMI 2.0 §4.2.4 for CS, §3.2.3 for ME; FMI 3.0 §3.2 and §4.2, where
/// `StepComplete` is the Step Mode and `Instantiated` the Instantiated state).
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Mode {
    Instantiated,
    /// FMI 3.0 Configuration Mode: only the structural parameter may be set.
    ConfigurationMode,
    InitializationMode,
    /// Co-simulation, between communication steps.
    StepComplete,
    /// Model exchange.
    EventMode,
    ContinuousTimeMode,
    Terminated,
    Error,
}

/// Why a call failed.
#[derive(Debug)]
pub enum Fail {
    /// Wrong call for the current mode, or a bad argument: fmi2Error, the mode is unchanged.
    Refused(String),
    /// The model or solver failed: fmi2Error and the instance enters `Error`.
    Failed(String),
}

pub type Outcome<T = ()> = Result<T, Fail>;

fn refuse<T>(msg: impl Into<String>) -> Outcome<T> {
    Err(Fail::Refused(msg.into()))
}

/// Log categories, in the order of the modelDescription's LogCategories.
pub const CATEGORIES: [&str; 4] = [
    "logStatusError",
    "logStatusWarning",
    "logEvents",
    "logCalls",
];

/// The tightest relative tolerance of the CS integrator: below it Dormand–Prince only takes
/// more steps without gaining accuracy (double precision), so tighter requests are raised to it.
pub const MIN_RTOL: f64 = 1e-12;

/// Everything an FMU state (fmi2GetFMUstate) captures.
#[derive(Clone, serde::Serialize, serde::Deserialize)]
pub struct Snapshot<M> {
    pub model_name: String,
    pub mode: Mode,
    pub time: f64,
    pub values: Values,
    pub input_derivatives: Vec<f64>,
    pub model: Option<M>,
    pub integrator: Dopri5,
    pub stale: bool,
}

pub struct Instance<M: Model> {
    pub name: String,
    /// FMI2_MODEL_EXCHANGE or FMI2_CO_SIMULATION (also for FMI 3.0 instances).
    pub kind: fmi2Type,
    pub version: Fmi,
    callbacks: Callbacks,
    /// Enabled log categories, indexed like [`CATEGORIES`].
    log_on: [bool; 4],
    pub s: Snapshot<M>,
    start_time: f64,
    stop_time: Option<f64>,
    tolerance: Option<f64>,
    /// The variable table: the binary's, or the one of the size the structural parameter was
    /// given in Configuration Mode (FMI 3.0).
    pub table: &'static [Variable],
    /// Largest internal Co-Simulation step for this table.
    max_step: f64,
    /// Value references of the continuous states and of their derivatives, in state order.
    states: Vec<usize>,
    derivatives: Vec<usize>,
    inputs: Vec<usize>,
    /// The FMI 3.0 variables (arrays, value references) over the table; FMI 3.0 instances only.
    pub layout3: Option<Arc<Layout>>,
}

// The callbacks hold raw pointers owned by the importer; FMI 2.0 lets an instance be used
// from any thread as long as calls on it are serialised, which the importer guarantees.
unsafe impl<M: Model> Send for Instance<M> {}

impl<M: Model> Instance<M> {
    /// An FMI 2.0 instance.
    pub fn new(
        name: &str,
        kind: fmi2Type,
        callbacks: fmi2CallbackFunctions,
        logging: bool,
    ) -> Self {
        Self::with_callbacks(name, kind, Callbacks::V2(callbacks), logging)
    }

    /// An instance of the FMI version the callbacks belong to.
    pub fn with_callbacks(name: &str, kind: fmi2Type, callbacks: Callbacks, logging: bool) -> Self {
        let table = M::INFO.vars();
        let e = M::INFO.experiment;
        let mut i = Instance {
            name: name.to_string(),
            kind,
            version: callbacks.version(),
            callbacks,
            log_on: [true, true, logging, false],
            s: Snapshot {
                model_name: M::INFO.name.to_string(),
                mode: Mode::Instantiated,
                time: e.start,
                values: Values::from_start(table),
                input_derivatives: vec![0.0; table.len()],
                model: None,
                integrator: Dopri5::new(e.tolerance, e.tolerance * 1e-2, M::INFO.max_step),
                stale: true,
            },
            start_time: e.start,
            stop_time: None,
            tolerance: None,
            table,
            max_step: M::INFO.max_step,
            states: vec![],
            derivatives: vec![],
            inputs: vec![],
            layout3: None,
        };
        i.index_table();
        if i.version == Fmi::V3 {
            // A table without an FMI 3.0 layout is refused by fmi3Instantiate* (it checks first).
            i.layout3 = Layout::new(table).ok().map(Arc::new);
        }
        i
    }

    /// The states, their derivatives and the inputs of the table, by value reference.
    fn index_table(&mut self) {
        let table = self.table;
        self.derivatives = (0..table.len())
            .filter(|&i| table[i].derivative_of.is_some())
            .collect();
        self.states = self
            .derivatives
            .iter()
            .map(|&d| table[d].derivative_of.unwrap_or(0))
            .collect();
        self.inputs = (0..table.len())
            .filter(|&i| table[i].causality == Causality::Input)
            .collect();
    }

    // ---------------------------------------------------------------- logging

    /// Sends a message to the importer's logger if its category is enabled.
    pub fn log(&self, status: fmi2Status, category: usize, msg: &str) {
        if !self.log_on[category] {
            return;
        }
        let cat = CString::new(CATEGORIES[category]).unwrap_or_default();
        match self.callbacks {
            Callbacks::V2(cb) => {
                let Some(logger) = cb.logger else {
                    return;
                };
                // The message is the format string of a C printf-style logger: escape '%'.
                let text =
                    CString::new(msg.replace('%', "%%").replace('\0', " ")).unwrap_or_default();
                let name = CString::new(self.name.replace('\0', " ")).unwrap_or_default();
                // SAFETY: the importer supplied the logger for exactly this signature.
                unsafe {
                    logger(
                        cb.componentEnvironment,
                        name.as_ptr(),
                        status,
                        cat.as_ptr(),
                        text.as_ptr(),
                    )
                };
            }
            Callbacks::V3 { environment, log } => {
                let Some(logger) = log else {
                    return;
                };
                // FMI 3.0 messages are plain text (the callback is not printf-style).
                let text = CString::new(msg.replace('\0', " ")).unwrap_or_default();
                // SAFETY: the importer supplied the callback for exactly this signature.
                unsafe { logger(environment, status, cat.as_ptr(), text.as_ptr()) };
            }
        }
    }

    pub fn log_call(&self, what: &str) {
        if self.log_on[3] {
            self.log(FMI2_OK, 3, what);
        }
    }

    pub fn set_debug_logging(&mut self, on: bool, categories: &[String]) -> Outcome {
        if categories.is_empty() {
            self.log_on = [true, true, on, on];
            return Ok(());
        }
        for c in categories {
            match CATEGORIES.iter().position(|k| k == c) {
                Some(i) => self.log_on[i] = on,
                None => return refuse(format!("unknown log category {c:?}")),
            }
        }
        Ok(())
    }

    // ---------------------------------------------------------------- state machine

    /// The name of a function in this instance's FMI version.
    pub fn n(&self, fmi2: &'static str, fmi3: &'static str) -> &'static str {
        match self.version {
            Fmi::V2 => fmi2,
            Fmi::V3 => fmi3,
        }
    }

    /// The current mode as the instance's FMI version calls it.
    pub fn mode_name(&self) -> String {
        match (self.version, self.s.mode) {
            (Fmi::V2, m) => format!("{m:?}"),
            (Fmi::V3, Mode::StepComplete) => "StepMode".into(),
            (Fmi::V3, Mode::Error) => "Terminated after an error (Error)".into(),
            (Fmi::V3, m) => format!("{m:?}"),
        }
    }

    fn expect(&self, function: &str, allowed: &[Mode]) -> Outcome {
        if allowed.contains(&self.s.mode) {
            Ok(())
        } else {
            refuse(format!(
                "{function}: illegal call sequence (instance is in {})",
                self.mode_name()
            ))
        }
    }

    fn is_cs(&self) -> bool {
        self.kind == FMI2_CO_SIMULATION
    }

    pub fn setup_experiment(&mut self, tol: Option<f64>, start: f64, stop: Option<f64>) -> Outcome {
        let f = self.n("fmi2SetupExperiment", "fmi3EnterInitializationMode");
        self.expect(f, &[Mode::Instantiated])?;
        if !start.is_finite() || stop.is_some_and(|s| s.is_nan() || s < start) {
            return refuse(format!(
                "{f}: bad time interval start = {start}, stop = {stop:?}"
            ));
        }
        if let Some(t) = tol {
            if !(t > 0.0 && t < 1.0) {
                return refuse(format!("{f}: tolerance {t} not in (0, 1)"));
            }
            if t < MIN_RTOL {
                self.log(FMI2_WARNING, 1, &format!("{f}: tolerance {t} is below what double precision resolves; {MIN_RTOL} is used"));
            }
        }
        self.tolerance = tol.map(|t| t.max(MIN_RTOL));
        self.start_time = start;
        self.stop_time = stop;
        self.s.time = start;
        Ok(())
    }

    pub fn enter_initialization_mode(&mut self) -> Outcome {
        let f = self.n("fmi2EnterInitializationMode", "fmi3EnterInitializationMode");
        self.expect(f, &[Mode::Instantiated])?;
        self.s.mode = Mode::InitializationMode;
        self.log(FMI2_OK, 2, "entered initialization mode");
        Ok(())
    }

    pub fn exit_initialization_mode(&mut self) -> Outcome {
        let f = self.n("fmi2ExitInitializationMode", "fmi3ExitInitializationMode");
        self.expect(f, &[Mode::InitializationMode])?;
        self.check_all_bounds()?;
        let model = M::initialize(&mut self.s.values).map_err(Fail::Failed)?;
        if let Some(tol) = self.tolerance {
            // CS accuracy follows the importer's tolerance; absolute tolerance two decades below.
            self.s.integrator.rtol = tol;
            self.s.integrator.atol = tol * 1e-2;
        }
        self.s.model = Some(model);
        // The mode changes first, so the outputs come from the real model (not a trial one)
        // and a failing evaluation leaves the instance in Error, not half initialised.
        self.s.mode = if self.is_cs() {
            Mode::StepComplete
        } else {
            Mode::EventMode
        };
        self.s.stale = true;
        self.refresh()?;
        let (t, v) = (self.s.time, &self.s.values);
        if let Some(m) = self.s.model.as_mut() {
            m.step_accepted(v, t);
        }
        self.log(FMI2_OK, 2, "initialization done");
        Ok(())
    }

    pub fn terminate(&mut self) -> Outcome {
        self.expect(
            self.n("fmi2Terminate", "fmi3Terminate"),
            &[
                Mode::StepComplete,
                Mode::EventMode,
                Mode::ContinuousTimeMode,
                Mode::Error,
            ],
        )?;
        self.s.mode = Mode::Terminated;
        Ok(())
    }

    pub fn reset(&mut self) -> Outcome {
        let fresh =
            Instance::<M>::with_callbacks(&self.name, self.kind, self.callbacks, self.log_on[2]);
        let log_on = self.log_on;
        *self = fresh;
        self.log_on = log_on;
        Ok(())
    }

    // ---------------------------------------------------------------- structural parameter

    /// Whether table variable `i` is the structural parameter (FMI 3.0 instances only: FMI 2.0
    /// has none, its size is fixed to the start value like any fixed parameter's bounds).
    pub fn is_structural(&self, i: usize) -> bool {
        self.version == Fmi::V3 && M::INFO.structural.is_some_and(|st| st.vr == i)
    }

    /// fmi3EnterConfigurationMode (from Instantiated; Co-Simulation and Model Exchange alike).
    pub fn enter_configuration_mode(&mut self) -> Outcome {
        let f = "fmi3EnterConfigurationMode";
        if M::INFO.structural.is_none() {
            return refuse(format!("{f}: the model has no structural parameters"));
        }
        self.expect(f, &[Mode::Instantiated])?;
        self.s.mode = Mode::ConfigurationMode;
        self.log(FMI2_OK, 2, "entered configuration mode");
        Ok(())
    }

    /// fmi3ExitConfigurationMode: back to Instantiated, with the variable table of the size the
    /// structural parameter now has. Variables outside the arrays keep their values; the
    /// resized arrays take the new table's start values (FMI 3.0 §2.4.7.3: a changed dimension
    /// invalidates the values).
    pub fn exit_configuration_mode(&mut self) -> Outcome {
        let f = "fmi3ExitConfigurationMode";
        self.expect(f, &[Mode::ConfigurationMode])?;
        let Some(st) = M::INFO.structural else {
            return refuse(format!("{f}: the model has no structural parameters"));
        };
        let n = self.s.values.0[st.vr];
        if n != self.table[st.vr].start {
            self.resize(n as usize)
                .map_err(|e| Fail::Refused(format!("{f}: {e}")))?;
        }
        self.s.mode = Mode::Instantiated;
        self.log(
            FMI2_OK,
            2,
            &format!(
                "left configuration mode with {} = {n}",
                fmi_name(self.table, st.vr)
            ),
        );
        Ok(())
    }

    /// fmi3Set* in Configuration Mode: only the structural parameter, an integer in its range.
    fn set_structural(&mut self, function: &str, vrs: &[u32], vals: &[f64]) -> Outcome {
        for (&vr, &x) in vrs.iter().zip(vals) {
            let i = vr as usize;
            let st = match M::INFO.structural {
                Some(st) if st.vr == i => st,
                _ => {
                    let what = self
                        .table
                        .get(i)
                        .map_or(format!("value reference {vr}"), |_| fmi_name(self.table, i));
                    return refuse(format!(
                        "{function}: {what} is not a structural parameter: Configuration Mode sets only those"
                    ));
                }
            };
            if x.fract() != 0.0 || x < st.min as f64 || x > st.max as f64 {
                return refuse(format!(
                    "{function}: {} = {x} is outside its range [{}, {}]",
                    fmi_name(self.table, i),
                    st.min,
                    st.max
                ));
            }
        }
        for (&vr, &x) in vrs.iter().zip(vals) {
            self.s.values.0[vr as usize] = x;
        }
        Ok(())
    }

    /// Switches to the table of size `n`, keeping what the importer set outside the arrays.
    fn resize(&mut self, n: usize) -> Result<(), String> {
        let (table, max_step) = M::INFO.sized(n);
        let layout = match &self.layout3 {
            Some(l) => Some(Arc::new(Layout::resized(table, l)?)),
            None => None,
        };
        let kept: HashMap<&str, usize> = (0..self.table.len())
            .filter(|&i| self.table[i].array.is_none())
            .map(|i| (self.table[i].ident, i))
            .collect();
        let mut values = Values::from_start(table);
        let mut input_derivatives = vec![0.0; table.len()];
        for (j, v) in table.iter().enumerate() {
            if let Some(&i) = kept.get(v.ident).filter(|_| v.array.is_none()) {
                values.0[j] = self.s.values.0[i];
                input_derivatives[j] = self.s.input_derivatives[i];
            }
        }
        let ig = &self.s.integrator;
        self.s.integrator = Dopri5::new(ig.rtol, ig.atol, max_step);
        self.s.values = values;
        self.s.input_derivatives = input_derivatives;
        self.s.stale = true;
        self.table = table;
        self.max_step = max_step;
        self.layout3 = layout;
        self.index_table();
        Ok(())
    }

    /// A model failure: the instance enters Error (recoverable through fmi2SetFMUstate).
    pub fn fail(&mut self) {
        self.s.mode = Mode::Error;
    }

    // ---------------------------------------------------------------- values

    fn check_bounds(&self, vr: usize, x: f64) -> Outcome {
        let v = &self.table[vr];
        if !x.is_finite() {
            return refuse(format!(
                "{} = {x} is not a finite number",
                fmi_name(self.table, vr)
            ));
        }
        if x < v.min || x > v.max {
            return refuse(format!(
                "{} = {x} is outside its range [{}, {}] {}",
                fmi_name(self.table, vr),
                v.min,
                v.max,
                v.unit
            ));
        }
        Ok(())
    }

    fn check_all_bounds(&self) -> Outcome {
        for (vr, v) in self.table.iter().enumerate() {
            if matches!(v.causality, Causality::Parameter | Causality::Input) {
                self.check_bounds(vr, self.s.values.0[vr])?;
            }
        }
        Ok(())
    }

    fn lookup(&self, function: &str, vr: fmi2ValueReference, ty: VarType) -> Outcome<usize> {
        let table = self.table;
        let i = vr as usize;
        match table.get(i) {
            None => refuse(format!("{function}: unknown value reference {vr}")),
            Some(v) if v.ty != ty => refuse(format!(
                "{function}: value reference {vr} ({}) is a {:?}, not a {ty:?}",
                fmi_name(table, i),
                v.ty
            )),
            Some(_) => Ok(i),
        }
    }

    /// Brings derived values (derivatives, outputs) up to date with states and inputs.
    fn refresh(&mut self) -> Outcome {
        if !self.s.stale {
            return Ok(());
        }
        let t = self.s.time;
        match self.s.mode {
            Mode::Instantiated | Mode::InitializationMode => {
                // Before initialisation ends there is no model yet: evaluate a trial one. Its
                // states and outputs are what the importer reads now (e.g. a chain's initial
                // speed); parameters and inputs stay exactly as the importer set them.
                let mut v = self.s.values.clone();
                let m = M::initialize(&mut v).map_err(Fail::Refused)?;
                m.evaluate(&mut v, t).map_err(Fail::Refused)?;
                for (i, var) in self.table.iter().enumerate() {
                    if !matches!(var.causality, Causality::Parameter | Causality::Input) {
                        self.s.values.0[i] = v.0[i];
                    }
                }
            }
            _ => {
                let m = self
                    .s
                    .model
                    .as_ref()
                    .ok_or_else(|| Fail::Failed("not initialised".into()))?;
                m.evaluate(&mut self.s.values, t).map_err(Fail::Failed)?;
            }
        }
        self.s.stale = false;
        Ok(())
    }

    pub fn get(
        &mut self,
        function: &str,
        vrs: &[fmi2ValueReference],
        ty: VarType,
        out: &mut [f64],
    ) -> Outcome {
        self.expect(
            function,
            &[
                Mode::InitializationMode,
                Mode::StepComplete,
                Mode::EventMode,
                Mode::ContinuousTimeMode,
                Mode::Terminated,
                Mode::Error,
            ],
        )?;
        if self.s.mode != Mode::Error {
            self.refresh()?;
        }
        for (o, &vr) in out.iter_mut().zip(vrs) {
            let i = self.lookup(function, vr, ty)?;
            *o = if i == 0 {
                self.s.time
            } else {
                self.s.values.0[i]
            };
        }
        Ok(())
    }

    pub fn set(
        &mut self,
        function: &str,
        vrs: &[fmi2ValueReference],
        ty: VarType,
        vals: &[f64],
    ) -> Outcome {
        let table = self.table;
        let mode = self.s.mode;
        if mode == Mode::ConfigurationMode {
            return self.set_structural(function, vrs, vals);
        }
        let before_init = matches!(mode, Mode::Instantiated | Mode::InitializationMode);
        let running = matches!(
            mode,
            Mode::StepComplete | Mode::EventMode | Mode::ContinuousTimeMode
        );
        if !before_init && !running {
            return refuse(format!(
                "{function}: illegal call sequence (instance is in {})",
                self.mode_name()
            ));
        }
        // Check everything first: a refused call changes nothing.
        for (&vr, &x) in vrs.iter().zip(vals) {
            let i = self.lookup(function, vr, ty)?;
            let v = &table[i];
            if self.is_structural(i) {
                return refuse(format!(
                    "{function}: {} is a structural parameter: it can be set only in Configuration Mode (fmi3EnterConfigurationMode)",
                    fmi_name(table, i)
                ));
            }
            let settable = match v.causality {
                Causality::Input => true,
                Causality::Parameter => {
                    before_init
                        || (v.variability == Variability::Tunable
                            && matches!(mode, Mode::StepComplete | Mode::EventMode))
                }
                // States with an exact start value may be given initial values.
                Causality::Output | Causality::Local => {
                    before_init && matches!(v.initial, Some(crate::Initial::Exact))
                }
                _ => false,
            };
            if !settable {
                return refuse(format!(
                    "{function}: {} ({:?}, {:?}) cannot be set in {}",
                    fmi_name(table, i),
                    v.causality,
                    v.variability,
                    self.mode_name()
                ));
            }
            self.check_bounds(i, x)?;
        }
        for (&vr, &x) in vrs.iter().zip(vals) {
            self.s.values.0[vr as usize] = x;
        }
        if !vrs.is_empty() {
            self.s.stale = true;
        }
        Ok(())
    }

    // ---------------------------------------------------------------- co-simulation

    pub fn set_input_derivatives(
        &mut self,
        vrs: &[fmi2ValueReference],
        orders: &[fmi2Integer],
        d: &[f64],
    ) -> Outcome {
        let f = self.n("fmi2SetRealInputDerivatives", "fmi3SetFloat64");
        self.expect(
            f,
            &[
                Mode::Instantiated,
                Mode::InitializationMode,
                Mode::StepComplete,
            ],
        )?;
        for ((&vr, &o), &x) in vrs.iter().zip(orders).zip(d) {
            let i = self.lookup(f, vr, VarType::Real)?;
            if self.table[i].causality != Causality::Input {
                return refuse(format!("{f}: {} is not an input", fmi_name(self.table, i)));
            }
            if o < 1 {
                return refuse(format!("{f}: order {o} must be ≥ 1"));
            }
            if o > 1 {
                // Inputs are interpolated linearly: higher derivatives are accepted and unused.
                self.log(
                    FMI2_WARNING,
                    1,
                    &format!("{f}: order {o} ignored (inputs are interpolated linearly)"),
                );
                continue;
            }
            if !x.is_finite() {
                return refuse(format!(
                    "{f}: derivative of {} is {x}",
                    fmi_name(self.table, i)
                ));
            }
            self.s.input_derivatives[i] = x;
        }
        Ok(())
    }

    pub fn do_step(&mut self, t: f64, h: f64) -> Outcome {
        let f = self.n("fmi2DoStep", "fmi3DoStep");
        self.expect(f, &[Mode::StepComplete])?;
        if !t.is_finite() {
            return refuse(format!(
                "{f}: currentCommunicationPoint {t} is not a finite time"
            ));
        }
        if h.is_nan() || h <= 0.0 || !h.is_finite() {
            return refuse(format!("{f}: communication step size {h} must be > 0"));
        }
        let tol = 1e-9 * h.max(t.abs() * 1e-3).max(1e-12);
        if (t - self.s.time).abs() > tol.max(1e-9 * self.s.time.abs()) {
            return refuse(format!(
                "{f}: currentCommunicationPoint {t} differs from the instance time {}",
                self.s.time
            ));
        }
        let t1 = t + h;
        if let Some(stop) = self.stop_time {
            if t1 > stop + tol.max(1e-9 * stop.abs()) {
                let by = self.n("fmi2SetupExperiment", "fmi3EnterInitializationMode");
                return refuse(format!(
                    "{f}: the step to t = {t1} s passes the stop time {stop} s set by {by}"
                ));
            }
        }
        let model = self
            .s
            .model
            .take()
            .ok_or_else(|| Fail::Failed("not initialised".into()))?;
        let mut sys = StepSystem {
            model,
            values: self.s.values.clone(),
            base: self.s.values.clone(),
            t0: t,
            states: &self.states,
            derivatives: &self.derivatives,
            inputs: &self.inputs,
            input_derivatives: &self.s.input_derivatives,
        };
        let mut y: Vec<f64> = self.states.iter().map(|&i| self.s.values.0[i]).collect();
        let result = if y.is_empty() {
            // A model without states: evaluate at the step's end and record it.
            sys.rhs(t1, &y, &mut []).map(|_| sys.accepted(t1, &y))
        } else {
            self.s
                .integrator
                .integrate(&mut sys, t, t1, &mut y)
                .map(|_| ())
        };
        let StepSystem { model, values, .. } = sys;
        self.s.model = Some(model);
        result.map_err(|e| Fail::Failed(format!("{f} from t = {t} s: {e}")))?;
        if let Some(bad) = values.0.iter().position(|x| !x.is_finite()) {
            return Err(Fail::Failed(format!(
                "{f}: {} became {} at t = {t1} s",
                fmi_name(self.table, bad),
                values.0[bad]
            )));
        }
        self.s.values = values;
        self.s.time = t1;
        // The extrapolated inputs are now the inputs; their derivatives held for this step only.
        self.s.input_derivatives.iter_mut().for_each(|d| *d = 0.0);
        self.s.stale = false;
        Ok(())
    }

    // ---------------------------------------------------------------- model exchange

    pub fn set_time(&mut self, t: f64) -> Outcome {
        let f = self.n("fmi2SetTime", "fmi3SetTime");
        self.expect(f, &[Mode::EventMode, Mode::ContinuousTimeMode])?;
        if !t.is_finite() {
            return refuse(format!("{f}: time {t} is not finite"));
        }
        self.s.time = t;
        self.s.stale = true;
        Ok(())
    }

    pub fn set_continuous_states(&mut self, x: &[f64]) -> Outcome {
        let f = self.n("fmi2SetContinuousStates", "fmi3SetContinuousStates");
        self.expect(f, &[Mode::ContinuousTimeMode])?;
        self.check_len(f, x.len())?;
        if let Some(k) = x.iter().position(|v| !v.is_finite()) {
            return refuse(format!(
                "{f}: {} = {} is not finite",
                fmi_name(self.table, self.states[k]),
                x[k]
            ));
        }
        for (&i, &v) in self.states.iter().zip(x) {
            self.s.values.0[i] = v;
        }
        self.s.stale = true;
        Ok(())
    }

    fn check_len(&self, function: &str, n: usize) -> Outcome {
        if n != self.states.len() {
            return refuse(format!(
                "{function}: nx = {n}, the model has {} states",
                self.states.len()
            ));
        }
        Ok(())
    }

    pub fn get_states(&mut self, function: &str, derivatives: bool, out: &mut [f64]) -> Outcome {
        self.expect(
            function,
            &[
                Mode::InitializationMode,
                Mode::EventMode,
                Mode::ContinuousTimeMode,
                Mode::Terminated,
                Mode::Error,
            ],
        )?;
        self.check_len(function, out.len())?;
        self.refresh()?;
        let which = if derivatives {
            &self.derivatives
        } else {
            &self.states
        };
        for (o, &i) in out.iter_mut().zip(which) {
            *o = self.s.values.0[i];
        }
        if let Some(k) = out.iter().position(|v| !v.is_finite()) {
            return Err(Fail::Failed(format!(
                "{function}: {} = {} at t = {} s",
                fmi_name(self.table, which[k]),
                out[k],
                self.s.time
            )));
        }
        Ok(())
    }

    pub fn nominals(&self, out: &mut [f64]) -> Outcome {
        self.check_len(
            self.n(
                "fmi2GetNominalsOfContinuousStates",
                "fmi3GetNominalsOfContinuousStates",
            ),
            out.len(),
        )?;
        out.iter_mut().for_each(|x| *x = 1.0);
        Ok(())
    }

    pub fn enter_event_mode(&mut self) -> Outcome {
        match self.version {
            Fmi::V2 => self.expect(
                "fmi2EnterEventMode",
                &[Mode::EventMode, Mode::ContinuousTimeMode],
            )?,
            // FMI 3.0: from Continuous-Time Mode only (CS has no Event Mode: hasEventMode is
            // false).
            Fmi::V3 => self.expect("fmi3EnterEventMode", &[Mode::ContinuousTimeMode])?,
        }
        self.s.mode = Mode::EventMode;
        Ok(())
    }

    pub fn new_discrete_states(&mut self, info: &mut fmi2EventInfo) -> Outcome {
        self.expect(
            self.n("fmi2NewDiscreteStates", "fmi3UpdateDiscreteStates"),
            &[Mode::EventMode],
        )?;
        *info = fmi2EventInfo::default();
        Ok(())
    }

    pub fn enter_continuous_time_mode(&mut self) -> Outcome {
        self.expect(
            self.n("fmi2EnterContinuousTimeMode", "fmi3EnterContinuousTimeMode"),
            &[Mode::EventMode],
        )?;
        self.s.mode = Mode::ContinuousTimeMode;
        Ok(())
    }

    pub fn completed_integrator_step(&mut self) -> Outcome {
        self.expect(
            self.n("fmi2CompletedIntegratorStep", "fmi3CompletedIntegratorStep"),
            &[Mode::ContinuousTimeMode],
        )?;
        self.refresh()?;
        let (t, v) = (self.s.time, &self.s.values);
        if let Some(m) = self.s.model.as_mut() {
            m.step_accepted(v, t);
        }
        Ok(())
    }

    // ---------------------------------------------------------------- FMU state

    pub fn snapshot(&self) -> Snapshot<M> {
        self.s.clone()
    }

    pub fn restore(&mut self, s: &Snapshot<M>) -> Outcome {
        let f = self.n("fmi2SetFMUstate", "fmi3SetFMUState");
        if self.s.mode == Mode::ConfigurationMode {
            return refuse(format!(
                "{f}: illegal call sequence (instance is in ConfigurationMode)"
            ));
        }
        Self::check_snapshot(f, s, self.table, self.max_step)?;
        self.s = s.clone();
        Ok(())
    }

    /// The GUID (FMI 2.0) or instantiationToken (FMI 3.0) of this binary's description.
    pub fn token(version: Fmi) -> String {
        match version {
            Fmi::V2 => crate::description::guid(&M::INFO),
            Fmi::V3 => crate::description3::token(&M::INFO),
        }
    }

    /// An FMI 2.0 serialized state.
    pub fn serialize(s: &Snapshot<M>) -> Outcome<Vec<u8>> {
        Self::serialize_as(Fmi::V2, s)
    }

    /// A serialized state, framed with the token of `version`'s description: an FMI 2.0 state
    /// is refused by the FMI 3.0 layer and the other way round.
    pub fn serialize_as(version: Fmi, s: &Snapshot<M>) -> Outcome<Vec<u8>> {
        let payload = postcard::to_stdvec(s)
            .map_err(|e| Fail::Refused(format!("cannot serialize FMU state: {e}")))?;
        Ok(crate::state_format::frame(&Self::token(version), &payload))
    }

    /// An FMI 2.0 state from its bytes (the binary's own variable table).
    pub fn deserialize(bytes: &[u8]) -> Outcome<Snapshot<M>> {
        Self::read_state(Fmi::V2, bytes, M::INFO.vars(), M::INFO.max_step)
    }

    /// A state from its bytes, serialized by this instance's FMI version and checked against
    /// its variable table (FMI 3.0: the size its structural parameter was given).
    pub fn deserialize_state(&self, bytes: &[u8]) -> Outcome<Snapshot<M>> {
        Self::read_state(self.version, bytes, self.table, self.max_step)
    }

    fn read_state(
        version: Fmi,
        bytes: &[u8],
        table: &[Variable],
        max_step: f64,
    ) -> Outcome<Snapshot<M>> {
        let f = match version {
            Fmi::V2 => "fmi2DeSerializeFMUstate",
            Fmi::V3 => "fmi3DeserializeFMUState",
        };
        let guid = Self::token(version);
        let payload = crate::state_format::unframe(&guid, bytes)
            .map_err(|e| Fail::Refused(format!("{f}: {e}")))?;
        let (s, rest): (Snapshot<M>, _) = postcard::take_from_bytes(payload)
            .map_err(|e| Fail::Refused(format!("{f}: corrupt state: {e}")))?;
        if !rest.is_empty() {
            return refuse(format!("{f}: {} stray bytes after the state", rest.len()));
        }
        Self::check_snapshot(f, &s, table, max_step)?;
        Ok(s)
    }

    /// Every field of a state checked against what this FMU itself could have produced, so a
    /// foreign or crafted state is refused here rather than making a later call fail or spin.
    fn check_snapshot(f: &str, s: &Snapshot<M>, table: &[Variable], max_step: f64) -> Outcome {
        if s.model_name != M::INFO.name {
            return refuse(format!(
                "{f}: the state belongs to model {:?}, not {:?}",
                s.model_name,
                M::INFO.name
            ));
        }
        if let Some(st) = M::INFO.structural {
            let (name, size) = (fmi_name(table, st.vr), table[st.vr].start);
            match s.values.0.get(st.vr) {
                Some(&x) if x != size => {
                    return refuse(format!(
                        "{f}: the state was taken with {name} = {x}, this instance has {name} = {size} (set it in Configuration Mode first)"
                    ))
                }
                _ => {}
            }
        }
        if s.values.0.len() != table.len() || s.input_derivatives.len() != table.len() {
            return refuse(format!(
                "{f}: the state holds {} values and {} input derivatives, the model has {} variables",
                s.values.0.len(),
                s.input_derivatives.len(),
                table.len()
            ));
        }
        if !s.time.is_finite() {
            return refuse(format!("{f}: time {} is not finite", s.time));
        }
        for (i, var) in table.iter().enumerate() {
            let x = s.values.0[i];
            let bounded = matches!(var.causality, Causality::Parameter | Causality::Input);
            if !x.is_finite() || (bounded && (x < var.min || x > var.max)) {
                return refuse(format!(
                    "{f}: {} = {x} is not a value this model can hold",
                    fmi_name(table, i)
                ));
            }
            if !s.input_derivatives[i].is_finite()
                || (s.input_derivatives[i] != 0.0 && var.causality != Causality::Input)
            {
                return refuse(format!(
                    "{f}: bad input derivative {} for {}",
                    s.input_derivatives[i],
                    fmi_name(table, i)
                ));
            }
        }
        let ig = &s.integrator;
        let h_ok = ig
            .h_next
            .is_none_or(|h| h.is_finite() && h > 0.0 && h <= ig.max_step);
        let settings_ok = (MIN_RTOL..1.0).contains(&ig.rtol)
            && ig.atol > 0.0
            && ig.atol < 1.0
            && ig.max_step == max_step
            && h_ok;
        if !settings_ok {
            return refuse(format!(
                "{f}: integrator settings rtol {}, atol {}, max_step {}, h_next {:?} are not this FMU's",
                ig.rtol, ig.atol, ig.max_step, ig.h_next
            ));
        }
        let initialised = matches!(
            s.mode,
            Mode::StepComplete | Mode::EventMode | Mode::ContinuousTimeMode | Mode::Terminated
        );
        match (&s.model, initialised) {
            (Some(m), true) => m
                .check_restored(&s.values)
                .map_err(|e| Fail::Refused(format!("{f}: {e}")))?,
            (None, false) => {}
            (Some(_), false) | (None, true) => {
                if s.mode != Mode::Error {
                    return refuse(format!(
                        "{f}: mode {:?} does not match the model data in the state",
                        s.mode
                    ));
                }
            }
        }
        Ok(())
    }

    // ---------------------------------------------------------------- directional derivatives

    /// ∂unknowns/∂knowns · seed by central differences on `evaluate` (cheap for these models;
    /// accurate to ~1e-8 relative).
    pub fn directional_derivative(
        &mut self,
        unknowns: &[fmi2ValueReference],
        knowns: &[fmi2ValueReference],
        seed: &[f64],
        out: &mut [f64],
    ) -> Outcome {
        let f = self.n(
            "fmi2GetDirectionalDerivative",
            "fmi3GetDirectionalDerivative",
        );
        self.expect(
            f,
            &[
                Mode::InitializationMode,
                Mode::StepComplete,
                Mode::EventMode,
                Mode::ContinuousTimeMode,
            ],
        )?;
        self.refresh()?;
        for &k in knowns {
            self.lookup(f, k, VarType::Real)?;
        }
        for &u in unknowns {
            self.lookup(f, u, VarType::Real)?;
        }
        let scale = knowns
            .iter()
            .map(|&k| self.s.values.0[k as usize].abs())
            .fold(1.0f64, f64::max);
        let eps = 1e-6 * scale;
        let eval = |sign: f64| -> Outcome<Values> {
            let mut v = self.s.values.clone();
            for (&k, &d) in knowns.iter().zip(seed) {
                v.0[k as usize] += sign * eps * d;
            }
            let m = match &self.s.model {
                Some(m) => m.clone(),
                None => M::initialize(&mut v.clone()).map_err(Fail::Refused)?,
            };
            m.evaluate(&mut v, self.s.time).map_err(Fail::Failed)?;
            Ok(v)
        };
        let (plus, minus) = (eval(1.0)?, eval(-1.0)?);
        for (o, &u) in out.iter_mut().zip(unknowns) {
            let u = u as usize;
            *o = if let Some(k) = knowns.iter().position(|&k| k as usize == u) {
                seed[k]
            } else {
                (plus.0[u] - minus.0[u]) / (2.0 * eps)
            };
        }
        Ok(())
    }
}

/// The ODE seen by the in-step integrator: states from `y`, inputs extrapolated linearly from
/// the communication point with the derivatives set by fmi2SetRealInputDerivatives.
struct StepSystem<'a, M> {
    model: M,
    values: Values,
    base: Values,
    t0: f64,
    states: &'a [usize],
    derivatives: &'a [usize],
    inputs: &'a [usize],
    input_derivatives: &'a [f64],
}

impl<M: Model> OdeSystem for StepSystem<'_, M> {
    fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), String> {
        for (&i, &x) in self.states.iter().zip(y) {
            self.values.0[i] = x;
        }
        for &i in self.inputs {
            self.values.0[i] = self.base.0[i] + self.input_derivatives[i] * (t - self.t0);
        }
        self.model.evaluate(&mut self.values, t)?;
        for (d, &i) in dy.iter_mut().zip(self.derivatives) {
            *d = self.values.0[i];
        }
        Ok(())
    }

    fn accepted(&mut self, t: f64, _y: &[f64]) {
        self.model.step_accepted(&self.values, t);
    }
}
