//! The FMI 2.0 functions, generic over the model. [`crate::export_fmi2`] exports one
//! `extern "C"` wrapper per function that calls the function of the same name here.
//!
//! # Safety
//! Every function expects the arguments the FMI 2.0 standard prescribes (valid pointers of the
//! given lengths or NULL where a length is 0). Within that contract they are sound: NULL,
//! misaligned and oversized arguments, unknown instance or state pointers (best effort, by a
//! magic header), wrong call sequences and panics are reported as errors, never UB or unwinding.
#![allow(non_snake_case, clippy::missing_safety_doc)]

use std::ptr;

use fmu_model::call::{check_build_id, instantiate_model, model_interface};
use fmu_model::{LogCategory, Model};

use fmi_export_common::contain_unwind;
use fmi_export_common::live::{into_pointer, LiveTag};
use fmi_export_common::pointers::{out, slice, slice_mut};
use fmi_export_common::text::{c_str, c_text};

use crate::ffi::*;
use crate::instance::{
    api, error, Api, CallResult, Instance, LayerState, Logger, StatusAnswer, INSTANCE_MAGIC,
};
use crate::uri::file_uri_to_path;

fmi_export_common::instance_entries! {
    instance: fmi2Component, status: fmi2Status, error: fmi2Error, fatal: fmi2Fatal, free: fmi2FreeInstance,
}

/// fmi2GetTypesPlatform: `"default"`.
pub fn fmi2GetTypesPlatform<M: Model>() -> fmi2String {
    c"default".as_ptr()
}

/// fmi2GetVersion: `"2.0"`.
pub fn fmi2GetVersion<M: Model>() -> fmi2String {
    c"2.0".as_ptr()
}

fmi_export_common::debug_logging_entry! {
    instance: fmi2Component, status: fmi2Status, boolean: fmi2Boolean, string: fmi2String,
    name: fmi2SetDebugLogging,
}

/// fmi2Instantiate: checks type, GUID and arguments, then creates the model.
pub unsafe fn fmi2Instantiate<M: Model>(
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    guid: fmi2String,
    resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    let body = || -> fmi2Component {
        // SAFETY: FMI contract for every pointer argument.
        let Ok(functions) = (unsafe { out(functions.cast_mut(), "functions") }) else {
            return ptr::null_mut(); // no logger to report to
        };
        let logger = Logger::new(functions, logging_on != fmi2False);
        let name = unsafe { c_str(instance_name) }.unwrap_or("");
        let name_c = c_text(name);
        let fail = |message: String| -> fmi2Component {
            logger.log(
                name_c.as_ptr(),
                LogCategory::Error,
                fmi2Error,
                &format!("fmi2Instantiate: {message}"),
            );
            ptr::null_mut()
        };
        if name.is_empty() {
            return fail("instanceName must be a non-empty UTF-8 string".into());
        }
        if fmu_type != fmi2CoSimulation {
            return fail(format!(
                "fmuType {} is not supported: this FMU implements Co-Simulation (fmi2CoSimulation = 1) only",
                fmu_type.0
            ));
        }
        let iface = match model_interface::<M>() {
            Ok(iface) => iface,
            Err(message) => return fail(message),
        };
        let own_guid = crate::model_description::guid(&iface);
        if let Err(message) = check_build_id(unsafe { c_str(guid) }, &own_guid, "fmuGUID", "GUID") {
            return fail(message);
        }
        let resource_dir = match unsafe { c_str(resource_location) } {
            None => None,
            Some(uri) => {
                let path = file_uri_to_path(uri);
                if path.is_none() {
                    logger.log(
                        name_c.as_ptr(),
                        LogCategory::Warning,
                        fmi2Warning,
                        &format!("fmi2Instantiate: fmuResourceLocation \"{uri}\" is not a local file URI; no resources"),
                    );
                }
                path
            }
        };
        let model = match instantiate_model::<M>(resource_dir.as_deref()) {
            Ok(m) => m,
            Err(message) => return fail(message),
        };
        let inst = Instance {
            tag: LiveTag::new::<M>(INSTANCE_MAGIC),
            name: name_c.clone(),
            logger,
            iface,
            guid: own_guid,
            resource_dir,
            model,
            layer: LayerState::initial(),
        };
        if inst.logger.enabled(LogCategory::Events) {
            inst.log(
                LogCategory::Events,
                fmi2OK,
                &format!("fmi2Instantiate: {} instantiated", inst.iface.info().model_identifier),
            );
        }
        into_pointer(inst)
    };
    contain_unwind(ptr::null_mut(), body)
}

/// fmi2SetupExperiment: stores tolerance, start and stop time.
pub unsafe fn fmi2SetupExperiment<M: Model>(
    c: fmi2Component,
    tolerance_defined: fmi2Boolean,
    tolerance: fmi2Real,
    start: fmi2Real,
    stop_defined: fmi2Boolean,
    stop: fmi2Real,
) -> fmi2Status {
    with::<M>(c, api::fmi2SetupExperiment, |inst| {
        let tol = (tolerance_defined != fmi2False).then_some(tolerance);
        let stop = (stop_defined != fmi2False).then_some(stop);
        inst.setup_experiment(tol, start, stop)
    })
}

fmi_export_common::forward_entries! {
    instance: fmi2Component, status: fmi2Status;
    /// fmi2EnterInitializationMode.
    fmi2EnterInitializationMode => enter_initialization;
    /// fmi2ExitInitializationMode: the model validates its parameters.
    fmi2ExitInitializationMode => exit_initialization;
    /// fmi2Terminate.
    fmi2Terminate => terminate;
    /// fmi2Reset: a fresh model, state instantiated, logging settings kept.
    fmi2Reset => reset;
}

fmi_export_common::value_entries! {
    instance: fmi2Component, status: fmi2Status, value_reference: fmi2ValueReference,
    labels: ("vr[]", "value[]"), values: uncounted;
    /// fmi2GetReal.
    get fmi2GetReal(fmi2Real as fmi2Real) => get_real;
    /// fmi2GetInteger.
    get fmi2GetInteger(fmi2Integer as fmi2Integer) => get_integer;
    /// fmi2GetBoolean.
    get fmi2GetBoolean(fmi2Boolean as fmi2Boolean) => get_boolean;
    /// fmi2SetReal: checks causality rules and min/max first, then sets all.
    set fmi2SetReal(fmi2Real as fmi2Real) => set_real;
    /// fmi2SetInteger: checks causality rules and min/max first, then sets all.
    set fmi2SetInteger(fmi2Integer as fmi2Integer) => set_integer;
    /// fmi2SetBoolean: checks causality rules first, then sets all.
    set fmi2SetBoolean(fmi2Boolean as fmi2Boolean) => set_boolean;
}

/// fmi2GetString: there are no String variables.
pub unsafe fn fmi2GetString<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    with::<M>(c, api::fmi2GetString, |inst| {
        // SAFETY: FMI contract.
        let vrs = unsafe { slice(vr, nvr, "vr[]")? };
        unsafe { slice_mut(value, nvr, "value[]")? };
        inst.string_access(vrs)
    })
}

/// fmi2SetString: there are no String variables.
pub unsafe fn fmi2SetString<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    with::<M>(c, api::fmi2SetString, |inst| {
        // SAFETY: FMI contract.
        let vrs = unsafe { slice(vr, nvr, "vr[]")? };
        unsafe { slice(value, nvr, "value[]")? };
        inst.string_access(vrs)
    })
}

fmi_export_common::state_entries! {
    instance: fmi2Component, state: fmi2FMUstate, byte: fmi2Byte, status: fmi2Status, ok: fmi2OK,
    get: fmi2GetFMUstate, set: fmi2SetFMUstate, free: fmi2FreeFMUstate,
    size: fmi2SerializedFMUstateSize, serialize: fmi2SerializeFMUstate, deserialize: fmi2DeSerializeFMUstate,
}

/// fmi2GetDirectionalDerivative: not provided (providesDirectionalDerivative=false).
pub unsafe fn fmi2GetDirectionalDerivative<M: Model>(
    c: fmi2Component,
    _unknowns: *const fmi2ValueReference,
    _n_unknown: usize,
    _knowns: *const fmi2ValueReference,
    _n_known: usize,
    _dv_known: *const fmi2Real,
    _dv_unknown: *mut fmi2Real,
) -> fmi2Status {
    with::<M>(c, api::fmi2GetDirectionalDerivative, |_| {
        Err(error("not supported by this FMU (providesDirectionalDerivative=false)"))
    })
}

/// fmi2SetRealInputDerivatives: forwarded to the model if canInterpolateInputs.
pub unsafe fn fmi2SetRealInputDerivatives<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *const fmi2Real,
) -> fmi2Status {
    with::<M>(c, api::fmi2SetRealInputDerivatives, |inst| {
        // SAFETY: FMI contract: `nvr` elements each.
        let (vrs, orders, values) = unsafe {
            (slice(vr, nvr, "vr[]")?, slice(order, nvr, "order[]")?, slice(value, nvr, "value[]")?)
        };
        inst.set_input_derivatives(vrs, orders, values)
    })
}

/// fmi2GetRealOutputDerivatives: up to maxOutputDerivativeOrder.
pub unsafe fn fmi2GetRealOutputDerivatives<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *mut fmi2Real,
) -> fmi2Status {
    with::<M>(c, api::fmi2GetRealOutputDerivatives, |inst| {
        // SAFETY: FMI contract: `nvr` elements each.
        let (vrs, orders, out) = unsafe {
            (slice(vr, nvr, "vr[]")?, slice(order, nvr, "order[]")?, slice_mut(value, nvr, "value[]")?)
        };
        inst.get_output_derivatives(vrs, orders, out)
    })
}

/// fmi2DoStep: synchronous; checks the communication point, step size and stop time.
pub unsafe fn fmi2DoStep<M: Model>(
    c: fmi2Component,
    t: fmi2Real,
    h: fmi2Real,
    _no_set_prior: fmi2Boolean,
) -> fmi2Status {
    with::<M>(c, api::fmi2DoStep, |inst| inst.do_step(t, h))
}

/// fmi2CancelStep: there is never an asynchronous step to cancel.
pub unsafe fn fmi2CancelStep<M: Model>(c: fmi2Component) -> fmi2Status {
    with::<M>(c, api::fmi2CancelStep, |_| {
        Err(error(
            "fmi2DoStep never returns fmi2Pending here (canRunAsynchronuously=false): there is no step to cancel",
        ))
    })
}

fn status_call<M: Model, T>(
    c: fmi2Component,
    a: Api,
    kind: fmi2StatusKind,
    value: *mut T,
    pick: impl FnOnce(StatusAnswer) -> Option<T>,
) -> fmi2Status {
    with::<M>(c, a, |inst| {
        // SAFETY: FMI contract: one writable element.
        let slot = unsafe { out(value, "value")? };
        match pick(inst.status_query(a, kind)?) {
            Some(v) => {
                *slot = v;
                Ok(fmi2OK)
            }
            None => Ok(fmi2Discard),
        }
    })
}

/// fmi2GetStatus: fmi2DoStepStatus gives the status of the last fmi2DoStep.
pub unsafe fn fmi2GetStatus<M: Model>(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Status,
) -> fmi2Status {
    status_call::<M, _>(c, api::fmi2GetStatus, s, value, |a| match a {
        StatusAnswer::Status(st) => Some(st),
        _ => None,
    })
}

/// fmi2GetRealStatus: fmi2LastSuccessfulTime.
pub unsafe fn fmi2GetRealStatus<M: Model>(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    status_call::<M, _>(c, api::fmi2GetRealStatus, s, value, |a| match a {
        StatusAnswer::Real(t) => Some(t),
        _ => None,
    })
}

/// fmi2GetIntegerStatus: no Integer status exists (fmi2Discard).
pub unsafe fn fmi2GetIntegerStatus<M: Model>(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Integer,
) -> fmi2Status {
    status_call::<M, _>(c, api::fmi2GetIntegerStatus, s, value, |_| None)
}

/// fmi2GetBooleanStatus: fmi2Terminated (the model asked to stop).
pub unsafe fn fmi2GetBooleanStatus<M: Model>(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    status_call::<M, _>(c, api::fmi2GetBooleanStatus, s, value, |a| match a {
        StatusAnswer::Boolean(b) => Some(if b { fmi2True } else { fmi2False }),
        _ => None,
    })
}

/// fmi2GetStringStatus: no asynchronous step, so no pending status (fmi2Discard).
pub unsafe fn fmi2GetStringStatus<M: Model>(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2String,
) -> fmi2Status {
    status_call::<M, _>(c, api::fmi2GetStringStatus, s, value, |_| None)
}

fmi_export_common::refused_entries! {
    instance: fmi2Component, status: fmi2Status;
    fmi2EnterEventMode() => "Model Exchange is not supported: this FMU implements Co-Simulation only";
    fmi2NewDiscreteStates(info: *mut fmi2EventInfo) => "Model Exchange is not supported: this FMU implements Co-Simulation only";
    fmi2EnterContinuousTimeMode() => "Model Exchange is not supported: this FMU implements Co-Simulation only";
    fmi2CompletedIntegratorStep(no_set: fmi2Boolean, enter_event_mode: *mut fmi2Boolean, terminate: *mut fmi2Boolean) => "Model Exchange is not supported: this FMU implements Co-Simulation only";
    fmi2SetTime(time: fmi2Real) => "Model Exchange is not supported: this FMU implements Co-Simulation only";
    fmi2SetContinuousStates(x: *const fmi2Real, nx: usize) => "Model Exchange is not supported: this FMU implements Co-Simulation only";
    fmi2GetDerivatives(dx: *mut fmi2Real, nx: usize) => "Model Exchange is not supported: this FMU implements Co-Simulation only";
    fmi2GetEventIndicators(z: *mut fmi2Real, nz: usize) => "Model Exchange is not supported: this FMU implements Co-Simulation only";
    fmi2GetContinuousStates(x: *mut fmi2Real, nx: usize) => "Model Exchange is not supported: this FMU implements Co-Simulation only";
    fmi2GetNominalsOfContinuousStates(x: *mut fmi2Real, nx: usize) => "Model Exchange is not supported: this FMU implements Co-Simulation only";
}
