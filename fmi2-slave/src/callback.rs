//! The master's C callbacks, as the FMU keeps them: the logger function and its environment
//! pointer, read once from `fmi2CallbackFunctions` in fmi2Instantiate.
#![allow(unsafe_code)]

use crate::Status;
use fmi::fmi2::binding as fmi2;
use std::ffi::CStr;

/// The master's logger function and its environment pointer.
#[derive(Debug, Clone, Copy)]
pub struct LoggerCallback {
    function: fmi2::fmi2CallbackLogger,
    environment: fmi2::fmi2ComponentEnvironment,
}

impl LoggerCallback {
    /// A logger that drops every message (for tests of the safe layer).
    pub fn none() -> Self {
        LoggerCallback {
            function: None,
            environment: std::ptr::null_mut(),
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
            function: f.logger,
            environment: f.componentEnvironment,
        })
    }

    /// Calls the master's logger. The message is passed as the argument of a `"%s"` format,
    /// so a `%` in it is printed as it is.
    pub fn call(&self, instance: &CStr, status: Status, category: &CStr, message: &CStr) {
        if let Some(f) = self.function {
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
