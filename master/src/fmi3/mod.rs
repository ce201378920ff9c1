//! Dynamic binding to an FMI 3.0 shared library, beside [`crate::fmi2`]: the function table and
//! the log callback. Raw on purpose, like the FMI 2.0 table: the conformance tests drive illegal
//! call sequences through it; the master's safe wrapper sits on top.

pub mod model_description;
pub mod slave;

use crate::fmi2::{text, LogMessage, LogSink};
use fmu_runtime::abi3::*;
use std::ffi::c_char;

type I = fmi3Instance;
type S = fmi3Status;
type Vr = *const fmi3ValueReference;

crate::fmi2::function_table! {
    /// The FMI 3.0 functions of one loaded library (kept alive with it). Those of one interface
    /// type only (Model Exchange, Co-Simulation) are optional: an FMU need not export what its
    /// modelDescription does not declare.
    required {
    get_version: "fmi3GetVersion" => fn() -> *const c_char;
    set_debug_logging: "fmi3SetDebugLogging" => fn(I, fmi3Boolean, usize, *const fmi3String) -> S;
    free_instance: "fmi3FreeInstance" => fn(I);
    enter_initialization_mode: "fmi3EnterInitializationMode" => fn(I, fmi3Boolean, f64, f64, fmi3Boolean, f64) -> S;
    exit_initialization_mode: "fmi3ExitInitializationMode" => fn(I) -> S;
    terminate: "fmi3Terminate" => fn(I) -> S;
    reset: "fmi3Reset" => fn(I) -> S;
    get_float64: "fmi3GetFloat64" => fn(I, Vr, usize, *mut f64, usize) -> S;
    set_float64: "fmi3SetFloat64" => fn(I, Vr, usize, *const f64, usize) -> S;
    get_int32: "fmi3GetInt32" => fn(I, Vr, usize, *mut i32, usize) -> S;
    set_int32: "fmi3SetInt32" => fn(I, Vr, usize, *const i32, usize) -> S;
    get_boolean: "fmi3GetBoolean" => fn(I, Vr, usize, *mut fmi3Boolean, usize) -> S;
    set_boolean: "fmi3SetBoolean" => fn(I, Vr, usize, *const fmi3Boolean, usize) -> S;
    }
    optional {
    get_string: "fmi3GetString" => fn(I, Vr, usize, *mut fmi3String, usize) -> S;
    set_string: "fmi3SetString" => fn(I, Vr, usize, *const fmi3String, usize) -> S;
    get_float32: "fmi3GetFloat32" => fn(I, Vr, usize, *mut f32, usize) -> S;
    set_float32: "fmi3SetFloat32" => fn(I, Vr, usize, *const f32, usize) -> S;
    get_int8: "fmi3GetInt8" => fn(I, Vr, usize, *mut i8, usize) -> S;
    set_int8: "fmi3SetInt8" => fn(I, Vr, usize, *const i8, usize) -> S;
    get_uint8: "fmi3GetUInt8" => fn(I, Vr, usize, *mut u8, usize) -> S;
    set_uint8: "fmi3SetUInt8" => fn(I, Vr, usize, *const u8, usize) -> S;
    get_int16: "fmi3GetInt16" => fn(I, Vr, usize, *mut i16, usize) -> S;
    set_int16: "fmi3SetInt16" => fn(I, Vr, usize, *const i16, usize) -> S;
    get_uint16: "fmi3GetUInt16" => fn(I, Vr, usize, *mut u16, usize) -> S;
    set_uint16: "fmi3SetUInt16" => fn(I, Vr, usize, *const u16, usize) -> S;
    get_uint32: "fmi3GetUInt32" => fn(I, Vr, usize, *mut u32, usize) -> S;
    set_uint32: "fmi3SetUInt32" => fn(I, Vr, usize, *const u32, usize) -> S;
    get_int64: "fmi3GetInt64" => fn(I, Vr, usize, *mut i64, usize) -> S;
    set_int64: "fmi3SetInt64" => fn(I, Vr, usize, *const i64, usize) -> S;
    get_uint64: "fmi3GetUInt64" => fn(I, Vr, usize, *mut u64, usize) -> S;
    set_uint64: "fmi3SetUInt64" => fn(I, Vr, usize, *const u64, usize) -> S;
    enter_configuration_mode: "fmi3EnterConfigurationMode" => fn(I) -> S;
    exit_configuration_mode: "fmi3ExitConfigurationMode" => fn(I) -> S;
    instantiate_co_simulation: "fmi3InstantiateCoSimulation" => fn(fmi3String, fmi3String, fmi3String, fmi3Boolean, fmi3Boolean, fmi3Boolean, fmi3Boolean, Vr, usize, fmi3InstanceEnvironment, fmi3LogMessageCallback, fmi3IntermediateUpdateCallback) -> I;
    instantiate_model_exchange: "fmi3InstantiateModelExchange" => fn(fmi3String, fmi3String, fmi3String, fmi3Boolean, fmi3Boolean, fmi3InstanceEnvironment, fmi3LogMessageCallback) -> I;
    do_step: "fmi3DoStep" => fn(I, f64, f64, fmi3Boolean, *mut fmi3Boolean, *mut fmi3Boolean, *mut fmi3Boolean, *mut f64) -> S;
    enter_step_mode: "fmi3EnterStepMode" => fn(I) -> S;
    get_fmu_state: "fmi3GetFMUState" => fn(I, *mut fmi3FMUState) -> S;
    set_fmu_state: "fmi3SetFMUState" => fn(I, fmi3FMUState) -> S;
    free_fmu_state: "fmi3FreeFMUState" => fn(I, *mut fmi3FMUState) -> S;
    serialized_fmu_state_size: "fmi3SerializedFMUStateSize" => fn(I, fmi3FMUState, *mut usize) -> S;
    serialize_fmu_state: "fmi3SerializeFMUState" => fn(I, fmi3FMUState, *mut fmi3Byte, usize) -> S;
    deserialize_fmu_state: "fmi3DeserializeFMUState" => fn(I, *const fmi3Byte, usize, *mut fmi3FMUState) -> S;
    enter_event_mode: "fmi3EnterEventMode" => fn(I) -> S;
    update_discrete_states: "fmi3UpdateDiscreteStates" => fn(I, *mut fmi3Boolean, *mut fmi3Boolean, *mut fmi3Boolean, *mut fmi3Boolean, *mut fmi3Boolean, *mut f64) -> S;
    enter_continuous_time_mode: "fmi3EnterContinuousTimeMode" => fn(I) -> S;
    completed_integrator_step: "fmi3CompletedIntegratorStep" => fn(I, fmi3Boolean, *mut fmi3Boolean, *mut fmi3Boolean) -> S;
    set_time: "fmi3SetTime" => fn(I, f64) -> S;
    set_continuous_states: "fmi3SetContinuousStates" => fn(I, *const f64, usize) -> S;
    get_continuous_state_derivatives: "fmi3GetContinuousStateDerivatives" => fn(I, *mut f64, usize) -> S;
    get_continuous_states: "fmi3GetContinuousStates" => fn(I, *mut f64, usize) -> S;
    get_number_of_continuous_states: "fmi3GetNumberOfContinuousStates" => fn(I, *mut usize) -> S;
    }
}

/// Receives every message an FMI 3.0 FMU logs. The callback is not variadic in FMI 3.0: the
/// message is already text.
///
/// # Safety
/// `env` is null or the [`environment`] of a live [`LogSink`]; the strings are null or C strings.
pub unsafe extern "C" fn log_message(
    env: fmi3InstanceEnvironment,
    status: fmi3Status,
    category: fmi3String,
    message: fmi3String,
) {
    if env.is_null() {
        return;
    }
    (*(env as *const LogSink)).push(LogMessage {
        status,
        category: text(category),
        message: text(message),
    });
}

/// The instance environment that makes [`log_message`] append to `sink`.
pub fn environment(sink: &LogSink) -> fmi3InstanceEnvironment {
    sink as *const LogSink as fmi3InstanceEnvironment
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn messages_reach_the_sink_verbatim() {
        let sink = LogSink::default();
        // FMI 3.0 messages are not format strings: '%' stays as it is.
        unsafe {
            log_message(
                environment(&sink),
                FMI3_WARNING,
                c"logStatusWarning".as_ptr(),
                c"5% done".as_ptr(),
            );
            log_message(
                std::ptr::null_mut(),
                FMI3_OK,
                c"c".as_ptr(),
                c"lost".as_ptr(),
            );
        }
        let got = sink.messages.lock().unwrap();
        assert_eq!(got.len(), 1);
        assert_eq!(got[0].status, FMI3_WARNING);
        assert_eq!(got[0].category, "logStatusWarning");
        assert_eq!(got[0].message, "5% done");
    }
}
