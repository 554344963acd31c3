//! The C types of `fmi2TypesPlatform.h` and `fmi2FunctionTypes.h`, with the standard's names,
//! so exported signatures read like the standard and cbindgen can emit the official typedef
//! names without redefining them.
#![allow(non_camel_case_types, non_upper_case_globals, non_snake_case)]

use std::ffi::{c_char, c_int, c_uint, c_void};

pub type fmi2Component = *mut c_void;
pub type fmi2ComponentEnvironment = *mut c_void;
pub type fmi2FMUstate = *mut c_void;
pub type fmi2ValueReference = c_uint;
pub type fmi2Real = f64;
pub type fmi2Integer = c_int;
pub type fmi2Boolean = c_int;
pub type fmi2Char = c_char;
pub type fmi2String = *const fmi2Char;
pub type fmi2Byte = c_char;

pub const fmi2True: fmi2Boolean = 1;
pub const fmi2False: fmi2Boolean = 0;

/// Status, ordered by severity so `max` escalates (OK < Warning < Discard < Error < Fatal).
#[repr(C)]
#[derive(
    Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, serde::Serialize, serde::Deserialize,
)]
pub enum fmi2Status {
    fmi2OK = 0,
    fmi2Warning = 1,
    fmi2Discard = 2,
    fmi2Error = 3,
    fmi2Fatal = 4,
    fmi2Pending = 5,
}

/// `fmi2Type` as it arrives from C. A newtype over the C int, not a Rust enum: an importer
/// may pass any int, and an out-of-range Rust enum value would be undefined behaviour.
#[repr(transparent)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct fmi2Type(pub c_int);

impl fmi2Type {
    pub const fmi2ModelExchange: fmi2Type = fmi2Type(0);
    pub const fmi2CoSimulation: fmi2Type = fmi2Type(1);
}

/// `fmi2StatusKind`, a newtype for the same reason as [`fmi2Type`].
#[repr(transparent)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct fmi2StatusKind(pub c_int);

impl fmi2StatusKind {
    pub const fmi2DoStepStatus: fmi2StatusKind = fmi2StatusKind(0);
    pub const fmi2PendingStatus: fmi2StatusKind = fmi2StatusKind(1);
    pub const fmi2LastSuccessfulTime: fmi2StatusKind = fmi2StatusKind(2);
    pub const fmi2Terminated: fmi2StatusKind = fmi2StatusKind(3);
}

/// The importer's logger; variadic: the message is a printf format, so the glue always
/// passes "%s" and the text as its argument.
pub type fmi2CallbackLogger = Option<
    unsafe extern "C" fn(
        componentEnvironment: fmi2ComponentEnvironment,
        instanceName: fmi2String,
        status: fmi2Status,
        category: fmi2String,
        message: fmi2String,
        ...
    ),
>;
pub type fmi2CallbackAllocateMemory =
    Option<unsafe extern "C" fn(nobj: usize, size: usize) -> *mut c_void>;
pub type fmi2CallbackFreeMemory = Option<unsafe extern "C" fn(obj: *mut c_void)>;
pub type fmi2StepFinished = Option<
    unsafe extern "C" fn(componentEnvironment: fmi2ComponentEnvironment, status: fmi2Status),
>;

#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct fmi2CallbackFunctions {
    pub logger: fmi2CallbackLogger,
    pub allocateMemory: fmi2CallbackAllocateMemory,
    pub freeMemory: fmi2CallbackFreeMemory,
    pub stepFinished: fmi2StepFinished,
    pub componentEnvironment: fmi2ComponentEnvironment,
}

/// `fmi2EventInfo` of fmi2FunctionTypes.h (Model Exchange, fmi2NewDiscreteStates).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default)]
pub struct fmi2EventInfo {
    pub newDiscreteStatesNeeded: fmi2Boolean,
    pub terminateSimulation: fmi2Boolean,
    pub nominalsOfContinuousStatesChanged: fmi2Boolean,
    pub valuesOfContinuousStatesChanged: fmi2Boolean,
    pub nextEventTimeDefined: fmi2Boolean,
    pub nextEventTime: fmi2Real,
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The sizes and values of fmi2TypesPlatform.h / fmi2FunctionTypes.h (the C check in
    /// tests/c_signatures.rs sees names only, this sees what is behind them).
    #[test]
    fn layout_matches_the_official_headers() {
        assert_eq!(size_of::<fmi2ValueReference>(), size_of::<c_uint>());
        assert_eq!(size_of::<fmi2Real>(), 8);
        assert_eq!(size_of::<fmi2Boolean>(), size_of::<c_int>());
        assert_eq!(size_of::<fmi2Status>(), size_of::<c_int>());
        assert_eq!(size_of::<fmi2Type>(), size_of::<c_int>());
        assert_eq!(size_of::<fmi2StatusKind>(), size_of::<c_int>());
        assert_eq!(
            size_of::<fmi2CallbackFunctions>(),
            5 * size_of::<*const c_void>()
        );
        assert_eq!(size_of::<fmi2CallbackLogger>(), size_of::<*const c_void>());
        use fmi2Status::*;
        let values = [
            fmi2OK,
            fmi2Warning,
            fmi2Discard,
            fmi2Error,
            fmi2Fatal,
            fmi2Pending,
        ]
        .map(|s| s as i32);
        assert_eq!(values, [0, 1, 2, 3, 4, 5]);
        assert_eq!(
            (fmi2Type::fmi2ModelExchange.0, fmi2Type::fmi2CoSimulation.0),
            (0, 1)
        );
        assert_eq!(fmi2StatusKind::fmi2Terminated.0, 3);
    }
}
