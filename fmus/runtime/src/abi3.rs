//! FMI 3.0 C types (fmi3PlatformTypes.h, fmi3FunctionTypes.h), written from the standard's
//! headers: the subset our FMUs export and the master imports.
#![allow(non_camel_case_types, non_snake_case)]

use std::ffi::{c_char, c_int, c_void};

pub type fmi3Instance = *mut c_void;
pub type fmi3InstanceEnvironment = *mut c_void;
pub type fmi3FMUState = *mut c_void;
pub type fmi3ValueReference = u32;
pub type fmi3Float64 = f64;
pub type fmi3Int32 = i32;
/// C `bool`. Held as a byte so that a foreign value other than 0/1 read through a pointer is
/// never an invalid Rust `bool` (same size and passing convention as `_Bool`).
pub type fmi3Boolean = u8;
pub type fmi3Char = c_char;
pub type fmi3String = *const c_char;
pub type fmi3Byte = u8;

pub const FMI3_TRUE: fmi3Boolean = 1;
pub const FMI3_FALSE: fmi3Boolean = 0;

/// `fmi3Status` (a C enum), as a plain integer so a foreign value can never be an invalid enum.
pub type fmi3Status = c_int;
pub const FMI3_OK: fmi3Status = 0;
pub const FMI3_WARNING: fmi3Status = 1;
pub const FMI3_DISCARD: fmi3Status = 2;
pub const FMI3_ERROR: fmi3Status = 3;
pub const FMI3_FATAL: fmi3Status = 4;

/// `fmi3LogMessageCallback`: not variadic in FMI 3.0, the message is plain text.
pub type fmi3LogMessageCallback =
    Option<unsafe extern "C" fn(fmi3InstanceEnvironment, fmi3Status, fmi3String, fmi3String)>;

/// `fmi3IntermediateUpdateCallback` (never called: providesIntermediateUpdate = false).
pub type fmi3IntermediateUpdateCallback = Option<
    unsafe extern "C" fn(
        fmi3InstanceEnvironment,
        fmi3Float64,
        fmi3Boolean,
        fmi3Boolean,
        fmi3Boolean,
        fmi3Boolean,
        *mut fmi3Boolean,
        *mut fmi3Float64,
    ),
>;

/// Name of a status for messages.
pub fn status_name3(s: fmi3Status) -> &'static str {
    match s {
        FMI3_OK => "fmi3OK",
        FMI3_WARNING => "fmi3Warning",
        FMI3_DISCARD => "fmi3Discard",
        FMI3_ERROR => "fmi3Error",
        FMI3_FATAL => "fmi3Fatal",
        _ => "unknown fmi3Status",
    }
}
