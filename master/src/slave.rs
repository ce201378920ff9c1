//! The version-neutral side of the importer: what the algorithms need from a unit ([`Unit`],
//! [`Vars`]), a loaded FMU ([`Fmu`]) and an instance of either FMI version ([`AnySlave`]: an
//! FMI 2.0 [`crate::fmi2::slave::Slave`] or an FMI 3.0 [`crate::fmi3::slave::Slave3`]).

use crate::fmi2::slave::Slave;
use crate::fmi2::Api;
use crate::fmu_file::FmuFile;
use crate::model_description::{ModelDescription, ScalarVariable, Type};
use std::sync::Arc;

/// The variables of one read or write, in the master's order, with their FMI types. Real ones go
/// to one fmi2GetReal/fmi2SetReal call (all of them, directly, when every variable is Real: the
/// hot path); Integer, Enumeration and Boolean ones are carried as f64, which holds every FMI
/// Integer and Boolean (0/1) exactly.
#[derive(Clone, Debug, Default)]
pub struct Vars {
    list: Vec<(Type, u32)>,
    real: Vec<u32>,
    real_pos: Vec<usize>,
}

impl Vars {
    pub fn new() -> Vars {
        Vars::default()
    }

    /// Position of `(ty, vr)`, appended if new.
    pub fn position_or_push(&mut self, ty: Type, vr: u32) -> usize {
        if let Some(k) = self.list.iter().position(|&x| x == (ty, vr)) {
            return k;
        }
        self.push(ty, vr);
        self.list.len() - 1
    }

    pub fn push(&mut self, ty: Type, vr: u32) {
        if ty == Type::Real {
            self.real.push(vr);
            self.real_pos.push(self.list.len());
        }
        self.list.push((ty, vr));
    }

    pub fn len(&self) -> usize {
        self.list.len()
    }

    pub fn is_empty(&self) -> bool {
        self.list.is_empty()
    }

    pub fn get(&self, k: usize) -> (Type, u32) {
        self.list[k]
    }

    pub fn is_real(&self, k: usize) -> bool {
        self.list[k].0 == Type::Real
    }

    fn all_real(&self) -> bool {
        self.real.len() == self.list.len()
    }

    /// Reads every variable into `out` (same order).
    pub fn read<U: Unit + ?Sized>(&self, unit: &mut U, out: &mut [f64]) -> Result<(), String> {
        if self.all_real() {
            return unit.get(&self.real, out);
        }
        let mut real = vec![0.0; self.real.len()];
        unit.get(&self.real, &mut real)?;
        for (&k, x) in self.real_pos.iter().zip(real) {
            out[k] = x;
        }
        for (k, &(ty, vr)) in self.list.iter().enumerate() {
            if ty != Type::Real {
                out[k] = unit.get_discrete(ty, vr)?;
            }
        }
        Ok(())
    }

    /// Writes `values` (same order) to every variable.
    pub fn write<U: Unit + ?Sized>(&self, unit: &mut U, values: &[f64]) -> Result<(), String> {
        if self.all_real() {
            return unit.set(&self.real, values);
        }
        let real: Vec<f64> = self.real_pos.iter().map(|&k| values[k]).collect();
        unit.set(&self.real, &real)?;
        for (k, &(ty, vr)) in self.list.iter().enumerate() {
            if ty != Type::Real {
                unit.set_discrete(ty, vr, values[k])?;
            }
        }
        Ok(())
    }

    /// Slopes of the Real variables (`slopes` in the same order as all of them).
    pub fn write_slopes<U: Unit + ?Sized>(
        &self,
        unit: &mut U,
        slopes: &[f64],
    ) -> Result<(), String> {
        if self.all_real() {
            return unit.set_slopes(&self.real, slopes);
        }
        let real: Vec<f64> = self.real_pos.iter().map(|&k| slopes[k]).collect();
        unit.set_slopes(&self.real, &real)
    }

    /// Time derivatives of order `order` ≥ 2 of the Real variables (same order as all).
    pub fn write_derivatives<U: Unit + ?Sized>(
        &self,
        unit: &mut U,
        order: u32,
        values: &[f64],
    ) -> Result<(), String> {
        let real: Vec<f64> = self.real_pos.iter().map(|&k| values[k]).collect();
        unit.set_derivatives(&self.real, order, &real)
    }
}

/// What the step loop needs from a co-simulation unit (libcosim's slave abstraction): the master
/// algorithms are written against this, not against FMI.
pub trait Unit {
    fn name(&self) -> &str;
    /// Ends initialisation (after the master's initial propagation of inputs).
    fn exit_initialization(&mut self) -> Result<(), String>;
    /// Real variables.
    fn get(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<(), String>;
    fn set(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), String>;
    /// An Integer, Enumeration or Boolean variable, as f64 (Boolean: 0 or 1).
    fn get_discrete(&mut self, ty: Type, vr: u32) -> Result<f64, String> {
        Err(format!("{}: has no {ty:?} variable {vr}", self.name()))
    }
    fn set_discrete(&mut self, ty: Type, vr: u32, _x: f64) -> Result<(), String> {
        Err(format!("{}: has no {ty:?} variable {vr}", self.name()))
    }
    /// A String variable (scalar).
    fn get_string(&mut self, vr: u32) -> Result<String, String> {
        Err(format!("{}: has no String variable {vr}", self.name()))
    }
    fn set_string(&mut self, vr: u32, _text: &str) -> Result<(), String> {
        Err(format!("{}: has no String variable {vr}", self.name()))
    }
    /// Slopes of real inputs over the coming step; ignored by units that cannot interpolate.
    fn set_slopes(&mut self, vrs: &[u32], slopes: &[f64]) -> Result<(), String>;
    fn can_interpolate(&self) -> bool;
    /// The highest order of input time derivatives the unit uses: 0 where it cannot interpolate
    /// inputs, else 1 (slopes) unless it says more ([`Unit::set_derivatives`]).
    fn input_order(&self) -> u32 {
        u32::from(self.can_interpolate())
    }
    /// Time derivatives of order `order` of real inputs over the coming step (order 1: the
    /// slopes); called only up to [`Unit::input_order`].
    fn set_derivatives(&mut self, vrs: &[u32], order: u32, values: &[f64]) -> Result<(), String> {
        if order == 1 {
            self.set_slopes(vrs, values)
        } else {
            Err(format!(
                "{}: input derivatives of order {order} are not supported",
                self.name()
            ))
        }
    }
    /// Steps from `t` to `t + h`. A unit that ends the simulation itself (FMI 2.0: fmi2Discard
    /// with fmi2Terminated) returns an error and reports the time it reached in
    /// [`Unit::stopped_at`].
    fn do_step(&mut self, t: f64, h: f64) -> Result<(), String>;
    /// The time at which the unit asked to end the simulation, if it did.
    fn stopped_at(&self) -> Option<f64> {
        None
    }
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
/// The description is the file's, or (FMI 3.0) flattened with the structural parameters the
/// scenario gives ([`Fmu::resize`]).
pub struct Fmu {
    pub file: Arc<FmuFile>,
    pub binding: Binding,
    description: ModelDescription,
}

/// The shared library's function table, of the FMI version the description declares.
#[derive(Clone)]
pub enum Binding {
    Fmi2(Arc<Api>),
    Fmi3(Arc<crate::fmi3::Api>),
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
        let binding = if file.description.fmi_version.starts_with('3') {
            Binding::Fmi3(Arc::new(unsafe { crate::fmi3::Api::load(&binary)? }))
        } else {
            Binding::Fmi2(Arc::new(unsafe { Api::load(&binary)? }))
        };
        let description = file.description.clone();
        Ok(Fmu {
            file: Arc::new(file),
            binding,
            description,
        })
    }

    /// The same unpacked FMU and loaded library, with the file's description (as described,
    /// no structural parameter given): re-resolving a plan does not unpack again.
    pub fn share(&self) -> Fmu {
        Fmu {
            file: self.file.clone(),
            binding: self.binding.clone(),
            description: self.file.description.clone(),
        }
    }

    /// Gives FMI 3.0 structural parameters (value reference, value): the arrays they size
    /// are flattened anew, and the instances set them in configuration mode.
    pub fn resize(&mut self, sizes: &[(u32, u64)]) -> Result<(), String> {
        self.description = self.description.resized(sizes)?;
        Ok(())
    }

    pub fn md(&self) -> &ModelDescription {
        &self.description
    }
}

/// An FMI 2.0 or FMI 3.0 Co-Simulation instance, as the FMU's description declares.
pub enum AnySlave {
    Fmi2(Slave),
    /// Boxed: it carries its array tables.
    Fmi3(Box<crate::fmi3::slave::Slave3>),
}

macro_rules! both {
    ($self:expr, $s:ident => $e:expr) => {
        match $self {
            AnySlave::Fmi2($s) => $e,
            AnySlave::Fmi3($s) => $e,
        }
    };
}

impl AnySlave {
    pub fn instantiate(fmu: &Fmu, name: &str) -> Result<AnySlave, String> {
        Ok(match &fmu.binding {
            Binding::Fmi2(api) => AnySlave::Fmi2(Slave::instantiate(fmu, api, name)?),
            Binding::Fmi3(api) => {
                AnySlave::Fmi3(Box::new(crate::fmi3::slave::Slave3::instantiate(
                    api,
                    fmu.md(),
                    &fmu.file.resource_path(),
                    name,
                )?))
            }
        })
    }
    pub fn setup(&mut self, start: f64) -> Result<(), String> {
        both!(self, s => s.setup(start))
    }
    pub fn enter_initialization(&mut self) -> Result<(), String> {
        both!(self, s => s.enter_initialization())
    }
    pub fn set_start(&mut self, v: &ScalarVariable, x: f64) -> Result<(), String> {
        both!(self, s => s.set_start(v, x))
    }
    pub fn terminate(&mut self) -> Result<(), String> {
        both!(self, s => s.terminate())
    }
    pub fn take_log(&self) -> Vec<crate::fmi2::LogMessage> {
        both!(self, s => s.take_log())
    }
}

impl Unit for AnySlave {
    fn name(&self) -> &str {
        both!(self, s => s.name())
    }
    fn exit_initialization(&mut self) -> Result<(), String> {
        both!(self, s => s.exit_initialization())
    }
    fn get(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<(), String> {
        both!(self, s => s.get(vrs, out))
    }
    fn set(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), String> {
        both!(self, s => s.set(vrs, values))
    }
    fn get_discrete(&mut self, ty: Type, vr: u32) -> Result<f64, String> {
        both!(self, s => s.get_discrete(ty, vr))
    }
    fn set_discrete(&mut self, ty: Type, vr: u32, x: f64) -> Result<(), String> {
        both!(self, s => s.set_discrete(ty, vr, x))
    }
    fn get_string(&mut self, vr: u32) -> Result<String, String> {
        both!(self, s => s.get_string(vr))
    }
    fn set_string(&mut self, vr: u32, text: &str) -> Result<(), String> {
        both!(self, s => s.set_string(vr, text))
    }
    fn set_slopes(&mut self, vrs: &[u32], slopes: &[f64]) -> Result<(), String> {
        both!(self, s => s.set_slopes(vrs, slopes))
    }
    fn can_interpolate(&self) -> bool {
        both!(self, s => s.can_interpolate())
    }
    fn input_order(&self) -> u32 {
        both!(self, s => s.input_order())
    }
    fn set_derivatives(&mut self, vrs: &[u32], order: u32, values: &[f64]) -> Result<(), String> {
        both!(self, s => s.set_derivatives(vrs, order, values))
    }
    fn do_step(&mut self, t: f64, h: f64) -> Result<(), String> {
        both!(self, s => s.do_step(t, h))
    }
    fn stopped_at(&self) -> Option<f64> {
        both!(self, s => s.stopped_at())
    }
    fn save(&mut self, slot: Slot) -> Result<(), String> {
        both!(self, s => s.save(slot))
    }
    fn restore(&mut self, slot: Slot) -> Result<(), String> {
        both!(self, s => s.restore(slot))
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
    fn get_discrete(&mut self, ty: Type, vr: u32) -> Result<f64, String> {
        self.time(|u| u.get_discrete(ty, vr))
    }
    fn set_discrete(&mut self, ty: Type, vr: u32, x: f64) -> Result<(), String> {
        self.time(|u| u.set_discrete(ty, vr, x))
    }
    fn get_string(&mut self, vr: u32) -> Result<String, String> {
        self.time(|u| u.get_string(vr))
    }
    fn set_string(&mut self, vr: u32, text: &str) -> Result<(), String> {
        self.time(|u| u.set_string(vr, text))
    }
    fn set_slopes(&mut self, vrs: &[u32], slopes: &[f64]) -> Result<(), String> {
        self.time(|u| u.set_slopes(vrs, slopes))
    }
    fn can_interpolate(&self) -> bool {
        self.inner.can_interpolate()
    }
    fn input_order(&self) -> u32 {
        self.inner.input_order()
    }
    fn set_derivatives(&mut self, vrs: &[u32], order: u32, values: &[f64]) -> Result<(), String> {
        self.time(|u| u.set_derivatives(vrs, order, values))
    }
    fn do_step(&mut self, t: f64, h: f64) -> Result<(), String> {
        self.time(|u| u.do_step(t, h))
    }
    fn stopped_at(&self) -> Option<f64> {
        self.inner.stopped_at()
    }
    fn save(&mut self, slot: Slot) -> Result<(), String> {
        self.time(|u| u.save(slot))
    }
    fn restore(&mut self, slot: Slot) -> Result<(), String> {
        self.time(|u| u.restore(slot))
    }
}
