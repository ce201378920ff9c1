//! A safe FMI 2.0 Co-Simulation instance over the raw [`Api`](crate::fmi2::Api): every call's
//! status is checked, and a failure becomes an error naming the instance, the function and the
//! FMU's own logged message.

use crate::fmi2::{callbacks, Api, LogSink};
use crate::fmu_file::FmuFile;
use crate::model_description::{ModelDescription, ScalarVariable, Type};
use fmu_runtime::abi::*;
use std::ffi::CString;
use std::sync::Arc;

/// What the step loop needs from a co-simulation unit (libcosim's slave abstraction): the master
/// algorithms are written against this, not against FMI.
pub trait Unit {
    fn name(&self) -> &str;
    /// Ends initialisation (after the master's initial propagation of inputs).
    fn exit_initialization(&mut self) -> Result<(), String>;
    fn get(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<(), String>;
    fn set(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), String>;
    /// Slopes of real inputs over the coming step; ignored by units that cannot interpolate.
    fn set_slopes(&mut self, vrs: &[u32], slopes: &[f64]) -> Result<(), String>;
    fn can_interpolate(&self) -> bool;
    fn do_step(&mut self, t: f64, h: f64) -> Result<(), String>;
    /// Saves the unit's state in `slot` (overwriting what the slot held).
    fn save(&mut self, slot: Slot) -> Result<(), String>;
    fn restore(&mut self, slot: Slot) -> Result<(), String>;
}

/// Saved-state slots: an iterated step saves in `Step`; the constraint solve nested inside
/// each of its evaluations saves in `Constraint`, so neither overwrites the other.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Slot {
    Step = 0,
    Constraint = 1,
}

/// A loaded FMU: its unpacked files, description and shared library (shared by its instances).
pub struct Fmu {
    pub file: FmuFile,
    pub api: Arc<Api>,
}

impl Fmu {
    pub fn open(path: &std::path::Path) -> Result<Fmu, String> {
        let file = FmuFile::open(path)?;
        let cs =
            file.description.co_simulation.as_ref().ok_or_else(|| {
                format!("{}: the FMU does not support Co-Simulation", path.display())
            })?;
        let binary = file.binary(&cs.model_identifier)?;
        crate::binary_check::check_shared_library(&binary).map_err(|e| {
            format!(
                "{}: {} cannot be loaded: {e}",
                path.display(),
                binary
                    .strip_prefix(file.root())
                    .unwrap_or(&binary)
                    .display()
            )
        })?;
        // SAFETY: loading an FMU binary is what an importer does; its initialisers run.
        let api = unsafe { Api::load(&binary)? };
        Ok(Fmu {
            file,
            api: Arc::new(api),
        })
    }

    pub fn md(&self) -> &ModelDescription {
        &self.file.description
    }
}

pub struct Slave {
    name: String,
    api: Arc<Api>,
    c: fmi2Component,
    log: Box<LogSink>,
    /// Kept for the instance's lifetime: FMI lets an FMU keep the pointer it was given.
    _callbacks: Box<fmi2CallbackFunctions>,
    interpolates: bool,
    states: [fmi2FMUstate; 2],
}

// FMI 2.0: an instance may be used from any thread, one call at a time.
unsafe impl Send for Slave {}

impl Slave {
    pub fn instantiate(fmu: &Fmu, name: &str) -> Result<Slave, String> {
        let md = fmu.md();
        let log = Box::new(LogSink::default());
        let cb = Box::new(callbacks(&log));
        let cname =
            CString::new(name).map_err(|_| format!("instance name {name:?} contains NUL"))?;
        let guid = CString::new(md.guid.clone()).map_err(|_| "GUID contains NUL".to_string())?;
        let res =
            CString::new(fmu.file.resource_uri()).map_err(|_| "path contains NUL".to_string())?;
        // SAFETY: valid C strings and callbacks that outlive the instance (`log` is boxed in it).
        let c = unsafe {
            (fmu.api.instantiate)(
                cname.as_ptr(),
                FMI2_CO_SIMULATION,
                guid.as_ptr(),
                res.as_ptr(),
                &*cb,
                0,
                0,
            )
        };
        let slave = Slave {
            name: name.to_string(),
            api: fmu.api.clone(),
            c,
            log,
            _callbacks: cb,
            interpolates: md
                .co_simulation
                .as_ref()
                .is_some_and(|c| c.can_interpolate_inputs),
            states: [std::ptr::null_mut(); 2],
        };
        if c.is_null() {
            return Err(format!(
                "{name}: fmi2Instantiate failed{}",
                slave.last_message()
            ));
        }
        Ok(slave)
    }

    fn last_message(&self) -> String {
        match self
            .log
            .messages
            .lock()
            .ok()
            .and_then(|m| m.last().cloned())
        {
            Some(m) => format!(": {}", m.message),
            None => String::new(),
        }
    }

    /// Messages the FMU logged (drained).
    pub fn take_log(&self) -> Vec<crate::fmi2::LogMessage> {
        self.log
            .messages
            .lock()
            .map(|mut m| std::mem::take(&mut *m))
            .unwrap_or_default()
    }

    fn check(&self, function: &str, status: fmi2Status) -> Result<(), String> {
        match status {
            FMI2_OK | FMI2_WARNING => Ok(()),
            s => Err(format!(
                "{}: {function} returned {}{}",
                self.name,
                status_name(s),
                self.last_message()
            )),
        }
    }

    pub fn setup(&mut self, start: f64) -> Result<(), String> {
        // SAFETY: live instance.
        let s = unsafe { (self.api.setup_experiment)(self.c, 0, 0.0, start, 0, 0.0) };
        self.check("fmi2SetupExperiment", s)
    }

    pub fn enter_initialization(&mut self) -> Result<(), String> {
        let s = unsafe { (self.api.enter_initialization_mode)(self.c) };
        self.check("fmi2EnterInitializationMode", s)
    }

    /// Sets a start value of any type by its variable.
    pub fn set_start(&mut self, v: &ScalarVariable, x: f64) -> Result<(), String> {
        let vr = [v.value_reference];
        let s = unsafe {
            match v.ty() {
                Type::Real => (self.api.set_real)(self.c, vr.as_ptr(), 1, [x].as_ptr()),
                Type::Integer | Type::Enumeration => {
                    (self.api.set_integer)(self.c, vr.as_ptr(), 1, [x as i32].as_ptr())
                }
                Type::Boolean => {
                    (self.api.set_boolean)(self.c, vr.as_ptr(), 1, [(x != 0.0) as i32].as_ptr())
                }
                Type::String => {
                    return Err(format!(
                        "{}.{}: String variables cannot be set from a scenario",
                        self.name, v.name
                    ))
                }
            }
        };
        self.check(&format!("setting {} = {x}", v.name), s)
    }

    pub fn terminate(&mut self) -> Result<(), String> {
        let s = unsafe { (self.api.terminate)(self.c) };
        self.check("fmi2Terminate", s)
    }
}

/// The FMU reads or writes as many values as there are value references: refuse a mismatch
/// rather than let it run past a buffer.
fn same_len(name: &str, vrs: usize, values: usize) -> Result<(), String> {
    if vrs == values {
        Ok(())
    } else {
        Err(format!(
            "{name}: {vrs} value references but {values} values"
        ))
    }
}

impl Unit for Slave {
    fn name(&self) -> &str {
        &self.name
    }

    fn exit_initialization(&mut self) -> Result<(), String> {
        let s = unsafe { (self.api.exit_initialization_mode)(self.c) };
        self.check("fmi2ExitInitializationMode", s)
    }

    fn get(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<(), String> {
        same_len(&self.name, vrs.len(), out.len())?;
        let s = unsafe { (self.api.get_real)(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        self.check("fmi2GetReal", s)
    }

    fn set(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), String> {
        same_len(&self.name, vrs.len(), values.len())?;
        let s = unsafe { (self.api.set_real)(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) };
        self.check("fmi2SetReal", s)
    }

    fn set_slopes(&mut self, vrs: &[u32], slopes: &[f64]) -> Result<(), String> {
        if !self.interpolates || vrs.is_empty() {
            return Ok(());
        }
        same_len(&self.name, vrs.len(), slopes.len())?;
        let order = vec![1i32; vrs.len()];
        let s = unsafe {
            (self.api.set_real_input_derivatives)(
                self.c,
                vrs.as_ptr(),
                vrs.len(),
                order.as_ptr(),
                slopes.as_ptr(),
            )
        };
        self.check("fmi2SetRealInputDerivatives", s)
    }

    fn can_interpolate(&self) -> bool {
        self.interpolates
    }

    fn do_step(&mut self, t: f64, h: f64) -> Result<(), String> {
        let s = unsafe { (self.api.do_step)(self.c, t, h, 0) };
        self.check(&format!("fmi2DoStep at t = {t} s"), s)
    }

    fn save(&mut self, slot: Slot) -> Result<(), String> {
        let s = unsafe { (self.api.get_fmu_state)(self.c, &mut self.states[slot as usize]) };
        self.check("fmi2GetFMUstate", s)
    }

    fn restore(&mut self, slot: Slot) -> Result<(), String> {
        let state = self.states[slot as usize];
        if state.is_null() {
            return Err(format!("{}: no saved FMU state to restore", self.name));
        }
        let s = unsafe { (self.api.set_fmu_state)(self.c, state) };
        self.check("fmi2SetFMUstate", s)
    }
}

impl Drop for Slave {
    fn drop(&mut self) {
        // SAFETY: the instance and its state are ours and freed exactly once here.
        unsafe {
            for state in self.states.iter_mut().filter(|s| !s.is_null()) {
                (self.api.free_fmu_state)(self.c, state);
            }
            if !self.c.is_null() {
                (self.api.free_instance)(self.c);
            }
        }
    }
}

/// A unit whose calls are timed: `busy` is the time spent inside them.
pub struct Timed<U> {
    pub inner: U,
    pub busy: std::time::Duration,
    /// Calls timed (each costs one clock pair, see [`clock_pair_cost`]).
    pub calls: u64,
}

impl<U> Timed<U> {
    pub fn new(inner: U) -> Self {
        Timed {
            inner,
            busy: std::time::Duration::ZERO,
            calls: 0,
        }
    }

    fn time<T>(&mut self, f: impl FnOnce(&mut U) -> T) -> T {
        let start = std::time::Instant::now();
        let r = f(&mut self.inner);
        self.busy += start.elapsed();
        self.calls += 1;
        r
    }
}

/// Measured cost of one `Instant::now()` + `elapsed()` pair, the price of timing a call.
pub fn clock_pair_cost() -> std::time::Duration {
    const N: u32 = 200_000;
    let start = std::time::Instant::now();
    let mut sink = std::time::Duration::ZERO;
    for _ in 0..N {
        sink += std::time::Instant::now().elapsed();
    }
    std::hint::black_box(sink);
    start.elapsed() / N
}

impl<U: Unit> Unit for Timed<U> {
    fn name(&self) -> &str {
        self.inner.name()
    }
    fn exit_initialization(&mut self) -> Result<(), String> {
        self.time(|u| u.exit_initialization())
    }
    fn get(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<(), String> {
        self.time(|u| u.get(vrs, out))
    }
    fn set(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), String> {
        self.time(|u| u.set(vrs, values))
    }
    fn set_slopes(&mut self, vrs: &[u32], slopes: &[f64]) -> Result<(), String> {
        self.time(|u| u.set_slopes(vrs, slopes))
    }
    fn can_interpolate(&self) -> bool {
        self.inner.can_interpolate()
    }
    fn do_step(&mut self, t: f64, h: f64) -> Result<(), String> {
        self.time(|u| u.do_step(t, h))
    }
    fn save(&mut self, slot: Slot) -> Result<(), String> {
        self.time(|u| u.save(slot))
    }
    fn restore(&mut self, slot: Slot) -> Result<(), String> {
        self.time(|u| u.restore(slot))
    }
}
