//! The master's C callbacks, as the FMU keeps them: the logger function and its environment
//! pointer, read once from `fmi2CallbackFunctions` in fmi2Instantiate, or the
//! `fmi3LogMessageCallback` of fmi3InstantiateCoSimulation (the FMI 3 glue, `fmi3-slave`).
#![allow(unsafe_code)]

use crate::Status;
use fmi::fmi2::binding as fmi2;
use fmi::fmi3::binding as fmi3;
use std::ffi::CStr;

/// The master's logger function, of either FMI version.
#[derive(Debug, Clone, Copy)]
enum Function {
    /// `fmi2CallbackLogger` (variadic; called with `"%s"`).
    Fmi2(fmi2::fmi2CallbackLogger),
    /// `fmi3LogMessageCallback` (the message as it is, no instance name).
    Fmi3(fmi3::fmi3LogMessageCallback),
}

/// The master's logger function and its environment pointer.
#[derive(Debug, Clone, Copy)]
pub struct LoggerCallback {
    function: Function,
    environment: fmi2::fmi2ComponentEnvironment,
}

impl LoggerCallback {
    /// A logger that drops every message (for tests of the safe layer).
    pub fn none() -> Self {
        LoggerCallback {
            function: Function::Fmi2(None),
            environment: std::ptr::null_mut(),
        }
    }

    /// The logger of fmi3InstantiateCoSimulation: `function` (NULL means no logging, which
    /// FMI 3.0 allows) with its `instanceEnvironment`.
    pub fn fmi3(
        function: fmi3::fmi3LogMessageCallback,
        environment: fmi3::fmi3InstanceEnvironment,
    ) -> Self {
        LoggerCallback {
            function: Function::Fmi3(function),
            environment,
        }
    }

    /// The logger in a callback-functions struct; `None` when the struct or its logger is
    /// NULL.
    pub(crate) fn from_functions(functions: *const fmi2::fmi2CallbackFunctions) -> Option<Self> {
        if functions.is_null() {
            return None;
        }
        // SAFETY: a non-NULL pointer to the master's callback struct (FMI's contract),
        // read once here.
        let f = unsafe { &*functions };
        f.logger.map(|_| LoggerCallback {
            function: Function::Fmi2(f.logger),
            environment: f.componentEnvironment,
        })
    }

    /// Calls the master's logger. An FMI 2 logger gets the message as the argument of a
    /// `"%s"` format, so a `%` in it is printed as it is; an FMI 3 one gets it as it is.
    pub fn call(&self, instance: &CStr, status: Status, category: &CStr, message: &CStr) {
        if let Function::Fmi3(Some(f)) = self.function {
            // SAFETY: the master gave us this function and environment in
            // fmi3InstantiateCoSimulation; the strings are valid NUL-terminated C strings
            // that outlive the call.
            unsafe {
                f(
                    self.environment,
                    status.to_fmi3(),
                    category.as_ptr(),
                    message.as_ptr(),
                )
            };
            return;
        }
        if let Function::Fmi2(Some(f)) = self.function {
            // SAFETY: the master gave us this function and environment in fmi2Instantiate;
            // every string is a valid NUL-terminated C string that outlives the call.
            unsafe {
                f(
                    self.environment,
                    instance.as_ptr(),
                    status.to_fmi2(),
                    category.as_ptr(),
                    c"%s".as_ptr(),
                    message.as_ptr(),
                )
            }
        }
    }
}
