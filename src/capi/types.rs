//! The C-facing types of the C API: constants, `PfcStatus`, `PfcObserverKind`,
//! `PfcConfig` and `PfcError`. cbindgen copies every item and doc comment of this file into
//! `include/pneumatic_pfc.h`.

use std::ffi::c_char;
use std::fmt;

/// Largest supported ARX model order: the length of `PfcConfig::a`, `PfcConfig::b` and of
/// the state estimate copied out by `pfc_controller_state_estimate`.
pub const PFC_MAX_ORDER: usize = 8;

/// Size of `PfcError::message` in bytes, the terminating NUL included.
pub const PFC_ERROR_MESSAGE_SIZE: usize = 256;

// The C constant is a literal (cbindgen copies literals only); it must equal the core's.
const _: () = assert!(PFC_MAX_ORDER == pfc_core::MAX_ORDER);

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

/// Which state observer estimates the state. The values are those of the FMU's `observer`
/// parameter; 0 is not a valid value, so a zero-filled `PfcConfig` is refused.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PfcObserverKind {
    /// Full-order prediction observer: `x^(k)` is predicted from measurements up to `k - 1`
    /// (the paper's eq. 18).
    PfcObserverFullOrder = 1,
    /// Reduced-order observer of the unmeasured states: `x^1(k)` is the measurement
    /// itself. The paper's default.
    PfcObserverReducedOrder = 2,
}

/// Every parameter of a controller: the same set as the FMU's parameters, plus `order`.
///
/// Fill it with `pfc_config_default` (the paper's set-up) and change what you need. The
/// struct is plain data owned by the caller; `pfc_controller_new` copies it.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PfcConfig {
    /// Reference-trajectory pole, `0 < alpha <= 1` (1 holds the actuator at rest). Default
    /// 0.9.
    pub alpha: f64,
    /// Coincidence horizon `n1` in samples, `1 <= n1 <= 1000`; 0 chooses it automatically.
    /// Default 8 (inferred from the paper's Table 1).
    pub coincidence_horizon: u32,
    /// The observer. Default `PFC_OBSERVER_REDUCED_ORDER`.
    pub observer: PfcObserverKind,
    /// Every observer pole, `0 <= observer_pole < 1` (0 = deadbeat). Default 0.5.
    pub observer_pole: f64,
    /// Lower input limit (valve command units), finite and `< u_max`. Default -315.
    pub u_min: f64,
    /// Upper input limit (valve command units), finite and `> u_min`. Default 315.
    pub u_max: f64,
    /// Sample period Ts in seconds, `> 0`; it records the period the model was identified
    /// at (the law itself is discrete). Default 0.01 s.
    pub sample_period: f64,
    /// Offset-free control (0 = off, the default; 1 = on): the observer also estimates a
    /// constant input disturbance `d` (dead band, friction, gain error) and the law applies
    /// `u - d^`, so the steady-state error vanishes under such model mismatch.
    pub offset_free: bool,
    /// ARX model order, informational: 0 means "do not check"; any other value must equal
    /// the order implied by `a` and `b` (the highest index with a non-zero coefficient), or
    /// the configuration is refused. Default 3.
    pub order: u32,
    /// ARX denominator: `a[i]` is `a_{i+1}` of `A = 1 + a_1 z^-1 + ... + a_8 z^-8`; unused
    /// entries 0. Default the paper's `{-1.932, 1.092, -0.1577}`.
    pub a: [f64; PFC_MAX_ORDER],
    /// ARX numerator: `b[i]` multiplies `u(k-i-1)`; unused entries 0. Default the paper's
    /// `{0.001269, 0.0004517, -0.0003498}`.
    pub b: [f64; PFC_MAX_ORDER],
    /// Hold band of offset-free control, mm, `0 <= hold_band <= 1000` (0 = off, the
    /// default): near the setpoint, a piston held by static friction is kept there with u
    /// frozen, and a breakaway from such a rest is braked. Set it to the encoder's
    /// resolution. No effect unless `offset_free`.
    pub hold_band: f64,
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
