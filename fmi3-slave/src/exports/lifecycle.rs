//! The life cycle: instantiation, debug logging, the mode changes, terminate and reset.

use super::*;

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
                h.fmi2(|c| {
                    e2::fmi2SetDebugLogging::<M>(
                        c,
                        fmi2Boolean::from(logging_on),
                        n_categories,
                        categories,
                    )
                })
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
            h.fmi2(|c| {
                e2::fmi2SetupExperiment::<M>(
                    c,
                    fmi2Boolean::from(tolerance_defined),
                    tolerance,
                    start_time,
                    fmi2Boolean::from(stop_time_defined),
                    stop_time,
                )
            })
        });
        if status != Status::Ok {
            return status;
        }
        // SAFETY: a live inner instance.
        let status = st(unsafe { h.fmi2(|c| e2::fmi2EnterInitializationMode::<M>(c)) });
        if status == Status::Ok {
            h.set_state(Fmi3State::InitializationMode);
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
            let status = st(unsafe { h.fmi2(|c| e2::fmi2ExitInitializationMode::<M>(c)) });
            if matches!(status, Status::Ok | Status::Warning) {
                h.set_state(if h.event_mode_used {
                    Fmi3State::EventMode
                } else {
                    Fmi3State::StepMode
                });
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
        h.set_state(Fmi3State::EventMode);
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
            h.set_state(Fmi3State::StepMode);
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
            h.set_state(if h.state() == Fmi3State::ConfigurationMode {
                Fmi3State::Instantiated
            } else {
                Fmi3State::StepMode
            });
            Status::Ok
        },
    )
}

/// `fmi3Terminate`.
pub unsafe fn fmi3Terminate<M: Fmi3Model>(instance: fmi3Instance) -> fmi3Status {
    handle::with_handle::<M>(instance, "fmi3Terminate", Some(Call::Terminate), |h| {
        // SAFETY: a live inner instance.
        let status = st(unsafe { h.fmi2(|c| e2::fmi2Terminate::<M>(c)) });
        if status == Status::Ok {
            h.set_state(Fmi3State::Terminated);
        }
        status
    })
}

/// `fmi3Reset`: back to Instantiated with the start values.
pub unsafe fn fmi3Reset<M: Fmi3Model>(instance: fmi3Instance) -> fmi3Status {
    handle::with_handle::<M>(instance, "fmi3Reset", Some(Call::Reset), |h| {
        // SAFETY: a live inner instance.
        let status = st(unsafe { h.fmi2(|c| e2::fmi2Reset::<M>(c)) });
        if status == Status::Ok {
            h.set_state(Fmi3State::Instantiated);
        }
        status
    })
}
