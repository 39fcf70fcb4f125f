//! C types of the FMI 3.0 headers (`fmi3PlatformTypes.h`, `fmi3FunctionTypes.h`), the table of
//! every FMI 3.0 function signature, and [`CType`] which renders Rust types as C so tests can
//! compile the table against the official headers.
#![allow(non_camel_case_types, non_upper_case_globals, non_snake_case)]

use std::ffi::{c_char, c_void};

/// `fmi3Instance`: the instance pointer.
pub type fmi3Instance = *mut c_void;
/// `fmi3InstanceEnvironment`: importer context passed back to callbacks.
pub type fmi3InstanceEnvironment = *mut c_void;
/// `fmi3FMUState`: an FMU state copy.
pub type fmi3FMUState = *mut c_void;
/// `fmi3ValueReference`.
pub type fmi3ValueReference = u32;
/// `fmi3Float32`.
pub type fmi3Float32 = f32;
/// `fmi3Float64`.
pub type fmi3Float64 = f64;
/// `fmi3Int8`.
pub type fmi3Int8 = i8;
/// `fmi3UInt8`.
pub type fmi3UInt8 = u8;
/// `fmi3Int16`.
pub type fmi3Int16 = i16;
/// `fmi3UInt16`.
pub type fmi3UInt16 = u16;
/// `fmi3Int32`.
pub type fmi3Int32 = i32;
/// `fmi3UInt32`.
pub type fmi3UInt32 = u32;
/// `fmi3Int64`.
pub type fmi3Int64 = i64;
/// `fmi3UInt64`.
pub type fmi3UInt64 = u64;
/// `fmi3Boolean` (C `bool`). Arrays of it are read as bytes by the layer, so that a byte other
/// than 0 or 1 from a hostile caller is "true", not undefined behaviour.
pub type fmi3Boolean = bool;
/// `fmi3Char`: a C `char`. A type of its own, not `c_char`, because `c_char` is `i8` or `u8`
/// by platform, and C's `char` is neither `int8_t` nor `uint8_t` for the header check.
#[repr(transparent)]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct fmi3Char(pub c_char);
/// `fmi3String`: NUL-terminated, read-only.
pub type fmi3String = *const fmi3Char;
/// `fmi3Byte`.
pub type fmi3Byte = u8;
/// `fmi3Binary`: read-only bytes.
pub type fmi3Binary = *const fmi3Byte;
/// `fmi3Clock` (C `bool`).
pub type fmi3Clock = bool;

/// `fmi3True`.
pub const fmi3True: fmi3Boolean = true;
/// `fmi3False`.
pub const fmi3False: fmi3Boolean = false;

fmi_export_common::c_enum! {
    /// `fmi3Status` (a C enum; kept as an int so any value from C is sound).
    fmi3Status;
    fmi3OK = 0,
    fmi3Warning = 1,
    fmi3Discard = 2,
    fmi3Error = 3,
    fmi3Fatal = 4,
}

fmi_export_common::c_enum! {
    /// `fmi3DependencyKind` (a C enum).
    fmi3DependencyKind;
    fmi3Independent = 0,
    fmi3Dependent = 5,
}

fmi_export_common::c_enum! {
    /// `fmi3IntervalQualifier` (a C enum).
    fmi3IntervalQualifier;
    fmi3IntervalNotYetKnown = 0,
    fmi3IntervalChanged = 2,
}

/// `fmi3LogMessageCallback` (not variadic in FMI 3.0: the message is one string).
pub type fmi3LogMessageCallback =
    unsafe extern "C" fn(fmi3InstanceEnvironment, fmi3Status, fmi3String, fmi3String);
/// `fmi3ClockUpdateCallback` (Scheduled Execution only).
pub type fmi3ClockUpdateCallback = unsafe extern "C" fn(fmi3InstanceEnvironment);
/// `fmi3IntermediateUpdateCallback` (never called: providesIntermediateUpdate=false).
pub type fmi3IntermediateUpdateCallback = unsafe extern "C" fn(
    fmi3InstanceEnvironment,
    fmi3Float64,
    fmi3Boolean,
    fmi3Boolean,
    fmi3Boolean,
    fmi3Boolean,
    *mut fmi3Boolean,
    *mut fmi3Float64,
);
/// `fmi3LockPreemptionCallback` (Scheduled Execution only).
pub type fmi3LockPreemptionCallback = unsafe extern "C" fn();
/// `fmi3UnlockPreemptionCallback` (Scheduled Execution only).
pub type fmi3UnlockPreemptionCallback = unsafe extern "C" fn();

fmi_export_common::c_type_rendering! {
    named {
        () => "void",
        c_void => "void",
        f32 => "float",
        f64 => "double",
        i8 => "int8_t",
        u8 => "uint8_t",
        i16 => "int16_t",
        u16 => "uint16_t",
        i32 => "int32_t",
        u32 => "uint32_t",
        i64 => "int64_t",
        u64 => "uint64_t",
        bool => "bool",
        fmi3Char => "char",
        usize => "size_t",
        fmi3Status => "fmi3Status",
        fmi3DependencyKind => "fmi3DependencyKind",
        fmi3IntervalQualifier => "fmi3IntervalQualifier",
    }
    function_pointers { () (A) (A, B, C, D) (A, B, C, D, E, F, G, H) }
}

/// The table of all 75 FMI 3.0 functions with their exact signatures (parameter names as in
/// the headers, in the order of `fmi3Functions.h`). `__fmi3_functions!((path::to::callback)
/// extra tokens)` invokes the callback macro with `(extra tokens)` followed by one
/// `name(args) -> ret;` entry per function. Used by [`crate::export_fmi3`] to generate the
/// exports, by the test harness to load them and by the ABI test to render C prototypes.
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi3_functions {
    (($($callback:tt)*) $($extra:tt)*) => {
        $($callback)* ! {
            ($($extra)*)
            fmi3GetVersion() -> $crate::ffi::fmi3String;
            fmi3SetDebugLogging(instance: $crate::ffi::fmi3Instance, loggingOn: $crate::ffi::fmi3Boolean, nCategories: usize, categories: *const $crate::ffi::fmi3String) -> $crate::ffi::fmi3Status;
            fmi3InstantiateModelExchange(instanceName: $crate::ffi::fmi3String, instantiationToken: $crate::ffi::fmi3String, resourcePath: $crate::ffi::fmi3String, visible: $crate::ffi::fmi3Boolean, loggingOn: $crate::ffi::fmi3Boolean, instanceEnvironment: $crate::ffi::fmi3InstanceEnvironment, logMessage: Option<$crate::ffi::fmi3LogMessageCallback>) -> $crate::ffi::fmi3Instance;
            fmi3InstantiateCoSimulation(instanceName: $crate::ffi::fmi3String, instantiationToken: $crate::ffi::fmi3String, resourcePath: $crate::ffi::fmi3String, visible: $crate::ffi::fmi3Boolean, loggingOn: $crate::ffi::fmi3Boolean, eventModeUsed: $crate::ffi::fmi3Boolean, earlyReturnAllowed: $crate::ffi::fmi3Boolean, requiredIntermediateVariables: *const $crate::ffi::fmi3ValueReference, nRequiredIntermediateVariables: usize, instanceEnvironment: $crate::ffi::fmi3InstanceEnvironment, logMessage: Option<$crate::ffi::fmi3LogMessageCallback>, intermediateUpdate: Option<$crate::ffi::fmi3IntermediateUpdateCallback>) -> $crate::ffi::fmi3Instance;
            fmi3InstantiateScheduledExecution(instanceName: $crate::ffi::fmi3String, instantiationToken: $crate::ffi::fmi3String, resourcePath: $crate::ffi::fmi3String, visible: $crate::ffi::fmi3Boolean, loggingOn: $crate::ffi::fmi3Boolean, instanceEnvironment: $crate::ffi::fmi3InstanceEnvironment, logMessage: Option<$crate::ffi::fmi3LogMessageCallback>, clockUpdate: Option<$crate::ffi::fmi3ClockUpdateCallback>, lockPreemption: Option<$crate::ffi::fmi3LockPreemptionCallback>, unlockPreemption: Option<$crate::ffi::fmi3UnlockPreemptionCallback>) -> $crate::ffi::fmi3Instance;
            fmi3FreeInstance(instance: $crate::ffi::fmi3Instance) -> ();
            fmi3EnterInitializationMode(instance: $crate::ffi::fmi3Instance, toleranceDefined: $crate::ffi::fmi3Boolean, tolerance: $crate::ffi::fmi3Float64, startTime: $crate::ffi::fmi3Float64, stopTimeDefined: $crate::ffi::fmi3Boolean, stopTime: $crate::ffi::fmi3Float64) -> $crate::ffi::fmi3Status;
            fmi3ExitInitializationMode(instance: $crate::ffi::fmi3Instance) -> $crate::ffi::fmi3Status;
            fmi3EnterEventMode(instance: $crate::ffi::fmi3Instance) -> $crate::ffi::fmi3Status;
            fmi3Terminate(instance: $crate::ffi::fmi3Instance) -> $crate::ffi::fmi3Status;
            fmi3Reset(instance: $crate::ffi::fmi3Instance) -> $crate::ffi::fmi3Status;
            fmi3GetFloat32(instance: $crate::ffi::fmi3Instance, valueReferences: *const $crate::ffi::fmi3ValueReference, nValueReferences: usize, values: *mut $crate::ffi::fmi3Float32, nValues: usize) -> $crate::ffi::fmi3Status;
            fmi3GetFloat64(instance: $crate::ffi::fmi3Instance, valueReferences: *const $crate::ffi::fmi3ValueReference, nValueReferences: usize, values: *mut $crate::ffi::fmi3Float64, nValues: usize) -> $crate::ffi::fmi3Status;
            fmi3GetInt8(instance: $crate::ffi::fmi3Instance, valueReferences: *const $crate::ffi::fmi3ValueReference, nValueReferences: usize, values: *mut $crate::ffi::fmi3Int8, nValues: usize) -> $crate::ffi::fmi3Status;
            fmi3GetUInt8(instance: $crate::ffi::fmi3Instance, valueReferences: *const $crate::ffi::fmi3ValueReference, nValueReferences: usize, values: *mut $crate::ffi::fmi3UInt8, nValues: usize) -> $crate::ffi::fmi3Status;
            fmi3GetInt16(instance: $crate::ffi::fmi3Instance, valueReferences: *const $crate::ffi::fmi3ValueReference, nValueReferences: usize, values: *mut $crate::ffi::fmi3Int16, nValues: usize) -> $crate::ffi::fmi3Status;
            fmi3GetUInt16(instance: $crate::ffi::fmi3Instance, valueReferences: *const $crate::ffi::fmi3ValueReference, nValueReferences: usize, values: *mut $crate::ffi::fmi3UInt16, nValues: usize) -> $crate::ffi::fmi3Status;
            fmi3GetInt32(instance: $crate::ffi::fmi3Instance, valueReferences: *const $crate::ffi::fmi3ValueReference, nValueReferences: usize, values: *mut $crate::ffi::fmi3Int32, nValues: usize) -> $crate::ffi::fmi3Status;
            fmi3GetUInt32(instance: $crate::ffi::fmi3Instance, valueReferences: *const $crate::ffi::fmi3ValueReference, nValueReferences: usize, values: *mut $crate::ffi::fmi3UInt32, nValues: usize) -> $crate::ffi::fmi3Status;
            fmi3GetInt64(instance: $crate::ffi::fmi3Instance, valueReferences: *const $crate::ffi::fmi3ValueReference, nValueReferences: usize, values: *mut $crate::ffi::fmi3Int64, nValues: usize) -> $crate::ffi::fmi3Status;
            fmi3GetUInt64(instance: $crate::ffi::fmi3Instance, valueReferences: *const $crate::ffi::fmi3ValueReference, nValueReferences: usize, values: *mut $crate::ffi::fmi3UInt64, nValues: usize) -> $crate::ffi::fmi3Status;
            fmi3GetBoolean(instance: $crate::ffi::fmi3Instance, valueReferences: *const $crate::ffi::fmi3ValueReference, nValueReferences: usize, values: *mut $crate::ffi::fmi3Boolean, nValues: usize) -> $crate::ffi::fmi3Status;
            fmi3GetString(instance: $crate::ffi::fmi3Instance, valueReferences: *const $crate::ffi::fmi3ValueReference, nValueReferences: usize, values: *mut $crate::ffi::fmi3String, nValues: usize) -> $crate::ffi::fmi3Status;
            fmi3GetBinary(instance: $crate::ffi::fmi3Instance, valueReferences: *const $crate::ffi::fmi3ValueReference, nValueReferences: usize, valueSizes: *mut usize, values: *mut $crate::ffi::fmi3Binary, nValues: usize) -> $crate::ffi::fmi3Status;
            fmi3GetClock(instance: $crate::ffi::fmi3Instance, valueReferences: *const $crate::ffi::fmi3ValueReference, nValueReferences: usize, values: *mut $crate::ffi::fmi3Clock) -> $crate::ffi::fmi3Status;
            fmi3SetFloat32(instance: $crate::ffi::fmi3Instance, valueReferences: *const $crate::ffi::fmi3ValueReference, nValueReferences: usize, values: *const $crate::ffi::fmi3Float32, nValues: usize) -> $crate::ffi::fmi3Status;
            fmi3SetFloat64(instance: $crate::ffi::fmi3Instance, valueReferences: *const $crate::ffi::fmi3ValueReference, nValueReferences: usize, values: *const $crate::ffi::fmi3Float64, nValues: usize) -> $crate::ffi::fmi3Status;
            fmi3SetInt8(instance: $crate::ffi::fmi3Instance, valueReferences: *const $crate::ffi::fmi3ValueReference, nValueReferences: usize, values: *const $crate::ffi::fmi3Int8, nValues: usize) -> $crate::ffi::fmi3Status;
            fmi3SetUInt8(instance: $crate::ffi::fmi3Instance, valueReferences: *const $crate::ffi::fmi3ValueReference, nValueReferences: usize, values: *const $crate::ffi::fmi3UInt8, nValues: usize) -> $crate::ffi::fmi3Status;
            fmi3SetInt16(instance: $crate::ffi::fmi3Instance, valueReferences: *const $crate::ffi::fmi3ValueReference, nValueReferences: usize, values: *const $crate::ffi::fmi3Int16, nValues: usize) -> $crate::ffi::fmi3Status;
            fmi3SetUInt16(instance: $crate::ffi::fmi3Instance, valueReferences: *const $crate::ffi::fmi3ValueReference, nValueReferences: usize, values: *const $crate::ffi::fmi3UInt16, nValues: usize) -> $crate::ffi::fmi3Status;
            fmi3SetInt32(instance: $crate::ffi::fmi3Instance, valueReferences: *const $crate::ffi::fmi3ValueReference, nValueReferences: usize, values: *const $crate::ffi::fmi3Int32, nValues: usize) -> $crate::ffi::fmi3Status;
            fmi3SetUInt32(instance: $crate::ffi::fmi3Instance, valueReferences: *const $crate::ffi::fmi3ValueReference, nValueReferences: usize, values: *const $crate::ffi::fmi3UInt32, nValues: usize) -> $crate::ffi::fmi3Status;
            fmi3SetInt64(instance: $crate::ffi::fmi3Instance, valueReferences: *const $crate::ffi::fmi3ValueReference, nValueReferences: usize, values: *const $crate::ffi::fmi3Int64, nValues: usize) -> $crate::ffi::fmi3Status;
            fmi3SetUInt64(instance: $crate::ffi::fmi3Instance, valueReferences: *const $crate::ffi::fmi3ValueReference, nValueReferences: usize, values: *const $crate::ffi::fmi3UInt64, nValues: usize) -> $crate::ffi::fmi3Status;
            fmi3SetBoolean(instance: $crate::ffi::fmi3Instance, valueReferences: *const $crate::ffi::fmi3ValueReference, nValueReferences: usize, values: *const $crate::ffi::fmi3Boolean, nValues: usize) -> $crate::ffi::fmi3Status;
            fmi3SetString(instance: $crate::ffi::fmi3Instance, valueReferences: *const $crate::ffi::fmi3ValueReference, nValueReferences: usize, values: *const $crate::ffi::fmi3String, nValues: usize) -> $crate::ffi::fmi3Status;
            fmi3SetBinary(instance: $crate::ffi::fmi3Instance, valueReferences: *const $crate::ffi::fmi3ValueReference, nValueReferences: usize, valueSizes: *const usize, values: *const $crate::ffi::fmi3Binary, nValues: usize) -> $crate::ffi::fmi3Status;
            fmi3SetClock(instance: $crate::ffi::fmi3Instance, valueReferences: *const $crate::ffi::fmi3ValueReference, nValueReferences: usize, values: *const $crate::ffi::fmi3Clock) -> $crate::ffi::fmi3Status;
            fmi3GetNumberOfVariableDependencies(instance: $crate::ffi::fmi3Instance, valueReference: $crate::ffi::fmi3ValueReference, nDependencies: *mut usize) -> $crate::ffi::fmi3Status;
            fmi3GetVariableDependencies(instance: $crate::ffi::fmi3Instance, dependent: $crate::ffi::fmi3ValueReference, elementIndicesOfDependent: *mut usize, independents: *mut $crate::ffi::fmi3ValueReference, elementIndicesOfIndependents: *mut usize, dependencyKinds: *mut $crate::ffi::fmi3DependencyKind, nDependencies: usize) -> $crate::ffi::fmi3Status;
            fmi3GetFMUState(instance: $crate::ffi::fmi3Instance, FMUState: *mut $crate::ffi::fmi3FMUState) -> $crate::ffi::fmi3Status;
            fmi3SetFMUState(instance: $crate::ffi::fmi3Instance, FMUState: $crate::ffi::fmi3FMUState) -> $crate::ffi::fmi3Status;
            fmi3FreeFMUState(instance: $crate::ffi::fmi3Instance, FMUState: *mut $crate::ffi::fmi3FMUState) -> $crate::ffi::fmi3Status;
            fmi3SerializedFMUStateSize(instance: $crate::ffi::fmi3Instance, FMUState: $crate::ffi::fmi3FMUState, size: *mut usize) -> $crate::ffi::fmi3Status;
            fmi3SerializeFMUState(instance: $crate::ffi::fmi3Instance, FMUState: $crate::ffi::fmi3FMUState, serializedState: *mut $crate::ffi::fmi3Byte, size: usize) -> $crate::ffi::fmi3Status;
            fmi3DeserializeFMUState(instance: $crate::ffi::fmi3Instance, serializedState: *const $crate::ffi::fmi3Byte, size: usize, FMUState: *mut $crate::ffi::fmi3FMUState) -> $crate::ffi::fmi3Status;
            fmi3GetDirectionalDerivative(instance: $crate::ffi::fmi3Instance, unknowns: *const $crate::ffi::fmi3ValueReference, nUnknowns: usize, knowns: *const $crate::ffi::fmi3ValueReference, nKnowns: usize, seed: *const $crate::ffi::fmi3Float64, nSeed: usize, sensitivity: *mut $crate::ffi::fmi3Float64, nSensitivity: usize) -> $crate::ffi::fmi3Status;
            fmi3GetAdjointDerivative(instance: $crate::ffi::fmi3Instance, unknowns: *const $crate::ffi::fmi3ValueReference, nUnknowns: usize, knowns: *const $crate::ffi::fmi3ValueReference, nKnowns: usize, seed: *const $crate::ffi::fmi3Float64, nSeed: usize, sensitivity: *mut $crate::ffi::fmi3Float64, nSensitivity: usize) -> $crate::ffi::fmi3Status;
            fmi3EnterConfigurationMode(instance: $crate::ffi::fmi3Instance) -> $crate::ffi::fmi3Status;
            fmi3ExitConfigurationMode(instance: $crate::ffi::fmi3Instance) -> $crate::ffi::fmi3Status;
            fmi3GetIntervalDecimal(instance: $crate::ffi::fmi3Instance, valueReferences: *const $crate::ffi::fmi3ValueReference, nValueReferences: usize, intervals: *mut $crate::ffi::fmi3Float64, qualifiers: *mut $crate::ffi::fmi3IntervalQualifier) -> $crate::ffi::fmi3Status;
            fmi3GetIntervalFraction(instance: $crate::ffi::fmi3Instance, valueReferences: *const $crate::ffi::fmi3ValueReference, nValueReferences: usize, counters: *mut $crate::ffi::fmi3UInt64, resolutions: *mut $crate::ffi::fmi3UInt64, qualifiers: *mut $crate::ffi::fmi3IntervalQualifier) -> $crate::ffi::fmi3Status;
            fmi3GetShiftDecimal(instance: $crate::ffi::fmi3Instance, valueReferences: *const $crate::ffi::fmi3ValueReference, nValueReferences: usize, shifts: *mut $crate::ffi::fmi3Float64) -> $crate::ffi::fmi3Status;
            fmi3GetShiftFraction(instance: $crate::ffi::fmi3Instance, valueReferences: *const $crate::ffi::fmi3ValueReference, nValueReferences: usize, counters: *mut $crate::ffi::fmi3UInt64, resolutions: *mut $crate::ffi::fmi3UInt64) -> $crate::ffi::fmi3Status;
            fmi3SetIntervalDecimal(instance: $crate::ffi::fmi3Instance, valueReferences: *const $crate::ffi::fmi3ValueReference, nValueReferences: usize, intervals: *const $crate::ffi::fmi3Float64) -> $crate::ffi::fmi3Status;
            fmi3SetIntervalFraction(instance: $crate::ffi::fmi3Instance, valueReferences: *const $crate::ffi::fmi3ValueReference, nValueReferences: usize, counters: *const $crate::ffi::fmi3UInt64, resolutions: *const $crate::ffi::fmi3UInt64) -> $crate::ffi::fmi3Status;
            fmi3SetShiftDecimal(instance: $crate::ffi::fmi3Instance, valueReferences: *const $crate::ffi::fmi3ValueReference, nValueReferences: usize, shifts: *const $crate::ffi::fmi3Float64) -> $crate::ffi::fmi3Status;
            fmi3SetShiftFraction(instance: $crate::ffi::fmi3Instance, valueReferences: *const $crate::ffi::fmi3ValueReference, nValueReferences: usize, counters: *const $crate::ffi::fmi3UInt64, resolutions: *const $crate::ffi::fmi3UInt64) -> $crate::ffi::fmi3Status;
            fmi3EvaluateDiscreteStates(instance: $crate::ffi::fmi3Instance) -> $crate::ffi::fmi3Status;
            fmi3UpdateDiscreteStates(instance: $crate::ffi::fmi3Instance, discreteStatesNeedUpdate: *mut $crate::ffi::fmi3Boolean, terminateSimulation: *mut $crate::ffi::fmi3Boolean, nominalsOfContinuousStatesChanged: *mut $crate::ffi::fmi3Boolean, valuesOfContinuousStatesChanged: *mut $crate::ffi::fmi3Boolean, nextEventTimeDefined: *mut $crate::ffi::fmi3Boolean, nextEventTime: *mut $crate::ffi::fmi3Float64) -> $crate::ffi::fmi3Status;
            fmi3EnterContinuousTimeMode(instance: $crate::ffi::fmi3Instance) -> $crate::ffi::fmi3Status;
            fmi3CompletedIntegratorStep(instance: $crate::ffi::fmi3Instance, noSetFMUStatePriorToCurrentPoint: $crate::ffi::fmi3Boolean, enterEventMode: *mut $crate::ffi::fmi3Boolean, terminateSimulation: *mut $crate::ffi::fmi3Boolean) -> $crate::ffi::fmi3Status;
            fmi3SetTime(instance: $crate::ffi::fmi3Instance, time: $crate::ffi::fmi3Float64) -> $crate::ffi::fmi3Status;
            fmi3SetContinuousStates(instance: $crate::ffi::fmi3Instance, continuousStates: *const $crate::ffi::fmi3Float64, nContinuousStates: usize) -> $crate::ffi::fmi3Status;
            fmi3GetContinuousStateDerivatives(instance: $crate::ffi::fmi3Instance, derivatives: *mut $crate::ffi::fmi3Float64, nContinuousStates: usize) -> $crate::ffi::fmi3Status;
            fmi3GetEventIndicators(instance: $crate::ffi::fmi3Instance, eventIndicators: *mut $crate::ffi::fmi3Float64, nEventIndicators: usize) -> $crate::ffi::fmi3Status;
            fmi3GetContinuousStates(instance: $crate::ffi::fmi3Instance, continuousStates: *mut $crate::ffi::fmi3Float64, nContinuousStates: usize) -> $crate::ffi::fmi3Status;
            fmi3GetNominalsOfContinuousStates(instance: $crate::ffi::fmi3Instance, nominals: *mut $crate::ffi::fmi3Float64, nContinuousStates: usize) -> $crate::ffi::fmi3Status;
            fmi3GetNumberOfEventIndicators(instance: $crate::ffi::fmi3Instance, nEventIndicators: *mut usize) -> $crate::ffi::fmi3Status;
            fmi3GetNumberOfContinuousStates(instance: $crate::ffi::fmi3Instance, nContinuousStates: *mut usize) -> $crate::ffi::fmi3Status;
            fmi3EnterStepMode(instance: $crate::ffi::fmi3Instance) -> $crate::ffi::fmi3Status;
            fmi3GetOutputDerivatives(instance: $crate::ffi::fmi3Instance, valueReferences: *const $crate::ffi::fmi3ValueReference, nValueReferences: usize, orders: *const $crate::ffi::fmi3Int32, values: *mut $crate::ffi::fmi3Float64, nValues: usize) -> $crate::ffi::fmi3Status;
            fmi3DoStep(instance: $crate::ffi::fmi3Instance, currentCommunicationPoint: $crate::ffi::fmi3Float64, communicationStepSize: $crate::ffi::fmi3Float64, noSetFMUStatePriorToCurrentPoint: $crate::ffi::fmi3Boolean, eventHandlingNeeded: *mut $crate::ffi::fmi3Boolean, terminateSimulation: *mut $crate::ffi::fmi3Boolean, earlyReturn: *mut $crate::ffi::fmi3Boolean, lastSuccessfulTime: *mut $crate::ffi::fmi3Float64) -> $crate::ffi::fmi3Status;
            fmi3ActivateModelPartition(instance: $crate::ffi::fmi3Instance, clockReference: $crate::ffi::fmi3ValueReference, activationTime: $crate::ffi::fmi3Float64) -> $crate::ffi::fmi3Status;
        }
    };
}
