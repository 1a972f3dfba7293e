//! The text of the C API's answers: the `PfcError` record (message truncated to fit, NUL
//! always, by `pfc_capi_common::write_message`) and the static description of each status.

use super::types::{PfcError, PfcStatus};
use fmi2_slave::boundary;
use pfc_core::ConfigError;
use std::ffi::{c_int, CStr};
use std::fmt;

/// A `PfcError` for `code` with `message` (truncated to fit).
pub(crate) fn error_record(code: PfcStatus, message: fmt::Arguments<'_>) -> PfcError {
    let mut record = PfcError::new();
    record.code = code;
    pfc_capi_common::write_message(&mut record.message, message);
    record
}

/// Stores the outcome in `*err` unless `err` is NULL.
pub(crate) fn report(err: *mut PfcError, code: PfcStatus, message: fmt::Arguments<'_>) {
    if !err.is_null() {
        boundary::write(err, error_record(code, message));
    }
}

/// Fills `*err` (unless NULL) for a call that returned `status`, with the refusal's text
/// when there is one and the status description otherwise.
pub(crate) fn report_status(err: *mut PfcError, status: PfcStatus, refusal: Option<ConfigError>) {
    match refusal {
        Some(e) => report(err, status, format_args!("{e}")),
        None if status == PfcStatus::PfcOk => report(err, status, format_args!("")),
        None => report(
            err,
            status,
            format_args!("{}", status_text(status as c_int).to_str().unwrap_or("")),
        ),
    }
}

/// The static description of a status code.
pub(crate) fn status_text(code: c_int) -> &'static CStr {
    const OK: c_int = PfcStatus::PfcOk as c_int;
    const NULL_ARGUMENT: c_int = PfcStatus::PfcErrorNullArgument as c_int;
    const INVALID_HANDLE: c_int = PfcStatus::PfcErrorInvalidHandle as c_int;
    const INVALID_CONFIG: c_int = PfcStatus::PfcErrorInvalidConfig as c_int;
    const INVALID_INPUT: c_int = PfcStatus::PfcErrorInvalidInput as c_int;
    const PANIC: c_int = PfcStatus::PfcErrorPanic as c_int;
    match code {
        OK => c"success",
        NULL_ARGUMENT => c"a pointer argument is NULL",
        INVALID_HANDLE => c"the controller pointer is not a live controller",
        INVALID_CONFIG => c"a parameter is invalid",
        INVALID_INPUT => c"setpoint or position is not a finite number, or too large",
        PANIC => c"internal error (panic caught); the controller is unusable",
        _ => c"unknown status code",
    }
}
