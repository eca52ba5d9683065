//! The FMI 3.0 C types (headers `fmi3PlatformTypes.h`, `fmi3FunctionTypes.h`), defined
//! once for the export layer and the importer. Not generated with bindgen (fmi-sys needs
//! libclang at build time, which a fresh machine lacks). Every alias, enum and function
//! type is declared through a macro that also records it as text ([`ALIASES`],
//! [`ENUMS`], [`FUNCTION_TYPES`]), from which [`crate::header`] writes C declarations
//! that a test compiles against the official headers (fmpy ships them), so a drift
//! between these Rust types and the standard is a compile error there.

#![allow(non_camel_case_types, non_upper_case_globals, non_snake_case)]

use std::os::raw::{c_char, c_void};

/// Declare type aliases and record `(name, Rust type)` in `ALIASES`.
macro_rules! c_aliases {
    ($($name:ident = $ty:ty;)*) => {
        $(pub type $name = $ty;)*
        /// `(alias, Rust type as written)` of every C typedef above.
        pub const ALIASES: &[(&str, &str)] = &[$((stringify!($name), stringify!($ty))),*];
    };
}

c_aliases! {
    fmi3Instance = *mut c_void;
    fmi3InstanceEnvironment = *mut c_void;
    fmi3FMUState = *mut c_void;
    fmi3ValueReference = u32;
    fmi3Float32 = f32;
    fmi3Float64 = f64;
    fmi3Int8 = i8;
    fmi3UInt8 = u8;
    fmi3Int16 = i16;
    fmi3UInt16 = u16;
    fmi3Int32 = i32;
    fmi3UInt32 = u32;
    fmi3Int64 = i64;
    fmi3UInt64 = u64;
    fmi3Boolean = bool;
    fmi3Char = c_char;
    fmi3String = *const fmi3Char;
    fmi3Byte = u8;
    fmi3Binary = *const fmi3Byte;
    fmi3Clock = bool;
}

pub const fmi3True: fmi3Boolean = true;
pub const fmi3False: fmi3Boolean = false;

/// Declare `#[repr(C)]` enums and record `(variant, value)` in `ENUMS`.
macro_rules! c_enums {
    ($($(#[$m:meta])* $name:ident { $($var:ident = $val:literal,)* })*) => {
        $(
            $(#[$m])*
            #[repr(C)]
            #[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
            pub enum $name { $($var = $val,)* }
        )*
        /// `(enum, variant, value)` of every C enum above.
        pub const ENUMS: &[(&str, &str, i32)] = &[$($((stringify!($name), stringify!($var), $val),)*)*];
    };
}

c_enums! {
    /// `fmi3Status`.
    fmi3Status {
        fmi3OK = 0,
        fmi3Warning = 1,
        fmi3Discard = 2,
        fmi3Error = 3,
        fmi3Fatal = 4,
    }
    /// `fmi3DependencyKind`.
    fmi3DependencyKind {
        fmi3Independent = 0,
        fmi3Constant = 1,
        fmi3Fixed = 2,
        fmi3Tunable = 3,
        fmi3Discrete = 4,
        fmi3Dependent = 5,
    }
    /// `fmi3IntervalQualifier`.
    fmi3IntervalQualifier {
        fmi3IntervalNotYetKnown = 0,
        fmi3IntervalUnchanged = 1,
        fmi3IntervalChanged = 2,
    }
}

/// Declare `unsafe extern "C" fn` types and record `(name, return, parameters)` in
/// `FUNCTION_TYPES`. Names ending in `TYPE` are the standard's function types (one per
/// exported function); names ending in `Fn` are the callbacks' function types (the
/// standard's callback pointer types are their `Option`).
macro_rules! c_functions {
    ($($name:ident = fn($($arg:ty),* $(,)?) $(-> $ret:ty)?;)*) => {
        $(pub type $name = unsafe extern "C" fn($($arg),*) $(-> $ret)?;)*
        /// `(type name, return type, parameter types)`, Rust as written, `()` for void.
        pub const FUNCTION_TYPES: &[(&str, &str, &[&str])] = &[
            $((stringify!($name), c_functions!(@ret $($ret)?), &[$(stringify!($arg)),*])),*
        ];
    };
    (@ret) => { "()" };
    (@ret $r:ty) => { stringify!($r) };
}

c_functions! {
    fmi3LogMessageCallbackFn = fn(fmi3InstanceEnvironment, fmi3Status, fmi3String, fmi3String);
    fmi3ClockUpdateCallbackFn = fn(fmi3InstanceEnvironment);
    fmi3IntermediateUpdateCallbackFn = fn(
        fmi3InstanceEnvironment, fmi3Float64, fmi3Boolean, fmi3Boolean, fmi3Boolean,
        fmi3Boolean, *mut fmi3Boolean, *mut fmi3Float64);
    fmi3LockPreemptionCallbackFn = fn();
    fmi3UnlockPreemptionCallbackFn = fn();

    fmi3GetVersionTYPE = fn() -> *const c_char;
    fmi3SetDebugLoggingTYPE = fn(fmi3Instance, fmi3Boolean, usize, *const fmi3String) -> fmi3Status;
    fmi3InstantiateModelExchangeTYPE = fn(
        fmi3String, fmi3String, fmi3String, fmi3Boolean, fmi3Boolean, fmi3InstanceEnvironment,
        fmi3LogMessageCallback) -> fmi3Instance;
    fmi3InstantiateCoSimulationTYPE = fn(
        fmi3String, fmi3String, fmi3String, fmi3Boolean, fmi3Boolean, fmi3Boolean, fmi3Boolean,
        *const fmi3ValueReference, usize, fmi3InstanceEnvironment, fmi3LogMessageCallback,
        fmi3IntermediateUpdateCallback) -> fmi3Instance;
    fmi3InstantiateScheduledExecutionTYPE = fn(
        fmi3String, fmi3String, fmi3String, fmi3Boolean, fmi3Boolean, fmi3InstanceEnvironment,
        fmi3LogMessageCallback, fmi3ClockUpdateCallback, fmi3LockPreemptionCallback,
        fmi3UnlockPreemptionCallback) -> fmi3Instance;
    fmi3FreeInstanceTYPE = fn(fmi3Instance);
    fmi3EnterInitializationModeTYPE = fn(
        fmi3Instance, fmi3Boolean, fmi3Float64, fmi3Float64, fmi3Boolean, fmi3Float64) -> fmi3Status;
    fmi3ExitInitializationModeTYPE = fn(fmi3Instance) -> fmi3Status;
    fmi3EnterEventModeTYPE = fn(fmi3Instance) -> fmi3Status;
    fmi3TerminateTYPE = fn(fmi3Instance) -> fmi3Status;
    fmi3ResetTYPE = fn(fmi3Instance) -> fmi3Status;

    fmi3GetFloat32TYPE = fn(fmi3Instance, *const fmi3ValueReference, usize, *mut fmi3Float32, usize) -> fmi3Status;
    fmi3GetFloat64TYPE = fn(fmi3Instance, *const fmi3ValueReference, usize, *mut fmi3Float64, usize) -> fmi3Status;
    fmi3GetInt8TYPE = fn(fmi3Instance, *const fmi3ValueReference, usize, *mut fmi3Int8, usize) -> fmi3Status;
    fmi3GetUInt8TYPE = fn(fmi3Instance, *const fmi3ValueReference, usize, *mut fmi3UInt8, usize) -> fmi3Status;
    fmi3GetInt16TYPE = fn(fmi3Instance, *const fmi3ValueReference, usize, *mut fmi3Int16, usize) -> fmi3Status;
    fmi3GetUInt16TYPE = fn(fmi3Instance, *const fmi3ValueReference, usize, *mut fmi3UInt16, usize) -> fmi3Status;
    fmi3GetInt32TYPE = fn(fmi3Instance, *const fmi3ValueReference, usize, *mut fmi3Int32, usize) -> fmi3Status;
    fmi3GetUInt32TYPE = fn(fmi3Instance, *const fmi3ValueReference, usize, *mut fmi3UInt32, usize) -> fmi3Status;
    fmi3GetInt64TYPE = fn(fmi3Instance, *const fmi3ValueReference, usize, *mut fmi3Int64, usize) -> fmi3Status;
    fmi3GetUInt64TYPE = fn(fmi3Instance, *const fmi3ValueReference, usize, *mut fmi3UInt64, usize) -> fmi3Status;
    fmi3GetBooleanTYPE = fn(fmi3Instance, *const fmi3ValueReference, usize, *mut fmi3Boolean, usize) -> fmi3Status;
    fmi3GetStringTYPE = fn(fmi3Instance, *const fmi3ValueReference, usize, *mut fmi3String, usize) -> fmi3Status;
    fmi3GetBinaryTYPE = fn(fmi3Instance, *const fmi3ValueReference, usize, *mut usize, *mut fmi3Binary, usize) -> fmi3Status;
    fmi3GetClockTYPE = fn(fmi3Instance, *const fmi3ValueReference, usize, *mut fmi3Clock) -> fmi3Status;
    fmi3SetFloat32TYPE = fn(fmi3Instance, *const fmi3ValueReference, usize, *const fmi3Float32, usize) -> fmi3Status;
    fmi3SetFloat64TYPE = fn(fmi3Instance, *const fmi3ValueReference, usize, *const fmi3Float64, usize) -> fmi3Status;
    fmi3SetInt8TYPE = fn(fmi3Instance, *const fmi3ValueReference, usize, *const fmi3Int8, usize) -> fmi3Status;
    fmi3SetUInt8TYPE = fn(fmi3Instance, *const fmi3ValueReference, usize, *const fmi3UInt8, usize) -> fmi3Status;
    fmi3SetInt16TYPE = fn(fmi3Instance, *const fmi3ValueReference, usize, *const fmi3Int16, usize) -> fmi3Status;
    fmi3SetUInt16TYPE = fn(fmi3Instance, *const fmi3ValueReference, usize, *const fmi3UInt16, usize) -> fmi3Status;
    fmi3SetInt32TYPE = fn(fmi3Instance, *const fmi3ValueReference, usize, *const fmi3Int32, usize) -> fmi3Status;
    fmi3SetUInt32TYPE = fn(fmi3Instance, *const fmi3ValueReference, usize, *const fmi3UInt32, usize) -> fmi3Status;
    fmi3SetInt64TYPE = fn(fmi3Instance, *const fmi3ValueReference, usize, *const fmi3Int64, usize) -> fmi3Status;
    fmi3SetUInt64TYPE = fn(fmi3Instance, *const fmi3ValueReference, usize, *const fmi3UInt64, usize) -> fmi3Status;
    fmi3SetBooleanTYPE = fn(fmi3Instance, *const fmi3ValueReference, usize, *const fmi3Boolean, usize) -> fmi3Status;
    fmi3SetStringTYPE = fn(fmi3Instance, *const fmi3ValueReference, usize, *const fmi3String, usize) -> fmi3Status;
    fmi3SetBinaryTYPE = fn(fmi3Instance, *const fmi3ValueReference, usize, *const usize, *const fmi3Binary, usize) -> fmi3Status;
    fmi3SetClockTYPE = fn(fmi3Instance, *const fmi3ValueReference, usize, *const fmi3Clock) -> fmi3Status;

    fmi3GetNumberOfVariableDependenciesTYPE = fn(fmi3Instance, fmi3ValueReference, *mut usize) -> fmi3Status;
    fmi3GetVariableDependenciesTYPE = fn(
        fmi3Instance, fmi3ValueReference, *mut usize, *mut fmi3ValueReference, *mut usize,
        *mut fmi3DependencyKind, usize) -> fmi3Status;
    fmi3GetFMUStateTYPE = fn(fmi3Instance, *mut fmi3FMUState) -> fmi3Status;
    fmi3SetFMUStateTYPE = fn(fmi3Instance, fmi3FMUState) -> fmi3Status;
    fmi3FreeFMUStateTYPE = fn(fmi3Instance, *mut fmi3FMUState) -> fmi3Status;
    fmi3SerializedFMUStateSizeTYPE = fn(fmi3Instance, fmi3FMUState, *mut usize) -> fmi3Status;
    fmi3SerializeFMUStateTYPE = fn(fmi3Instance, fmi3FMUState, *mut fmi3Byte, usize) -> fmi3Status;
    fmi3DeserializeFMUStateTYPE = fn(fmi3Instance, *const fmi3Byte, usize, *mut fmi3FMUState) -> fmi3Status;
    fmi3GetDirectionalDerivativeTYPE = fn(
        fmi3Instance, *const fmi3ValueReference, usize, *const fmi3ValueReference, usize,
        *const fmi3Float64, usize, *mut fmi3Float64, usize) -> fmi3Status;
    fmi3GetAdjointDerivativeTYPE = fn(
        fmi3Instance, *const fmi3ValueReference, usize, *const fmi3ValueReference, usize,
        *const fmi3Float64, usize, *mut fmi3Float64, usize) -> fmi3Status;
    fmi3EnterConfigurationModeTYPE = fn(fmi3Instance) -> fmi3Status;
    fmi3ExitConfigurationModeTYPE = fn(fmi3Instance) -> fmi3Status;
    fmi3GetIntervalDecimalTYPE = fn(
        fmi3Instance, *const fmi3ValueReference, usize, *mut fmi3Float64,
        *mut fmi3IntervalQualifier) -> fmi3Status;
    fmi3GetIntervalFractionTYPE = fn(
        fmi3Instance, *const fmi3ValueReference, usize, *mut fmi3UInt64, *mut fmi3UInt64,
        *mut fmi3IntervalQualifier) -> fmi3Status;
    fmi3GetShiftDecimalTYPE = fn(fmi3Instance, *const fmi3ValueReference, usize, *mut fmi3Float64) -> fmi3Status;
    fmi3GetShiftFractionTYPE = fn(
        fmi3Instance, *const fmi3ValueReference, usize, *mut fmi3UInt64, *mut fmi3UInt64) -> fmi3Status;
    fmi3SetIntervalDecimalTYPE = fn(fmi3Instance, *const fmi3ValueReference, usize, *const fmi3Float64) -> fmi3Status;
    fmi3SetIntervalFractionTYPE = fn(
        fmi3Instance, *const fmi3ValueReference, usize, *const fmi3UInt64, *const fmi3UInt64) -> fmi3Status;
    fmi3SetShiftDecimalTYPE = fn(fmi3Instance, *const fmi3ValueReference, usize, *const fmi3Float64) -> fmi3Status;
    fmi3SetShiftFractionTYPE = fn(
        fmi3Instance, *const fmi3ValueReference, usize, *const fmi3UInt64, *const fmi3UInt64) -> fmi3Status;
    fmi3EvaluateDiscreteStatesTYPE = fn(fmi3Instance) -> fmi3Status;
    fmi3UpdateDiscreteStatesTYPE = fn(
        fmi3Instance, *mut fmi3Boolean, *mut fmi3Boolean, *mut fmi3Boolean, *mut fmi3Boolean,
        *mut fmi3Boolean, *mut fmi3Float64) -> fmi3Status;

    fmi3EnterContinuousTimeModeTYPE = fn(fmi3Instance) -> fmi3Status;
    fmi3CompletedIntegratorStepTYPE = fn(
        fmi3Instance, fmi3Boolean, *mut fmi3Boolean, *mut fmi3Boolean) -> fmi3Status;
    fmi3SetTimeTYPE = fn(fmi3Instance, fmi3Float64) -> fmi3Status;
    fmi3SetContinuousStatesTYPE = fn(fmi3Instance, *const fmi3Float64, usize) -> fmi3Status;
    fmi3GetContinuousStateDerivativesTYPE = fn(fmi3Instance, *mut fmi3Float64, usize) -> fmi3Status;
    fmi3GetEventIndicatorsTYPE = fn(fmi3Instance, *mut fmi3Float64, usize) -> fmi3Status;
    fmi3GetContinuousStatesTYPE = fn(fmi3Instance, *mut fmi3Float64, usize) -> fmi3Status;
    fmi3GetNominalsOfContinuousStatesTYPE = fn(fmi3Instance, *mut fmi3Float64, usize) -> fmi3Status;
    fmi3GetNumberOfEventIndicatorsTYPE = fn(fmi3Instance, *mut usize) -> fmi3Status;
    fmi3GetNumberOfContinuousStatesTYPE = fn(fmi3Instance, *mut usize) -> fmi3Status;

    fmi3EnterStepModeTYPE = fn(fmi3Instance) -> fmi3Status;
    fmi3GetOutputDerivativesTYPE = fn(
        fmi3Instance, *const fmi3ValueReference, usize, *const fmi3Int32, *mut fmi3Float64,
        usize) -> fmi3Status;
    fmi3DoStepTYPE = fn(
        fmi3Instance, fmi3Float64, fmi3Float64, fmi3Boolean, *mut fmi3Boolean, *mut fmi3Boolean,
        *mut fmi3Boolean, *mut fmi3Float64) -> fmi3Status;

    fmi3ActivateModelPartitionTYPE = fn(fmi3Instance, fmi3ValueReference, fmi3Float64) -> fmi3Status;
}

pub type fmi3LogMessageCallback = Option<fmi3LogMessageCallbackFn>;
pub type fmi3ClockUpdateCallback = Option<fmi3ClockUpdateCallbackFn>;
pub type fmi3IntermediateUpdateCallback = Option<fmi3IntermediateUpdateCallbackFn>;
pub type fmi3LockPreemptionCallback = Option<fmi3LockPreemptionCallbackFn>;
pub type fmi3UnlockPreemptionCallback = Option<fmi3UnlockPreemptionCallbackFn>;

/// The functions every curvebridge FMI 3.0 FMU exports: all of `fmi3Functions.h`. The
/// standard asks a co-simulation FMU for the common and co-simulation ones; the Model
/// Exchange and Scheduled Execution ones are exported too (answering fmi3Error), since
/// importers such as fmpy resolve every function at load time.
pub const FMI3_CS_FUNCTIONS: &[&str] = &[
    "fmi3GetVersion",
    "fmi3SetDebugLogging",
    "fmi3InstantiateModelExchange",
    "fmi3InstantiateCoSimulation",
    "fmi3InstantiateScheduledExecution",
    "fmi3FreeInstance",
    "fmi3EnterInitializationMode",
    "fmi3ExitInitializationMode",
    "fmi3EnterEventMode",
    "fmi3Terminate",
    "fmi3Reset",
    "fmi3GetFloat32",
    "fmi3GetFloat64",
    "fmi3GetInt8",
    "fmi3GetUInt8",
    "fmi3GetInt16",
    "fmi3GetUInt16",
    "fmi3GetInt32",
    "fmi3GetUInt32",
    "fmi3GetInt64",
    "fmi3GetUInt64",
    "fmi3GetBoolean",
    "fmi3GetString",
    "fmi3GetBinary",
    "fmi3GetClock",
    "fmi3SetFloat32",
    "fmi3SetFloat64",
    "fmi3SetInt8",
    "fmi3SetUInt8",
    "fmi3SetInt16",
    "fmi3SetUInt16",
    "fmi3SetInt32",
    "fmi3SetUInt32",
    "fmi3SetInt64",
    "fmi3SetUInt64",
    "fmi3SetBoolean",
    "fmi3SetString",
    "fmi3SetBinary",
    "fmi3SetClock",
    "fmi3GetNumberOfVariableDependencies",
    "fmi3GetVariableDependencies",
    "fmi3GetFMUState",
    "fmi3SetFMUState",
    "fmi3FreeFMUState",
    "fmi3SerializedFMUStateSize",
    "fmi3SerializeFMUState",
    "fmi3DeserializeFMUState",
    "fmi3GetDirectionalDerivative",
    "fmi3GetAdjointDerivative",
    "fmi3EnterConfigurationMode",
    "fmi3ExitConfigurationMode",
    "fmi3GetIntervalDecimal",
    "fmi3GetIntervalFraction",
    "fmi3GetShiftDecimal",
    "fmi3GetShiftFraction",
    "fmi3SetIntervalDecimal",
    "fmi3SetIntervalFraction",
    "fmi3SetShiftDecimal",
    "fmi3SetShiftFraction",
    "fmi3EvaluateDiscreteStates",
    "fmi3UpdateDiscreteStates",
    "fmi3EnterContinuousTimeMode",
    "fmi3CompletedIntegratorStep",
    "fmi3SetTime",
    "fmi3SetContinuousStates",
    "fmi3GetContinuousStateDerivatives",
    "fmi3GetEventIndicators",
    "fmi3GetContinuousStates",
    "fmi3GetNominalsOfContinuousStates",
    "fmi3GetNumberOfEventIndicators",
    "fmi3GetNumberOfContinuousStates",
    "fmi3EnterStepMode",
    "fmi3GetOutputDerivatives",
    "fmi3DoStep",
    "fmi3ActivateModelPartition",
];
