//! C types of the FMI 2.0 headers (`fmi2TypesPlatform.h`, `fmi2FunctionTypes.h`), the table of
//! every FMI 2.0 function signature, and [`CType`] which renders Rust types as C so tests can
//! compile the table against the official headers.
#![allow(non_camel_case_types, non_upper_case_globals, non_snake_case)]

use std::ffi::{c_char, c_int, c_uint, c_void};

/// `fmi2Component`: the instance pointer.
pub type fmi2Component = *mut c_void;
/// `fmi2ComponentEnvironment`: importer context passed back to callbacks.
pub type fmi2ComponentEnvironment = *mut c_void;
/// `fmi2FMUstate`: an FMU state copy.
pub type fmi2FMUstate = *mut c_void;
/// `fmi2ValueReference`.
pub type fmi2ValueReference = c_uint;
/// `fmi2Real`.
pub type fmi2Real = f64;
/// `fmi2Integer`.
pub type fmi2Integer = c_int;
/// `fmi2Boolean` (0 = false, anything else = true).
pub type fmi2Boolean = c_int;
/// `fmi2Char`.
pub type fmi2Char = c_char;
/// `fmi2String`: NUL-terminated, read-only.
pub type fmi2String = *const fmi2Char;
/// `fmi2Byte`.
pub type fmi2Byte = c_char;

/// `fmi2True`.
pub const fmi2True: fmi2Boolean = 1;
/// `fmi2False`.
pub const fmi2False: fmi2Boolean = 0;

fmi_export_common::c_enum! {
    /// `fmi2Status` (a C enum; kept as an int so any value from C is sound).
    fmi2Status;
    fmi2OK = 0,
    fmi2Warning = 1,
    fmi2Discard = 2,
    fmi2Error = 3,
    fmi2Fatal = 4,
    fmi2Pending = 5,
}

fmi_export_common::c_enum! {
    /// `fmi2Type` (a C enum).
    fmi2Type;
    fmi2ModelExchange = 0,
    fmi2CoSimulation = 1,
}

fmi_export_common::c_enum! {
    /// `fmi2StatusKind` (a C enum).
    fmi2StatusKind;
    fmi2DoStepStatus = 0,
    fmi2PendingStatus = 1,
    fmi2LastSuccessfulTime = 2,
    fmi2Terminated = 3,
}

/// `fmi2CallbackLogger` (variadic; this layer always passes `"%s"` and one string).
pub type fmi2CallbackLogger =
    unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, ...);
/// `fmi2CallbackAllocateMemory`.
pub type fmi2CallbackAllocateMemory = unsafe extern "C" fn(usize, usize) -> *mut c_void;
/// `fmi2CallbackFreeMemory`.
pub type fmi2CallbackFreeMemory = unsafe extern "C" fn(*mut c_void);
/// `fmi2StepFinished`.
pub type fmi2StepFinished = unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2Status);

/// `fmi2CallbackFunctions`.
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct fmi2CallbackFunctions {
    /// Logger, may be null (then nothing is logged).
    pub logger: Option<fmi2CallbackLogger>,
    /// Not used by this layer (`canNotUseMemoryManagementFunctions=true`).
    pub allocateMemory: Option<fmi2CallbackAllocateMemory>,
    /// Not used by this layer.
    pub freeMemory: Option<fmi2CallbackFreeMemory>,
    /// Not used (no asynchronous doStep).
    pub stepFinished: Option<fmi2StepFinished>,
    /// Passed back to the logger.
    pub componentEnvironment: fmi2ComponentEnvironment,
}

/// `fmi2EventInfo` (Model Exchange only; present for the signature of fmi2NewDiscreteStates).
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct fmi2EventInfo {
    /// `newDiscreteStatesNeeded`.
    pub newDiscreteStatesNeeded: fmi2Boolean,
    /// `terminateSimulation`.
    pub terminateSimulation: fmi2Boolean,
    /// `nominalsOfContinuousStatesChanged`.
    pub nominalsOfContinuousStatesChanged: fmi2Boolean,
    /// `valuesOfContinuousStatesChanged`.
    pub valuesOfContinuousStatesChanged: fmi2Boolean,
    /// `nextEventTimeDefined`.
    pub nextEventTimeDefined: fmi2Boolean,
    /// `nextEventTime`.
    pub nextEventTime: fmi2Real,
}

fmi_export_common::c_type_rendering! {
    named {
        () => "void",
        c_void => "void",
        f64 => "double",
        c_int => "int",
        c_uint => "unsigned int",
        c_char => "char",
        usize => "size_t",
        fmi2Status => "fmi2Status",
        fmi2Type => "fmi2Type",
        fmi2StatusKind => "fmi2StatusKind",
        fmi2CallbackFunctions => "fmi2CallbackFunctions",
        fmi2EventInfo => "fmi2EventInfo",
    }
    function_pointers { (A) (A, B) }
}

/// The logger: variadic, which only FMI 2.0 has.
impl<A: CType, B: CType, C: CType, D: CType, E: CType> CType
    for Option<unsafe extern "C" fn(A, B, C, D, E, ...)>
{
    fn c_type() -> String {
        format!(
            "void (*)({}, {}, {}, {}, {}, ...)",
            A::c_type(),
            B::c_type(),
            C::c_type(),
            D::c_type(),
            E::c_type()
        )
    }
}

/// The table of all 44 FMI 2.0 functions with their exact signatures (parameter names as in
/// the headers). `__fmi2_functions!((path::to::callback) extra tokens)` invokes the callback
/// macro with `(extra tokens)` followed by one `name(args) -> ret;` entry per function. Used by
/// [`crate::export_fmi2`] to generate the exports and by the ABI test to render C prototypes.
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi2_functions {
    (($($callback:tt)*) $($extra:tt)*) => {
        $($callback)* ! {
            ($($extra)*)
            // Common functions
            fmi2GetTypesPlatform() -> $crate::ffi::fmi2String;
            fmi2GetVersion() -> $crate::ffi::fmi2String;
            fmi2SetDebugLogging(c: $crate::ffi::fmi2Component, loggingOn: $crate::ffi::fmi2Boolean, nCategories: usize, categories: *const $crate::ffi::fmi2String) -> $crate::ffi::fmi2Status;
            fmi2Instantiate(instanceName: $crate::ffi::fmi2String, fmuType: $crate::ffi::fmi2Type, fmuGUID: $crate::ffi::fmi2String, fmuResourceLocation: $crate::ffi::fmi2String, functions: *const $crate::ffi::fmi2CallbackFunctions, visible: $crate::ffi::fmi2Boolean, loggingOn: $crate::ffi::fmi2Boolean) -> $crate::ffi::fmi2Component;
            fmi2FreeInstance(c: $crate::ffi::fmi2Component) -> ();
            fmi2SetupExperiment(c: $crate::ffi::fmi2Component, toleranceDefined: $crate::ffi::fmi2Boolean, tolerance: $crate::ffi::fmi2Real, startTime: $crate::ffi::fmi2Real, stopTimeDefined: $crate::ffi::fmi2Boolean, stopTime: $crate::ffi::fmi2Real) -> $crate::ffi::fmi2Status;
            fmi2EnterInitializationMode(c: $crate::ffi::fmi2Component) -> $crate::ffi::fmi2Status;
            fmi2ExitInitializationMode(c: $crate::ffi::fmi2Component) -> $crate::ffi::fmi2Status;
            fmi2Terminate(c: $crate::ffi::fmi2Component) -> $crate::ffi::fmi2Status;
            fmi2Reset(c: $crate::ffi::fmi2Component) -> $crate::ffi::fmi2Status;
            fmi2GetReal(c: $crate::ffi::fmi2Component, vr: *const $crate::ffi::fmi2ValueReference, nvr: usize, value: *mut $crate::ffi::fmi2Real) -> $crate::ffi::fmi2Status;
            fmi2GetInteger(c: $crate::ffi::fmi2Component, vr: *const $crate::ffi::fmi2ValueReference, nvr: usize, value: *mut $crate::ffi::fmi2Integer) -> $crate::ffi::fmi2Status;
            fmi2GetBoolean(c: $crate::ffi::fmi2Component, vr: *const $crate::ffi::fmi2ValueReference, nvr: usize, value: *mut $crate::ffi::fmi2Boolean) -> $crate::ffi::fmi2Status;
            fmi2GetString(c: $crate::ffi::fmi2Component, vr: *const $crate::ffi::fmi2ValueReference, nvr: usize, value: *mut $crate::ffi::fmi2String) -> $crate::ffi::fmi2Status;
            fmi2SetReal(c: $crate::ffi::fmi2Component, vr: *const $crate::ffi::fmi2ValueReference, nvr: usize, value: *const $crate::ffi::fmi2Real) -> $crate::ffi::fmi2Status;
            fmi2SetInteger(c: $crate::ffi::fmi2Component, vr: *const $crate::ffi::fmi2ValueReference, nvr: usize, value: *const $crate::ffi::fmi2Integer) -> $crate::ffi::fmi2Status;
            fmi2SetBoolean(c: $crate::ffi::fmi2Component, vr: *const $crate::ffi::fmi2ValueReference, nvr: usize, value: *const $crate::ffi::fmi2Boolean) -> $crate::ffi::fmi2Status;
            fmi2SetString(c: $crate::ffi::fmi2Component, vr: *const $crate::ffi::fmi2ValueReference, nvr: usize, value: *const $crate::ffi::fmi2String) -> $crate::ffi::fmi2Status;
            fmi2GetFMUstate(c: $crate::ffi::fmi2Component, FMUstate: *mut $crate::ffi::fmi2FMUstate) -> $crate::ffi::fmi2Status;
            fmi2SetFMUstate(c: $crate::ffi::fmi2Component, FMUstate: $crate::ffi::fmi2FMUstate) -> $crate::ffi::fmi2Status;
            fmi2FreeFMUstate(c: $crate::ffi::fmi2Component, FMUstate: *mut $crate::ffi::fmi2FMUstate) -> $crate::ffi::fmi2Status;
            fmi2SerializedFMUstateSize(c: $crate::ffi::fmi2Component, FMUstate: $crate::ffi::fmi2FMUstate, size: *mut usize) -> $crate::ffi::fmi2Status;
            fmi2SerializeFMUstate(c: $crate::ffi::fmi2Component, FMUstate: $crate::ffi::fmi2FMUstate, serializedState: *mut $crate::ffi::fmi2Byte, size: usize) -> $crate::ffi::fmi2Status;
            fmi2DeSerializeFMUstate(c: $crate::ffi::fmi2Component, serializedState: *const $crate::ffi::fmi2Byte, size: usize, FMUstate: *mut $crate::ffi::fmi2FMUstate) -> $crate::ffi::fmi2Status;
            fmi2GetDirectionalDerivative(c: $crate::ffi::fmi2Component, vUnknown_ref: *const $crate::ffi::fmi2ValueReference, nUnknown: usize, vKnown_ref: *const $crate::ffi::fmi2ValueReference, nKnown: usize, dvKnown: *const $crate::ffi::fmi2Real, dvUnknown: *mut $crate::ffi::fmi2Real) -> $crate::ffi::fmi2Status;
            // Model Exchange functions
            fmi2EnterEventMode(c: $crate::ffi::fmi2Component) -> $crate::ffi::fmi2Status;
            fmi2NewDiscreteStates(c: $crate::ffi::fmi2Component, fmi2eventInfo: *mut $crate::ffi::fmi2EventInfo) -> $crate::ffi::fmi2Status;
            fmi2EnterContinuousTimeMode(c: $crate::ffi::fmi2Component) -> $crate::ffi::fmi2Status;
            fmi2CompletedIntegratorStep(c: $crate::ffi::fmi2Component, noSetFMUStatePriorToCurrentPoint: $crate::ffi::fmi2Boolean, enterEventMode: *mut $crate::ffi::fmi2Boolean, terminateSimulation: *mut $crate::ffi::fmi2Boolean) -> $crate::ffi::fmi2Status;
            fmi2SetTime(c: $crate::ffi::fmi2Component, time: $crate::ffi::fmi2Real) -> $crate::ffi::fmi2Status;
            fmi2SetContinuousStates(c: $crate::ffi::fmi2Component, x: *const $crate::ffi::fmi2Real, nx: usize) -> $crate::ffi::fmi2Status;
            fmi2GetDerivatives(c: $crate::ffi::fmi2Component, derivatives: *mut $crate::ffi::fmi2Real, nx: usize) -> $crate::ffi::fmi2Status;
            fmi2GetEventIndicators(c: $crate::ffi::fmi2Component, eventIndicators: *mut $crate::ffi::fmi2Real, ni: usize) -> $crate::ffi::fmi2Status;
            fmi2GetContinuousStates(c: $crate::ffi::fmi2Component, x: *mut $crate::ffi::fmi2Real, nx: usize) -> $crate::ffi::fmi2Status;
            fmi2GetNominalsOfContinuousStates(c: $crate::ffi::fmi2Component, x_nominal: *mut $crate::ffi::fmi2Real, nx: usize) -> $crate::ffi::fmi2Status;
            // Co-Simulation functions
            fmi2SetRealInputDerivatives(c: $crate::ffi::fmi2Component, vr: *const $crate::ffi::fmi2ValueReference, nvr: usize, order: *const $crate::ffi::fmi2Integer, value: *const $crate::ffi::fmi2Real) -> $crate::ffi::fmi2Status;
            fmi2GetRealOutputDerivatives(c: $crate::ffi::fmi2Component, vr: *const $crate::ffi::fmi2ValueReference, nvr: usize, order: *const $crate::ffi::fmi2Integer, value: *mut $crate::ffi::fmi2Real) -> $crate::ffi::fmi2Status;
            fmi2DoStep(c: $crate::ffi::fmi2Component, currentCommunicationPoint: $crate::ffi::fmi2Real, communicationStepSize: $crate::ffi::fmi2Real, noSetFMUStatePriorToCurrentPoint: $crate::ffi::fmi2Boolean) -> $crate::ffi::fmi2Status;
            fmi2CancelStep(c: $crate::ffi::fmi2Component) -> $crate::ffi::fmi2Status;
            fmi2GetStatus(c: $crate::ffi::fmi2Component, s: $crate::ffi::fmi2StatusKind, value: *mut $crate::ffi::fmi2Status) -> $crate::ffi::fmi2Status;
            fmi2GetRealStatus(c: $crate::ffi::fmi2Component, s: $crate::ffi::fmi2StatusKind, value: *mut $crate::ffi::fmi2Real) -> $crate::ffi::fmi2Status;
            fmi2GetIntegerStatus(c: $crate::ffi::fmi2Component, s: $crate::ffi::fmi2StatusKind, value: *mut $crate::ffi::fmi2Integer) -> $crate::ffi::fmi2Status;
            fmi2GetBooleanStatus(c: $crate::ffi::fmi2Component, s: $crate::ffi::fmi2StatusKind, value: *mut $crate::ffi::fmi2Boolean) -> $crate::ffi::fmi2Status;
            fmi2GetStringStatus(c: $crate::ffi::fmi2Component, s: $crate::ffi::fmi2StatusKind, value: *mut $crate::ffi::fmi2String) -> $crate::ffi::fmi2Status;
        }
    };
}
