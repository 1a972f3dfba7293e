//! The C API: `pfc_*` functions over the controller core, declared in
//! `include/pneumatic_pfc.h`.
//!
//! cbindgen generates that header from this file alone (see `build.rs` and `cbindgen.toml`),
//! so every item here is C-facing and every doc comment is copied into the header. The
//! checked-in header must equal the generated one (`tests/c_header.rs`).
//!
//! Conventions, the same for every function:
//!
//! - Ownership: a `PfcController` is created by `pfc_controller_new` and owned by the
//!   caller until it passes it to `pfc_controller_free`, exactly once. Every other pointer
//!   argument is borrowed for the duration of the call only: the library keeps no pointer
//!   the caller gave it, and the caller keeps no pointer into the library except the
//!   controller handle and the static strings of `pfc_version` and `pfc_status_message`.
//! - Errors: a function that can fail returns a `PfcStatus`. A NULL pointer argument gives
//!   `PFC_ERROR_NULL_ARGUMENT` and changes nothing; out-arguments are written only on
//!   success.
//! - Panics: no Rust panic crosses the boundary. A caught panic gives `PFC_ERROR_PANIC` and
//!   marks the controller unusable (every later call on it returns `PFC_ERROR_PANIC`; it
//!   must still be freed).
//! - Threads: a controller may be moved between threads but not used from two threads at
//!   once. Functions without a controller argument are thread-safe.
//!
//! No function here contains `unsafe` code: every raw-pointer operation is in
//! [`crate::ffi`].

use crate::ffi::{self, ConfigReadError, Handle};
use pfc_core::{ConfigError, InputError, ObserverKind};
use std::ffi::{c_char, c_int, CStr};
use std::fmt::{self, Write as _};
use std::panic::{catch_unwind, AssertUnwindSafe};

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

/// Writes into a `PfcError::message`, truncating at a character boundary so that the
/// terminating NUL always fits.
struct MessageWriter<'a> {
    buf: &'a mut [c_char; PFC_ERROR_MESSAGE_SIZE],
    len: usize,
    full: bool,
}

impl fmt::Write for MessageWriter<'_> {
    fn write_str(&mut self, s: &str) -> fmt::Result {
        for ch in s.chars() {
            let mut utf8 = [0u8; 4];
            let bytes = ch.encode_utf8(&mut utf8).as_bytes();
            if self.full || self.len + bytes.len() >= PFC_ERROR_MESSAGE_SIZE {
                self.full = true; // truncated: drop the rest
                return Ok(());
            }
            for &b in bytes {
                self.buf[self.len] = b as c_char;
                self.len += 1;
            }
        }
        Ok(())
    }
}

/// A `PfcError` for `code` with `message` (truncated to fit).
fn error_record(code: PfcStatus, message: fmt::Arguments<'_>) -> PfcError {
    let mut record = PfcError::new();
    record.code = code;
    let mut writer = MessageWriter {
        buf: &mut record.message,
        len: 0,
        full: false,
    };
    // MessageWriter never fails; a failing Display impl just leaves the message short.
    let _ = writer.write_fmt(message);
    record
}

/// Stores the outcome in `*err` unless `err` is NULL.
fn report(err: *mut PfcError, code: PfcStatus, message: fmt::Arguments<'_>) {
    if !err.is_null() {
        ffi::write(err, error_record(code, message));
    }
}

/// The opaque controller handle. Created by `pfc_controller_new`, owned by the caller,
/// released by `pfc_controller_free`.
pub struct PfcController {
    magic: u64,
    controller: pfc_core::PfcController,
    poisoned: bool,
}

/// Marks a live controller ("PFC_CAPI").
const MAGIC: u64 = 0x5046_435f_4341_5049;

impl Handle for PfcController {
    fn is_live(&self) -> bool {
        self.magic == MAGIC
    }

    fn retire(&mut self) {
        self.magic = 0;
    }
}

/// The default configuration, as a Rust value: `pfc_core::PfcConfig::paper()` in C form.
fn default_config() -> PfcConfig {
    let paper = pfc_core::PfcConfig::paper();
    PfcConfig {
        alpha: paper.alpha,
        coincidence_horizon: u32::try_from(paper.coincidence_horizon).unwrap_or(0),
        observer: observer_to_c(paper.observer),
        observer_pole: paper.observer_pole,
        u_min: paper.u_min,
        u_max: paper.u_max,
        sample_period: paper.sample_period,
        offset_free: paper.offset_free,
        order: 3,
        a: paper.a,
        b: paper.b,
    }
}

fn observer_to_c(kind: ObserverKind) -> PfcObserverKind {
    match kind {
        ObserverKind::FullOrder => PfcObserverKind::PfcObserverFullOrder,
        ObserverKind::ReducedOrder => PfcObserverKind::PfcObserverReducedOrder,
    }
}

fn observer_from_c(kind: PfcObserverKind) -> ObserverKind {
    match kind {
        PfcObserverKind::PfcObserverFullOrder => ObserverKind::FullOrder,
        PfcObserverKind::PfcObserverReducedOrder => ObserverKind::ReducedOrder,
    }
}

/// Why a C configuration was refused, with the text for `PfcError::message`.
enum Refusal {
    Core(ConfigError),
    OrderMismatch { given: u32, implied: usize },
}

impl fmt::Display for Refusal {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Refusal::Core(e) => e.fmt(f),
            Refusal::OrderMismatch { given, implied } => write!(
                f,
                "parameter order = {given} does not match the order {implied} implied by \
                 a[1..8], b[1..8]: allowed is 0 (not checked) or {implied}"
            ),
        }
    }
}

/// Validates a C configuration and builds the controller.
fn build(cfg: &PfcConfig) -> Result<pfc_core::PfcController, Refusal> {
    // Inside pfc_controller_new's panic boundary.
    #[cfg(feature = "fault-injection")]
    fmi2_slave::fault::trip("pfc_controller_new");
    let core = pfc_core::PfcConfig {
        a: cfg.a,
        b: cfg.b,
        alpha: cfg.alpha,
        coincidence_horizon: usize::try_from(cfg.coincidence_horizon).unwrap_or(usize::MAX),
        observer: observer_from_c(cfg.observer),
        observer_pole: cfg.observer_pole,
        u_min: cfg.u_min,
        u_max: cfg.u_max,
        sample_period: cfg.sample_period,
        offset_free: cfg.offset_free,
    };
    let model = core.validate().map_err(Refusal::Core)?;
    if cfg.order != 0 && usize::try_from(cfg.order).ok() != Some(model.order()) {
        return Err(Refusal::OrderMismatch {
            given: cfg.order,
            implied: model.order(),
        });
    }
    pfc_core::PfcController::new(&core).map_err(Refusal::Core)
}

/// Runs `f` on the live controller behind `c` inside the panic boundary. NULL, a dead
/// handle and an unusable (poisoned) controller are refused; a panic poisons it.
fn with_controller(
    c: *mut PfcController,
    f: impl FnOnce(&mut pfc_core::PfcController) -> PfcStatus,
) -> PfcStatus {
    if c.is_null() {
        return PfcStatus::PfcErrorNullArgument;
    }
    let Some(handle) = ffi::handle_mut(c) else {
        return PfcStatus::PfcErrorInvalidHandle;
    };
    if handle.poisoned {
        return PfcStatus::PfcErrorPanic;
    }
    match catch_unwind(AssertUnwindSafe(|| f(&mut handle.controller))) {
        Ok(status) => status,
        Err(_) => {
            handle.poisoned = true;
            PfcStatus::PfcErrorPanic
        }
    }
}

/// [`with_controller`] for the functions that only read the controller.
fn with_controller_ref(
    c: *const PfcController,
    f: impl FnOnce(&pfc_core::PfcController) -> PfcStatus,
) -> PfcStatus {
    if c.is_null() {
        return PfcStatus::PfcErrorNullArgument;
    }
    let Some(handle) = ffi::handle_ref(c) else {
        return PfcStatus::PfcErrorInvalidHandle;
    };
    if handle.poisoned {
        return PfcStatus::PfcErrorPanic;
    }
    catch_unwind(AssertUnwindSafe(|| f(&handle.controller))).unwrap_or(PfcStatus::PfcErrorPanic)
}

/// Writes the paper's configuration into `*out`: alpha 0.9, coincidence horizon 8,
/// reduced-order observer with pole 0.5, input limits -315..315, Ts 0.01 s, order 3 and the
/// paper's ARX model.
///
/// `out` is caller-owned storage for one `PfcConfig`; it is overwritten completely.
/// Returns `PFC_OK`, or `PFC_ERROR_NULL_ARGUMENT` when `out` is NULL.
#[no_mangle]
pub extern "C" fn pfc_config_default(out: *mut PfcConfig) -> PfcStatus {
    ffi::guard(PfcStatus::PfcErrorPanic, || {
        if ffi::write(out, default_config()) {
            PfcStatus::PfcOk
        } else {
            PfcStatus::PfcErrorNullArgument
        }
    })
}

/// Validates `*cfg` and creates a controller at rest (state estimate zero, last input 0).
///
/// `cfg` is borrowed for the call only; the controller keeps its own copy. Returns a new
/// controller that the caller owns and must release with `pfc_controller_free`, or NULL
/// when `cfg` is NULL (`PFC_ERROR_NULL_ARGUMENT`), a parameter is invalid
/// (`PFC_ERROR_INVALID_CONFIG`, including an `observer` value that is not a
/// `PfcObserverKind`) or a panic was caught (`PFC_ERROR_PANIC`).
///
/// `err` may be NULL. Otherwise it is caller-owned storage that receives the outcome: the
/// code, and a message naming the refused parameter and its allowed range (empty on
/// success).
#[no_mangle]
pub extern "C" fn pfc_controller_new(
    cfg: *const PfcConfig,
    err: *mut PfcError,
) -> *mut PfcController {
    let created = catch_unwind(|| match ffi::read_config(cfg) {
        Err(ConfigReadError::Null) => {
            report(
                err,
                PfcStatus::PfcErrorNullArgument,
                format_args!("argument cfg is NULL"),
            );
            None
        }
        Err(ConfigReadError::Observer(value)) => {
            report(
                err,
                PfcStatus::PfcErrorInvalidConfig,
                format_args!(
                    "parameter observer = {value} is out of range: allowed is \
                     PFC_OBSERVER_FULL_ORDER (1) or PFC_OBSERVER_REDUCED_ORDER (2)"
                ),
            );
            None
        }
        Err(ConfigReadError::OffsetFree(value)) => {
            report(
                err,
                PfcStatus::PfcErrorInvalidConfig,
                format_args!("parameter offset_free = {value} is out of range: allowed is 0 or 1"),
            );
            None
        }
        Ok(config) => match build(&config) {
            Ok(controller) => {
                report(err, PfcStatus::PfcOk, format_args!(""));
                Some(controller)
            }
            Err(refusal) => {
                report(
                    err,
                    PfcStatus::PfcErrorInvalidConfig,
                    format_args!("{refusal}"),
                );
                None
            }
        },
    });
    match created {
        Ok(Some(controller)) => ffi::into_handle(PfcController {
            magic: MAGIC,
            controller,
            poisoned: false,
        }),
        Ok(None) => std::ptr::null_mut(),
        Err(_) => {
            report(
                err,
                PfcStatus::PfcErrorPanic,
                format_args!("panic caught in pfc_controller_new"),
            );
            std::ptr::null_mut()
        }
    }
}

/// Releases a controller made by `pfc_controller_new`. After the call `c` is dangling and
/// must not be used again. NULL is a no-op; a pointer that is not a live controller is
/// ignored (best effort: freeing twice is undefined behaviour).
#[no_mangle]
pub extern "C" fn pfc_controller_free(c: *mut PfcController) {
    ffi::guard((), || {
        ffi::free_handle(c);
    })
}

/// One control update: takes the setpoint `r(k)` and the measured position `y(k)` (mm),
/// writes the applied input `u(k)` (clipped to the input limits) to `*u` and advances the
/// observer with it. Call it once per sample period.
///
/// `c` is borrowed (still owned by the caller); `u` is caller-owned storage for one double,
/// written only on success. Returns `PFC_OK`; `PFC_ERROR_NULL_ARGUMENT` if `c` or `u` is
/// NULL; `PFC_ERROR_INVALID_INPUT` if `setpoint` or `position` is NaN or infinite (or so
/// large that the state estimate would overflow), in which case the controller's state is
/// unchanged and `*u` is not written;
/// `PFC_ERROR_INVALID_HANDLE` or `PFC_ERROR_PANIC` (see `PfcStatus`).
#[no_mangle]
pub extern "C" fn pfc_controller_step(
    c: *mut PfcController,
    setpoint: f64,
    position: f64,
    u: *mut f64,
) -> PfcStatus {
    ffi::guard(PfcStatus::PfcErrorPanic, || {
        if u.is_null() {
            return PfcStatus::PfcErrorNullArgument;
        }
        with_controller(c, |controller| {
            #[cfg(feature = "fault-injection")]
            fmi2_slave::fault::trip("pfc_controller_step");
            match controller.update(setpoint, position) {
                Ok(value) => {
                    ffi::write(u, value);
                    PfcStatus::PfcOk
                }
                Err(
                    InputError::SetpointNotFinite
                    | InputError::PositionNotFinite
                    | InputError::StateOverflow,
                ) => PfcStatus::PfcErrorInvalidInput,
            }
        })
    })
}

/// Returns the controller to its state just after `pfc_controller_new` (state estimate
/// zero, last input 0), keeping its configuration, including an alpha or input limits set
/// since. `c` is borrowed.
///
/// Returns `PFC_OK`, `PFC_ERROR_NULL_ARGUMENT`, `PFC_ERROR_INVALID_HANDLE` or
/// `PFC_ERROR_PANIC`.
#[no_mangle]
pub extern "C" fn pfc_controller_reset(c: *mut PfcController) -> PfcStatus {
    ffi::guard(PfcStatus::PfcErrorPanic, || {
        with_controller(c, |controller| {
            controller.reset();
            PfcStatus::PfcOk
        })
    })
}

/// Retunes the reference-trajectory pole online, `0 < alpha <= 1`. The running state is
/// kept, so the next `pfc_controller_step` continues smoothly with the new law. The
/// coincidence horizon in force is kept, also when it was chosen automatically.
///
/// `c` is borrowed. `err` may be NULL; otherwise it is caller-owned storage that receives
/// the outcome. Returns `PFC_OK`; `PFC_ERROR_INVALID_CONFIG` for an invalid alpha, in which
/// case nothing changes; `PFC_ERROR_NULL_ARGUMENT`, `PFC_ERROR_INVALID_HANDLE` or
/// `PFC_ERROR_PANIC`.
#[no_mangle]
pub extern "C" fn pfc_controller_set_alpha(
    c: *mut PfcController,
    alpha: f64,
    err: *mut PfcError,
) -> PfcStatus {
    ffi::guard(PfcStatus::PfcErrorPanic, || {
        let mut refusal = None;
        let status = with_controller(c, |controller| match controller.set_alpha(alpha) {
            Ok(()) => PfcStatus::PfcOk,
            Err(e) => {
                refusal = Some(e);
                PfcStatus::PfcErrorInvalidConfig
            }
        });
        report_status(err, status, refusal);
        status
    })
}

/// Changes the input limits online (finite, `u_min < u_max`); they apply from the next
/// `pfc_controller_step`.
///
/// `c` is borrowed. `err` may be NULL; otherwise it is caller-owned storage that receives
/// the outcome. Returns `PFC_OK`; `PFC_ERROR_INVALID_CONFIG` for invalid limits, in which
/// case nothing changes; `PFC_ERROR_NULL_ARGUMENT`, `PFC_ERROR_INVALID_HANDLE` or
/// `PFC_ERROR_PANIC`.
#[no_mangle]
pub extern "C" fn pfc_controller_set_input_limits(
    c: *mut PfcController,
    u_min: f64,
    u_max: f64,
    err: *mut PfcError,
) -> PfcStatus {
    ffi::guard(PfcStatus::PfcErrorPanic, || {
        let mut refusal = None;
        let status = with_controller(c, |controller| {
            match controller.set_input_limits(u_min, u_max) {
                Ok(()) => PfcStatus::PfcOk,
                Err(e) => {
                    refusal = Some(e);
                    PfcStatus::PfcErrorInvalidConfig
                }
            }
        });
        report_status(err, status, refusal);
        status
    })
}

/// Fills `*err` (unless NULL) for a call that returned `status`, with the refusal's text
/// when there is one and the status description otherwise.
fn report_status(err: *mut PfcError, status: PfcStatus, refusal: Option<ConfigError>) {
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

/// Copies out the state estimate `x^(k)` and the position estimate `y^(k) = C x^(k)` (mm)
/// used by the last `pfc_controller_step` (all zero before the first step and after a
/// reset). For the reduced-order observer `y^(k)` is the measurement itself.
///
/// `c` is borrowed and not changed. `x_hat` is caller-owned storage for `PFC_MAX_ORDER`
/// doubles (entries past the model order are written as 0); `y_hat` for one double. Both
/// are written only on success. Returns `PFC_OK`; `PFC_ERROR_NULL_ARGUMENT` if any
/// pointer is NULL; `PFC_ERROR_INVALID_HANDLE` or `PFC_ERROR_PANIC`.
#[no_mangle]
pub extern "C" fn pfc_controller_state_estimate(
    c: *const PfcController,
    x_hat: *mut f64,
    y_hat: *mut f64,
) -> PfcStatus {
    ffi::guard(PfcStatus::PfcErrorPanic, || {
        if y_hat.is_null() {
            return PfcStatus::PfcErrorNullArgument;
        }
        let Some(out) = ffi::slice_mut(x_hat, PFC_MAX_ORDER) else {
            return PfcStatus::PfcErrorNullArgument;
        };
        with_controller_ref(c, |controller| {
            out.copy_from_slice(controller.state_estimate());
            ffi::write(y_hat, controller.position_estimate());
            PfcStatus::PfcOk
        })
    })
}

/// Writes the input-disturbance estimate `d^(k)` of the last `pfc_controller_step` (units of
/// u) to `*d_hat`: 0 unless the controller was configured with `offset_free`.
///
/// `c` is borrowed and not changed; `d_hat` is caller-owned storage for one double, written
/// only on success. Returns `PFC_OK`, `PFC_ERROR_NULL_ARGUMENT`, `PFC_ERROR_INVALID_HANDLE`
/// or `PFC_ERROR_PANIC`.
#[no_mangle]
pub extern "C" fn pfc_controller_disturbance_estimate(
    c: *const PfcController,
    d_hat: *mut f64,
) -> PfcStatus {
    ffi::guard(PfcStatus::PfcErrorPanic, || {
        if d_hat.is_null() {
            return PfcStatus::PfcErrorNullArgument;
        }
        with_controller_ref(c, |controller| {
            ffi::write(d_hat, controller.disturbance_estimate());
            PfcStatus::PfcOk
        })
    })
}

/// Writes the coincidence horizon `n1` in force (samples) to `*n1`: the configured one, or
/// the automatic choice when the configuration had 0.
///
/// `c` is borrowed; `n1` is caller-owned storage for one `uint32_t`, written only on
/// success. Returns `PFC_OK`, `PFC_ERROR_NULL_ARGUMENT`, `PFC_ERROR_INVALID_HANDLE` or
/// `PFC_ERROR_PANIC`.
#[no_mangle]
pub extern "C" fn pfc_controller_coincidence_horizon(
    c: *const PfcController,
    n1: *mut u32,
) -> PfcStatus {
    ffi::guard(PfcStatus::PfcErrorPanic, || {
        if n1.is_null() {
            return PfcStatus::PfcErrorNullArgument;
        }
        with_controller_ref(c, |controller| {
            // The law caps n1 at 1000, so it always fits.
            let value = u32::try_from(controller.coincidence_horizon()).unwrap_or(u32::MAX);
            ffi::write(n1, value);
            PfcStatus::PfcOk
        })
    })
}

/// The static description of a status code.
fn status_text(code: c_int) -> &'static CStr {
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

/// A static, NUL-terminated English description of a status code (a `PfcStatus` value;
/// any other number gives "unknown status code"). The string is owned by the library,
/// lives for the whole program and must not be freed or modified. Never NULL.
#[no_mangle]
pub extern "C" fn pfc_status_message(code: c_int) -> *const c_char {
    status_text(code).as_ptr()
}

/// The library version, `CARGO_PKG_VERSION` of the crate.
const VERSION: &CStr =
    match CStr::from_bytes_with_nul(concat!(env!("CARGO_PKG_VERSION"), "\0").as_bytes()) {
        Ok(v) => v,
        Err(_) => panic!("the package version contains a NUL"),
    };

/// The library version as a static, NUL-terminated string ("MAJOR.MINOR.PATCH"). The
/// string is owned by the library, lives for the whole program and must not be freed or
/// modified. Never NULL.
#[no_mangle]
pub extern "C" fn pfc_version() -> *const c_char {
    VERSION.as_ptr()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_config_is_the_paper_set_up() {
        let cfg = default_config();
        let paper = pfc_core::PfcConfig::paper();
        assert_eq!(cfg.alpha, paper.alpha);
        assert_eq!(cfg.coincidence_horizon as usize, paper.coincidence_horizon);
        assert_eq!(observer_from_c(cfg.observer), paper.observer);
        assert_eq!(cfg.a, paper.a);
        assert_eq!(cfg.b, paper.b);
        assert_eq!(cfg.order as usize, pfc_core::ArxModel::paper().order());
    }

    #[test]
    fn long_messages_are_truncated_at_a_character_boundary_with_room_for_the_nul() {
        let long = "é".repeat(PFC_ERROR_MESSAGE_SIZE);
        let record = error_record(PfcStatus::PfcErrorInvalidConfig, format_args!("x{long}"));
        let text = record.message();
        assert!(text.len() < PFC_ERROR_MESSAGE_SIZE, "{}", text.len());
        assert_eq!(text.len(), 1 + 2 * 127, "'x' then 127 two-byte characters");
        assert_eq!(record.message[text.len()], 0);
    }

    #[test]
    fn a_panic_inside_the_boundary_poisons_the_controller() {
        let c = pfc_controller_new(&default_config(), std::ptr::null_mut());
        assert!(!c.is_null());
        let status = with_controller(c, |_| panic!("deliberate test panic"));
        assert_eq!(status, PfcStatus::PfcErrorPanic);
        let mut u = 0.0;
        assert_eq!(
            pfc_controller_step(c, 100.0, 0.0, &mut u),
            PfcStatus::PfcErrorPanic
        );
        let (mut x, mut y) = ([0.0; PFC_MAX_ORDER], 0.0);
        assert_eq!(
            pfc_controller_state_estimate(c, x.as_mut_ptr(), &mut y),
            PfcStatus::PfcErrorPanic
        );
        pfc_controller_free(c);
    }

    #[test]
    fn every_status_has_its_own_message() {
        let all = [
            PfcStatus::PfcOk,
            PfcStatus::PfcErrorNullArgument,
            PfcStatus::PfcErrorInvalidHandle,
            PfcStatus::PfcErrorInvalidConfig,
            PfcStatus::PfcErrorInvalidInput,
            PfcStatus::PfcErrorPanic,
        ];
        let texts: std::collections::BTreeSet<_> =
            all.iter().map(|&s| status_text(s as c_int)).collect();
        assert_eq!(texts.len(), all.len());
        assert!(!texts.contains(status_text(-1)));
    }
}
