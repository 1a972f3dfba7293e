//! The bodies of the FMI 3.0 functions, generic over the model; [`crate::export_fmi3!`]
//! writes the `#[no_mangle] unsafe extern "C"` wrappers that call them.
//!
//! Each body checks the instance handle and the FMI 3 state table
//! ([`crate::handle::with_handle`]), converts what FMI 3 does differently (arrays and
//! `nValues`, `fmi3Boolean`, enumerations as Int64, the independent variable `time`, the
//! out-arguments of fmi3DoStep) and calls the FMI 2 body of `fmi2_slave::exports` on the
//! instance's model, which does the rest as it does for FMI 2.
//!
//! # Safety
//!
//! Every function here is `unsafe`: it dereferences the pointers it is given. Each pointer
//! argument must be NULL or valid as the FMI 3.0 standard says for the function of that
//! name.
#![allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]

use crate::handle::{self, Handle};
use crate::state::{fmi3_name, fmi3_name_int64, Call, Fmi3State};
use crate::{Fmi3Model, Fmi3Table, Type, Variable};
use fmi::fmi3::binding::*;
use fmi2_slave::binding::{fmi2Boolean, fmi2FMUstate};
use fmi2_slave::exports as e2;
use fmi2_slave::{boundary, resources, Causality, Instance, Status};
use std::ffi::c_char;

/// The FMI 2 status as the safe layer's.
fn st(status: fmi2_slave::binding::fmi2Status) -> Status {
    Status::from_fmi2(status)
}

/// `fmi3GetVersion`: "3.0".
pub unsafe fn fmi3GetVersion<M: Fmi3Model>() -> *const c_char {
    c"3.0".as_ptr()
}

/// `fmi3InstantiateCoSimulation`: NULL for an empty name or an instantiationToken that is
/// not this FMU's, or unreadable start values (`resourcePath`/start_values.txt; a NULL
/// `resourcePath` means none). `eventModeUsed` is supported (the FMU has no events),
/// `earlyReturnAllowed` accepted (it never returns early); `intermediateUpdate` is never
/// called, so NULL is fine, and so is a NULL `logMessage`.
pub unsafe fn fmi3InstantiateCoSimulation<M: Fmi3Model>(
    instance_name: fmi3String,
    instantiation_token: fmi3String,
    resource_path: fmi3String,
    _visible: fmi3Boolean,
    logging_on: fmi3Boolean,
    event_mode_used: fmi3Boolean,
    _early_return_allowed: fmi3Boolean,
    _required_intermediate_variables: *const fmi3ValueReference,
    _n_required_intermediate_variables: usize,
    instance_environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
    _intermediate_update: fmi3IntermediateUpdateCallback,
) -> fmi3Instance {
    boundary::catch_panic(std::ptr::null_mut, || {
        #[cfg(feature = "fault-injection")]
        fmi2_slave::fault::trip("fmi3InstantiateCoSimulation");
        let logger = fmi2_slave::callback::LoggerCallback::fmi3(log_message, instance_environment);
        let name = boundary::c_str(instance_name).unwrap_or("");
        let mut instance =
            Instance::new(name, logger, logging_on, M::new()).with_call_names(fmi3_name);
        let problem = e2::instantiation_problem(
            &mut instance,
            name,
            ("instantiationToken", boundary::c_str(instantiation_token)),
            <M::Fmi3Table as Fmi3Table>::INSTANTIATION_TOKEN,
            || resources::start_values_in(boundary::c_str(resource_path)),
        );
        match problem {
            Some(msg) => {
                instance.log_error(format_args!("fmi3InstantiateCoSimulation refused: {msg}"));
                std::ptr::null_mut()
            }
            None => handle::into_instance(instance, event_mode_used),
        }
    })
}

/// An instantiation function of an interface this FMU does not have: NULL, with the reason
/// given to `log_message`.
unsafe fn refuse_instantiation<M: Fmi3Model>(
    function: &str,
    instance_name: fmi3String,
    instance_environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
) -> fmi3Instance {
    boundary::catch_panic(std::ptr::null_mut, || {
        let logger = fmi2_slave::callback::LoggerCallback::fmi3(log_message, instance_environment);
        let name = boundary::c_str(instance_name).unwrap_or("");
        Instance::<M>::new(name, logger, false, M::new()).log_error(format_args!(
            "{function} refused: this FMU implements FMI for Co-Simulation only"
        ));
        std::ptr::null_mut()
    })
}

/// `fmi3InstantiateModelExchange`: refused (Co-Simulation only).
pub unsafe fn fmi3InstantiateModelExchange<M: Fmi3Model>(
    instance_name: fmi3String,
    _instantiation_token: fmi3String,
    _resource_path: fmi3String,
    _visible: fmi3Boolean,
    _logging_on: fmi3Boolean,
    instance_environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
) -> fmi3Instance {
    // SAFETY: the caller's contract is the FMI one.
    unsafe {
        refuse_instantiation::<M>(
            "fmi3InstantiateModelExchange",
            instance_name,
            instance_environment,
            log_message,
        )
    }
}

/// `fmi3InstantiateScheduledExecution`: refused (Co-Simulation only).
pub unsafe fn fmi3InstantiateScheduledExecution<M: Fmi3Model>(
    instance_name: fmi3String,
    _instantiation_token: fmi3String,
    _resource_path: fmi3String,
    _visible: fmi3Boolean,
    _logging_on: fmi3Boolean,
    instance_environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
    _clock_update: fmi3ClockUpdateCallback,
    _lock_preemption: fmi3LockPreemptionCallback,
    _unlock_preemption: fmi3UnlockPreemptionCallback,
) -> fmi3Instance {
    // SAFETY: the caller's contract is the FMI one.
    unsafe {
        refuse_instantiation::<M>(
            "fmi3InstantiateScheduledExecution",
            instance_name,
            instance_environment,
            log_message,
        )
    }
}

/// `fmi3FreeInstance`: frees the instance and its FMU states; NULL is a no-op.
pub unsafe fn fmi3FreeInstance<M: Fmi3Model>(instance: fmi3Instance) {
    boundary::catch_panic(
        || (),
        || {
            #[cfg(feature = "fault-injection")]
            fmi2_slave::fault::trip("fmi3FreeInstance");
            handle::free_instance::<M>(instance)
        },
    )
}

/// `fmi3SetDebugLogging`.
pub unsafe fn fmi3SetDebugLogging<M: Fmi3Model>(
    instance: fmi3Instance,
    logging_on: fmi3Boolean,
    n_categories: usize,
    categories: *const fmi3String,
) -> fmi3Status {
    handle::with_handle::<M>(
        instance,
        "fmi3SetDebugLogging",
        Some(Call::SetDebugLogging),
        |h| {
            // SAFETY: the same contract as fmi2SetDebugLogging's (fmi3String is fmi2String).
            st(unsafe {
                e2::fmi2SetDebugLogging::<M>(
                    h.inner,
                    fmi2Boolean::from(logging_on),
                    n_categories,
                    categories,
                )
            })
        },
    )
}

/// `fmi3EnterInitializationMode`: the start time (the stop time must not be before it;
/// tolerance and stop time are not needed).
pub unsafe fn fmi3EnterInitializationMode<M: Fmi3Model>(
    instance: fmi3Instance,
    tolerance_defined: fmi3Boolean,
    tolerance: fmi3Float64,
    start_time: fmi3Float64,
    stop_time_defined: fmi3Boolean,
    stop_time: fmi3Float64,
) -> fmi3Status {
    const NAME: &str = "fmi3EnterInitializationMode";
    handle::with_handle::<M>(instance, NAME, Some(Call::EnterInitializationMode), |h| {
        if stop_time_defined && (stop_time.is_nan() || stop_time < start_time) {
            return h.refuse(
                NAME,
                format_args!("stopTime = {stop_time} is before startTime = {start_time}"),
            );
        }
        // SAFETY: a live inner instance.
        let status = st(unsafe {
            e2::fmi2SetupExperiment::<M>(
                h.inner,
                fmi2Boolean::from(tolerance_defined),
                tolerance,
                start_time,
                fmi2Boolean::from(stop_time_defined),
                stop_time,
            )
        });
        if status != Status::Ok {
            return status;
        }
        // SAFETY: a live inner instance.
        let status = st(unsafe { e2::fmi2EnterInitializationMode::<M>(h.inner) });
        if status == Status::Ok {
            h.state = Fmi3State::InitializationMode;
        }
        status
    })
}

/// `fmi3ExitInitializationMode`: designs the controller (refuses an invalid configuration,
/// staying in InitializationMode); then EventMode with `eventModeUsed`, else StepMode.
pub unsafe fn fmi3ExitInitializationMode<M: Fmi3Model>(instance: fmi3Instance) -> fmi3Status {
    handle::with_handle::<M>(
        instance,
        "fmi3ExitInitializationMode",
        Some(Call::ExitInitializationMode),
        |h| {
            // SAFETY: a live inner instance.
            let status = st(unsafe { e2::fmi2ExitInitializationMode::<M>(h.inner) });
            if matches!(status, Status::Ok | Status::Warning) {
                h.state = if h.event_mode_used {
                    Fmi3State::EventMode
                } else {
                    Fmi3State::StepMode
                };
            }
            status
        },
    )
}

/// `fmi3EnterEventMode`: only with `eventModeUsed`.
pub unsafe fn fmi3EnterEventMode<M: Fmi3Model>(instance: fmi3Instance) -> fmi3Status {
    const NAME: &str = "fmi3EnterEventMode";
    handle::with_handle::<M>(instance, NAME, Some(Call::EnterEventMode), |h| {
        if !h.event_mode_used {
            return h.refuse(
                NAME,
                format_args!("the instance was instantiated with eventModeUsed = false"),
            );
        }
        h.state = Fmi3State::EventMode;
        Status::Ok
    })
}

/// `fmi3UpdateDiscreteStates`: the FMU has no events, so nothing needs an update and no
/// next event time is defined.
pub unsafe fn fmi3UpdateDiscreteStates<M: Fmi3Model>(
    instance: fmi3Instance,
    discrete_states_need_update: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
    nominals_changed: *mut fmi3Boolean,
    values_changed: *mut fmi3Boolean,
    next_event_time_defined: *mut fmi3Boolean,
    next_event_time: *mut fmi3Float64,
) -> fmi3Status {
    const NAME: &str = "fmi3UpdateDiscreteStates";
    handle::with_handle::<M>(instance, NAME, Some(Call::UpdateDiscreteStates), |h| {
        let flags = [
            discrete_states_need_update,
            terminate_simulation,
            nominals_changed,
            values_changed,
            next_event_time_defined,
        ];
        if flags.iter().any(|p| p.is_null()) || next_event_time.is_null() {
            return h.refuse(NAME, format_args!("an output argument is NULL"));
        }
        for p in flags {
            boundary::write(p, false);
        }
        boundary::write(next_event_time, 0.0);
        Status::Ok
    })
}

/// `fmi3EnterStepMode`.
pub unsafe fn fmi3EnterStepMode<M: Fmi3Model>(instance: fmi3Instance) -> fmi3Status {
    handle::with_handle::<M>(
        instance,
        "fmi3EnterStepMode",
        Some(Call::EnterStepMode),
        |h| {
            h.state = Fmi3State::StepMode;
            Status::Ok
        },
    )
}

/// `fmi3EnterConfigurationMode`: the FMU has no structural parameters, so there is nothing
/// to configure (FMI 3.0 forbids the call then).
pub unsafe fn fmi3EnterConfigurationMode<M: Fmi3Model>(instance: fmi3Instance) -> fmi3Status {
    const NAME: &str = "fmi3EnterConfigurationMode";
    handle::with_handle::<M>(instance, NAME, Some(Call::EnterConfigurationMode), |h| {
        h.refuse(
            NAME,
            format_args!("this FMU has no structural parameters, so no configuration mode"),
        )
    })
}

/// `fmi3ExitConfigurationMode`: back to Instantiated or StepMode.
pub unsafe fn fmi3ExitConfigurationMode<M: Fmi3Model>(instance: fmi3Instance) -> fmi3Status {
    handle::with_handle::<M>(
        instance,
        "fmi3ExitConfigurationMode",
        Some(Call::ExitConfigurationMode),
        |h| {
            h.state = if h.state == Fmi3State::ConfigurationMode {
                Fmi3State::Instantiated
            } else {
                Fmi3State::StepMode
            };
            Status::Ok
        },
    )
}

/// `fmi3Terminate`.
pub unsafe fn fmi3Terminate<M: Fmi3Model>(instance: fmi3Instance) -> fmi3Status {
    handle::with_handle::<M>(instance, "fmi3Terminate", Some(Call::Terminate), |h| {
        // SAFETY: a live inner instance.
        let status = st(unsafe { e2::fmi2Terminate::<M>(h.inner) });
        if status == Status::Ok {
            h.state = Fmi3State::Terminated;
        }
        status
    })
}

/// `fmi3Reset`: back to Instantiated with the start values.
pub unsafe fn fmi3Reset<M: Fmi3Model>(instance: fmi3Instance) -> fmi3Status {
    handle::with_handle::<M>(instance, "fmi3Reset", Some(Call::Reset), |h| {
        // SAFETY: a live inner instance.
        let status = st(unsafe { e2::fmi2Reset::<M>(h.inner) });
        if status == Status::Ok {
            h.state = Fmi3State::Instantiated;
        }
        status
    })
}

/// Looks up every value reference of `vrs` for an access of type `ty` by `function`, puts
/// the FMI 2 value references of their elements in `h.vrs` and returns whether `time` is
/// among them; refuses an unknown reference, another type, a count of values other than
/// `n_values`, and any variable in the configuration modes (only structural parameters
/// are accessible there, and the FMU has none).
fn expand<M: Fmi3Model>(
    h: &mut Handle<M>,
    function: &str,
    vrs: &[u32],
    ty: Type,
    n_values: usize,
) -> Result<bool, Status> {
    if matches!(
        h.state,
        Fmi3State::ConfigurationMode | Fmi3State::ReconfigurationMode
    ) && !vrs.is_empty()
    {
        return Err(h.refuse(
            function,
            format_args!(
                "only structural parameters are accessible in {}, and this FMU has none",
                h.state.name()
            ),
        ));
    }
    let mut list = std::mem::take(&mut h.vrs);
    list.clear();
    let mut time = false;
    for &vr in vrs {
        let Some(v) = <M::Fmi3Table as Fmi3Table>::lookup(vr) else {
            h.vrs = list;
            return Err(h.refuse(function, format_args!("unknown value reference {vr}")));
        };
        if v.ty != ty {
            h.vrs = list;
            return Err(wrong_type(h, function, v));
        }
        if v.causality == Causality::Independent {
            time = true;
        }
        list.extend_from_slice(v.elements);
    }
    let count = list.len() + usize::from(time);
    if time && vrs.len() > 1 {
        // `time` has no FMI 2 element: its value is placed separately (see `get_float64`).
        list.clear();
        for &vr in vrs {
            if let Some(v) = <M::Fmi3Table as Fmi3Table>::lookup(vr) {
                list.extend_from_slice(v.elements);
            }
        }
    }
    h.vrs = list;
    if count != n_values {
        return Err(h.refuse(
            function,
            format_args!(
                "nValues = {n_values}, but the {} value references have {count} values",
                vrs.len()
            ),
        ));
    }
    Ok(time)
}

/// The refusal of a variable accessed with a function of another type.
fn wrong_type<M: Fmi3Model>(h: &mut Handle<M>, function: &str, v: &Variable) -> Status {
    h.refuse(
        function,
        format_args!(
            "value reference {} ({}) is of type {}, not accessible with this function",
            v.value_reference,
            v.name,
            v.ty.name()
        ),
    )
}

/// `fmi3GetFloat64`: scalars and the elements of arrays, `nValues` in all.
pub unsafe fn fmi3GetFloat64<M: Fmi3Model>(
    instance: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *mut fmi3Float64,
    n_values: usize,
) -> fmi3Status {
    const NAME: &str = "fmi3GetFloat64";
    handle::with_handle::<M>(instance, NAME, Some(Call::GetValues), |h| {
        let (Some(vrs), Some(out)) = (
            boundary::slice(vr, nvr),
            boundary::slice_mut(values, n_values),
        ) else {
            return h.refuse(
                NAME,
                format_args!("argument valueReferences or values is NULL"),
            );
        };
        let time = match expand(h, NAME, vrs, Type::Float64, n_values) {
            Ok(time) => time,
            Err(s) => return s,
        };
        if !time {
            // SAFETY: `h.vrs` and `out` have `n_values` elements.
            return st(unsafe {
                e2::fmi2GetReal::<M>(h.inner, h.vrs.as_ptr(), n_values, out.as_mut_ptr())
            });
        }
        // With `time` among them, one variable at a time (reading changes nothing).
        let mut at = 0;
        for &vr in vrs {
            let Some(v) = <M::Fmi3Table as Fmi3Table>::lookup(vr) else {
                return Status::Error;
            };
            if v.causality == Causality::Independent {
                out[at] = h.instance().fmu_state().time;
                at += 1;
                continue;
            }
            let n = v.elements.len();
            // SAFETY: `v.elements` and `out[at..]` have `n` elements.
            let s = st(unsafe {
                e2::fmi2GetReal::<M>(h.inner, v.elements.as_ptr(), n, out[at..].as_mut_ptr())
            });
            if s != Status::Ok {
                return s;
            }
            at += n;
        }
        Status::Ok
    })
}

/// `fmi3SetFloat64`: all values are checked first; if any is refused, nothing is written.
pub unsafe fn fmi3SetFloat64<M: Fmi3Model>(
    instance: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *const fmi3Float64,
    n_values: usize,
) -> fmi3Status {
    const NAME: &str = "fmi3SetFloat64";
    handle::with_handle::<M>(instance, NAME, Some(Call::SetValues), |h| {
        let (Some(vrs), Some(input)) =
            (boundary::slice(vr, nvr), boundary::slice(values, n_values))
        else {
            return h.refuse(
                NAME,
                format_args!("argument valueReferences or values is NULL"),
            );
        };
        match expand(h, NAME, vrs, Type::Float64, n_values) {
            Ok(true) => h.refuse(NAME, format_args!("time (independent) cannot be set")),
            // SAFETY: `h.vrs` and `input` have `n_values` elements.
            Ok(false) => st(unsafe {
                e2::fmi2SetReal::<M>(h.inner, h.vrs.as_ptr(), n_values, input.as_ptr())
            }),
            Err(s) => s,
        }
    })
}

/// The shared body of fmi3GetInt32, fmi3GetInt64 (enumerations) and fmi3GetBoolean: the FMI 2
/// integers (`fmi2GetInteger` or `fmi2GetBoolean`) converted with `convert`.
fn get_ints<M: Fmi3Model, T>(
    instance: fmi3Instance,
    function: &'static str,
    ty: Type,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *mut T,
    n_values: usize,
    convert: impl Fn(i32) -> T,
) -> fmi3Status {
    handle::with_handle::<M>(instance, function, Some(Call::GetValues), |h| {
        let (Some(vrs), Some(out)) = (
            boundary::slice(vr, nvr),
            boundary::slice_mut(values, n_values),
        ) else {
            return h.refuse(
                function,
                format_args!("argument valueReferences or values is NULL"),
            );
        };
        if let Err(s) = expand(h, function, vrs, ty, n_values) {
            return s;
        }
        let mut ints = std::mem::take(&mut h.ints);
        ints.clear();
        ints.resize(n_values, 0);
        if ty == Type::Enumeration {
            h.instance().set_call_names(fmi3_name_int64);
        }
        // SAFETY: `h.vrs` and `ints` have `n_values` elements.
        let status = st(unsafe {
            if ty == Type::Boolean {
                e2::fmi2GetBoolean::<M>(h.inner, h.vrs.as_ptr(), n_values, ints.as_mut_ptr())
            } else {
                e2::fmi2GetInteger::<M>(h.inner, h.vrs.as_ptr(), n_values, ints.as_mut_ptr())
            }
        });
        h.instance().set_call_names(fmi3_name);
        if status == Status::Ok {
            for (slot, &v) in out.iter_mut().zip(&ints) {
                *slot = convert(v);
            }
        }
        h.ints = ints;
        status
    })
}

/// The shared body of fmi3SetInt32, fmi3SetInt64 (enumerations) and fmi3SetBoolean.
fn set_ints<M: Fmi3Model, T: Copy>(
    instance: fmi3Instance,
    function: &'static str,
    ty: Type,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *const T,
    n_values: usize,
    convert: impl Fn(T) -> Option<i32>,
) -> fmi3Status {
    handle::with_handle::<M>(instance, function, Some(Call::SetValues), |h| {
        let (Some(vrs), Some(input)) =
            (boundary::slice(vr, nvr), boundary::slice(values, n_values))
        else {
            return h.refuse(
                function,
                format_args!("argument valueReferences or values is NULL"),
            );
        };
        if let Err(s) = expand(h, function, vrs, ty, n_values) {
            return s;
        }
        let mut ints = std::mem::take(&mut h.ints);
        ints.clear();
        for &v in input {
            match convert(v) {
                Some(i) => ints.push(i),
                None => {
                    h.ints = ints;
                    return h.refuse(
                        function,
                        format_args!(
                            "a value is outside the 32-bit range of every enumeration item"
                        ),
                    );
                }
            }
        }
        if ty == Type::Enumeration {
            h.instance().set_call_names(fmi3_name_int64);
        }
        // SAFETY: `h.vrs` and `ints` have `n_values` elements.
        let status = st(unsafe {
            if ty == Type::Boolean {
                e2::fmi2SetBoolean::<M>(h.inner, h.vrs.as_ptr(), n_values, ints.as_ptr())
            } else {
                e2::fmi2SetInteger::<M>(h.inner, h.vrs.as_ptr(), n_values, ints.as_ptr())
            }
        });
        h.instance().set_call_names(fmi3_name);
        h.ints = ints;
        status
    })
}

/// `fmi3GetInt32`.
pub unsafe fn fmi3GetInt32<M: Fmi3Model>(
    instance: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *mut fmi3Int32,
    n_values: usize,
) -> fmi3Status {
    get_ints::<M, _>(
        instance,
        "fmi3GetInt32",
        Type::Int32,
        vr,
        nvr,
        values,
        n_values,
        |v| v,
    )
}

/// `fmi3SetInt32`.
pub unsafe fn fmi3SetInt32<M: Fmi3Model>(
    instance: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *const fmi3Int32,
    n_values: usize,
) -> fmi3Status {
    set_ints::<M, _>(
        instance,
        "fmi3SetInt32",
        Type::Int32,
        vr,
        nvr,
        values,
        n_values,
        Some,
    )
}

/// `fmi3GetInt64`: enumerations.
pub unsafe fn fmi3GetInt64<M: Fmi3Model>(
    instance: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *mut fmi3Int64,
    n_values: usize,
) -> fmi3Status {
    get_ints::<M, _>(
        instance,
        "fmi3GetInt64",
        Type::Enumeration,
        vr,
        nvr,
        values,
        n_values,
        i64::from,
    )
}

/// `fmi3SetInt64`: enumerations.
pub unsafe fn fmi3SetInt64<M: Fmi3Model>(
    instance: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *const fmi3Int64,
    n_values: usize,
) -> fmi3Status {
    set_ints::<M, _>(
        instance,
        "fmi3SetInt64",
        Type::Enumeration,
        vr,
        nvr,
        values,
        n_values,
        |v| i32::try_from(v).ok(),
    )
}

/// `fmi3GetBoolean`.
pub unsafe fn fmi3GetBoolean<M: Fmi3Model>(
    instance: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *mut fmi3Boolean,
    n_values: usize,
) -> fmi3Status {
    get_ints::<M, _>(
        instance,
        "fmi3GetBoolean",
        Type::Boolean,
        vr,
        nvr,
        values,
        n_values,
        |v| v != 0,
    )
}

/// `fmi3SetBoolean`.
pub unsafe fn fmi3SetBoolean<M: Fmi3Model>(
    instance: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *const fmi3Boolean,
    n_values: usize,
) -> fmi3Status {
    set_ints::<M, _>(
        instance,
        "fmi3SetBoolean",
        Type::Boolean,
        vr,
        nvr,
        values,
        n_values,
        |v| Some(i32::from(v)),
    )
}

/// A typed accessor of a type this FMU has no variable of: legal in the states of its
/// family; an empty list is fine, any value reference is refused as unknown or of another
/// type.
pub unsafe fn no_variables_of_type<M: Fmi3Model>(
    instance: fmi3Instance,
    function: &'static str,
    call: Call,
    vr: *const fmi3ValueReference,
    nvr: usize,
) -> fmi3Status {
    handle::with_handle::<M>(instance, function, Some(call), |h| {
        let Some(vrs) = boundary::slice(vr, nvr) else {
            return h.refuse(function, format_args!("argument valueReferences is NULL"));
        };
        match vrs.first() {
            None => Status::Ok,
            Some(&vr) => match <M::Fmi3Table as Fmi3Table>::lookup(vr) {
                Some(v) => wrong_type(h, function, v),
                None => h.refuse(function, format_args!("unknown value reference {vr}")),
            },
        }
    })
}

/// A function that does not apply to this FMU: fmi3Error with `reason` logged (NULL or a
/// foreign instance: fmi3Error without a message).
pub unsafe fn not_applicable<M: Fmi3Model>(
    instance: fmi3Instance,
    function: &'static str,
    reason: &'static str,
) -> fmi3Status {
    handle::with_handle::<M>(instance, function, None, |h| {
        h.refuse(function, format_args!("{reason}"))
    })
}

/// `fmi3GetFMUState`: a new state when `*FMUState` is NULL, else overwrites that state.
pub unsafe fn fmi3GetFMUState<M: Fmi3Model>(
    instance: fmi3Instance,
    state: *mut fmi3FMUState,
) -> fmi3Status {
    handle::with_handle::<M>(instance, "fmi3GetFMUState", Some(Call::GetFmuState), |h| {
        // SAFETY: fmi3FMUState is fmi2FMUstate (an opaque pointer).
        st(unsafe { e2::fmi2GetFMUstate::<M>(h.inner, state.cast::<fmi2FMUstate>()) })
    })
}

/// `fmi3SetFMUState`: restores a state of this instance (and the FMI 3 state it was taken
/// in; EventMode restores as StepMode).
pub unsafe fn fmi3SetFMUState<M: Fmi3Model>(
    instance: fmi3Instance,
    state: fmi3FMUState,
) -> fmi3Status {
    handle::with_handle::<M>(instance, "fmi3SetFMUState", Some(Call::SetFmuState), |h| {
        // SAFETY: as fmi2SetFMUstate.
        let status = st(unsafe { e2::fmi2SetFMUstate::<M>(h.inner, state) });
        if status == Status::Ok {
            h.state = Fmi3State::of_fmi2(h.instance().fmu_state().phase);
        }
        status
    })
}

/// `fmi3FreeFMUState`.
pub unsafe fn fmi3FreeFMUState<M: Fmi3Model>(
    instance: fmi3Instance,
    state: *mut fmi3FMUState,
) -> fmi3Status {
    handle::with_handle::<M>(
        instance,
        "fmi3FreeFMUState",
        Some(Call::FreeFmuState),
        |h| {
            // SAFETY: as fmi2FreeFMUstate.
            st(unsafe { e2::fmi2FreeFMUstate::<M>(h.inner, state) })
        },
    )
}

/// `fmi3SerializedFMUStateSize`.
pub unsafe fn fmi3SerializedFMUStateSize<M: Fmi3Model>(
    instance: fmi3Instance,
    state: fmi3FMUState,
    size: *mut usize,
) -> fmi3Status {
    handle::with_handle::<M>(
        instance,
        "fmi3SerializedFMUStateSize",
        Some(Call::SerializedFmuStateSize),
        // SAFETY: as fmi2SerializedFMUstateSize.
        |h| st(unsafe { e2::fmi2SerializedFMUstateSize::<M>(h.inner, state, size) }),
    )
}

/// `fmi3SerializeFMUState`: the versioned, checksummed bytes of `fmi2_slave::serialize`
/// (the same format as the FMI 2 FMU's, which they restore in too).
pub unsafe fn fmi3SerializeFMUState<M: Fmi3Model>(
    instance: fmi3Instance,
    state: fmi3FMUState,
    bytes: *mut fmi3Byte,
    size: usize,
) -> fmi3Status {
    handle::with_handle::<M>(
        instance,
        "fmi3SerializeFMUState",
        Some(Call::SerializeFmuState),
        // SAFETY: as fmi2SerializeFMUstate.
        |h| st(unsafe { e2::fmi2SerializeFMUstate::<M>(h.inner, state, bytes.cast(), size) }),
    )
}

/// `fmi3DeserializeFMUState`: checks the bytes completely before making a state.
pub unsafe fn fmi3DeserializeFMUState<M: Fmi3Model>(
    instance: fmi3Instance,
    bytes: *const fmi3Byte,
    size: usize,
    state: *mut fmi3FMUState,
) -> fmi3Status {
    handle::with_handle::<M>(
        instance,
        "fmi3DeserializeFMUState",
        Some(Call::DeserializeFmuState),
        // SAFETY: as fmi2DeSerializeFMUstate.
        |h| st(unsafe { e2::fmi2DeSerializeFMUstate::<M>(h.inner, bytes.cast(), size, state) }),
    )
}

/// `fmi3DoStep`: every sample in `[t, t + h)`, as fmi2DoStep; no event handling is ever
/// needed, the FMU never asks to terminate and never returns early; `lastSuccessfulTime`
/// is the communication point after the call (unchanged by a refused step).
pub unsafe fn fmi3DoStep<M: Fmi3Model>(
    instance: fmi3Instance,
    t: fmi3Float64,
    h_step: fmi3Float64,
    no_set_prior: fmi3Boolean,
    event_handling_needed: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
    early_return: *mut fmi3Boolean,
    last_successful_time: *mut fmi3Float64,
) -> fmi3Status {
    const NAME: &str = "fmi3DoStep";
    handle::with_handle::<M>(instance, NAME, Some(Call::DoStep), |h| {
        if event_handling_needed.is_null()
            || terminate_simulation.is_null()
            || early_return.is_null()
            || last_successful_time.is_null()
        {
            return h.refuse(NAME, format_args!("an output argument is NULL"));
        }
        // SAFETY: a live inner instance.
        let status =
            st(unsafe { e2::fmi2DoStep::<M>(h.inner, t, h_step, fmi2Boolean::from(no_set_prior)) });
        boundary::write(event_handling_needed, false);
        boundary::write(terminate_simulation, false);
        boundary::write(early_return, false);
        boundary::write(last_successful_time, h.instance().fmu_state().time);
        status
    })
}

/// The `#[no_mangle] unsafe extern "C"` fmi3* functions of an FMU for the model type
/// `$model` (an [`Fmi3Model`]), each calling its body in [`crate::exports`]: every function
/// of `fmi3Functions.h`, with the official prototype (checked against the FMI 3.0 header's
/// types at compile time).
#[macro_export]
macro_rules! export_fmi3 {
    ($model:ty) => {
        $crate::__export_fmi3_body!($model);
    };
}

include!("exports_macro.rs");
