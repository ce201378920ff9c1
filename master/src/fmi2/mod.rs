//! Dynamic binding to an FMI 2.0 shared library: the function table, and a logger that
//! collects the FMU's messages. The table is raw on purpose: the conformance tests drive illegal
//! call sequences through it; the master's safe wrapper sits on top.

pub mod slave;

use fmu_runtime::abi::*;
use std::ffi::{c_char, CStr};
use std::sync::Mutex;

/// A function table: `required` functions must be exported (a missing one is an error naming
/// it), `optional` ones may be absent. Written once for FMI 2.0 and FMI 3.0 (`crate::fmi3`).
macro_rules! function_table {
    ($(#[doc = $doc:literal])*
     required { $( $field:ident : $sym:literal => fn($($arg:ty),*) $(-> $ret:ty)? ;)* }
     optional { $( $ofield:ident : $osym:literal => fn($($oarg:ty),*) $(-> $oret:ty)? ;)* }) => {
        $(#[doc = $doc])*
        pub struct Api {
            $( pub $field: unsafe extern "C" fn($($arg),*) $(-> $ret)?, )*
            $( pub $ofield: Option<unsafe extern "C" fn($($oarg),*) $(-> $oret)?>, )*
            _lib: libloading::Library,
        }

        impl Api {
            /// Loads the library and resolves every function; a missing one is an error naming it.
            ///
            /// # Safety
            /// Loading runs the library's initialisers: only load FMU binaries.
            pub unsafe fn load(path: &std::path::Path) -> Result<Api, String> {
                let lib = libloading::Library::new(path)
                    .map_err(|e| format!("{}: cannot load: {e}", path.display()))?;
                Ok(Api {
                    $( $field: *lib.get(concat!($sym, "\0").as_bytes()).map_err(|e| {
                        format!("{}: missing FMI function {}: {e}", path.display(), $sym)
                    })?, )*
                    $( $ofield: lib.get(concat!($osym, "\0").as_bytes()).ok().map(|f| *f), )*
                    _lib: lib,
                })
            }
        }
    };
}
pub(crate) use function_table;

function_table! {
    /// The FMI 2.0 functions of one loaded library (kept alive with it). The Model Exchange
    /// functions are optional: a Co-Simulation-only FMU need not export them.
    required {
    get_version: "fmi2GetVersion" => fn() -> *const c_char;
    set_debug_logging: "fmi2SetDebugLogging" => fn(fmi2Component, fmi2Boolean, usize, *const fmi2String) -> fmi2Status;
    instantiate: "fmi2Instantiate" => fn(fmi2String, fmi2Type, fmi2String, fmi2String, *const fmi2CallbackFunctions, fmi2Boolean, fmi2Boolean) -> fmi2Component;
    free_instance: "fmi2FreeInstance" => fn(fmi2Component);
    setup_experiment: "fmi2SetupExperiment" => fn(fmi2Component, fmi2Boolean, f64, f64, fmi2Boolean, f64) -> fmi2Status;
    enter_initialization_mode: "fmi2EnterInitializationMode" => fn(fmi2Component) -> fmi2Status;
    exit_initialization_mode: "fmi2ExitInitializationMode" => fn(fmi2Component) -> fmi2Status;
    terminate: "fmi2Terminate" => fn(fmi2Component) -> fmi2Status;
    reset: "fmi2Reset" => fn(fmi2Component) -> fmi2Status;
    get_real: "fmi2GetReal" => fn(fmi2Component, *const u32, usize, *mut f64) -> fmi2Status;
    get_integer: "fmi2GetInteger" => fn(fmi2Component, *const u32, usize, *mut i32) -> fmi2Status;
    get_boolean: "fmi2GetBoolean" => fn(fmi2Component, *const u32, usize, *mut i32) -> fmi2Status;
    set_real: "fmi2SetReal" => fn(fmi2Component, *const u32, usize, *const f64) -> fmi2Status;
    set_integer: "fmi2SetInteger" => fn(fmi2Component, *const u32, usize, *const i32) -> fmi2Status;
    set_boolean: "fmi2SetBoolean" => fn(fmi2Component, *const u32, usize, *const i32) -> fmi2Status;
    get_fmu_state: "fmi2GetFMUstate" => fn(fmi2Component, *mut fmi2FMUstate) -> fmi2Status;
    set_fmu_state: "fmi2SetFMUstate" => fn(fmi2Component, fmi2FMUstate) -> fmi2Status;
    free_fmu_state: "fmi2FreeFMUstate" => fn(fmi2Component, *mut fmi2FMUstate) -> fmi2Status;
    serialized_fmu_state_size: "fmi2SerializedFMUstateSize" => fn(fmi2Component, fmi2FMUstate, *mut usize) -> fmi2Status;
    serialize_fmu_state: "fmi2SerializeFMUstate" => fn(fmi2Component, fmi2FMUstate, *mut fmi2Byte, usize) -> fmi2Status;
    deserialize_fmu_state: "fmi2DeSerializeFMUstate" => fn(fmi2Component, *const fmi2Byte, usize, *mut fmi2FMUstate) -> fmi2Status;
    get_directional_derivative: "fmi2GetDirectionalDerivative" => fn(fmi2Component, *const u32, usize, *const u32, usize, *const f64, *mut f64) -> fmi2Status;
    set_real_input_derivatives: "fmi2SetRealInputDerivatives" => fn(fmi2Component, *const u32, usize, *const i32, *const f64) -> fmi2Status;
    do_step: "fmi2DoStep" => fn(fmi2Component, f64, f64, fmi2Boolean) -> fmi2Status;
    }
    optional {
    // Required by the standard, but only String variables need them.
    get_string: "fmi2GetString" => fn(fmi2Component, *const u32, usize, *mut fmi2String) -> fmi2Status;
    set_string: "fmi2SetString" => fn(fmi2Component, *const u32, usize, *const fmi2String) -> fmi2Status;
    // Required by the standard for Co-Simulation, but a master only needs them after fmi2Discard.
    get_real_status: "fmi2GetRealStatus" => fn(fmi2Component, fmi2StatusKind, *mut f64) -> fmi2Status;
    get_boolean_status: "fmi2GetBooleanStatus" => fn(fmi2Component, fmi2StatusKind, *mut fmi2Boolean) -> fmi2Status;
    enter_event_mode: "fmi2EnterEventMode" => fn(fmi2Component) -> fmi2Status;
    new_discrete_states: "fmi2NewDiscreteStates" => fn(fmi2Component, *mut fmi2EventInfo) -> fmi2Status;
    enter_continuous_time_mode: "fmi2EnterContinuousTimeMode" => fn(fmi2Component) -> fmi2Status;
    completed_integrator_step: "fmi2CompletedIntegratorStep" => fn(fmi2Component, fmi2Boolean, *mut fmi2Boolean, *mut fmi2Boolean) -> fmi2Status;
    set_time: "fmi2SetTime" => fn(fmi2Component, f64) -> fmi2Status;
    set_continuous_states: "fmi2SetContinuousStates" => fn(fmi2Component, *const f64, usize) -> fmi2Status;
    get_derivatives: "fmi2GetDerivatives" => fn(fmi2Component, *mut f64, usize) -> fmi2Status;
    get_continuous_states: "fmi2GetContinuousStates" => fn(fmi2Component, *mut f64, usize) -> fmi2Status;
    }
}

/// One message an FMU sent to the logger.
#[derive(Clone, Debug, PartialEq)]
pub struct LogMessage {
    pub status: fmi2Status,
    pub category: String,
    pub message: String,
}

/// Where an instance's log messages go: its `componentEnvironment` points here, so it must
/// outlive the instance (the master keeps it boxed beside it).
#[derive(Debug, Default)]
pub struct LogSink {
    pub messages: Mutex<Vec<LogMessage>>,
}

impl LogSink {
    /// ": <the last message>", or "" when nothing was logged: the tail of an error message.
    pub fn last_message(&self) -> String {
        match self.messages.lock().ok().and_then(|m| m.last().cloned()) {
            Some(m) => format!(": {}", m.message),
            None => String::new(),
        }
    }

    /// The messages logged so far (drained).
    pub fn take(&self) -> Vec<LogMessage> {
        self.messages
            .lock()
            .map(|mut m| std::mem::take(&mut *m))
            .unwrap_or_default()
    }

    pub fn push(&self, m: LogMessage) {
        if let Ok(mut v) = self.messages.lock() {
            v.push(m);
        }
    }
}

pub(crate) unsafe fn text(p: fmi2String) -> String {
    if p.is_null() {
        String::new()
    } else {
        CStr::from_ptr(p).to_string_lossy().into_owned()
    }
}

/// Receives every message an FMU logs, formatted by the C shim `drillcosim_logger`
/// (`logger.c`: FMI's logger is variadic, printf-style, which Rust cannot define on stable).
#[no_mangle]
unsafe extern "C" fn drillcosim_log_sink(
    env: fmi2ComponentEnvironment,
    _instance: fmi2String,
    status: fmi2Status,
    category: fmi2String,
    text_ptr: fmi2String,
) {
    if env.is_null() {
        return;
    }
    (*(env as *const LogSink)).push(LogMessage {
        status,
        category: text(category),
        message: text(text_ptr),
    });
}

extern "C" {
    /// The variadic logger of `logger.c`.
    fn drillcosim_logger(
        env: fmi2ComponentEnvironment,
        instance: fmi2String,
        status: fmi2Status,
        category: fmi2String,
        message: fmi2String,
        ...
    );
}

/// Callback functions whose logger appends to `sink`.
pub fn callbacks(sink: &LogSink) -> fmi2CallbackFunctions {
    fmi2CallbackFunctions {
        logger: Some(drillcosim_logger),
        allocateMemory: Some(calloc),
        freeMemory: Some(free),
        stepFinished: None,
        componentEnvironment: sink as *const LogSink as *mut _,
    }
}

unsafe extern "C" fn calloc(n: usize, size: usize) -> *mut std::ffi::c_void {
    libc_calloc(n, size)
}
unsafe extern "C" fn free(p: *mut std::ffi::c_void) {
    libc_free(p)
}
extern "C" {
    #[link_name = "calloc"]
    fn libc_calloc(n: usize, size: usize) -> *mut std::ffi::c_void;
    #[link_name = "free"]
    fn libc_free(p: *mut std::ffi::c_void);
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Third-party FMUs log printf-style: the directives are formatted with their arguments;
    /// our own FMUs escape '%' as "%%", which comes out as one '%'.
    #[test]
    fn the_logger_formats_printf_directives() {
        let sink = LogSink::default();
        let cb = callbacks(&sink);
        let log = cb.logger.unwrap();
        unsafe {
            log(
                cb.componentEnvironment,
                c"m".as_ptr(),
                FMI2_WARNING,
                c"logStatusWarning".as_ptr(),
                c"x = %d, y = %.2f, %s: 5%% done".as_ptr(),
                42 as std::ffi::c_int,
                1.5f64,
                c"ok".as_ptr(),
            );
            let long = "a".repeat(5000);
            let long_c = std::ffi::CString::new(long.clone()).unwrap();
            log(
                cb.componentEnvironment,
                c"m".as_ptr(),
                FMI2_OK,
                c"c".as_ptr(),
                c"%s".as_ptr(),
                long_c.as_ptr(),
            );
            log(
                cb.componentEnvironment,
                c"m".as_ptr(),
                FMI2_OK,
                c"c".as_ptr(),
                std::ptr::null(),
            );
            let m = sink.messages.lock().unwrap();
            assert_eq!(m[0].message, "x = 42, y = 1.50, ok: 5% done");
            assert_eq!(m[0].status, FMI2_WARNING);
            assert_eq!(m[0].category, "logStatusWarning");
            assert_eq!(m[1].message, long);
            assert_eq!(m[2].message, "");
        }
    }
}
