//! A safe FMI 2.0 Co-Simulation instance over the raw [`Api`]: every call's status is checked,
//! and a failure becomes an error naming the instance, the function and the FMU's own logged
//! message.

use super::{callbacks, Api, LogSink};
use crate::model_description::{ScalarVariable, Type};
use crate::slave::{Fmu, Slot, Unit};
use fmu_runtime::abi::*;
use std::ffi::CString;
use std::sync::Arc;

pub struct Slave {
    name: String,
    api: Arc<Api>,
    c: fmi2Component,
    log: Box<LogSink>,
    /// Kept for the instance's lifetime: FMI lets an FMU keep the pointer it was given.
    _callbacks: Box<fmi2CallbackFunctions>,
    interpolates: bool,
    /// [`Unit::input_order`]: FMI 2.0 declares no order for input derivatives, so an FMU that
    /// interpolates takes order 2 only where it declares maxOutputDerivativeOrder ≥ 2 (it
    /// computes polynomial signals to that order), else order 1.
    input_order: u32,
    states: [fmi2FMUstate; 2],
    /// fmi2LastSuccessfulTime of an FMU that asked to terminate.
    stopped_at: Option<f64>,
}

// FMI 2.0: an instance may be used from any thread, one call at a time.
unsafe impl Send for Slave {}

impl Slave {
    pub fn instantiate(fmu: &Fmu, api: &Arc<Api>, name: &str) -> Result<Slave, String> {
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
            (api.instantiate)(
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
            api: api.clone(),
            c,
            log,
            _callbacks: cb,
            interpolates: md
                .co_simulation
                .as_ref()
                .is_some_and(|c| c.can_interpolate_inputs),
            input_order: md.co_simulation.as_ref().map_or(0, |c| {
                match (c.can_interpolate_inputs, c.max_output_derivative_order) {
                    (false, _) => 0,
                    (true, 0 | 1) => 1,
                    (true, _) => 2,
                }
            }),
            states: [std::ptr::null_mut(); 2],
            stopped_at: None,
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
        self.log.last_message()
    }

    /// Messages the FMU logged (drained).
    pub fn take_log(&self) -> Vec<crate::fmi2::LogMessage> {
        self.log.take()
    }

    /// As [`Slave::check`], naming the call only on failure: the step loop's calls format
    /// nothing when they succeed (a formatted float per step was a third of a trivial step).
    fn check_lazy(
        &self,
        function: impl FnOnce() -> String,
        status: fmi2Status,
    ) -> Result<(), String> {
        match status {
            FMI2_OK | FMI2_WARNING => Ok(()),
            s => self.check(&function(), s),
        }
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

    /// After fmi2Discard: an FMU that asks to terminate (fmi2Terminated) stopped at its
    /// fmi2LastSuccessfulTime; any other discarded step is an error (fixed steps cannot retry).
    fn discarded(&mut self, t: f64, h: f64) -> String {
        let mut terminated: fmi2Boolean = FMI2_FALSE;
        let asked = self.api.get_boolean_status.is_some_and(|f| {
            let status = unsafe { f(self.c, FMI2_TERMINATED, &mut terminated) };
            status == FMI2_OK && terminated != FMI2_FALSE
        });
        if !asked {
            return format!(
                "{}: fmi2DoStep from t = {t} s to {} s returned fmi2Discard without asking to \
                 terminate (the master uses fixed communication steps: try a smaller step){}",
                self.name,
                t + h,
                self.last_message()
            );
        }
        let mut last = t;
        if let Some(f) = self.api.get_real_status {
            let mut x = f64::NAN;
            let status = unsafe { f(self.c, FMI2_LAST_SUCCESSFUL_TIME, &mut x) };
            if status == FMI2_OK && x.is_finite() && (t..=t + h).contains(&x) {
                last = x;
            }
        }
        self.stopped_at = Some(last);
        format!(
            "{}: the FMU asked to terminate at t = {last} s{}",
            self.name,
            self.last_message()
        )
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

    fn get_discrete(&mut self, ty: Type, vr: u32) -> Result<f64, String> {
        let mut x: i32 = 0;
        let s = unsafe {
            match ty {
                Type::Integer | Type::Enumeration => (self.api.get_integer)(self.c, &vr, 1, &mut x),
                Type::Boolean => (self.api.get_boolean)(self.c, &vr, 1, &mut x),
                Type::Real | Type::String => {
                    return Err(format!("{}: {ty:?} {vr} is not discrete", self.name))
                }
            }
        };
        self.check_lazy(|| format!("reading {ty:?} {vr}"), s)?;
        Ok(if ty == Type::Boolean {
            (x != FMI2_FALSE) as i32 as f64
        } else {
            x as f64
        })
    }

    fn set_discrete(&mut self, ty: Type, vr: u32, x: f64) -> Result<(), String> {
        // The scenario admits only integral values here (equal-type connections, checked starts).
        let v = x as i32;
        let s = unsafe {
            match ty {
                Type::Integer | Type::Enumeration => (self.api.set_integer)(self.c, &vr, 1, &v),
                Type::Boolean => (self.api.set_boolean)(self.c, &vr, 1, &((x != 0.0) as i32)),
                Type::Real | Type::String => {
                    return Err(format!("{}: {ty:?} {vr} is not discrete", self.name))
                }
            }
        };
        self.check_lazy(|| format!("setting {ty:?} {vr} = {x}"), s)
    }

    fn get_string(&mut self, vr: u32) -> Result<String, String> {
        let f = self
            .api
            .get_string
            .ok_or_else(|| format!("{}: the FMU does not export fmi2GetString", self.name))?;
        let mut p: fmi2String = std::ptr::null();
        // SAFETY: one reference, one out pointer; the FMU owns the string until its next call.
        let s = unsafe { f(self.c, &vr, 1, &mut p) };
        self.check_lazy(|| format!("reading String {vr}"), s)?;
        if p.is_null() {
            return Err(format!(
                "{}: fmi2GetString gave no string for {vr}",
                self.name
            ));
        }
        // SAFETY: a non-null C string from the FMU, copied before any other call.
        Ok(unsafe { super::text(p) })
    }

    fn set_string(&mut self, vr: u32, text: &str) -> Result<(), String> {
        let f = self
            .api
            .set_string
            .ok_or_else(|| format!("{}: the FMU does not export fmi2SetString", self.name))?;
        let c = CString::new(text).map_err(|_| format!("{}: {text:?} contains NUL", self.name))?;
        let p = c.as_ptr();
        // SAFETY: one reference and one C string, alive for the call (the FMU copies it).
        let s = unsafe { f(self.c, &vr, 1, &p) };
        self.check_lazy(|| format!("setting String {vr} = {text:?}"), s)
    }

    fn set_slopes(&mut self, vrs: &[u32], slopes: &[f64]) -> Result<(), String> {
        if !self.interpolates {
            return Ok(());
        }
        self.set_derivatives(vrs, 1, slopes)
    }

    fn input_order(&self) -> u32 {
        self.input_order
    }

    fn set_derivatives(&mut self, vrs: &[u32], order: u32, slopes: &[f64]) -> Result<(), String> {
        if vrs.is_empty() {
            return Ok(());
        }
        if order > self.input_order {
            return Err(format!(
                "{}: input derivatives of order {order} exceed the FMU's {}",
                self.name, self.input_order
            ));
        }
        same_len(&self.name, vrs.len(), slopes.len())?;
        let order = vec![order as i32; vrs.len()];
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
        match s {
            FMI2_DISCARD => Err(self.discarded(t, h)),
            // Asynchronous doStep needs canRunAsynchronuously, which the master never uses.
            FMI2_PENDING => Err(format!(
                "{}: fmi2DoStep at t = {t} s returned fmi2Pending: asynchronous steps are not \
                 supported (the FMU must finish fmi2DoStep before returning){}",
                self.name,
                self.last_message()
            )),
            s => self.check_lazy(|| format!("fmi2DoStep at t = {t} s"), s),
        }
    }

    fn stopped_at(&self) -> Option<f64> {
        self.stopped_at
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
