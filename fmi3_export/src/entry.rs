//! The FMI 3.0 functions, generic over the model. [`crate::export_fmi3`] exports one
//! `extern "C"` wrapper per function that calls the function of the same name here.
//!
//! # Safety
//! Every function expects the arguments the FMI 3.0 standard prescribes (valid pointers of the
//! given lengths or NULL where a length is 0). Within that contract they are sound: NULL,
//! misaligned and oversized arguments, unknown instance or state pointers (best effort, by a
//! magic header), wrong call sequences and panics are reported as errors, never UB or unwinding.
#![allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]

use std::path::{Path, PathBuf};
use std::ptr;

use fmu_model::call::{check_build_id, instantiate_model, model_interface};
use fmu_model::{LogCategory, Model};

use fmi_export_common::contain_unwind;
use fmi_export_common::live::{into_pointer, LiveTag};
use fmi_export_common::pointers::{out, slice, slice_mut};
use fmi_export_common::text::c_str;

use crate::ffi::*;
use crate::instance::{
    api, error, Api, CallResult, Failure, Instance, LayerState, Logger, StepOutcome, INSTANCE_MAGIC,
};
use crate::model_description::{instantiation_token, interface_with_time, time_value_reference};

fmi_export_common::instance_entries! {
    instance: fmi3Instance, status: fmi3Status, error: fmi3Error, fatal: fmi3Fatal, free: fmi3FreeInstance,
}

/// Scalar variables only: one value per value reference.
fn check_counts(n_vr: usize, n_values: usize) -> Result<(), Failure> {
    if n_vr != n_values {
        return Err(error(format!(
            "nValues {n_values} differs from nValueReferences {n_vr} (every variable of this FMU is a scalar)"
        )));
    }
    Ok(())
}

/// fmi3GetVersion: `"3.0"`.
pub fn fmi3GetVersion<M: Model>() -> fmi3String {
    c"3.0".as_ptr().cast()
}

fmi_export_common::debug_logging_entry! {
    instance: fmi3Instance, status: fmi3Status, boolean: fmi3Boolean, string: fmi3String,
    name: fmi3SetDebugLogging,
}

/// Logs a refusal of an instantiation function through the callback it was given.
fn refuse_instantiation(
    callback: Option<fmi3LogMessageCallback>,
    environment: fmi3InstanceEnvironment,
    logging_on: bool,
    function: &str,
    message: &str,
) -> fmi3Instance {
    Logger::new(callback, environment, logging_on).log(
        LogCategory::Error,
        fmi3Error,
        &format!("{function}: {message}"),
    );
    ptr::null_mut()
}

/// fmi3InstantiateModelExchange: NULL (this FMU is Co-Simulation only).
pub unsafe fn fmi3InstantiateModelExchange<M: Model>(
    _instance_name: fmi3String,
    _token: fmi3String,
    _resource_path: fmi3String,
    _visible: fmi3Boolean,
    logging_on: fmi3Boolean,
    environment: fmi3InstanceEnvironment,
    log_message: Option<fmi3LogMessageCallback>,
) -> fmi3Instance {
    contain_unwind(ptr::null_mut(), || {
        refuse_instantiation(
            log_message,
            environment,
            logging_on,
            "fmi3InstantiateModelExchange",
            "Model Exchange is not supported: this FMU implements Co-Simulation only",
        )
    })
}

/// fmi3InstantiateScheduledExecution: NULL (this FMU is Co-Simulation only).
pub unsafe fn fmi3InstantiateScheduledExecution<M: Model>(
    _instance_name: fmi3String,
    _token: fmi3String,
    _resource_path: fmi3String,
    _visible: fmi3Boolean,
    logging_on: fmi3Boolean,
    environment: fmi3InstanceEnvironment,
    log_message: Option<fmi3LogMessageCallback>,
    _clock_update: Option<fmi3ClockUpdateCallback>,
    _lock: Option<fmi3LockPreemptionCallback>,
    _unlock: Option<fmi3UnlockPreemptionCallback>,
) -> fmi3Instance {
    contain_unwind(ptr::null_mut(), || {
        refuse_instantiation(
            log_message,
            environment,
            logging_on,
            "fmi3InstantiateScheduledExecution",
            "Scheduled Execution is not supported: this FMU implements Co-Simulation only",
        )
    })
}

/// fmi3InstantiateCoSimulation: checks the token and arguments, then creates the model.
pub unsafe fn fmi3InstantiateCoSimulation<M: Model>(
    instance_name: fmi3String,
    token: fmi3String,
    resource_path: fmi3String,
    _visible: fmi3Boolean,
    logging_on: fmi3Boolean,
    event_mode_used: fmi3Boolean,
    // A permission only: an FMU that never returns early (mightReturnEarlyFromDoStep=false)
    // needs nothing from it.
    _early_return_allowed: fmi3Boolean,
    required_intermediate: *const fmi3ValueReference,
    n_required_intermediate: usize,
    environment: fmi3InstanceEnvironment,
    log_message: Option<fmi3LogMessageCallback>,
    _intermediate_update: Option<fmi3IntermediateUpdateCallback>,
) -> fmi3Instance {
    let body = || -> fmi3Instance {
        let logger = Logger::new(log_message, environment, logging_on);
        let fail = |message: String| -> fmi3Instance {
            logger.log(LogCategory::Error, fmi3Error, &format!("fmi3InstantiateCoSimulation: {message}"));
            ptr::null_mut()
        };
        // SAFETY: FMI contract for every pointer argument.
        let name = unsafe { c_str(instance_name.cast()) }.unwrap_or("");
        // FMI 3.0 section 2.3.1: "must have at least one character that is not a white space".
        if name.trim().is_empty() {
            return fail(format!(
                "instanceName \"{}\" must be a UTF-8 string with a character that is not white space",
                name.escape_default()
            ));
        }
        if event_mode_used {
            return fail("eventModeUsed = true, but this FMU has no event mode (hasEventMode=false)".into());
        }
        if n_required_intermediate > 0 {
            // SAFETY: checked like every array; only the count matters here.
            if let Err(f) = unsafe {
                slice(required_intermediate, n_required_intermediate, "requiredIntermediateVariables")
            } {
                return fail(f.message);
            }
            return fail(format!(
                "{n_required_intermediate} required intermediate variables, but this FMU provides no intermediate update (providesIntermediateUpdate=false)"
            ));
        }
        let (iface, time_vr) = match model_interface::<M>() {
            Ok(model) => match interface_with_time(&model) {
                Ok(iface) => (iface, time_value_reference(&model)),
                Err(e) => return fail(format!("the model's variable table with `time` is invalid: {e}")),
            },
            Err(message) => return fail(message),
        };
        let own_token = instantiation_token(&iface);
        let given = unsafe { c_str(token.cast()) };
        if let Err(message) = check_build_id(given, &own_token, "instantiationToken", "token") {
            return fail(message);
        }
        // FMI 3.0 passes the resources folder as a native path, not a URI.
        let resource_dir = match unsafe { c_str(resource_path.cast()) } {
            Some(path) if !path.is_empty() => Some(PathBuf::from(path)),
            _ => None,
        };
        // FMI 3.0 section 2.3.1: an FMU that cannot work without its resources returns NULL.
        if M::needs_resources() && !resource_dir.as_deref().is_some_and(Path::is_dir) {
            return fail(match &resource_dir {
                None => format!(
                    "resourcePath is NULL or empty, but {} needs the files of its resources folder",
                    M::info().model_identifier
                ),
                Some(dir) => format!("resourcePath {} is not a folder", dir.display()),
            });
        }
        let model = match instantiate_model::<M>(resource_dir.as_deref()) {
            Ok(m) => m,
            Err(message) => return fail(message),
        };
        let inst = Instance {
            tag: LiveTag::new::<M>(INSTANCE_MAGIC),
            logger,
            iface,
            time_vr,
            token: own_token,
            resource_dir,
            model,
            layer: LayerState::initial(),
        };
        if inst.logger.enabled(LogCategory::Events) {
            inst.log(
                LogCategory::Events,
                fmi3OK,
                &format!(
                    "fmi3InstantiateCoSimulation: {} instantiated as \"{name}\"",
                    inst.iface.info().model_identifier
                ),
            );
        }
        into_pointer(inst)
    };
    contain_unwind(ptr::null_mut(), body)
}

/// fmi3EnterInitializationMode: stores tolerance, start and stop time.
pub unsafe fn fmi3EnterInitializationMode<M: Model>(
    c: fmi3Instance,
    tolerance_defined: fmi3Boolean,
    tolerance: fmi3Float64,
    start: fmi3Float64,
    stop_defined: fmi3Boolean,
    stop: fmi3Float64,
) -> fmi3Status {
    with::<M>(c, api::fmi3EnterInitializationMode, |inst| {
        inst.enter_initialization(tolerance_defined.then_some(tolerance), start, stop_defined.then_some(stop))
    })
}

fmi_export_common::forward_entries! {
    instance: fmi3Instance, status: fmi3Status;
    /// fmi3ExitInitializationMode: the model validates its parameters.
    fmi3ExitInitializationMode => exit_initialization;
    /// fmi3Terminate.
    fmi3Terminate => terminate;
    /// fmi3Reset: a fresh model, state Instantiated, logging settings kept.
    fmi3Reset => reset;
}

fmi_export_common::value_entries! {
    instance: fmi3Instance, status: fmi3Status, value_reference: fmi3ValueReference,
    labels: ("valueReferences", "values"), values: counted;
    /// fmi3GetFloat64.
    get fmi3GetFloat64(fmi3Float64 as fmi3Float64) => get_real;
    /// fmi3GetInt32.
    get fmi3GetInt32(fmi3Int32 as fmi3Int32) => get_integer;
    /// fmi3GetBoolean: written as bytes 0/1, which are valid `bool`s.
    get fmi3GetBoolean(fmi3Boolean as u8) => get_boolean;
    /// fmi3SetFloat64: checks causality rules and min/max first, then sets all.
    set fmi3SetFloat64(fmi3Float64 as fmi3Float64) => set_real;
    /// fmi3SetInt32: checks causality rules and min/max first, then sets all.
    set fmi3SetInt32(fmi3Int32 as fmi3Int32) => set_integer;
    /// fmi3SetBoolean: checks causality rules first, then sets all (read as bytes: any
    /// nonzero byte is true).
    set fmi3SetBoolean(fmi3Boolean as u8) => set_boolean;
}

macro_rules! foreign_getters {
    ($($name:ident($t:ty, $type_name:literal);)*) => {$(
        #[doc = concat!(stringify!($name), ": this FMU has no ", $type_name, " variables.")]
        pub unsafe fn $name<M: Model>(
            c: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            values: *mut $t,
            n_values: usize,
        ) -> fmi3Status {
            with::<M>(c, api::$name, |inst| {
                check_counts(nvr, n_values)?;
                // SAFETY: FMI contract: `nvr` elements each (checked, never written).
                let vrs = unsafe { slice(vr, nvr, "valueReferences")? };
                unsafe { slice_mut(values, nvr, "values")? };
                inst.foreign_type(vrs, $type_name)
            })
        }
    )*};
}

macro_rules! foreign_setters {
    ($($name:ident($t:ty, $type_name:literal);)*) => {$(
        #[doc = concat!(stringify!($name), ": this FMU has no ", $type_name, " variables.")]
        pub unsafe fn $name<M: Model>(
            c: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            values: *const $t,
            n_values: usize,
        ) -> fmi3Status {
            with::<M>(c, api::$name, |inst| {
                check_counts(nvr, n_values)?;
                // SAFETY: FMI contract: `nvr` elements each (checked, never read).
                let vrs = unsafe { slice(vr, nvr, "valueReferences")? };
                unsafe { slice(values, nvr, "values")? };
                inst.foreign_type(vrs, $type_name)
            })
        }
    )*};
}

foreign_getters! {
    fmi3GetFloat32(fmi3Float32, "Float32");
    fmi3GetInt8(fmi3Int8, "Int8");
    fmi3GetUInt8(fmi3UInt8, "UInt8");
    fmi3GetInt16(fmi3Int16, "Int16");
    fmi3GetUInt16(fmi3UInt16, "UInt16");
    fmi3GetUInt32(fmi3UInt32, "UInt32");
    fmi3GetInt64(fmi3Int64, "Int64");
    fmi3GetUInt64(fmi3UInt64, "UInt64");
    fmi3GetString(fmi3String, "String");
}

foreign_setters! {
    fmi3SetFloat32(fmi3Float32, "Float32");
    fmi3SetInt8(fmi3Int8, "Int8");
    fmi3SetUInt8(fmi3UInt8, "UInt8");
    fmi3SetInt16(fmi3Int16, "Int16");
    fmi3SetUInt16(fmi3UInt16, "UInt16");
    fmi3SetUInt32(fmi3UInt32, "UInt32");
    fmi3SetInt64(fmi3Int64, "Int64");
    fmi3SetUInt64(fmi3UInt64, "UInt64");
    fmi3SetString(fmi3String, "String");
}

/// fmi3GetBinary: this FMU has no Binary variables.
pub unsafe fn fmi3GetBinary<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    sizes: *mut usize,
    values: *mut fmi3Binary,
    n_values: usize,
) -> fmi3Status {
    with::<M>(c, api::fmi3GetBinary, |inst| {
        check_counts(nvr, n_values)?;
        // SAFETY: FMI contract: `nvr` elements each (checked, never written).
        let vrs = unsafe { slice(vr, nvr, "valueReferences")? };
        unsafe { (slice_mut(sizes, nvr, "valueSizes")?, slice_mut(values, nvr, "values")?) };
        inst.foreign_type(vrs, "Binary")
    })
}

/// fmi3SetBinary: this FMU has no Binary variables.
pub unsafe fn fmi3SetBinary<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    sizes: *const usize,
    values: *const fmi3Binary,
    n_values: usize,
) -> fmi3Status {
    with::<M>(c, api::fmi3SetBinary, |inst| {
        check_counts(nvr, n_values)?;
        // SAFETY: FMI contract: `nvr` elements each (checked, never read).
        let vrs = unsafe { slice(vr, nvr, "valueReferences")? };
        unsafe { (slice(sizes, nvr, "valueSizes")?, slice(values, nvr, "values")?) };
        inst.foreign_type(vrs, "Binary")
    })
}

/// fmi3GetClock: this FMU has no clocks.
pub unsafe fn fmi3GetClock<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    _values: *mut fmi3Clock,
) -> fmi3Status {
    with::<M>(c, api::fmi3GetClock, |inst| {
        // SAFETY: FMI contract: `nvr` value references.
        let vrs = unsafe { slice(vr, nvr, "valueReferences")? };
        inst.foreign_type(vrs, "Clock")
    })
}

/// fmi3SetClock: this FMU has no clocks.
pub unsafe fn fmi3SetClock<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    _values: *const fmi3Clock,
) -> fmi3Status {
    with::<M>(c, api::fmi3SetClock, |inst| {
        // SAFETY: FMI contract: `nvr` value references.
        let vrs = unsafe { slice(vr, nvr, "valueReferences")? };
        inst.foreign_type(vrs, "Clock")
    })
}

fmi_export_common::state_entries! {
    instance: fmi3Instance, state: fmi3FMUState, byte: fmi3Byte, status: fmi3Status, ok: fmi3OK,
    get: fmi3GetFMUState, set: fmi3SetFMUState, free: fmi3FreeFMUState,
    size: fmi3SerializedFMUStateSize, serialize: fmi3SerializeFMUState, deserialize: fmi3DeserializeFMUState,
}

/// fmi3GetOutputDerivatives: up to maxOutputDerivativeOrder.
pub unsafe fn fmi3GetOutputDerivatives<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    orders: *const fmi3Int32,
    values: *mut fmi3Float64,
    n_values: usize,
) -> fmi3Status {
    with::<M>(c, api::fmi3GetOutputDerivatives, |inst| {
        check_counts(nvr, n_values)?;
        // SAFETY: FMI contract: `nvr` elements each.
        let (vrs, orders, out) = unsafe {
            (
                slice(vr, nvr, "valueReferences")?,
                slice(orders, nvr, "orders")?,
                slice_mut(values, nvr, "values")?,
            )
        };
        inst.get_output_derivatives(vrs, orders, out)
    })
}

/// fmi3DoStep: synchronous; checks the communication point, step size and stop time, and
/// reports lastSuccessfulTime (earlyReturn and eventHandlingNeeded are always false).
pub unsafe fn fmi3DoStep<M: Model>(
    c: fmi3Instance,
    t: fmi3Float64,
    h: fmi3Float64,
    _no_set_prior: fmi3Boolean,
    event_handling_needed: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
    early_return: *mut fmi3Boolean,
    last_successful_time: *mut fmi3Float64,
) -> fmi3Status {
    with::<M>(c, api::fmi3DoStep, |inst| {
        // SAFETY: FMI contract: four writable out-parameters; checked before the step runs.
        let outs = unsafe {
            (
                out(event_handling_needed.cast::<u8>(), "eventHandlingNeeded")?,
                out(terminate_simulation.cast::<u8>(), "terminateSimulation")?,
                out(early_return.cast::<u8>(), "earlyReturn")?,
                out(last_successful_time, "lastSuccessfulTime")?,
            )
        };
        let mut outcome = StepOutcome::default();
        let result = inst.do_step(t, h, &mut outcome);
        *outs.0 = 0;
        *outs.1 = u8::from(outcome.terminate_simulation);
        *outs.2 = 0;
        *outs.3 = outcome.last_successful_time;
        result
    })
}

fmi_export_common::refused_entries! {
    instance: fmi3Instance, status: fmi3Status;
    fmi3EnterEventMode() => "this FMU has no event mode (hasEventMode=false)";
    fmi3GetNumberOfVariableDependencies(vr: fmi3ValueReference, n: *mut usize)
        => "variable dependencies are given only in modelDescription.xml (providesPerElementDependencies=false)";
    fmi3GetVariableDependencies(vr: fmi3ValueReference, a: *mut usize, b: *mut fmi3ValueReference, c: *mut usize, d: *mut fmi3DependencyKind, n: usize)
        => "variable dependencies are given only in modelDescription.xml (providesPerElementDependencies=false)";
    fmi3GetDirectionalDerivative(a: *const fmi3ValueReference, b: usize, c: *const fmi3ValueReference, d: usize, e: *const fmi3Float64, f: usize, g: *mut fmi3Float64, h: usize)
        => "not supported by this FMU (providesDirectionalDerivatives=false)";
    fmi3GetAdjointDerivative(a: *const fmi3ValueReference, b: usize, c: *const fmi3ValueReference, d: usize, e: *const fmi3Float64, f: usize, g: *mut fmi3Float64, h: usize)
        => "not supported by this FMU (providesAdjointDerivatives=false)";
    fmi3EnterConfigurationMode() => "this FMU has no structural parameters, so no configuration mode";
    fmi3ExitConfigurationMode() => "this FMU has no structural parameters, so no configuration mode";
    fmi3GetIntervalDecimal(a: *const fmi3ValueReference, b: usize, c: *mut fmi3Float64, d: *mut fmi3IntervalQualifier) => "this FMU has no clocks";
    fmi3GetIntervalFraction(a: *const fmi3ValueReference, b: usize, c: *mut fmi3UInt64, d: *mut fmi3UInt64, e: *mut fmi3IntervalQualifier) => "this FMU has no clocks";
    fmi3GetShiftDecimal(a: *const fmi3ValueReference, b: usize, c: *mut fmi3Float64) => "this FMU has no clocks";
    fmi3GetShiftFraction(a: *const fmi3ValueReference, b: usize, c: *mut fmi3UInt64, d: *mut fmi3UInt64) => "this FMU has no clocks";
    fmi3SetIntervalDecimal(a: *const fmi3ValueReference, b: usize, c: *const fmi3Float64) => "this FMU has no clocks";
    fmi3SetIntervalFraction(a: *const fmi3ValueReference, b: usize, c: *const fmi3UInt64, d: *const fmi3UInt64) => "this FMU has no clocks";
    fmi3SetShiftDecimal(a: *const fmi3ValueReference, b: usize, c: *const fmi3Float64) => "this FMU has no clocks";
    fmi3SetShiftFraction(a: *const fmi3ValueReference, b: usize, c: *const fmi3UInt64, d: *const fmi3UInt64) => "this FMU has no clocks";
    fmi3EvaluateDiscreteStates() => "not supported by this FMU (providesEvaluateDiscreteStates=false)";
    fmi3UpdateDiscreteStates(a: *mut fmi3Boolean, b: *mut fmi3Boolean, c: *mut fmi3Boolean, d: *mut fmi3Boolean, e: *mut fmi3Boolean, f: *mut fmi3Float64)
        => "this FMU has no event mode (hasEventMode=false)";
    fmi3EnterContinuousTimeMode() => "Model Exchange is not supported: this FMU implements Co-Simulation only";
    fmi3CompletedIntegratorStep(a: fmi3Boolean, b: *mut fmi3Boolean, c: *mut fmi3Boolean) => "Model Exchange is not supported: this FMU implements Co-Simulation only";
    fmi3SetTime(t: fmi3Float64) => "Model Exchange is not supported: this FMU implements Co-Simulation only";
    fmi3SetContinuousStates(x: *const fmi3Float64, n: usize) => "Model Exchange is not supported: this FMU implements Co-Simulation only";
    fmi3GetContinuousStateDerivatives(x: *mut fmi3Float64, n: usize) => "Model Exchange is not supported: this FMU implements Co-Simulation only";
    fmi3GetEventIndicators(x: *mut fmi3Float64, n: usize) => "Model Exchange is not supported: this FMU implements Co-Simulation only";
    fmi3GetContinuousStates(x: *mut fmi3Float64, n: usize) => "Model Exchange is not supported: this FMU implements Co-Simulation only";
    fmi3GetNominalsOfContinuousStates(x: *mut fmi3Float64, n: usize) => "Model Exchange is not supported: this FMU implements Co-Simulation only";
    fmi3GetNumberOfEventIndicators(n: *mut usize) => "Model Exchange is not supported: this FMU implements Co-Simulation only";
    fmi3GetNumberOfContinuousStates(n: *mut usize) => "Model Exchange is not supported: this FMU implements Co-Simulation only";
    fmi3EnterStepMode() => "Step Mode follows fmi3ExitInitializationMode directly: this FMU has no event mode (hasEventMode=false)";
    fmi3ActivateModelPartition(clock: fmi3ValueReference, t: fmi3Float64) => "Scheduled Execution is not supported: this FMU implements Co-Simulation only";
}
