//! The life-cycle exports: instantiation and freeing, debug logging, experiment set-up,
//! initialisation, termination and reset.
#![allow(non_snake_case)]

use super::{illegal, null_argument};
use crate::boundary;
use crate::callback::LoggerCallback;
use crate::instance::Instance;
use crate::state::Call;
use crate::{ffi, resources, Model, VariableTable};
use fmi::fmi2::binding::*;
use std::ffi::c_char;

/// `fmi2GetTypesPlatform`: "default".
pub unsafe fn fmi2GetTypesPlatform<M: Model>() -> *const c_char {
    c"default".as_ptr()
}

/// `fmi2GetVersion`: "2.0".
pub unsafe fn fmi2GetVersion<M: Model>() -> *const c_char {
    c"2.0".as_ptr()
}

/// `fmi2Instantiate`: NULL for a missing logger, an empty name, a model-exchange request, a
/// GUID that is not this FMU's, or unreadable start values. Start values are the model's
/// defaults, overridden by `resources/start_values.txt` when the FMU carries one.
pub unsafe fn fmi2Instantiate<M: Model>(
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    fmu_guid: fmi2String,
    fmu_resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    boundary::catch_panic(std::ptr::null_mut, || {
        #[cfg(feature = "fault-injection")]
        crate::fault::trip("fmi2Instantiate");
        let Some(logger) = LoggerCallback::from_functions(functions) else {
            return std::ptr::null_mut();
        };
        let name = boundary::c_str(instance_name).unwrap_or("");
        let mut instance = Instance::new(name, logger, logging_on != 0, M::new());
        let problem = if fmu_type != fmi2Type_fmi2CoSimulation && !name.trim().is_empty() {
            Some("this FMU supports Co-Simulation only".to_string())
        } else {
            instantiation_problem(
                &mut instance,
                name,
                ("fmuGUID", boundary::c_str(fmu_guid)),
                <M::Table as VariableTable>::GUID,
                || resources::start_values(boundary::c_str(fmu_resource_location)),
            )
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

/// Why an instantiation (of either FMI version) is refused, if it is: an instance `name`
/// without a character that is not white space, an interface identifier `given` (`(argument
/// name, value)`: fmuGUID, or FMI 3's instantiationToken) other than `expected`, or start
/// values (`start_values`, read only when the rest is fine) that cannot be read or applied
/// to `instance`.
pub fn instantiation_problem<M: Model>(
    instance: &mut Instance<M>,
    name: &str,
    given: (&str, Option<&str>),
    expected: &str,
    start_values: impl FnOnce() -> Result<Option<String>, String>,
) -> Option<String> {
    let (argument, value) = given;
    if name.trim().is_empty() {
        Some("instanceName must contain a character that is not white space".to_string())
    } else if value != Some(expected) {
        Some(match value {
            Some(v) => format!("{argument} \"{v}\" does not match this FMU's {expected}"),
            None => format!("{argument} is NULL or not UTF-8; this FMU's is {expected}"),
        })
    } else {
        start_values()
            .and_then(|text| match text {
                Some(text) => instance.apply_start_values(&text),
                None => Ok(()),
            })
            .err()
    }
}

/// `fmi2FreeInstance`: frees the instance and the FMU states it still owns; NULL is a no-op.
pub unsafe fn fmi2FreeInstance<M: Model>(c: fmi2Component) {
    boundary::catch_panic(
        || (),
        || {
            #[cfg(feature = "fault-injection")]
            crate::fault::trip("fmi2FreeInstance");
            ffi::free_component::<M>(c)
        },
    )
}

/// `fmi2SetDebugLogging`.
pub unsafe fn fmi2SetDebugLogging<M: Model>(
    c: fmi2Component,
    logging_on: fmi2Boolean,
    n_categories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    ffi::with_instance::<M>(c, "fmi2SetDebugLogging", |inst| {
        if let Some(refused) = illegal(inst, Call::SetDebugLogging) {
            return refused;
        }
        let Some(ptrs) = boundary::slice(categories, n_categories) else {
            return null_argument(inst, Call::SetDebugLogging, "categories");
        };
        let names: Option<Vec<&str>> = ptrs.iter().map(|&p| boundary::c_str(p)).collect();
        match names {
            Some(names) => inst.set_debug_logging(logging_on != 0, &names),
            None => null_argument(inst, Call::SetDebugLogging, "categories[i]"),
        }
    })
}

/// `fmi2SetupExperiment`: tolerance and stop time are accepted and not needed.
pub unsafe fn fmi2SetupExperiment<M: Model>(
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
pub unsafe fn fmi2EnterInitializationMode<M: Model>(c: fmi2Component) -> fmi2Status {
    ffi::with_instance::<M>(
        c,
        "fmi2EnterInitializationMode",
        Instance::<M>::enter_initialization_mode,
    )
}

/// `fmi2ExitInitializationMode`: initialises the model; refuses an invalid configuration.
pub unsafe fn fmi2ExitInitializationMode<M: Model>(c: fmi2Component) -> fmi2Status {
    ffi::with_instance::<M>(
        c,
        "fmi2ExitInitializationMode",
        Instance::<M>::exit_initialization_mode,
    )
}

/// `fmi2Terminate`.
pub unsafe fn fmi2Terminate<M: Model>(c: fmi2Component) -> fmi2Status {
    ffi::with_instance::<M>(c, "fmi2Terminate", Instance::<M>::terminate)
}

/// `fmi2Reset`: back to the freshly instantiated state.
pub unsafe fn fmi2Reset<M: Model>(c: fmi2Component) -> fmi2Status {
    ffi::with_instance::<M>(c, "fmi2Reset", Instance::<M>::reset)
}
