//! The FMI 3.0 C functions: the FMI 3.0 entry file over the version-neutral [`Instance`], as
//! `ffi` is for FMI 2.0. [`export_fmu!`](crate::export_fmu) puts `#[no_mangle]` names on them
//! next to the FMI 2.0 ones (the prefixes differ, so one binary serves both versions).
//!
//! What FMI 3.0 adds over the core is only argument shape: separate instantiation functions,
//! the experiment passed to fmi3EnterInitializationMode, `nValues` beside `nValueReferences`,
//! out-arguments of fmi3DoStep and fmi3UpdateDiscreteStates, and input derivatives set as
//! variables (`der(u)`, value references after the table, see [`crate::description3`]), and
//! arrays: an array's value reference stands for its elements (nValues counts the elements) and
//! the continuous states are in the order of the ContinuousStateDerivative list, arrays
//! expanded ([`Layout`]), and Configuration Mode for a model's structural parameter (UInt64, the
//! size of its arrays: [`crate::Structural`]). Features the models do not have (clocks, event
//! mode in Co-Simulation, intermediate update, adjoint derivatives, the integer and float types
//! other than Int32, UInt64 and Float64, strings and binaries) are refused with a message naming
//! the call.

// The functions mirror fmi3Functions.h, whose signatures have many arguments.
#![allow(clippy::too_many_arguments)]

use crate::abi::{FMI2_CO_SIMULATION, FMI2_MODEL_EXCHANGE};
use crate::abi3::*;
use crate::description3::{Layout, Slot};
use crate::ffi::{cstr, guarded, slice, slice_mut, snapshot, store, with};
use crate::handles;
use crate::instance::{Callbacks, Fail, Fmi, Instance, Mode, Outcome, Snapshot};
use crate::variables::VarType;
use crate::Model;
use std::borrow::Cow;
use std::ffi::c_char;
use std::sync::Arc;

fn refuse<T>(msg: String) -> Outcome<T> {
    Err(Fail::Refused(msg))
}

pub fn get_version() -> *const c_char {
    c"3.0".as_ptr()
}

/// What FMI 3.0 value references stand for: table variables only (borrowed when nothing needs
/// translating), or a mix with `der(u)` inputs.
enum Resolved<'a> {
    Table(Cow<'a, [u32]>),
    Mixed(Vec<Slot>),
}

/// The values behind FMI 3.0 value references in this instance's table: an array's stand for
/// its elements, in order; a reference that is no FMI 3.0 variable is refused.
fn resolve<'a, M: Model>(i: &Instance<M>, name: &str, vrs: &'a [u32]) -> Outcome<Resolved<'a>> {
    let Some(l) = i.layout3.as_deref() else {
        return refuse(format!("{name}: not an FMI 3.0 instance"));
    };
    if l.is_identity(vrs) {
        return Ok(Resolved::Table(Cow::Borrowed(vrs)));
    }
    let slots = l
        .resolve(i.table, vrs)
        .map_err(|e| Fail::Refused(format!("{name}: {e}")))?;
    let table: Option<Vec<u32>> = slots
        .iter()
        .map(|s| match s {
            Slot::Var(v) => Some(*v),
            Slot::Der(_) => None,
        })
        .collect();
    Ok(match table {
        Some(t) => Resolved::Table(Cow::Owned(t)),
        None => Resolved::Mixed(slots),
    })
}

/// Table variables behind the references; a `der(u)` (a Float64 input) is refused as not of
/// the type `ty` names.
fn table_refs<'a, M: Model>(
    i: &Instance<M>,
    name: &str,
    vrs: &'a [u32],
    ty: &str,
) -> Outcome<Cow<'a, [u32]>> {
    match resolve(i, name, vrs)? {
        Resolved::Table(t) => Ok(t),
        Resolved::Mixed(slots) => {
            let input = slots.iter().find_map(|s| match s {
                Slot::Der(u) => Some(*u),
                Slot::Var(_) => None,
            });
            let u = input.map_or("", |u| i.table[u].ident);
            refuse(format!(
                "{name}: der({u}) is a Float64 input derivative, not {ty}"
            ))
        }
    }
}

/// # Safety
/// FMI 3.0 argument contract.
pub unsafe fn set_debug_logging<M: Model>(
    c: fmi3Instance,
    on: fmi3Boolean,
    n: usize,
    cats: *const fmi3String,
) -> fmi3Status {
    with::<M>(c, "fmi3SetDebugLogging", |i| {
        let list = slice("categories", cats, n)?;
        let names: Vec<String> = list
            .iter()
            .map(|&p| cstr(p).ok_or_else(|| Fail::Refused("null log category".into())))
            .collect::<Result<_, _>>()?;
        i.set_debug_logging(on != 0, &names)
    })
}

/// Creates an instance after checking the arguments common to both interface types; `extra`
/// names a Co-Simulation option the FMU does not provide.
unsafe fn instantiate<M: Model>(
    function: &str,
    kind: i32,
    name: fmi3String,
    token: fmi3String,
    logging: fmi3Boolean,
    environment: fmi3InstanceEnvironment,
    log: fmi3LogMessageCallback,
    extra: Option<String>,
) -> fmi3Instance {
    let r = guarded(|| {
        let name = cstr(name).unwrap_or_default();
        let inst = Instance::<M>::with_callbacks(
            &name,
            kind,
            Callbacks::V3 { environment, log },
            logging != 0,
        );
        let expected = Instance::<M>::token(Fmi::V3);
        let problem = if name.is_empty() {
            Some(format!(
                "{function}: instanceName must be a non-empty string"
            ))
        } else if cstr(token).as_deref() != Some(expected.as_str()) {
            Some(format!(
                "{function}: instantiationToken {:?} does not match this binary's {expected}",
                cstr(token)
            ))
        } else if inst.layout3.is_none() {
            // The core found no layout; only now is the reason worth rebuilding it for.
            let e = Layout::new(M::INFO.vars()).err().unwrap_or_default();
            Some(format!(
                "{function}: the variable table has no FMI 3.0 layout: {e}"
            ))
        } else {
            extra.map(|e| format!("{function}: {e}"))
        };
        if let Some(msg) = problem {
            inst.log(FMI3_ERROR, 0, &msg);
            return std::ptr::null_mut();
        }
        handles::register(inst) as fmi3Instance
    });
    r.unwrap_or(std::ptr::null_mut())
}

/// # Safety
/// FMI 3.0 argument contract.
pub unsafe fn instantiate_model_exchange<M: Model>(
    name: fmi3String,
    token: fmi3String,
    _resources: fmi3String,
    _visible: fmi3Boolean,
    logging: fmi3Boolean,
    environment: fmi3InstanceEnvironment,
    log: fmi3LogMessageCallback,
) -> fmi3Instance {
    instantiate::<M>(
        "fmi3InstantiateModelExchange",
        FMI2_MODEL_EXCHANGE,
        name,
        token,
        logging,
        environment,
        log,
        None,
    )
}

/// # Safety
/// FMI 3.0 argument contract.
pub unsafe fn instantiate_co_simulation<M: Model>(
    name: fmi3String,
    token: fmi3String,
    _resources: fmi3String,
    _visible: fmi3Boolean,
    logging: fmi3Boolean,
    event_mode_used: fmi3Boolean,
    _early_return_allowed: fmi3Boolean,
    _required: *const fmi3ValueReference,
    n_required: usize,
    environment: fmi3InstanceEnvironment,
    log: fmi3LogMessageCallback,
    _intermediate: fmi3IntermediateUpdateCallback,
) -> fmi3Instance {
    // earlyReturnAllowed is harmless: the FMU never returns early.
    let extra = if event_mode_used != 0 {
        Some("eventModeUsed is true, but the FMU has no event mode (hasEventMode = false)".into())
    } else if n_required != 0 {
        Some(format!("{n_required} required intermediate variables, but the FMU provides no intermediate update"))
    } else {
        None
    };
    instantiate::<M>(
        "fmi3InstantiateCoSimulation",
        FMI2_CO_SIMULATION,
        name,
        token,
        logging,
        environment,
        log,
        extra,
    )
}

/// # Safety
/// `c` from this library's fmi3Instantiate*, not used afterwards.
pub unsafe fn free_instance<M: Model>(c: fmi3Instance) {
    crate::ffi::free_instance::<M>(c)
}

/// # Safety
/// FMI 3.0 argument contract.
pub unsafe fn enter_initialization_mode<M: Model>(
    c: fmi3Instance,
    tol_defined: fmi3Boolean,
    tol: f64,
    start: f64,
    stop_defined: fmi3Boolean,
    stop: f64,
) -> fmi3Status {
    with::<M>(c, "fmi3EnterInitializationMode", |i| {
        i.setup_experiment(
            (tol_defined != 0).then_some(tol),
            start,
            (stop_defined != 0).then_some(stop),
        )?;
        i.enter_initialization_mode()
    })
}

macro_rules! simple {
    ($($fn:ident => $method:ident, $name:literal;)*) => {$(
        /// # Safety
        /// `c` from this library's fmi3Instantiate*.
        pub unsafe fn $fn<M: Model>(c: fmi3Instance) -> fmi3Status {
            with::<M>(c, $name, |i| i.$method())
        }
    )*};
}

simple! {
    exit_initialization_mode => exit_initialization_mode, "fmi3ExitInitializationMode";
    terminate => terminate, "fmi3Terminate";
    reset => reset, "fmi3Reset";
    enter_event_mode => enter_event_mode, "fmi3EnterEventMode";
    enter_continuous_time_mode => enter_continuous_time_mode, "fmi3EnterContinuousTimeMode";
    enter_configuration_mode => enter_configuration_mode, "fmi3EnterConfigurationMode";
    exit_configuration_mode => exit_configuration_mode, "fmi3ExitConfigurationMode";
}

/// A call the FMU's capabilities exclude (its modelDescription says so): fmi3Error.
/// # Safety
/// `c` from this library's fmi3Instantiate* (or null).
pub unsafe fn not_provided<M: Model>(c: fmi3Instance, name: &str, why: &str) -> fmi3Status {
    with::<M>(c, name, |_| refuse(format!("{name}: {why}")))
}

/// nValues must be the number of values the references stand for (arrays: their elements).
fn check_counts(name: &str, nvr: usize, values: usize, nvalues: usize) -> Outcome {
    if values != nvalues {
        return refuse(format!(
            "{name}: {nvr} value references with {values} values, but nValues = {nvalues}"
        ));
    }
    Ok(())
}

/// # Safety
/// FMI 3.0 argument contract.
pub unsafe fn get_float64<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    out: *mut f64,
    nv: usize,
) -> fmi3Status {
    let name = "fmi3GetFloat64";
    with::<M>(c, name, |i| {
        let vrs = slice("valueReferences", vr, nvr)?;
        let slots = match resolve(i, name, vrs)? {
            Resolved::Table(t) => {
                check_counts(name, nvr, t.len(), nv)?;
                return i.get(name, &t, VarType::Real, slice_mut("values", out, nv)?);
            }
            Resolved::Mixed(slots) => slots,
        };
        check_counts(name, nvr, slots.len(), nv)?;
        let out = slice_mut("values", out, nv)?;
        // Mixed with input derivatives: one at a time (they are read from the core's store).
        for (o, s) in out.iter_mut().zip(slots) {
            match s {
                Slot::Der(input) => {
                    i.get(name, &[], VarType::Real, &mut [])?;
                    *o = i.s.input_derivatives[input];
                }
                Slot::Var(v) => i.get(name, &[v], VarType::Real, std::slice::from_mut(o))?,
            }
        }
        Ok(())
    })
}

/// # Safety
/// FMI 3.0 argument contract.
pub unsafe fn set_float64<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    vals: *const f64,
    nv: usize,
) -> fmi3Status {
    let name = "fmi3SetFloat64";
    with::<M>(c, name, |i| {
        let vrs = slice("valueReferences", vr, nvr)?;
        let slots = match resolve(i, name, vrs)? {
            Resolved::Table(t) => {
                check_counts(name, nvr, t.len(), nv)?;
                return i.set(name, &t, VarType::Real, slice("values", vals, nv)?);
            }
            Resolved::Mixed(slots) => slots,
        };
        check_counts(name, nvr, slots.len(), nv)?;
        let vals = slice("values", vals, nv)?;
        let (mut plain, mut pv, mut dvr, mut dv) = (vec![], vec![], vec![], vec![]);
        for (s, &x) in slots.into_iter().zip(vals) {
            match s {
                Slot::Der(input) => {
                    dvr.push(input as u32);
                    dv.push(x);
                }
                Slot::Var(v) => {
                    plain.push(v);
                    pv.push(x);
                }
            }
        }
        // Values first (the core checks them all before changing any), then the input
        // derivatives: a refused derivative leaves the values of the same call set.
        i.set(name, &plain, VarType::Real, &pv)?;
        if !dvr.is_empty() {
            i.set_input_derivatives(&dvr, &vec![1; dvr.len()], &dv)?;
        }
        Ok(())
    })
}

/// Refuses the structural parameter where a non-UInt64 function names it (the core holds it as
/// an Integer).
fn not_structural<M: Model>(i: &Instance<M>, name: &str, vrs: &[u32], ty: &str) -> Outcome {
    match vrs.iter().find(|&&v| i.is_structural(v as usize)) {
        Some(&v) => refuse(format!(
            "{name}: value reference {v} ({}) is a UInt64 structural parameter, not {ty}",
            i.table[v as usize].ident
        )),
        None => Ok(()),
    }
}

/// Only the structural parameter is a UInt64.
fn only_structural<M: Model>(i: &Instance<M>, name: &str, vrs: &[u32]) -> Outcome {
    match vrs.iter().find(|&&v| !i.is_structural(v as usize)) {
        Some(&v) => refuse(format!(
            "{name}: value reference {v} is not a UInt64 variable ({})",
            match M::INFO.structural {
                Some(st) => format!(
                    "the only one is the structural parameter {}, value reference {}",
                    i.table[st.vr].ident, st.vr
                ),
                None => "the model has none".into(),
            }
        )),
        None => Ok(()),
    }
}

/// The FMI 3.0 name of a core value type, for messages.
fn type_name(ty: VarType, unsigned: bool) -> &'static str {
    match (ty, unsigned) {
        (VarType::Integer, true) => "a UInt64",
        (VarType::Integer, false) => "an Int32",
        (VarType::Boolean, _) => "a Boolean",
        (VarType::Real, _) => "a Float64",
    }
}

/// Int32, UInt64 (`unsigned`: the structural parameter) and Boolean values live as f64 in the
/// core.
unsafe fn get_as<M: Model, T>(
    c: fmi3Instance,
    name: &str,
    (ty, unsigned): (VarType, bool),
    vr: *const fmi3ValueReference,
    nvr: usize,
    out: *mut T,
    nv: usize,
    conv: impl Fn(f64) -> T,
) -> fmi3Status {
    with::<M>(c, name, |i| {
        let vrs = slice("valueReferences", vr, nvr)?;
        let vrs = &*typed_refs(i, name, vrs, (ty, unsigned))?;
        check_counts(name, nvr, vrs.len(), nv)?;
        let out = slice_mut("values", out, nv)?;
        let mut tmp = vec![0.0; nv];
        i.get(name, vrs, ty, &mut tmp)?;
        for (o, x) in out.iter_mut().zip(tmp) {
            *o = conv(x);
        }
        Ok(())
    })
}

/// The table variables behind references of a non-Float64 type.
fn typed_refs<'a, M: Model>(
    i: &Instance<M>,
    name: &str,
    vrs: &'a [u32],
    (ty, unsigned): (VarType, bool),
) -> Outcome<Cow<'a, [u32]>> {
    let t = table_refs(i, name, vrs, type_name(ty, unsigned))?;
    match unsigned {
        true => only_structural(i, name, &t)?,
        false => not_structural(i, name, &t, type_name(ty, false))?,
    }
    Ok(t)
}

unsafe fn set_as<M: Model, T: Copy>(
    c: fmi3Instance,
    name: &str,
    (ty, unsigned): (VarType, bool),
    vr: *const fmi3ValueReference,
    nvr: usize,
    vals: *const T,
    nv: usize,
    conv: impl Fn(T) -> f64,
) -> fmi3Status {
    with::<M>(c, name, |i| {
        let vrs = slice("valueReferences", vr, nvr)?;
        let vrs = &*typed_refs(i, name, vrs, (ty, unsigned))?;
        check_counts(name, nvr, vrs.len(), nv)?;
        let vals = slice("values", vals, nv)?;
        let tmp: Vec<f64> = vals.iter().map(|&x| conv(x)).collect();
        i.set(name, vrs, ty, &tmp)
    })
}

/// # Safety
/// FMI 3.0 argument contract.
pub unsafe fn get_int32<M: Model>(
    c: fmi3Instance,
    vr: *const u32,
    nvr: usize,
    out: *mut i32,
    nv: usize,
) -> fmi3Status {
    let ty = (VarType::Integer, false);
    get_as::<M, i32>(c, "fmi3GetInt32", ty, vr, nvr, out, nv, |x| x as i32)
}

/// # Safety
/// FMI 3.0 argument contract.
pub unsafe fn set_int32<M: Model>(
    c: fmi3Instance,
    vr: *const u32,
    nvr: usize,
    v: *const i32,
    nv: usize,
) -> fmi3Status {
    let ty = (VarType::Integer, false);
    set_as::<M, i32>(c, "fmi3SetInt32", ty, vr, nvr, v, nv, |x| x as f64)
}

/// # Safety
/// FMI 3.0 argument contract.
pub unsafe fn get_uint64<M: Model>(
    c: fmi3Instance,
    vr: *const u32,
    nvr: usize,
    out: *mut u64,
    nv: usize,
) -> fmi3Status {
    let ty = (VarType::Integer, true);
    get_as::<M, u64>(c, "fmi3GetUInt64", ty, vr, nvr, out, nv, |x| x as u64)
}

/// # Safety
/// FMI 3.0 argument contract.
pub unsafe fn set_uint64<M: Model>(
    c: fmi3Instance,
    vr: *const u32,
    nvr: usize,
    v: *const u64,
    nv: usize,
) -> fmi3Status {
    // Exact up to 2^53, far above any size's range (the core checks the range).
    let ty = (VarType::Integer, true);
    set_as::<M, u64>(c, "fmi3SetUInt64", ty, vr, nvr, v, nv, |x| x as f64)
}

/// # Safety
/// FMI 3.0 argument contract.
pub unsafe fn get_boolean<M: Model>(
    c: fmi3Instance,
    vr: *const u32,
    nvr: usize,
    out: *mut fmi3Boolean,
    nv: usize,
) -> fmi3Status {
    get_as::<M, u8>(
        c,
        "fmi3GetBoolean",
        (VarType::Boolean, false),
        vr,
        nvr,
        out,
        nv,
        |x| (x != 0.0) as u8,
    )
}

/// # Safety
/// FMI 3.0 argument contract.
pub unsafe fn set_boolean<M: Model>(
    c: fmi3Instance,
    vr: *const u32,
    nvr: usize,
    v: *const fmi3Boolean,
    nv: usize,
) -> fmi3Status {
    set_as::<M, u8>(
        c,
        "fmi3SetBoolean",
        (VarType::Boolean, false),
        vr,
        nvr,
        v,
        nv,
        |x| (x != 0) as i32 as f64,
    )
}

/// A type none of the models' variables has: any value reference is refused, an empty call
/// succeeds where the mode allows access at all.
/// # Safety
/// FMI 3.0 argument contract.
pub unsafe fn no_such_type<M: Model>(
    c: fmi3Instance,
    name: &str,
    vr: *const u32,
    nvr: usize,
) -> fmi3Status {
    with::<M>(c, name, |_| {
        let vrs = slice("valueReferences", vr, nvr)?;
        match vrs.first() {
            Some(v) => refuse(format!(
                "{name}: value reference {v} is not a variable of this type (the model has only Float64, Int32 and Boolean variables)"
            )),
            None => Ok(()),
        }
    })
}

/// # Safety
/// FMI 3.0 argument contract.
pub unsafe fn get_fmu_state<M: Model>(c: fmi3Instance, state: *mut fmi3FMUState) -> fmi3Status {
    let name = "fmi3GetFMUState";
    with::<M>(c, name, |i| {
        if state.is_null() {
            return refuse(format!("{name}: FMUState is a null pointer"));
        }
        if i.s.mode == Mode::ConfigurationMode {
            return refuse(format!(
                "{name}: illegal call sequence (instance is in ConfigurationMode)"
            ));
        }
        store(name, state, i.snapshot())
    })
}

/// # Safety
/// FMI 3.0 argument contract; `state` from this model's fmi3GetFMUState.
pub unsafe fn set_fmu_state<M: Model>(c: fmi3Instance, state: fmi3FMUState) -> fmi3Status {
    let name = "fmi3SetFMUState";
    with::<M>(c, name, |i| i.restore(snapshot::<M>(name, state)?))
}

/// # Safety
/// FMI 3.0 argument contract.
pub unsafe fn free_fmu_state<M: Model>(c: fmi3Instance, state: *mut fmi3FMUState) -> fmi3Status {
    let name = "fmi3FreeFMUState";
    with::<M>(c, name, |_| {
        if state.is_null() || (*state).is_null() {
            return Ok(());
        }
        match handles::release(*state as *mut Snapshot<M>) {
            Some(snap) => {
                drop(snap);
                *state = std::ptr::null_mut();
                Ok(())
            }
            None => snapshot::<M>(name, *state).map(|_| ()),
        }
    })
}

/// # Safety
/// FMI 3.0 argument contract.
pub unsafe fn serialized_size<M: Model>(
    c: fmi3Instance,
    state: fmi3FMUState,
    size: *mut usize,
) -> fmi3Status {
    with::<M>(c, "fmi3SerializedFMUStateSize", |_| {
        if size.is_null() {
            return refuse("fmi3SerializedFMUStateSize: size is a null pointer".into());
        }
        let snap = snapshot::<M>("fmi3SerializedFMUStateSize", state)?;
        *size = Instance::<M>::serialize_as(Fmi::V3, snap)?.len();
        Ok(())
    })
}

/// # Safety
/// FMI 3.0 argument contract.
pub unsafe fn serialize<M: Model>(
    c: fmi3Instance,
    state: fmi3FMUState,
    buf: *mut fmi3Byte,
    size: usize,
) -> fmi3Status {
    with::<M>(c, "fmi3SerializeFMUState", |_| {
        let snap = snapshot::<M>("fmi3SerializeFMUState", state)?;
        let bytes = Instance::<M>::serialize_as(Fmi::V3, snap)?;
        if bytes.len() > size {
            return refuse(format!(
                "fmi3SerializeFMUState: buffer of {size} bytes, {} needed",
                bytes.len()
            ));
        }
        let out = slice_mut("serializedState", buf, bytes.len())?;
        out.copy_from_slice(&bytes);
        Ok(())
    })
}

/// # Safety
/// FMI 3.0 argument contract.
pub unsafe fn deserialize<M: Model>(
    c: fmi3Instance,
    buf: *const fmi3Byte,
    size: usize,
    state: *mut fmi3FMUState,
) -> fmi3Status {
    with::<M>(c, "fmi3DeserializeFMUState", |i| {
        if state.is_null() {
            return refuse("fmi3DeserializeFMUState: FMUState is a null pointer".into());
        }
        let bytes = slice("serializedState", buf, size)?;
        let snap = i.deserialize_state(bytes)?;
        store("fmi3DeserializeFMUState", state, snap)
    })
}

/// # Safety
/// FMI 3.0 argument contract.
pub unsafe fn directional_derivative<M: Model>(
    c: fmi3Instance,
    unknowns: *const u32,
    nu: usize,
    knowns: *const u32,
    nk: usize,
    seed: *const f64,
    nseed: usize,
    out: *mut f64,
    nout: usize,
) -> fmi3Status {
    let name = "fmi3GetDirectionalDerivative";
    with::<M>(c, name, |i| {
        let u = slice("unknowns", unknowns, nu)?;
        let k = slice("knowns", knowns, nk)?;
        let ty = "a Float64 variable";
        let (u, k) = (&*table_refs(i, name, u, ty)?, &*table_refs(i, name, k, ty)?);
        if nseed != k.len() || nout != u.len() {
            return refuse(format!("{name}: nSeed = {nseed} and nSensitivity = {nout} must equal the numbers of values of the knowns ({}) and of the unknowns ({}) (arrays count their elements)", k.len(), u.len()));
        }
        let s = slice("seed", seed, nseed)?;
        let o = slice_mut("sensitivity", out, nout)?;
        i.directional_derivative(u, k, s, o)
    })
}

// ---------------------------------------------------------------- model exchange

/// # Safety
/// FMI 3.0 argument contract.
pub unsafe fn update_discrete_states<M: Model>(
    c: fmi3Instance,
    needs_update: *mut fmi3Boolean,
    terminate: *mut fmi3Boolean,
    nominals_changed: *mut fmi3Boolean,
    values_changed: *mut fmi3Boolean,
    next_defined: *mut fmi3Boolean,
    next_time: *mut f64,
) -> fmi3Status {
    with::<M>(c, "fmi3UpdateDiscreteStates", |i| {
        let outs = [
            needs_update,
            terminate,
            nominals_changed,
            values_changed,
            next_defined,
        ];
        if outs.iter().any(|p| p.is_null()) || next_time.is_null() {
            return refuse("fmi3UpdateDiscreteStates: null pointer".into());
        }
        let mut info = crate::abi::fmi2EventInfo::default();
        i.new_discrete_states(&mut info)?;
        for p in outs {
            *p = FMI3_FALSE;
        }
        *next_time = 0.0;
        Ok(())
    })
}

/// # Safety
/// FMI 3.0 argument contract.
pub unsafe fn completed_integrator_step<M: Model>(
    c: fmi3Instance,
    _no_set_prior: fmi3Boolean,
    enter_event: *mut fmi3Boolean,
    terminate: *mut fmi3Boolean,
) -> fmi3Status {
    with::<M>(c, "fmi3CompletedIntegratorStep", |i| {
        if enter_event.is_null() || terminate.is_null() {
            return refuse("fmi3CompletedIntegratorStep: null pointer".into());
        }
        i.completed_integrator_step()?;
        *enter_event = FMI3_FALSE;
        *terminate = FMI3_FALSE;
        Ok(())
    })
}

/// # Safety
/// FMI 3.0 argument contract.
pub unsafe fn set_time<M: Model>(c: fmi3Instance, t: f64) -> fmi3Status {
    with::<M>(c, "fmi3SetTime", |i| i.set_time(t))
}

/// # Safety
/// FMI 3.0 argument contract.
pub unsafe fn set_continuous_states<M: Model>(
    c: fmi3Instance,
    x: *const f64,
    n: usize,
) -> fmi3Status {
    with::<M>(c, "fmi3SetContinuousStates", |i| {
        let x = slice("continuousStates", x, n)?;
        let layout = state_order(i);
        match layout.as_ref().and_then(|l| l.state_order.as_deref()) {
            Some(order) if order.len() == n => {
                let mut core = vec![0.0; n];
                for (&v, &k) in x.iter().zip(order) {
                    core[k] = v;
                }
                i.set_continuous_states(&core)
            }
            _ => i.set_continuous_states(x),
        }
    })
}

/// The FMI 3.0 state order as positions in the core's, when they differ (TorsionChain: the
/// element angles, then the element speeds; the core interleaves them).
fn state_order<M: Model>(i: &Instance<M>) -> Option<Arc<Layout>> {
    i.layout3.clone().filter(|l| l.state_order.is_some())
}

/// States or derivatives in FMI 3.0 order.
fn get_ordered<M: Model>(
    i: &mut Instance<M>,
    name: &str,
    derivatives: bool,
    out: &mut [f64],
) -> Outcome {
    let layout = state_order(i);
    match layout.as_ref().and_then(|l| l.state_order.as_deref()) {
        Some(order) if order.len() == out.len() => {
            let mut core = vec![0.0; out.len()];
            i.get_states(name, derivatives, &mut core)?;
            for (o, &k) in out.iter_mut().zip(order) {
                *o = core[k];
            }
            Ok(())
        }
        _ => i.get_states(name, derivatives, out),
    }
}

/// # Safety
/// FMI 3.0 argument contract.
pub unsafe fn get_derivatives<M: Model>(c: fmi3Instance, dx: *mut f64, n: usize) -> fmi3Status {
    let name = "fmi3GetContinuousStateDerivatives";
    with::<M>(c, name, |i| {
        get_ordered(i, name, true, slice_mut("derivatives", dx, n)?)
    })
}

/// # Safety
/// FMI 3.0 argument contract.
pub unsafe fn get_continuous_states<M: Model>(
    c: fmi3Instance,
    x: *mut f64,
    n: usize,
) -> fmi3Status {
    let name = "fmi3GetContinuousStates";
    with::<M>(c, name, |i| {
        get_ordered(i, name, false, slice_mut("continuousStates", x, n)?)
    })
}

/// # Safety
/// FMI 3.0 argument contract.
pub unsafe fn get_nominals<M: Model>(c: fmi3Instance, x: *mut f64, n: usize) -> fmi3Status {
    with::<M>(c, "fmi3GetNominalsOfContinuousStates", |i| {
        i.nominals(slice_mut("nominals", x, n)?)
    })
}

/// The models have no event indicators.
/// # Safety
/// FMI 3.0 argument contract.
pub unsafe fn get_event_indicators<M: Model>(
    c: fmi3Instance,
    _z: *mut f64,
    n: usize,
) -> fmi3Status {
    with::<M>(c, "fmi3GetEventIndicators", |_| match n {
        0 => Ok(()),
        _ => refuse(format!(
            "fmi3GetEventIndicators: nEventIndicators = {n}, the model has none"
        )),
    })
}

/// # Safety
/// FMI 3.0 argument contract.
pub unsafe fn get_number_of_event_indicators<M: Model>(
    c: fmi3Instance,
    n: *mut usize,
) -> fmi3Status {
    with::<M>(c, "fmi3GetNumberOfEventIndicators", |_| {
        if n.is_null() {
            return refuse("fmi3GetNumberOfEventIndicators: null pointer".into());
        }
        *n = 0;
        Ok(())
    })
}

/// # Safety
/// FMI 3.0 argument contract.
pub unsafe fn get_number_of_continuous_states<M: Model>(
    c: fmi3Instance,
    n: *mut usize,
) -> fmi3Status {
    with::<M>(c, "fmi3GetNumberOfContinuousStates", |i| {
        if n.is_null() {
            return refuse("fmi3GetNumberOfContinuousStates: null pointer".into());
        }
        // This instance's table: the size of its structural parameter.
        *n = i.table.iter().filter(|v| v.derivative_of.is_some()).count();
        Ok(())
    })
}

// ---------------------------------------------------------------- co-simulation

/// maxOutputDerivativeOrder is 0: only an empty request succeeds.
/// # Safety
/// FMI 3.0 argument contract.
pub unsafe fn get_output_derivatives<M: Model>(
    c: fmi3Instance,
    _vr: *const u32,
    n: usize,
) -> fmi3Status {
    with::<M>(c, "fmi3GetOutputDerivatives", |_| {
        match n {
        0 => Ok(()),
        _ => refuse("fmi3GetOutputDerivatives: output derivatives are not provided (maxOutputDerivativeOrder = 0)".into()),
    }
    })
}

/// # Safety
/// FMI 3.0 argument contract.
pub unsafe fn do_step<M: Model>(
    c: fmi3Instance,
    t: f64,
    h: f64,
    _no_prior: fmi3Boolean,
    event_needed: *mut fmi3Boolean,
    terminate: *mut fmi3Boolean,
    early_return: *mut fmi3Boolean,
    last_time: *mut f64,
) -> fmi3Status {
    with::<M>(c, "fmi3DoStep", |i| {
        if event_needed.is_null()
            || terminate.is_null()
            || early_return.is_null()
            || last_time.is_null()
        {
            return refuse("fmi3DoStep: null pointer".into());
        }
        i.do_step(t, h)?;
        *event_needed = FMI3_FALSE;
        *terminate = FMI3_FALSE;
        *early_return = FMI3_FALSE;
        *last_time = i.s.time;
        Ok(())
    })
}
