//! The C-facing types of the C API: `PfcStatus` and `PfcError`, and, shared with the
//! microcontroller library (crate `pneumatic-pfc-capi-common`), the constants,
//! `PfcObserverKind` and `PfcConfig`. cbindgen copies every item and doc comment of this
//! file and of the shared crate's into `include/pneumatic_pfc.h`.

use std::ffi::c_char;
use std::fmt;

pub use pfc_capi_common::{PfcConfig, PfcObserverKind, PFC_ERROR_MESSAGE_SIZE, PFC_MAX_ORDER};

/// The outcome of a `pfc_*` call. `PFC_OK` is 0; every error is positive.
/// `pfc_status_message` describes each one.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[allow(clippy::enum_variant_names)] // the C names carry the PFC_ prefix
pub enum PfcStatus {
    /// Success.
    PfcOk = 0,
    /// A pointer argument was NULL. Nothing was done.
    PfcErrorNullArgument = 1,
    /// The controller pointer is not a live controller made by `pfc_controller_new` (best
    /// effort: passing a freed pointer is undefined behaviour). Nothing was done.
    PfcErrorInvalidHandle = 2,
    /// A parameter is invalid; `PfcError::message` names it and its allowed range.
    /// Nothing was changed.
    PfcErrorInvalidConfig = 3,
    /// The setpoint or the position is NaN or infinite, or so large that the state estimate
    /// would overflow. The controller's state is unchanged and the output was not written.
    PfcErrorInvalidInput = 4,
    /// A Rust panic was caught (a bug in the library). The controller is unusable: every
    /// later call on it returns `PFC_ERROR_PANIC`, and it must still be freed.
    PfcErrorPanic = 5,
}

/// The details of a refused call: filled by the functions that take a `PfcError *`.
/// Caller-owned storage; the library writes it and keeps no pointer to it.
#[repr(C)]
#[derive(Clone, Copy)]
pub struct PfcError {
    /// The status the function returned (`PFC_OK` on success).
    pub code: PfcStatus,
    /// A NUL-terminated, human-readable description in ASCII/UTF-8, truncated to fit;
    /// empty on success. For `PFC_ERROR_INVALID_CONFIG` it names the parameter and its
    /// allowed range.
    pub message: [c_char; PFC_ERROR_MESSAGE_SIZE],
}

impl PfcError {
    /// An error record holding `PFC_OK` and an empty message (for Rust callers).
    pub const fn new() -> Self {
        PfcError {
            code: PfcStatus::PfcOk,
            message: [0; PFC_ERROR_MESSAGE_SIZE],
        }
    }

    /// The message as text, up to its NUL (for Rust callers).
    pub fn message(&self) -> String {
        let bytes: Vec<u8> = self
            .message
            .iter()
            .take_while(|&&c| c != 0)
            .map(|&c| c as u8)
            .collect();
        String::from_utf8_lossy(&bytes).into_owned()
    }
}

impl Default for PfcError {
    fn default() -> Self {
        Self::new()
    }
}

impl fmt::Debug for PfcError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("PfcError")
            .field("code", &self.code)
            .field("message", &self.message())
            .finish()
    }
}
