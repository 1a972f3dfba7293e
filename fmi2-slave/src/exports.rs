//! The `extern "C"` FMI 2.0 common and co-simulation functions.
//!
//! Each export converts its C arguments with [`crate::ffi`] (NULL pointers become
//! fmi2Error) and delegates to [`Instance`] inside the panic boundary. The prototypes are
//! checked against the official headers' function types at the end of this file.
#![allow(non_snake_case, clippy::not_unsafe_ptr_arg_deref)]

use crate::instance::{Instance, Snapshot, Value};
use crate::serialize;
use crate::state::Call;
use crate::variables::Kind;
use crate::{ffi, Model, Status, VariableTable};
use fmi::fmi2::binding::*;
use std::ffi::c_char;

/// Refuses a call whose pointer argument is NULL.
fn null_argument<M: Model>(instance: &Instance<M>, call: Call, what: &str) -> Status {
    instance.refuse(call, format_args!("argument {what} is NULL"))
}

/// Refuses `call` when the state machine forbids it now, before any argument is looked at,
/// so that an illegal call is reported as one even when its arguments are wrong too (the
/// instance methods check the state again; this only decides which refusal is reported).
fn illegal<M: Model>(instance: &Instance<M>, call: Call) -> Option<Status> {
    if crate::state::allowed(call, instance.simulation().phase) {
        None
    } else {
        instance.check(call).err()
    }
}

/// `fmi2GetTypesPlatform`: "default".
pub fn fmi2GetTypesPlatform<M: Model>() -> *const c_char {
    c"default".as_ptr()
}

/// `fmi2GetVersion`: "2.0".
pub fn fmi2GetVersion<M: Model>() -> *const c_char {
    c"2.0".as_ptr()
}

/// `fmi2Instantiate`: NULL for a missing logger, an empty name, a model-exchange request, a
/// GUID that is not this FMU's, or unreadable start values. Start values are the model's
/// defaults, overridden by `resources/start_values.txt` when the FMU carries one.
pub fn fmi2Instantiate<M: Model>(
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    fmu_guid: fmi2String,
    fmu_resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    ffi::guard(std::ptr::null_mut(), || {
        #[cfg(feature = "fault-injection")]
        crate::fault::trip("fmi2Instantiate");
        let Some(logger) = ffi::logger_from(functions) else {
            return std::ptr::null_mut();
        };
        let name = ffi::c_str(instance_name).unwrap_or("");
        let mut instance = Instance::new(name, logger, logging_on != 0, M::new());
        let problem = if name.trim().is_empty() {
            Some("instanceName must contain a character that is not white space".to_string())
        } else if fmu_type != fmi2Type_fmi2CoSimulation {
            Some("this FMU supports Co-Simulation only".to_string())
        } else if ffi::c_str(fmu_guid) != Some(<M::Table as VariableTable>::GUID) {
            Some(format!(
                "fmuGUID {:?} does not match this FMU's {}",
                ffi::c_str(fmu_guid),
                <M::Table as VariableTable>::GUID
            ))
        } else {
            start_values(ffi::c_str(fmu_resource_location))
                .and_then(|text| match text {
                    Some(text) => instance.apply_start_values(&text),
                    None => Ok(()),
                })
                .err()
        };
        match problem {
            Some(msg) => {
                instance.log_error(format_args!("fmi2Instantiate refused: {msg}"));
                std::ptr::null_mut()
            }
            None => ffi::into_component(instance),
        }
    })
}

/// The text of `start_values.txt` in the resource folder given as a `file:` URI, if there is
/// one. A location that is absent or not a local file URI means no start values.
fn start_values(resource_location: Option<&str>) -> Result<Option<String>, String> {
    let Some(path) = resource_location.and_then(file_uri_path) else {
        return Ok(None);
    };
    let file = std::path::Path::new(&path).join("start_values.txt");
    match std::fs::read_to_string(&file) {
        Ok(text) => Ok(Some(text)),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(None),
        Err(e) => Err(format!("cannot read {}: {e}", file.display())),
    }
}

/// The local path of a `file:` URI (`file:///p`, `file:/p` or `file://localhost/p`), with
/// `%XX` escapes decoded.
fn file_uri_path(uri: &str) -> Option<String> {
    let rest = uri.strip_prefix("file:")?;
    let rest = rest
        .strip_prefix("//localhost")
        .or_else(|| rest.strip_prefix("//"))
        .unwrap_or(rest);
    let bytes = rest.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' && i + 2 < bytes.len() {
            let hex = std::str::from_utf8(&bytes[i + 1..i + 3]).ok()?;
            out.push(u8::from_str_radix(hex, 16).ok()?);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    String::from_utf8(out).ok()
}

/// `fmi2FreeInstance`: frees the instance and the FMU states it still owns; NULL is a no-op.
pub fn fmi2FreeInstance<M: Model>(c: fmi2Component) {
    ffi::guard((), || {
        #[cfg(feature = "fault-injection")]
        crate::fault::trip("fmi2FreeInstance");
        ffi::free_component::<M>(c)
    })
}

/// `fmi2SetDebugLogging`.
pub fn fmi2SetDebugLogging<M: Model>(
    c: fmi2Component,
    logging_on: fmi2Boolean,
    n_categories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    ffi::with_instance::<M>(c, "fmi2SetDebugLogging", |inst| {
        if let Some(refused) = illegal(inst, Call::SetDebugLogging) {
            return refused;
        }
        let Some(ptrs) = ffi::slice(categories, n_categories) else {
            return null_argument(inst, Call::SetDebugLogging, "categories");
        };
        let names: Option<Vec<&str>> = ptrs.iter().map(|&p| ffi::c_str(p)).collect();
        match names {
            Some(names) => inst.set_debug_logging(logging_on != 0, &names),
            None => null_argument(inst, Call::SetDebugLogging, "categories[i]"),
        }
    })
}

/// `fmi2SetupExperiment`: tolerance and stop time are accepted and not needed.
pub fn fmi2SetupExperiment<M: Model>(
    c: fmi2Component,
    _tolerance_defined: fmi2Boolean,
    _tolerance: fmi2Real,
    start_time: fmi2Real,
    _stop_time_defined: fmi2Boolean,
    _stop_time: fmi2Real,
) -> fmi2Status {
    ffi::with_instance::<M>(c, "fmi2SetupExperiment", |inst| {
        inst.setup_experiment(start_time)
    })
}

/// `fmi2EnterInitializationMode`.
pub fn fmi2EnterInitializationMode<M: Model>(c: fmi2Component) -> fmi2Status {
    ffi::with_instance::<M>(
        c,
        "fmi2EnterInitializationMode",
        Instance::<M>::enter_initialization_mode,
    )
}

/// `fmi2ExitInitializationMode`: designs the controller; refuses an invalid configuration.
pub fn fmi2ExitInitializationMode<M: Model>(c: fmi2Component) -> fmi2Status {
    ffi::with_instance::<M>(
        c,
        "fmi2ExitInitializationMode",
        Instance::<M>::exit_initialization_mode,
    )
}

/// `fmi2Terminate`.
pub fn fmi2Terminate<M: Model>(c: fmi2Component) -> fmi2Status {
    ffi::with_instance::<M>(c, "fmi2Terminate", Instance::<M>::terminate)
}

/// `fmi2Reset`: back to the freshly instantiated state.
pub fn fmi2Reset<M: Model>(c: fmi2Component) -> fmi2Status {
    ffi::with_instance::<M>(c, "fmi2Reset", Instance::<M>::reset)
}

fn real_of(v: Value) -> Option<fmi2Real> {
    match v {
        Value::Real(x) => Some(x),
        _ => None,
    }
}

fn integer_of(v: Value) -> Option<fmi2Integer> {
    match v {
        Value::Integer(x) => Some(x),
        _ => None,
    }
}

fn boolean_of(v: Value) -> Option<fmi2Boolean> {
    match v {
        Value::Boolean(x) => Some(fmi2Boolean::from(x)),
        _ => None,
    }
}

fn no_string(_: Value) -> Option<fmi2String> {
    None
}

fn is_real(k: Kind) -> bool {
    k == Kind::Real
}

fn is_boolean(k: Kind) -> bool {
    k == Kind::Boolean
}

fn is_string(k: Kind) -> bool {
    k == Kind::String
}

/// Shared body of the fmi2Get* exports.
fn get<M: Model, T>(
    call: Call,
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut T,
    accepts: impl Fn(Kind) -> bool + Copy,
    convert: impl Fn(Value) -> Option<T>,
) -> fmi2Status {
    ffi::with_instance::<M>(c, call.name(), |inst| {
        if let Some(refused) = illegal(inst, call) {
            return refused;
        }
        match (ffi::slice(vr, nvr), ffi::slice_mut(value, nvr)) {
            (Some(vrs), Some(out)) => inst.get(call, vrs, out, accepts, convert),
            _ => null_argument(inst, call, "vr or value"),
        }
    })
}

/// Shared body of the fmi2Set* exports.
fn set<M: Model, T: Copy>(
    call: Call,
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const T,
    accepts: impl Fn(Kind) -> bool + Copy,
    wrap: impl Fn(T) -> Value + Copy,
) -> fmi2Status {
    ffi::with_instance::<M>(c, call.name(), |inst| {
        if let Some(refused) = illegal(inst, call) {
            return refused;
        }
        match (ffi::slice(vr, nvr), ffi::slice(value, nvr)) {
            (Some(vrs), Some(values)) => inst.set(call, vrs, values, accepts, wrap),
            _ => null_argument(inst, call, "vr or value"),
        }
    })
}

/// `fmi2GetReal`.
pub fn fmi2GetReal<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    get::<M, _>(Call::GetReal, c, vr, nvr, value, is_real, real_of)
}

/// `fmi2GetInteger` (integers and enumerations).
pub fn fmi2GetInteger<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    get::<M, _>(
        Call::GetInteger,
        c,
        vr,
        nvr,
        value,
        Kind::is_integer,
        integer_of,
    )
}

/// `fmi2GetBoolean`.
pub fn fmi2GetBoolean<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    get::<M, _>(Call::GetBoolean, c, vr, nvr, value, is_boolean, boolean_of)
}

/// `fmi2GetString`: the FMU has no string variables, so any value reference is refused.
pub fn fmi2GetString<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    get::<M, _>(Call::GetString, c, vr, nvr, value, is_string, no_string)
}

/// `fmi2SetReal`: inputs, and parameters where FMI allows; non-finite values are refused.
pub fn fmi2SetReal<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    set::<M, _>(Call::SetReal, c, vr, nvr, value, is_real, Value::Real)
}

/// `fmi2SetInteger` (integers and enumerations).
pub fn fmi2SetInteger<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    set::<M, _>(
        Call::SetInteger,
        c,
        vr,
        nvr,
        value,
        Kind::is_integer,
        Value::Integer,
    )
}

/// `fmi2SetBoolean`.
pub fn fmi2SetBoolean<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    set::<M, _>(Call::SetBoolean, c, vr, nvr, value, is_boolean, |b| {
        Value::Boolean(b != 0)
    })
}

/// `fmi2SetString`: the FMU has no string variables, so any value reference is refused.
pub fn fmi2SetString<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    set::<M, _>(Call::SetString, c, vr, nvr, value, is_string, |_| {
        Value::Boolean(false)
    })
}

/// `fmi2GetFMUstate`: a new state when `*state` is NULL, else overwrites that state (which
/// must be one this instance handed out).
pub fn fmi2GetFMUstate<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    ffi::with_instance::<M>(c, "fmi2GetFMUstate", |inst| {
        if let Some(refused) = illegal(inst, Call::GetFmuState) {
            return refused;
        }
        let Some(slot) = ffi::slice_mut(state, 1) else {
            return null_argument(inst, Call::GetFmuState, "FMUstate");
        };
        let existing = slot[0];
        let into = if existing.is_null() {
            None
        } else {
            match ffi::snapshot_mut(inst, existing) {
                Some(s) => Some(s),
                None => {
                    return inst.refuse(
                        Call::GetFmuState,
                        format_args!("*FMUstate is not a state of this instance"),
                    )
                }
            }
        };
        match inst.get_fmu_state(into) {
            Ok(Some(snapshot)) => {
                slot[0] = ffi::into_snapshot(inst, snapshot);
                Status::Ok
            }
            Ok(None) => Status::Ok,
            Err(s) => s,
        }
    })
}

/// `fmi2SetFMUstate`: restores a state of this instance; anything else is refused.
pub fn fmi2SetFMUstate<M: Model>(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    ffi::with_instance::<M>(c, "fmi2SetFMUstate", |inst| {
        if let Some(refused) = illegal(inst, Call::SetFmuState) {
            return refused;
        }
        match ffi::snapshot_mut(inst, state) {
            Some(snapshot) => {
                let snapshot: Snapshot<M> = snapshot.clone();
                inst.set_fmu_state(&snapshot)
            }
            None => inst.refuse(
                Call::SetFmuState,
                format_args!("FMUstate is not a state of this instance"),
            ),
        }
    })
}

/// `fmi2FreeFMUstate`: frees a state of this instance and sets `*state` to NULL; a NULL
/// `*state` is a no-op.
pub fn fmi2FreeFMUstate<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    ffi::with_instance::<M>(c, "fmi2FreeFMUstate", |inst| {
        if let Err(s) = inst.check(Call::FreeFmuState) {
            return s;
        }
        let Some(slot) = ffi::slice_mut(state, 1) else {
            return null_argument(inst, Call::FreeFmuState, "FMUstate");
        };
        if slot[0].is_null() {
            return Status::Ok;
        }
        if ffi::free_snapshot(inst, slot[0]) {
            slot[0] = std::ptr::null_mut();
            Status::Ok
        } else {
            inst.refuse(
                Call::FreeFmuState,
                format_args!("*FMUstate is not a state of this instance"),
            )
        }
    })
}

/// `fmi2SerializedFMUstateSize`.
pub fn fmi2SerializedFMUstateSize<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    ffi::with_instance::<M>(c, "fmi2SerializedFMUstateSize", |inst| {
        if let Err(s) = inst.check(Call::SerializedFmuStateSize) {
            return s;
        }
        let Some(snapshot) = ffi::snapshot_mut(inst, state) else {
            return inst.refuse(
                Call::SerializedFmuStateSize,
                format_args!("FMUstate is not a state of this instance"),
            );
        };
        if ffi::write(size, serialize::encode(&snapshot.0).len()) {
            Status::Ok
        } else {
            null_argument(inst, Call::SerializedFmuStateSize, "size")
        }
    })
}

/// `fmi2SerializeFMUstate`: `size` must be at least fmi2SerializedFMUstateSize.
pub fn fmi2SerializeFMUstate<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    bytes: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    ffi::with_instance::<M>(c, "fmi2SerializeFMUstate", |inst| {
        if let Err(s) = inst.check(Call::SerializeFmuState) {
            return s;
        }
        let Some(snapshot) = ffi::snapshot_mut(inst, state) else {
            return inst.refuse(
                Call::SerializeFmuState,
                format_args!("FMUstate is not a state of this instance"),
            );
        };
        let encoded = serialize::encode(&snapshot.0);
        if size < encoded.len() {
            return inst.refuse(
                Call::SerializeFmuState,
                format_args!(
                    "buffer of {size} bytes is smaller than the state's {} bytes",
                    encoded.len()
                ),
            );
        }
        let Some(out) = ffi::slice_mut(bytes.cast::<u8>(), encoded.len()) else {
            return null_argument(inst, Call::SerializeFmuState, "serializedState");
        };
        out.copy_from_slice(&encoded);
        Status::Ok
    })
}

/// `fmi2DeSerializeFMUstate`: checks the bytes completely before making a new state.
pub fn fmi2DeSerializeFMUstate<M: Model>(
    c: fmi2Component,
    bytes: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    ffi::with_instance::<M>(c, "fmi2DeSerializeFMUstate", |inst| {
        if let Err(s) = inst.check(Call::DeSerializeFmuState) {
            return s;
        }
        let (Some(input), Some(slot)) = (
            ffi::slice(bytes.cast::<u8>(), size),
            ffi::slice_mut(state, 1),
        ) else {
            return null_argument(
                inst,
                Call::DeSerializeFmuState,
                "serializedState or FMUstate",
            );
        };
        match serialize::decode::<M>(input) {
            Ok(sim) => {
                let existing = slot[0];
                if !existing.is_null() {
                    if let Some(s) = ffi::snapshot_mut(inst, existing) {
                        s.0 = sim;
                        return Status::Ok;
                    }
                }
                slot[0] = ffi::into_snapshot(inst, Snapshot(sim));
                Status::Ok
            }
            Err(msg) => inst.refuse(Call::DeSerializeFmuState, format_args!("{msg}")),
        }
    })
}

/// Refuses a function this FMU does not provide (after the state-machine check).
fn unsupported<M: Model>(c: fmi2Component, call: Call, why: &'static str) -> fmi2Status {
    ffi::with_instance::<M>(c, call.name(), |inst| match inst.check(call) {
        Err(s) => s,
        Ok(()) => inst.refuse(call, format_args!("not supported: {why}")),
    })
}

/// `fmi2GetDirectionalDerivative`: not provided (providesDirectionalDerivative = false).
pub fn fmi2GetDirectionalDerivative<M: Model>(
    c: fmi2Component,
    _v_unknown: *const fmi2ValueReference,
    _n_unknown: usize,
    _v_known: *const fmi2ValueReference,
    _n_known: usize,
    _dv_known: *const fmi2Real,
    _dv_unknown: *mut fmi2Real,
) -> fmi2Status {
    unsupported::<M>(
        c,
        Call::GetDirectionalDerivative,
        "providesDirectionalDerivative is false",
    )
}

/// `fmi2SetRealInputDerivatives`: not provided (canInterpolateInputs = false).
pub fn fmi2SetRealInputDerivatives<M: Model>(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *const fmi2Real,
) -> fmi2Status {
    unsupported::<M>(
        c,
        Call::SetRealInputDerivatives,
        "canInterpolateInputs is false",
    )
}

/// `fmi2GetRealOutputDerivatives`: not provided (maxOutputDerivativeOrder = 0).
pub fn fmi2GetRealOutputDerivatives<M: Model>(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *mut fmi2Real,
) -> fmi2Status {
    unsupported::<M>(
        c,
        Call::GetRealOutputDerivatives,
        "maxOutputDerivativeOrder is 0",
    )
}

/// `fmi2DoStep`: every controller sample in `[t, t + h)`.
pub fn fmi2DoStep<M: Model>(
    c: fmi2Component,
    t: fmi2Real,
    h: fmi2Real,
    _no_set_prior: fmi2Boolean,
) -> fmi2Status {
    ffi::with_instance::<M>(c, "fmi2DoStep", |inst| inst.do_step(t, h))
}

/// `fmi2CancelStep`: steps are never asynchronous, so there is nothing to cancel.
pub fn fmi2CancelStep<M: Model>(c: fmi2Component) -> fmi2Status {
    unsupported::<M>(c, Call::CancelStep, "steps are never asynchronous")
}

/// `fmi2GetStatus`: no asynchronous step exists, so no status kind is available.
pub fn fmi2GetStatus<M: Model>(
    c: fmi2Component,
    _kind: fmi2StatusKind,
    _value: *mut fmi2Status,
) -> fmi2Status {
    unsupported::<M>(c, Call::GetStatus, "fmi2DoStep never returns fmi2Pending")
}

/// `fmi2GetRealStatus`: `fmi2LastSuccessfulTime` is the current communication point.
pub fn fmi2GetRealStatus<M: Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    ffi::with_instance::<M>(c, "fmi2GetRealStatus", |inst| {
        let time = match inst.last_successful_time(Call::GetRealStatus) {
            Ok(t) => t,
            Err(s) => return s,
        };
        if kind != fmi2StatusKind_fmi2LastSuccessfulTime {
            return inst.refuse(
                Call::GetRealStatus,
                format_args!("fmi2GetRealStatus supports fmi2LastSuccessfulTime only"),
            );
        }
        if ffi::write(value, time) {
            Status::Ok
        } else {
            null_argument(inst, Call::GetRealStatus, "value")
        }
    })
}

/// `fmi2GetIntegerStatus`: no integer status kind exists in FMI 2.0.
pub fn fmi2GetIntegerStatus<M: Model>(
    c: fmi2Component,
    _kind: fmi2StatusKind,
    _value: *mut fmi2Integer,
) -> fmi2Status {
    unsupported::<M>(
        c,
        Call::GetIntegerStatus,
        "FMI 2.0 defines no integer status",
    )
}

/// `fmi2GetBooleanStatus`: `fmi2Terminated` is always false (the controller never asks to
/// stop).
pub fn fmi2GetBooleanStatus<M: Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    ffi::with_instance::<M>(c, "fmi2GetBooleanStatus", |inst| {
        if let Err(s) = inst.last_successful_time(Call::GetBooleanStatus) {
            return s;
        }
        if kind != fmi2StatusKind_fmi2Terminated {
            return inst.refuse(
                Call::GetBooleanStatus,
                format_args!("fmi2GetBooleanStatus supports fmi2Terminated only"),
            );
        }
        if ffi::write(value, fmi2False as fmi2Boolean) {
            Status::Ok
        } else {
            null_argument(inst, Call::GetBooleanStatus, "value")
        }
    })
}

/// `fmi2GetStringStatus`: fmi2PendingStatus never applies (no asynchronous step).
pub fn fmi2GetStringStatus<M: Model>(
    c: fmi2Component,
    _kind: fmi2StatusKind,
    _value: *mut fmi2String,
) -> fmi2Status {
    unsupported::<M>(
        c,
        Call::GetStringStatus,
        "fmi2DoStep never returns fmi2Pending",
    )
}
