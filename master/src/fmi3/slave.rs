//! A safe FMI 3.0 Co-Simulation instance over the raw [`Api`](crate::fmi3::Api), the FMI 3.0
//! counterpart of [`crate::fmi2::slave::Slave`]: the same checks and messages, the same [`Unit`].
//!
//! Arrays: the master addresses each element by a reference of its own
//! ([`crate::fmi3::model_description`]); this unit reads and writes whole arrays and keeps the last
//! value written to every element of a settable array, so that setting one element sends the
//! others unchanged. Elements whose values the master does not know (an array resized by a
//! structural parameter has the FMU's defaults) are read before the array is written back; before
//! initialisation, when nothing can be read, such writes wait for fmi3EnterInitializationMode.
//!
//! Structural parameters the scenario gives are set in configuration mode right after
//! instantiation ([`Slave3::instantiate`]).

use crate::fmi2::{LogMessage, LogSink};
use crate::fmi3::{environment, log_message, Api};
use crate::model_description::{ModelDescription, ScalarVariable, Type, Width};
use crate::slave::{Slot, Unit};
use fmu_runtime::abi3::*;
use std::collections::HashMap;
use std::ffi::CString;
use std::sync::Arc;

/// Where a master reference points in the FMU: an array's value reference and element.
#[derive(Clone, Copy, Debug)]
struct Element {
    array: u32,
    index: usize,
}

pub struct Slave3 {
    name: String,
    api: Arc<Api>,
    c: fmi3Instance,
    log: Box<LogSink>,
    start: f64,
    states: [fmi3FMUState; 2],
    stopped_at: Option<f64>,
    /// Master reference → array element; empty when the FMU has no arrays (the hot path).
    elements: HashMap<u32, Element>,
    /// Array value reference → its element count.
    lengths: HashMap<u32, usize>,
    /// Settable array's value reference → the values last written (start values at first).
    written: HashMap<u32, Written>,
    /// Arrays with elements written before initialisation whose other elements' values are
    /// not known (an array resized by a structural parameter: the FMU's defaults): written
    /// whole at fmi3EnterInitializationMode, once they can be read.
    deferred: Vec<u32>,
    /// In the Instantiated state (before fmi3EnterInitializationMode): nothing can be read.
    instantiated: bool,
    /// Array value reference → its name, for messages.
    array_names: HashMap<u32, String>,
    /// Real input → its derivative variable `der(u)`, when every Real input has one.
    slope_refs: HashMap<u32, u32>,
    /// FMU reference → its FMI 3.0 type and name, where that is not the default of its
    /// version-neutral type ([`default_width`]): Float32, the 8-, 16-, 64-bit and unsigned
    /// integers. Empty for most FMUs (the hot path).
    widths: HashMap<u32, (Width, String)>,
    /// Some Real is a Float32: Real reads go through [`Slave3::read_raw`].
    float32: bool,
}

/// The FMI 3.0 type of a version-neutral type's values unless the description says otherwise.
fn default_width(ty: Type) -> Option<Width> {
    match ty {
        Type::Real => Some(Width::Float64),
        Type::Integer => Some(Width::Int32),
        Type::Enumeration => Some(Width::Int64),
        Type::Boolean | Type::String => None,
    }
}

/// What the master knows of an array's values: FMI 3.0 writes arrays whole, so setting one
/// element sends the others as last written.
struct Written {
    ty: Type,
    values: Vec<f64>,
    /// Whether each value is known (a start value or written): an array resized by a
    /// structural parameter starts with the FMU's defaults, read before they are sent back.
    known: Vec<bool>,
}

// FMI 3.0: an instance may be used from any thread, one call at a time.
unsafe impl Send for Slave3 {}

fn status3(s: fmi3Status) -> &'static str {
    status_name3(s)
}

impl Slave3 {
    pub fn instantiate(
        api: &Arc<Api>,
        md: &ModelDescription,
        resources: &str,
        name: &str,
    ) -> Result<Slave3, String> {
        let f = api.instantiate_co_simulation.ok_or_else(|| {
            format!(
                "{name}: the FMU declares Co-Simulation but exports no fmi3InstantiateCoSimulation"
            )
        })?;
        let log = Box::new(LogSink::default());
        let cname =
            CString::new(name).map_err(|_| format!("instance name {name:?} contains NUL"))?;
        let token = CString::new(md.guid.clone())
            .map_err(|_| "instantiationToken contains NUL".to_string())?;
        let res = CString::new(resources).map_err(|_| "path contains NUL".to_string())?;
        // SAFETY: valid C strings; the environment (`log`) is boxed in the slave and outlives
        // the instance. No event mode, no early return, no intermediate update.
        let c = unsafe {
            f(
                cname.as_ptr(),
                token.as_ptr(),
                res.as_ptr(),
                0,
                0,
                0,
                0,
                std::ptr::null(),
                0,
                environment(&log),
                Some(log_message),
                None,
            )
        };
        let mut elements = HashMap::new();
        let mut lengths: HashMap<u32, usize> = HashMap::new();
        let mut written: HashMap<u32, Written> = HashMap::new();
        for v in &md.model_variables.variables {
            if let Some((array, index)) = v.element {
                elements.insert(v.value_reference, Element { array, index });
                let n = lengths.entry(array).or_default();
                *n = (*n).max(index + 1);
                let start = v
                    .attrs()
                    .start
                    .as_deref()
                    .and_then(|s| start_number(v.ty(), s));
                let w = written.entry(array).or_insert_with(|| Written {
                    ty: v.ty(),
                    values: Vec::new(),
                    known: Vec::new(),
                });
                if w.values.len() <= index {
                    w.values.resize(index + 1, 0.0);
                    w.known.resize(index + 1, false);
                }
                w.values[index] = start.unwrap_or(0.0);
                w.known[index] = start.is_some();
            }
        }
        let widths: HashMap<u32, (Width, String)> = md
            .model_variables
            .variables
            .iter()
            .filter(|v| v.width.is_some() && v.width != default_width(v.ty()))
            .map(|v| {
                let (r, name) = match v.element {
                    Some((array, _)) => (
                        array,
                        v.name[..v.name.rfind('[').unwrap_or(v.name.len())].to_string(),
                    ),
                    None => (v.value_reference, v.name.clone()),
                };
                (r, (v.width.expect("filtered"), name))
            })
            .collect();
        let float32 = widths.values().any(|(w, _)| *w == Width::Float32);
        let array_names = md
            .arrays
            .iter()
            .map(|a| (a.value_reference, a.name.clone()))
            .collect();
        let vars = &md.model_variables.variables;
        let interpolates = md
            .co_simulation
            .as_ref()
            .is_some_and(|c| c.can_interpolate_inputs);
        let slope_refs: HashMap<u32, u32> = vars
            .iter()
            .filter(|d| interpolates && d.is_input_derivative() && d.element.is_none())
            .filter_map(|d| {
                let i = d.real.as_ref()?.derivative? as usize;
                Some((
                    vars.get(i.checked_sub(1)?)?.value_reference,
                    d.value_reference,
                ))
            })
            .collect();
        let slave = Slave3 {
            name: name.to_string(),
            api: api.clone(),
            c,
            log,
            start: 0.0,
            states: [std::ptr::null_mut(); 2],
            stopped_at: None,
            elements,
            lengths,
            written,
            deferred: Vec::new(),
            instantiated: true,
            array_names,
            slope_refs,
            widths,
            float32,
        };
        if c.is_null() {
            return Err(format!(
                "{name}: fmi3InstantiateCoSimulation failed{}",
                slave.last_message()
            ));
        }
        slave.configure(md)?;
        Ok(slave)
    }

    /// The structural parameters the scenario gives, set in configuration mode (entered
    /// from and left back to the Instantiated state), before any other start value.
    fn configure(&self, md: &ModelDescription) -> Result<(), String> {
        let given: Vec<_> = md.structural.iter().filter(|p| p.given).collect();
        let Some(first) = given.first() else {
            return Ok(());
        };
        let api = &self.api;
        let (Some(enter), Some(set), Some(exit)) = (
            api.enter_configuration_mode,
            api.set_uint64,
            api.exit_configuration_mode,
        ) else {
            return Err(format!(
                "{}: structural parameter {} is given, but the FMU does not export \
                 fmi3EnterConfigurationMode, fmi3SetUInt64 and fmi3ExitConfigurationMode",
                self.name, first.name
            ));
        };
        // SAFETY: a live instance; one reference and one value per call.
        let s = unsafe { enter(self.c) };
        self.check("fmi3EnterConfigurationMode", s)?;
        for p in given {
            let s = unsafe { set(self.c, &p.value_reference, 1, &p.value, 1) };
            self.check_lazy(
                || {
                    format!(
                        "fmi3SetUInt64 of structural parameter {} = {} (configuration mode)",
                        p.name, p.value
                    )
                },
                s,
            )?;
        }
        let s = unsafe { exit(self.c) };
        self.check("fmi3ExitConfigurationMode", s)
    }

    fn last_message(&self) -> String {
        self.log.last_message()
    }

    /// Messages the FMU logged (drained).
    pub fn take_log(&self) -> Vec<LogMessage> {
        self.log.take()
    }

    fn check(&self, function: &str, status: fmi3Status) -> Result<(), String> {
        match status {
            FMI3_OK | FMI3_WARNING => Ok(()),
            s => Err(format!(
                "{}: {function} returned {}{}",
                self.name,
                status3(s),
                self.last_message()
            )),
        }
    }

    /// As [`Slave3::check`], naming the call only on failure: calls of the step loop format
    /// nothing when they succeed (as `Slave::check_lazy` does for FMI 2.0).
    fn check_lazy(
        &self,
        function: impl FnOnce() -> String,
        status: fmi3Status,
    ) -> Result<(), String> {
        match status {
            FMI3_OK | FMI3_WARNING => Ok(()),
            s => self.check(&function(), s),
        }
    }

    /// FMI 3.0 passes the experiment to fmi3EnterInitializationMode: kept until then.
    pub fn setup(&mut self, start: f64) -> Result<(), String> {
        self.start = start;
        Ok(())
    }

    pub fn enter_initialization(&mut self) -> Result<(), String> {
        let s = unsafe { (self.api.enter_initialization_mode)(self.c, 0, 0.0, self.start, 0, 0.0) };
        self.check("fmi3EnterInitializationMode", s)?;
        self.instantiated = false;
        // Arrays partly given before initialisation: their other elements read, all written.
        for array in std::mem::take(&mut self.deferred) {
            self.fill(array)?;
            let w = &self.written[&array];
            let (ty, flat) = (w.ty, w.values.clone());
            let s = self.write_raw(ty, &[array], &flat)?;
            self.check_lazy(
                || format!("setting the start values of {}", self.array_name(array)),
                s,
            )?;
        }
        Ok(())
    }

    fn array_name(&self, array: u32) -> String {
        self.array_names
            .get(&array)
            .cloned()
            .unwrap_or_else(|| format!("array {array}"))
    }

    /// Reads the elements of `array` the master does not know (the FMU's defaults).
    fn fill(&mut self, array: u32) -> Result<(), String> {
        let w = &self.written[&array];
        if w.known.iter().all(|&k| k) {
            return Ok(());
        }
        let (ty, n) = (w.ty, w.values.len());
        let (s, read) = self.read_raw(ty, &[array], n)?;
        self.check_lazy(
            || {
                format!(
                    "reading {} (its elements not given) to write some of its elements",
                    self.array_name(array)
                )
            },
            s,
        )?;
        let w = self.written.get_mut(&array).expect("array");
        for (k, x) in read.into_iter().enumerate() {
            if !w.known[k] {
                w.values[k] = x;
                w.known[k] = true;
            }
        }
        Ok(())
    }

    /// The FMI 3.0 type of the values of FMU reference `r` of version-neutral type `ty`.
    fn width(&self, ty: Type, r: u32) -> Option<Width> {
        match self.widths.get(&r) {
            Some((w, _)) => Some(*w),
            None => default_width(ty),
        }
    }

    /// Splits FMU references `refs` into runs of one FMI 3.0 type (an FMU with some non-default
    /// types): (type, references, number of values).
    fn runs<'a>(&self, ty: Type, refs: &'a [u32]) -> Vec<(Option<Width>, &'a [u32], usize)> {
        let mut out: Vec<(Option<Width>, &'a [u32], usize)> = Vec::new();
        let mut k = 0;
        while k < refs.len() {
            let w = self.width(ty, refs[k]);
            let (mut j, mut n) = (k, 0);
            while j < refs.len() && self.width(ty, refs[j]) == w {
                n += self.lengths.get(&refs[j]).copied().unwrap_or(1);
                j += 1;
            }
            out.push((w, &refs[k..j], n));
            k = j;
        }
        out
    }

    /// The name of FMU reference `r` for messages.
    fn ref_name(&self, r: u32) -> String {
        match self.widths.get(&r) {
            Some((_, name)) => format!("{}.{name}", self.name),
            None => format!("{} reference {r}", self.name),
        }
    }

    /// Reads `total` values of type `ty` of the FMU references `refs`, as f64: one call per
    /// run of one FMI 3.0 type.
    fn read_raw(
        &self,
        ty: Type,
        refs: &[u32],
        total: usize,
    ) -> Result<(fmi3Status, Vec<f64>), String> {
        if self.widths.is_empty() {
            // One type throughout (most FMUs): one call, no copy.
            return self.read_run(ty, default_width(ty), refs, total);
        }
        let mut all = Vec::with_capacity(total);
        let mut status = FMI3_OK;
        for (w, run, n) in self.runs(ty, refs) {
            let (s, v) = self.read_run(ty, w, run, n)?;
            if !matches!(s, FMI3_OK | FMI3_WARNING) {
                return Ok((s, vec![0.0; total]));
            }
            if s == FMI3_WARNING {
                status = s;
            }
            all.extend(v);
        }
        Ok((status, all))
    }

    fn missing(&self, what: &str) -> String {
        format!("{}: the FMU exports no {what}", self.name)
    }

    /// One typed get call for references of one FMI 3.0 type (`None`: Boolean).
    fn read_run(
        &self,
        ty: Type,
        w: Option<Width>,
        refs: &[u32],
        total: usize,
    ) -> Result<(fmi3Status, Vec<f64>), String> {
        // Reads into the type's own buffer and widens to f64, refusing integers f64 cannot
        // hold exactly (64-bit ones beyond 2^53) rather than rounding them.
        macro_rules! get {
            ($f:expr, $t:ty, $what:literal) => {{
                let f = $f.ok_or_else(|| self.missing($what))?;
                let mut x: Vec<$t> = vec![<$t>::default(); total];
                // SAFETY: `total` values for `refs` (whole arrays), a buffer of that length.
                let s = unsafe { f(self.c, refs.as_ptr(), refs.len(), x.as_mut_ptr(), total) };
                if !matches!(s, FMI3_OK | FMI3_WARNING) {
                    // The caller reports the status; the buffer may hold anything.
                    return Ok((s, vec![0.0; total]));
                }
                if let Some((lo, hi)) = w.and_then(Width::integer_range) {
                    let (lo, hi) = (lo as i128, hi as i128);
                    if let Some(b) = x.iter().find(|&&b| !(lo..=hi).contains(&(b as i128))) {
                        return Err(format!(
                            "{}: {} read {b}, beyond the ±2^53 the master carries exactly",
                            self.ref_name(refs[0]),
                            $what
                        ));
                    }
                }
                (s, x.into_iter().map(|b| b as f64).collect())
            }};
        }
        Ok(match (ty, w) {
            (Type::String, _) => {
                return Err(format!("{}: String values are not numbers", self.name))
            }
            (Type::Boolean, _) => {
                let mut x = vec![0u8; total];
                // SAFETY: as above.
                let s = unsafe {
                    (self.api.get_boolean)(self.c, refs.as_ptr(), refs.len(), x.as_mut_ptr(), total)
                };
                (s, x.into_iter().map(|b| (b != 0) as i32 as f64).collect())
            }
            (_, Some(Width::Float64) | None) => {
                let mut x = vec![0.0; total];
                // SAFETY: as above.
                let s = unsafe {
                    (self.api.get_float64)(self.c, refs.as_ptr(), refs.len(), x.as_mut_ptr(), total)
                };
                (s, x)
            }
            (_, Some(Width::Float32)) => get!(self.api.get_float32, f32, "fmi3GetFloat32"),
            (_, Some(Width::Int8)) => get!(self.api.get_int8, i8, "fmi3GetInt8"),
            (_, Some(Width::UInt8)) => get!(self.api.get_uint8, u8, "fmi3GetUInt8"),
            (_, Some(Width::Int16)) => get!(self.api.get_int16, i16, "fmi3GetInt16"),
            (_, Some(Width::UInt16)) => get!(self.api.get_uint16, u16, "fmi3GetUInt16"),
            (_, Some(Width::Int32)) => get!(Some(self.api.get_int32), i32, "fmi3GetInt32"),
            (_, Some(Width::UInt32)) => get!(self.api.get_uint32, u32, "fmi3GetUInt32"),
            (_, Some(Width::Int64)) => get!(self.api.get_int64, i64, "fmi3GetInt64"),
            (_, Some(Width::UInt64)) => get!(self.api.get_uint64, u64, "fmi3GetUInt64"),
        })
    }

    /// Writes values of type `ty` (carried as f64) to the FMU references `refs`: one call per
    /// run of one FMI 3.0 type ([`Slave3::write_run`]).
    fn write_raw(&self, ty: Type, refs: &[u32], v: &[f64]) -> Result<fmi3Status, String> {
        if self.widths.is_empty() {
            return self.write_run(ty, default_width(ty), refs, v);
        }
        let mut status = FMI3_OK;
        let mut at = 0;
        for (w, run, n) in self.runs(ty, refs) {
            let s = self.write_run(ty, w, run, &v[at..at + n])?;
            at += n;
            if !matches!(s, FMI3_OK | FMI3_WARNING) {
                return Ok(s);
            }
            if s == FMI3_WARNING {
                status = s;
            }
        }
        Ok(status)
    }

    /// One typed set call for references of one FMI 3.0 type (`None`: Boolean). A value the
    /// type cannot hold (an integer type's fraction or out-of-range value, a Float32 beyond its
    /// largest) is refused naming the variable, before anything is sent.
    fn write_run(
        &self,
        ty: Type,
        w: Option<Width>,
        refs: &[u32],
        v: &[f64],
    ) -> Result<fmi3Status, String> {
        if let Some((lo, hi)) = w
            .and_then(Width::integer_range)
            .filter(|_| ty == Type::Integer)
        {
            if let Some(x) = v
                .iter()
                .find(|&&x| !(x.fract() == 0.0 && x >= lo && x <= hi))
            {
                return Err(format!(
                    "{}: {x} is not a value of its type {} (an integer from {lo} to {hi})",
                    self.ref_name(refs[0]),
                    w.map_or("", Width::name)
                ));
            }
        }
        if w == Some(Width::Float32) {
            if let Some(x) = v
                .iter()
                .find(|x| x.is_finite() && x.abs() > f32::MAX as f64)
            {
                return Err(format!(
                    "{}: {x} is beyond the largest Float32 ({})",
                    self.ref_name(refs[0]),
                    f32::MAX
                ));
            }
        }
        macro_rules! set {
            ($f:expr, $t:ty, $what:literal) => {{
                let f = $f.ok_or_else(|| self.missing($what))?;
                let x: Vec<$t> = v.iter().map(|&y| y as $t).collect();
                // SAFETY: as many values as the references take (whole arrays).
                unsafe { f(self.c, refs.as_ptr(), refs.len(), x.as_ptr(), x.len()) }
            }};
        }
        Ok(match (ty, w) {
            (Type::String, _) => FMI3_ERROR,
            (Type::Boolean, _) => {
                let x: Vec<u8> = v.iter().map(|&y| (y != 0.0) as u8).collect();
                // SAFETY: as above.
                unsafe {
                    (self.api.set_boolean)(self.c, refs.as_ptr(), refs.len(), x.as_ptr(), x.len())
                }
            }
            // SAFETY: as above.
            (_, Some(Width::Float64) | None) => unsafe {
                (self.api.set_float64)(self.c, refs.as_ptr(), refs.len(), v.as_ptr(), v.len())
            },
            (_, Some(Width::Float32)) => set!(self.api.set_float32, f32, "fmi3SetFloat32"),
            (_, Some(Width::Int8)) => set!(self.api.set_int8, i8, "fmi3SetInt8"),
            (_, Some(Width::UInt8)) => set!(self.api.set_uint8, u8, "fmi3SetUInt8"),
            (_, Some(Width::Int16)) => set!(self.api.set_int16, i16, "fmi3SetInt16"),
            (_, Some(Width::UInt16)) => set!(self.api.set_uint16, u16, "fmi3SetUInt16"),
            (_, Some(Width::Int32)) => set!(Some(self.api.set_int32), i32, "fmi3SetInt32"),
            (_, Some(Width::UInt32)) => set!(self.api.set_uint32, u32, "fmi3SetUInt32"),
            (_, Some(Width::Int64)) => set!(self.api.set_int64, i64, "fmi3SetInt64"),
            (_, Some(Width::UInt64)) => set!(self.api.set_uint64, u64, "fmi3SetUInt64"),
        })
    }

    pub fn set_start(&mut self, v: &ScalarVariable, x: f64) -> Result<(), String> {
        match v.ty() {
            Type::Real => self.set(&[v.value_reference], &[x]),
            Type::String => Err(format!(
                "{}.{}: String variables cannot be set from a scenario",
                self.name, v.name
            )),
            ty => self.set_discrete(ty, v.value_reference, x),
        }
        .map_err(|e| format!("setting {} = {x}: {e}", v.name))
    }

    pub fn terminate(&mut self) -> Result<(), String> {
        let s = unsafe { (self.api.terminate)(self.c) };
        self.check("fmi3Terminate", s)
    }

    /// The FMU references and value counts for the master references `vrs`, with, per master
    /// reference, its position in the values read (arrays are read whole).
    fn resolve(&self, vrs: &[u32]) -> (Vec<u32>, usize, Vec<usize>) {
        let mut refs = Vec::new();
        let mut offsets: HashMap<u32, usize> = HashMap::new();
        let mut total = 0;
        let mut at = Vec::with_capacity(vrs.len());
        for vr in vrs {
            let (array, index, len) = match self.elements.get(vr) {
                Some(e) => (e.array, e.index, self.lengths[&e.array]),
                None => (*vr, 0, 1),
            };
            let base = *offsets.entry(array).or_insert_with(|| {
                refs.push(array);
                total += len;
                total - len
            });
            at.push(base + index);
        }
        (refs, total, at)
    }

    fn get_f64(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<(), String> {
        let s = unsafe {
            (self.api.get_float64)(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), out.len())
        };
        self.check("fmi3GetFloat64", s)
    }

    /// Writes master references of type `ty`, whole arrays at a time.
    fn set_typed(
        &mut self,
        ty: Type,
        vrs: &[u32],
        values: &[f64],
        function: impl Fn() -> String,
    ) -> Result<(), String> {
        if self.elements.is_empty() {
            let s = self.write_raw(ty, vrs, values)?;
            return self.check_lazy(function, s);
        }
        let mut refs: Vec<u32> = Vec::new();
        for (vr, &x) in vrs.iter().zip(values) {
            let array = match self.elements.get(vr) {
                Some(e) => {
                    let w = self.written.get_mut(&e.array).expect("array");
                    w.values[e.index] = x;
                    w.known[e.index] = true;
                    e.array
                }
                None => *vr,
            };
            if !refs.contains(&array) {
                refs.push(array);
            }
        }
        let mut send = Vec::with_capacity(refs.len());
        for r in refs {
            let complete = self
                .written
                .get(&r)
                .is_none_or(|w| w.known.iter().all(|&k| k));
            if complete {
                send.push(r);
            } else if self.instantiated {
                // Nothing can be read yet: written whole on entering initialisation.
                if !self.deferred.contains(&r) {
                    self.deferred.push(r);
                }
            } else {
                self.fill(r)?;
                send.push(r);
            }
        }
        let mut flat = Vec::new();
        for r in &send {
            match self.written.get(r) {
                Some(w) => flat.extend_from_slice(&w.values),
                None => {
                    let k = vrs.iter().position(|v| v == r).expect("scalar");
                    flat.push(values[k]);
                }
            }
        }
        if send.is_empty() {
            return Ok(());
        }
        let s = self.write_raw(ty, &send, &flat)?;
        self.check_lazy(function, s)
    }
}

/// A start value as the number the master carries (Boolean true/false as 1/0).
fn start_number(ty: Type, s: &str) -> Option<f64> {
    match (ty, s.trim()) {
        (Type::Boolean, "true") => Some(1.0),
        (Type::Boolean, "false") => Some(0.0),
        (_, t) => t.parse().ok(),
    }
}

impl Unit for Slave3 {
    fn name(&self) -> &str {
        &self.name
    }

    fn exit_initialization(&mut self) -> Result<(), String> {
        let s = unsafe { (self.api.exit_initialization_mode)(self.c) };
        self.check("fmi3ExitInitializationMode", s)
    }

    fn get(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<(), String> {
        if vrs.len() != out.len() {
            return Err(format!(
                "{}: {} value references but {} values",
                self.name,
                vrs.len(),
                out.len()
            ));
        }
        if self.elements.is_empty() && !self.float32 {
            return self.get_f64(vrs, out);
        }
        let (refs, total, at) = self.resolve(vrs);
        let (s, all) = self.read_raw(Type::Real, &refs, total)?;
        self.check_lazy(|| "reading Real outputs".into(), s)?;
        for (o, k) in out.iter_mut().zip(at) {
            *o = all[k];
        }
        Ok(())
    }

    fn set(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), String> {
        if vrs.len() != values.len() {
            return Err(format!(
                "{}: {} value references but {} values",
                self.name,
                vrs.len(),
                values.len()
            ));
        }
        self.set_typed(Type::Real, vrs, values, || "fmi3SetFloat64".into())
    }

    fn get_discrete(&mut self, ty: Type, vr: u32) -> Result<f64, String> {
        if matches!(ty, Type::Real | Type::String) {
            return Err(format!("{}: {ty:?} {vr} is not discrete", self.name));
        }
        let (refs, total, at) = self.resolve(&[vr]);
        let (s, all) = self.read_raw(ty, &refs, total)?;
        self.check_lazy(|| format!("reading {ty:?} {vr}"), s)?;
        Ok(all[at[0]])
    }

    fn get_string(&mut self, vr: u32) -> Result<String, String> {
        let f = self
            .api
            .get_string
            .ok_or_else(|| format!("{}: the FMU does not export fmi3GetString", self.name))?;
        let (refs, total, _) = self.resolve(&[vr]);
        if total != 1 {
            return Err(format!(
                "{}: String arrays are not supported ({vr})",
                self.name
            ));
        }
        let mut p: fmi3String = std::ptr::null();
        // SAFETY: one scalar reference, one out pointer; the FMU owns the string until its next
        // call, and it is copied before any.
        let s = unsafe { f(self.c, refs.as_ptr(), 1, &mut p, 1) };
        self.check_lazy(|| format!("fmi3GetString({vr})"), s)?;
        if p.is_null() {
            return Err(format!(
                "{}: fmi3GetString gave no string for {vr}",
                self.name
            ));
        }
        Ok(unsafe { crate::fmi2::text(p) })
    }

    fn set_string(&mut self, vr: u32, text: &str) -> Result<(), String> {
        let f = self
            .api
            .set_string
            .ok_or_else(|| format!("{}: the FMU does not export fmi3SetString", self.name))?;
        let (refs, total, _) = self.resolve(&[vr]);
        if total != 1 {
            return Err(format!(
                "{}: String arrays are not supported ({vr})",
                self.name
            ));
        }
        let c = CString::new(text).map_err(|_| format!("{}: {text:?} contains NUL", self.name))?;
        let p = c.as_ptr();
        // SAFETY: one scalar reference and one C string alive for the call.
        let s = unsafe { f(self.c, refs.as_ptr(), 1, &p, 1) };
        self.check_lazy(|| format!("fmi3SetString({vr}, {text:?})"), s)
    }

    fn set_discrete(&mut self, ty: Type, vr: u32, x: f64) -> Result<(), String> {
        match ty {
            Type::Real | Type::String => Err(format!("{}: {ty:?} {vr} is not discrete", self.name)),
            Type::Enumeration if self.api.set_int64.is_none() => Err(format!(
                "{}: the FMU exports no fmi3SetInt64 for its Enumeration",
                self.name
            )),
            _ => self.set_typed(ty, &[vr], &[x], || format!("setting {ty:?} {vr} = {x}")),
        }
    }

    /// FMI 3.0 sets input derivatives as variables (`der(u)`, see
    /// [`ScalarVariable::is_input_derivative`]).
    fn set_slopes(&mut self, vrs: &[u32], slopes: &[f64]) -> Result<(), String> {
        if self.slope_refs.is_empty() || vrs.is_empty() {
            return Ok(());
        }
        let (refs, values): (Vec<u32>, Vec<f64>) = vrs
            .iter()
            .zip(slopes)
            .filter_map(|(vr, &x)| Some((*self.slope_refs.get(vr)?, x)))
            .unzip();
        let s = self.write_raw(Type::Real, &refs, &values)?;
        self.check("fmi3SetFloat64 (input derivatives)", s)
    }

    fn can_interpolate(&self) -> bool {
        !self.slope_refs.is_empty()
    }

    fn do_step(&mut self, t: f64, h: f64) -> Result<(), String> {
        let f = self
            .api
            .do_step
            .ok_or_else(|| format!("{}: the FMU exports no fmi3DoStep", self.name))?;
        let (mut event, mut terminate, mut early) = (FMI3_FALSE, FMI3_FALSE, FMI3_FALSE);
        let mut last = t;
        let s = unsafe {
            f(
                self.c,
                t,
                h,
                0,
                &mut event,
                &mut terminate,
                &mut early,
                &mut last,
            )
        };
        let reached = if last.is_finite() && (t..=t + h).contains(&last) {
            last
        } else {
            t
        };
        match s {
            FMI3_OK | FMI3_WARNING | FMI3_DISCARD if terminate != FMI3_FALSE => {
                self.stopped_at = Some(reached);
                Err(format!(
                    "{}: the FMU asked to terminate at t = {reached} s{}",
                    self.name,
                    self.last_message()
                ))
            }
            FMI3_DISCARD => Err(format!(
                "{}: fmi3DoStep from t = {t} s to {} s returned fmi3Discard without asking to \
                 terminate (the master uses fixed communication steps: try a smaller step){}",
                self.name,
                t + h,
                self.last_message()
            )),
            FMI3_OK | FMI3_WARNING if early != FMI3_FALSE => Err(format!(
                "{}: fmi3DoStep returned early at t = {reached} s although early return was not \
                 allowed{}",
                self.name,
                self.last_message()
            )),
            s => self.check_lazy(|| format!("fmi3DoStep at t = {t} s"), s),
        }
    }

    fn stopped_at(&self) -> Option<f64> {
        self.stopped_at
    }

    fn save(&mut self, slot: Slot) -> Result<(), String> {
        let f = self.api.get_fmu_state.ok_or_else(|| {
            format!(
                "{}: the FMU exports no fmi3GetFMUState (canGetAndSetFMUState)",
                self.name
            )
        })?;
        let s = unsafe { f(self.c, &mut self.states[slot as usize]) };
        self.check("fmi3GetFMUState", s)
    }

    fn restore(&mut self, slot: Slot) -> Result<(), String> {
        let state = self.states[slot as usize];
        let f = self
            .api
            .set_fmu_state
            .filter(|_| !state.is_null())
            .ok_or_else(|| format!("{}: no saved FMU state to restore", self.name))?;
        let s = unsafe { f(self.c, state) };
        self.check("fmi3SetFMUState", s)
    }
}

impl Drop for Slave3 {
    fn drop(&mut self) {
        // SAFETY: the instance and its states are ours and freed exactly once here.
        unsafe {
            if let Some(free) = self.api.free_fmu_state {
                for state in self.states.iter_mut().filter(|s| !s.is_null()) {
                    free(self.c, state);
                }
            }
            if !self.c.is_null() {
                (self.api.free_instance)(self.c);
            }
        }
    }
}
