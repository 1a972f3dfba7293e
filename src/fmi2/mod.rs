//! The FMI 2.0 Co-Simulation layer over the controller core.
//!
//! - [`variables`]: the variable table generated from `modelDescription.xml`;
//! - [`state`]: the FMI state machine (which call is legal when);
//! - [`instance`]: one instance in safe Rust (variables, sampling, FMU state);
//! - [`serialize`]: the versioned, checksummed FMU-state format;
//! - [`logger`]: log categories and the master's callback;
//! - [`exports`]: the `extern "C"` `fmi2*` functions, one delegation each.

pub mod exports;
pub mod instance;
pub mod logger;
pub mod serialize;
pub mod state;
pub mod variables;

use fmi::fmi2::binding as fmi2;

/// An FMI status, as the safe layer returns it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Status {
    /// fmi2OK.
    Ok,
    /// fmi2Warning.
    Warning,
    /// fmi2Discard.
    Discard,
    /// fmi2Error: the call was refused and changed nothing.
    Error,
    /// fmi2Fatal: the instance is unusable.
    Fatal,
}

impl Status {
    /// The C value.
    pub fn to_fmi2(self) -> fmi2::fmi2Status {
        match self {
            Status::Ok => fmi2::fmi2Status_fmi2OK,
            Status::Warning => fmi2::fmi2Status_fmi2Warning,
            Status::Discard => fmi2::fmi2Status_fmi2Discard,
            Status::Error => fmi2::fmi2Status_fmi2Error,
            Status::Fatal => fmi2::fmi2Status_fmi2Fatal,
        }
    }
}
