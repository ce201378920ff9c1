//! The FMI 2.0 C functions (the FMI 2.0 entry file over the version-neutral [`Instance`]),
//! generic over the model; [`export_fmu!`](crate::export_fmu) puts
//! `#[no_mangle]` names on them. Every entry point checks its pointers and runs the instance
//! code under `catch_unwind`: no panic crosses the C ABI.

use crate::abi::*;
use crate::handles;
use crate::instance::{Fail, Instance, Outcome, Snapshot};
use crate::variables::VarType;
use crate::Model;
use std::cell::{Cell, RefCell};
use std::ffi::{c_char, CStr};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::Once;

/// A C-string argument, or `None` for a null pointer or non-UTF-8 text.
pub(crate) unsafe fn cstr(p: fmi2String) -> Option<String> {
    if p.is_null() {
        None
    } else {
        CStr::from_ptr(p).to_str().ok().map(str::to_owned)
    }
}

/// A slice from an importer's (pointer, length); a null pointer with n > 0 is refused.
pub(crate) unsafe fn slice<'a, T>(what: &str, p: *const T, n: usize) -> Outcome<&'a [T]> {
    if n == 0 {
        Ok(&[])
    } else if p.is_null() {
        Err(Fail::Refused(format!("{what} is a null pointer")))
    } else {
        Ok(std::slice::from_raw_parts(p, n))
    }
}

pub(crate) unsafe fn slice_mut<'a, T>(what: &str, p: *mut T, n: usize) -> Outcome<&'a mut [T]> {
    if n == 0 {
        Ok(&mut [])
    } else if p.is_null() {
        Err(Fail::Refused(format!("{what} is a null pointer")))
    } else {
        Ok(std::slice::from_raw_parts_mut(p, n))
    }
}

thread_local! {
    /// True while this thread runs FMU code under [`guarded`].
    static IN_FMU: Cell<bool> = const { Cell::new(false) };
    /// What the panic hook saw of the last panic inside FMU code (message and location).
    static LAST_PANIC: RefCell<Option<String>> = const { RefCell::new(None) };
}

/// Installs, once, a panic hook that keeps panics inside FMU code off the importer's stderr:
/// their text reaches the importer only through its logger callback. Panics elsewhere in the
/// process (the library may share a process with Rust code of its own) go to the previous hook.
fn install_panic_hook() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        let previous = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            if IN_FMU.with(Cell::get) {
                let msg = info
                    .payload()
                    .downcast_ref::<&str>()
                    .map(|s| s.to_string())
                    .or_else(|| info.payload().downcast_ref::<String>().cloned())
                    .unwrap_or_else(|| "unknown panic".into());
                let at = info
                    .location()
                    .map(|l| format!(" ({}:{})", l.file(), l.line()))
                    .unwrap_or_default();
                LAST_PANIC.with(|p| *p.borrow_mut() = Some(format!("{msg}{at}")));
            } else {
                previous(info);
            }
        }));
    });
}

/// Runs `f` under `catch_unwind` with the panic hook silenced; a panic comes back as its text.
pub(crate) fn guarded<R>(f: impl FnOnce() -> R) -> Result<R, String> {
    install_panic_hook();
    let outer = IN_FMU.with(|g| g.replace(true));
    let r = catch_unwind(AssertUnwindSafe(f));
    IN_FMU.with(|g| g.set(outer));
    r.map_err(|_| {
        LAST_PANIC
            .with(|p| p.borrow_mut().take())
            .unwrap_or_else(|| "unknown panic".into())
    })
}

/// Runs `f` on the instance behind `c`, turning refusals, failures and panics into a status
/// and a logged message that names the function.
pub(crate) unsafe fn with<M: Model>(
    c: fmi2Component,
    function: &str,
    f: impl FnOnce(&mut Instance<M>) -> Outcome,
) -> fmi2Status {
    // A component this library did not hand out (or already freed) has no logger to report to.
    if !handles::is_live(c as *const Instance<M>) {
        return FMI2_ERROR;
    }
    let inst = &mut *(c as *mut Instance<M>);
    inst.log_call(function);
    match guarded(|| f(inst)) {
        Ok(Ok(())) => FMI2_OK,
        Ok(Err(Fail::Refused(msg))) => {
            inst.log(FMI2_ERROR, 0, &msg);
            FMI2_ERROR
        }
        Ok(Err(Fail::Failed(msg))) => {
            inst.fail();
            inst.log(FMI2_ERROR, 0, &msg);
            FMI2_ERROR
        }
        Err(p) => {
            let msg = format!("{function}: internal error: {p}");
            // The instance may be half-updated: only a restore or reset can continue.
            let _ = guarded(|| {
                inst.fail();
                inst.log(FMI2_ERROR, 0, &msg)
            });
            FMI2_ERROR
        }
    }
}

pub fn get_types_platform() -> *const c_char {
    c"default".as_ptr()
}

pub fn get_version() -> *const c_char {
    c"2.0".as_ptr()
}

/// # Safety
/// Arguments as in FMI 2.0 `fmi2Instantiate`.
pub unsafe fn instantiate<M: Model>(
    name: fmi2String,
    kind: fmi2Type,
    guid: fmi2String,
    _resources: fmi2String,
    callbacks: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    let r = guarded(|| {
        if callbacks.is_null() {
            return std::ptr::null_mut();
        }
        let cb = *callbacks;
        let name = cstr(name).unwrap_or_default();
        let inst = Instance::<M>::new(&name, kind, cb, logging_on != 0);
        let expected = crate::description::guid(&M::INFO);
        let problem = if name.is_empty() {
            Some("fmi2Instantiate: instanceName must be a non-empty string".to_string())
        } else if kind != FMI2_CO_SIMULATION && kind != FMI2_MODEL_EXCHANGE {
            Some(format!("fmi2Instantiate: unknown fmuType {kind}"))
        } else if cstr(guid).as_deref() != Some(expected.as_str()) {
            Some(format!(
                "fmi2Instantiate: GUID {:?} does not match this binary's {expected}",
                cstr(guid)
            ))
        } else {
            None
        };
        if let Some(msg) = problem {
            inst.log(FMI2_ERROR, 0, &msg);
            return std::ptr::null_mut();
        }
        handles::register(inst) as fmi2Component
    });
    r.unwrap_or(std::ptr::null_mut())
}

/// # Safety
/// FMI 2.0 argument contract; a pointer this library did not hand out is ignored.
pub unsafe fn free_instance<M: Model>(c: fmi2Component) {
    let _ = guarded(|| drop(handles::release(c as *mut Instance<M>)));
}

/// The snapshot behind an FMU state this library handed out for model `M`.
pub(crate) unsafe fn snapshot<'a, M: Model>(
    function: &str,
    state: fmi2FMUstate,
) -> Outcome<&'a mut Snapshot<M>> {
    if state.is_null() {
        Err(Fail::Refused(format!(
            "{function}: FMUstate is a null pointer"
        )))
    } else if !handles::is_live(state as *const Snapshot<M>) {
        Err(Fail::Refused(format!(
            "{function}: FMU state {state:p} was not made by this FMU's get or deserialize \
             FMU state function, or has been freed"
        )))
    } else {
        Ok(&mut *(state as *mut Snapshot<M>))
    }
}

/// Stores `snap` in `*state`: into the existing FMU state if one is passed, else a new one.
pub(crate) unsafe fn store<M: Model>(
    function: &str,
    state: *mut fmi2FMUstate,
    snap: Snapshot<M>,
) -> Outcome {
    if (*state).is_null() {
        *state = handles::register(snap) as fmi2FMUstate;
    } else {
        *snapshot::<M>(function, *state)? = snap;
    }
    Ok(())
}

/// # Safety
/// FMI 2.0 argument contract.
pub unsafe fn set_debug_logging<M: Model>(
    c: fmi2Component,
    on: fmi2Boolean,
    n: usize,
    cats: *const fmi2String,
) -> fmi2Status {
    with::<M>(c, "fmi2SetDebugLogging", |i| {
        let list = slice("categories", cats, n)?;
        let names: Vec<String> = list
            .iter()
            .map(|&p| cstr(p).ok_or_else(|| Fail::Refused("null log category".into())))
            .collect::<Result<_, _>>()?;
        i.set_debug_logging(on != 0, &names)
    })
}

/// # Safety
/// FMI 2.0 argument contract.
pub unsafe fn setup_experiment<M: Model>(
    c: fmi2Component,
    tol_defined: fmi2Boolean,
    tol: f64,
    start: f64,
    stop_defined: fmi2Boolean,
    stop: f64,
) -> fmi2Status {
    with::<M>(c, "fmi2SetupExperiment", |i| {
        i.setup_experiment(
            (tol_defined != 0).then_some(tol),
            start,
            (stop_defined != 0).then_some(stop),
        )
    })
}

macro_rules! simple {
    ($($fn:ident => $method:ident, $name:literal;)*) => {$(
        /// # Safety
        /// `c` from this library's `fmi2Instantiate`.
        pub unsafe fn $fn<M: Model>(c: fmi2Component) -> fmi2Status {
            with::<M>(c, $name, |i| i.$method())
        }
    )*};
}

simple! {
    enter_initialization_mode => enter_initialization_mode, "fmi2EnterInitializationMode";
    exit_initialization_mode => exit_initialization_mode, "fmi2ExitInitializationMode";
    terminate => terminate, "fmi2Terminate";
    reset => reset, "fmi2Reset";
    enter_event_mode => enter_event_mode, "fmi2EnterEventMode";
    enter_continuous_time_mode => enter_continuous_time_mode, "fmi2EnterContinuousTimeMode";
}

/// # Safety
/// FMI 2.0 argument contract.
pub unsafe fn get_real<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    out: *mut f64,
) -> fmi2Status {
    with::<M>(c, "fmi2GetReal", |i| {
        let vrs = slice("vr", vr, n)?;
        let out = slice_mut("value", out, n)?;
        i.get("fmi2GetReal", vrs, VarType::Real, out)
    })
}

/// # Safety
/// FMI 2.0 argument contract.
pub unsafe fn set_real<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    vals: *const f64,
) -> fmi2Status {
    with::<M>(c, "fmi2SetReal", |i| {
        let vrs = slice("vr", vr, n)?;
        let vals = slice("value", vals, n)?;
        i.set("fmi2SetReal", vrs, VarType::Real, vals)
    })
}

/// Integer and Boolean values travel as C ints and live as f64 inside.
unsafe fn get_ints<M: Model>(
    c: fmi2Component,
    name: &str,
    ty: VarType,
    vr: *const fmi2ValueReference,
    n: usize,
    out: *mut fmi2Integer,
) -> fmi2Status {
    with::<M>(c, name, |i| {
        let vrs = slice("vr", vr, n)?;
        let out = slice_mut("value", out, n)?;
        let mut tmp = vec![0.0; n];
        i.get(name, vrs, ty, &mut tmp)?;
        for (o, x) in out.iter_mut().zip(tmp) {
            *o = x as fmi2Integer;
        }
        Ok(())
    })
}

unsafe fn set_ints<M: Model>(
    c: fmi2Component,
    name: &str,
    ty: VarType,
    vr: *const fmi2ValueReference,
    n: usize,
    vals: *const fmi2Integer,
) -> fmi2Status {
    with::<M>(c, name, |i| {
        let vrs = slice("vr", vr, n)?;
        let vals = slice("value", vals, n)?;
        let tmp: Vec<f64> = vals
            .iter()
            .map(|&x| match ty {
                VarType::Boolean => (x != 0) as i32 as f64,
                _ => x as f64,
            })
            .collect();
        i.set(name, vrs, ty, &tmp)
    })
}

/// # Safety
/// FMI 2.0 argument contract.
pub unsafe fn get_integer<M: Model>(
    c: fmi2Component,
    vr: *const u32,
    n: usize,
    out: *mut i32,
) -> fmi2Status {
    get_ints::<M>(c, "fmi2GetInteger", VarType::Integer, vr, n, out)
}
/// # Safety
/// FMI 2.0 argument contract.
pub unsafe fn set_integer<M: Model>(
    c: fmi2Component,
    vr: *const u32,
    n: usize,
    v: *const i32,
) -> fmi2Status {
    set_ints::<M>(c, "fmi2SetInteger", VarType::Integer, vr, n, v)
}
/// # Safety
/// FMI 2.0 argument contract.
pub unsafe fn get_boolean<M: Model>(
    c: fmi2Component,
    vr: *const u32,
    n: usize,
    out: *mut i32,
) -> fmi2Status {
    get_ints::<M>(c, "fmi2GetBoolean", VarType::Boolean, vr, n, out)
}
/// # Safety
/// FMI 2.0 argument contract.
pub unsafe fn set_boolean<M: Model>(
    c: fmi2Component,
    vr: *const u32,
    n: usize,
    v: *const i32,
) -> fmi2Status {
    set_ints::<M>(c, "fmi2SetBoolean", VarType::Boolean, vr, n, v)
}

/// Our models have no String variables: any value reference is unknown.
/// # Safety
/// FMI 2.0 argument contract.
pub unsafe fn strings<M: Model>(
    c: fmi2Component,
    name: &str,
    vr: *const u32,
    n: usize,
) -> fmi2Status {
    with::<M>(c, name, |_| {
        let vrs = slice("vr", vr, n)?;
        match vrs.first() {
            Some(v) => Err(Fail::Refused(format!(
                "{name}: unknown String value reference {v}"
            ))),
            None => Ok(()),
        }
    })
}

/// # Safety
/// FMI 2.0 argument contract.
pub unsafe fn get_fmu_state<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    with::<M>(c, "fmi2GetFMUstate", |i| {
        if state.is_null() {
            return Err(Fail::Refused(
                "fmi2GetFMUstate: FMUstate is a null pointer".into(),
            ));
        }
        store("fmi2GetFMUstate", state, i.snapshot())
    })
}

/// # Safety
/// FMI 2.0 argument contract; `state` from this model's fmi2GetFMUstate.
pub unsafe fn set_fmu_state<M: Model>(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    with::<M>(c, "fmi2SetFMUstate", |i| {
        i.restore(snapshot::<M>("fmi2SetFMUstate", state)?)
    })
}

/// # Safety
/// FMI 2.0 argument contract.
pub unsafe fn free_fmu_state<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    with::<M>(c, "fmi2FreeFMUstate", |_| {
        if state.is_null() || (*state).is_null() {
            return Ok(());
        }
        match handles::release(*state as *mut Snapshot<M>) {
            Some(snap) => {
                drop(snap);
                *state = std::ptr::null_mut();
                Ok(())
            }
            None => snapshot::<M>("fmi2FreeFMUstate", *state).map(|_| ()),
        }
    })
}

/// # Safety
/// FMI 2.0 argument contract.
pub unsafe fn serialized_size<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    with::<M>(c, "fmi2SerializedFMUstateSize", |_| {
        if size.is_null() {
            return Err(Fail::Refused(
                "fmi2SerializedFMUstateSize: size is a null pointer".into(),
            ));
        }
        *size =
            Instance::<M>::serialize(snapshot::<M>("fmi2SerializedFMUstateSize", state)?)?.len();
        Ok(())
    })
}

/// # Safety
/// FMI 2.0 argument contract.
pub unsafe fn serialize<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    buf: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    with::<M>(c, "fmi2SerializeFMUstate", |_| {
        let bytes = Instance::<M>::serialize(snapshot::<M>("fmi2SerializeFMUstate", state)?)?;
        if bytes.len() > size {
            return Err(Fail::Refused(format!(
                "fmi2SerializeFMUstate: buffer of {size} bytes, {} needed",
                bytes.len()
            )));
        }
        let out = slice_mut("serializedState", buf as *mut u8, bytes.len())?;
        out.copy_from_slice(&bytes);
        Ok(())
    })
}

/// # Safety
/// FMI 2.0 argument contract.
pub unsafe fn deserialize<M: Model>(
    c: fmi2Component,
    buf: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    with::<M>(c, "fmi2DeSerializeFMUstate", |_| {
        if state.is_null() {
            return Err(Fail::Refused(
                "fmi2DeSerializeFMUstate: FMUstate is a null pointer".into(),
            ));
        }
        let bytes = slice("serializedState", buf as *const u8, size)?;
        store(
            "fmi2DeSerializeFMUstate",
            state,
            Instance::<M>::deserialize(bytes)?,
        )
    })
}

/// # Safety
/// FMI 2.0 argument contract.
#[allow(clippy::too_many_arguments)]
pub unsafe fn directional_derivative<M: Model>(
    c: fmi2Component,
    unknowns: *const u32,
    nu: usize,
    knowns: *const u32,
    nk: usize,
    seed: *const f64,
    out: *mut f64,
) -> fmi2Status {
    with::<M>(c, "fmi2GetDirectionalDerivative", |i| {
        let u = slice("vUnknown_ref", unknowns, nu)?;
        let k = slice("vKnown_ref", knowns, nk)?;
        let s = slice("dvKnown", seed, nk)?;
        let o = slice_mut("dvUnknown", out, nu)?;
        i.directional_derivative(u, k, s, o)
    })
}

// ---------------------------------------------------------------- model exchange

/// # Safety
/// FMI 2.0 argument contract.
pub unsafe fn new_discrete_states<M: Model>(
    c: fmi2Component,
    info: *mut fmi2EventInfo,
) -> fmi2Status {
    with::<M>(c, "fmi2NewDiscreteStates", |i| {
        if info.is_null() {
            return Err(Fail::Refused(
                "fmi2NewDiscreteStates: eventInfo is a null pointer".into(),
            ));
        }
        i.new_discrete_states(&mut *info)
    })
}

/// # Safety
/// FMI 2.0 argument contract.
pub unsafe fn completed_integrator_step<M: Model>(
    c: fmi2Component,
    _no_set_prior: fmi2Boolean,
    enter_event: *mut fmi2Boolean,
    terminate: *mut fmi2Boolean,
) -> fmi2Status {
    with::<M>(c, "fmi2CompletedIntegratorStep", |i| {
        if enter_event.is_null() || terminate.is_null() {
            return Err(Fail::Refused(
                "fmi2CompletedIntegratorStep: null pointer".into(),
            ));
        }
        i.completed_integrator_step()?;
        *enter_event = FMI2_FALSE;
        *terminate = FMI2_FALSE;
        Ok(())
    })
}

/// # Safety
/// FMI 2.0 argument contract.
pub unsafe fn set_time<M: Model>(c: fmi2Component, t: f64) -> fmi2Status {
    with::<M>(c, "fmi2SetTime", |i| i.set_time(t))
}

/// # Safety
/// FMI 2.0 argument contract.
pub unsafe fn set_continuous_states<M: Model>(
    c: fmi2Component,
    x: *const f64,
    n: usize,
) -> fmi2Status {
    with::<M>(c, "fmi2SetContinuousStates", |i| {
        i.set_continuous_states(slice("x", x, n)?)
    })
}

/// # Safety
/// FMI 2.0 argument contract.
pub unsafe fn get_derivatives<M: Model>(c: fmi2Component, dx: *mut f64, n: usize) -> fmi2Status {
    with::<M>(c, "fmi2GetDerivatives", |i| {
        i.get_states("fmi2GetDerivatives", true, slice_mut("derivatives", dx, n)?)
    })
}

/// # Safety
/// FMI 2.0 argument contract.
pub unsafe fn get_continuous_states<M: Model>(
    c: fmi2Component,
    x: *mut f64,
    n: usize,
) -> fmi2Status {
    with::<M>(c, "fmi2GetContinuousStates", |i| {
        i.get_states("fmi2GetContinuousStates", false, slice_mut("x", x, n)?)
    })
}

/// # Safety
/// FMI 2.0 argument contract.
pub unsafe fn get_nominals<M: Model>(c: fmi2Component, x: *mut f64, n: usize) -> fmi2Status {
    with::<M>(c, "fmi2GetNominalsOfContinuousStates", |i| {
        i.nominals(slice_mut("x_nominal", x, n)?)
    })
}

/// The models have no event indicators.
/// # Safety
/// FMI 2.0 argument contract.
pub unsafe fn get_event_indicators<M: Model>(
    c: fmi2Component,
    _z: *mut f64,
    n: usize,
) -> fmi2Status {
    with::<M>(c, "fmi2GetEventIndicators", |_| match n {
        0 => Ok(()),
        _ => Err(Fail::Refused(format!(
            "fmi2GetEventIndicators: ni = {n}, the model has none"
        ))),
    })
}

// ---------------------------------------------------------------- co-simulation

/// # Safety
/// FMI 2.0 argument contract.
pub unsafe fn set_real_input_derivatives<M: Model>(
    c: fmi2Component,
    vr: *const u32,
    n: usize,
    order: *const i32,
    values: *const f64,
) -> fmi2Status {
    with::<M>(c, "fmi2SetRealInputDerivatives", |i| {
        i.set_input_derivatives(
            slice("vr", vr, n)?,
            slice("order", order, n)?,
            slice("value", values, n)?,
        )
    })
}

/// maxOutputDerivativeOrder is 0: only an empty request succeeds.
/// # Safety
/// FMI 2.0 argument contract.
pub unsafe fn get_real_output_derivatives<M: Model>(
    c: fmi2Component,
    _vr: *const u32,
    n: usize,
) -> fmi2Status {
    with::<M>(c, "fmi2GetRealOutputDerivatives", |_| {
        match n {
        0 => Ok(()),
        _ => Err(Fail::Refused("fmi2GetRealOutputDerivatives: output derivatives are not provided (maxOutputDerivativeOrder = 0)".into())),
    }
    })
}

/// # Safety
/// FMI 2.0 argument contract.
pub unsafe fn do_step<M: Model>(
    c: fmi2Component,
    t: f64,
    h: f64,
    _no_prior: fmi2Boolean,
) -> fmi2Status {
    with::<M>(c, "fmi2DoStep", |i| i.do_step(t, h))
}

/// Steps run synchronously: there is never a step to cancel or a pending status to ask about.
/// # Safety
/// FMI 2.0 argument contract.
pub unsafe fn no_async<M: Model>(c: fmi2Component, name: &str) -> fmi2Status {
    with::<M>(c, name, |_| {
        Err(Fail::Refused(format!(
            "{name}: steps are synchronous; no asynchronous status exists"
        )))
    })
}
