//! The PneumaticPFC C API for microcontrollers: the `pfc_*` functions of the host library
//! (`include/pneumatic_pfc.h`) over the same control law, as a `no_std` static library with
//! no heap, declared in `embedded/include/pneumatic_pfc_embedded.h` (cbindgen, from this file
//! and the shared `capi-common/src/lib.rs`, by the root crate's build script;
//! `tests/c_header.rs` there fails when the checked-in copy differs). The configuration
//! struct, its default, its checks and the controller's design are those of the host
//! library, from the crate `pneumatic-pfc-capi-common`.
//!
//! What differs from the host API, and why:
//!
//! - Storage: the controller lives in memory the caller provides, a `PfcControllerStorage`
//!   (for example a `static`), or any `pfc_controller_size()` bytes aligned to
//!   `PFC_CONTROLLER_STORAGE_ALIGN`. `pfc_controller_init` replaces `pfc_controller_new`, and
//!   there is no `pfc_controller_free`: nothing was allocated.
//! - Panics: there is no unwinding to catch on a microcontroller (the thumb targets abort), so
//!   `PFC_ERROR_PANIC` is gone. The update path cannot panic: `make embedded` checks in the
//!   built library that no panic can be reached from `pfc_controller_step` and the functions
//!   that only read or reset a controller (`examples/embedded/panic_paths.py`). Any other panic
//!   (a bug in the design code of `pfc_controller_init` or `pfc_controller_set_alpha`) calls
//!   the firmware's `pfc_panic()`, which puts the actuator into its safe state.
//! - `PFC_ERROR_INVALID_STORAGE`: the storage given to `pfc_controller_init` is too small or
//!   misaligned.
//!
//! There is no global state: every function works on its arguments only, so any number of
//! controllers may run side by side, each in its own storage. A controller must not be used
//! from an interrupt and from the main loop at the same time.
//!
//! On the host (tests, clippy) the crate builds with std; for a target without an operating
//! system (`target_os = "none"`) it is `no_std` and brings its own panic handler.
#![cfg_attr(target_os = "none", no_std)]
#![deny(missing_docs, unsafe_op_in_unsafe_fn)]

mod ffi;

use core::ffi::{c_char, c_int, c_void, CStr};
use core::fmt;
use ffi::StorageError;
use pfc_capi_common::{default_config, write_message, DesignError};
pub use pfc_capi_common::{PfcConfig, PfcObserverKind, PFC_ERROR_MESSAGE_SIZE, PFC_MAX_ORDER};
use pfc_core::{ConfigError, InputError};

/// Bytes of a `PfcControllerStorage`: enough for one controller on every supported target
/// (`pfc_controller_size()` is the exact need of this build).
pub const PFC_CONTROLLER_STORAGE_SIZE: usize = 3072;

/// `PFC_CONTROLLER_STORAGE_SIZE` in 64-bit words: the length of `PfcControllerStorage::opaque`.
pub const PFC_CONTROLLER_STORAGE_WORDS: usize = 384;

/// Alignment, in bytes, that controller storage needs.
pub const PFC_CONTROLLER_STORAGE_ALIGN: usize = 8;

// The C constants are literals (cbindgen copies literals only); they must hold.
const _: () = assert!(PFC_CONTROLLER_STORAGE_WORDS * 8 == PFC_CONTROLLER_STORAGE_SIZE);
const _: () = assert!(core::mem::size_of::<PfcController>() <= PFC_CONTROLLER_STORAGE_SIZE);
const _: () =
    assert!(core::mem::align_of::<PfcControllerStorage>() == PFC_CONTROLLER_STORAGE_ALIGN);
const _: () = assert!(core::mem::size_of::<PfcControllerStorage>() == PFC_CONTROLLER_STORAGE_SIZE);

/// The outcome of a `pfc_*` call. `PFC_OK` is 0; every error is positive.
/// `pfc_status_message` describes each one. The values are those of the host API, which
/// has one more, 5, for a caught panic; none is caught here (see `pfc_panic`).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[allow(clippy::enum_variant_names)] // the C names carry the PFC_ prefix
pub enum PfcStatus {
    /// Success.
    PfcOk = 0,
    /// A pointer argument was NULL. Nothing was done.
    PfcErrorNullArgument = 1,
    /// The controller pointer does not point to a controller made by `pfc_controller_init`
    /// (for example zero-filled storage). Nothing was done.
    PfcErrorInvalidHandle = 2,
    /// A parameter is invalid; `PfcError::message` names it and its allowed range.
    /// Nothing was changed.
    PfcErrorInvalidConfig = 3,
    /// The setpoint or the position is NaN or infinite, or so large that the state estimate
    /// would overflow. The controller's state is unchanged and the output was not written.
    PfcErrorInvalidInput = 4,
    /// The storage given to `pfc_controller_init` is smaller than `pfc_controller_size()` or
    /// not aligned to `PFC_CONTROLLER_STORAGE_ALIGN`. Nothing was written to it.
    PfcErrorInvalidStorage = 6,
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

    /// The message's bytes, up to its NUL (for Rust callers).
    pub fn message_bytes(&self) -> impl Iterator<Item = u8> + '_ {
        self.message
            .iter()
            .take_while(|&&c| c != 0)
            .map(|&c| c as u8)
    }
}

impl Default for PfcError {
    fn default() -> Self {
        Self::new()
    }
}

/// Storage for one controller, for the caller to place where it likes (a `static`, a
/// member of its own struct): `PFC_CONTROLLER_STORAGE_SIZE` bytes aligned to
/// `PFC_CONTROLLER_STORAGE_ALIGN`. Its contents are private; zero-filled storage holds no
/// controller (calls on it return `PFC_ERROR_INVALID_HANDLE`).
#[repr(C)]
pub struct PfcControllerStorage {
    /// Opaque (64-bit words, for the alignment).
    pub opaque: [u64; PFC_CONTROLLER_STORAGE_WORDS],
}

/// The opaque controller, inside caller-provided storage: the pointer that
/// `pfc_controller_init` returns.
pub struct PfcController {
    magic: u32,
    controller: pfc_core::PfcController,
}

/// Marks storage that holds a controller ("PFCE").
const MAGIC: u32 = 0x5046_4345;

impl PfcController {
    fn is_live(&self) -> bool {
        self.magic == MAGIC
    }
}

/// Stores the outcome in `*err` unless `err` is NULL.
fn report(err: *mut PfcError, code: PfcStatus, message: fmt::Arguments<'_>) {
    if err.is_null() {
        return;
    }
    let mut record = PfcError::new();
    record.code = code;
    write_message(&mut record.message, message);
    ffi::write(err, record);
}

/// Runs `f` on the controller behind `c`; NULL and storage without a controller are refused.
fn with_controller(
    c: *mut PfcController,
    f: impl FnOnce(&mut pfc_core::PfcController) -> PfcStatus,
) -> PfcStatus {
    if c.is_null() {
        return PfcStatus::PfcErrorNullArgument;
    }
    match ffi::controller_mut(c) {
        Some(handle) => f(&mut handle.controller),
        None => PfcStatus::PfcErrorInvalidHandle,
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
    match ffi::controller_ref(c) {
        Some(handle) => f(&handle.controller),
        None => PfcStatus::PfcErrorInvalidHandle,
    }
}

/// Writes the paper's configuration into `*out`: alpha 0.9, coincidence horizon 8,
/// reduced-order observer with pole 0.5, input limits -315..315, Ts 0.01 s, order 3 and the
/// paper's ARX model.
///
/// `out` is caller-owned storage for one `PfcConfig`; it is overwritten completely.
/// Returns `PFC_OK`, or `PFC_ERROR_NULL_ARGUMENT` when `out` is NULL.
#[no_mangle]
pub extern "C" fn pfc_config_default(out: *mut PfcConfig) -> PfcStatus {
    if ffi::write(out, default_config()) {
        PfcStatus::PfcOk
    } else {
        PfcStatus::PfcErrorNullArgument
    }
}

/// The number of bytes a controller needs in this build (at most
/// `PFC_CONTROLLER_STORAGE_SIZE`), for callers that provide their own storage.
#[no_mangle]
pub extern "C" fn pfc_controller_size() -> usize {
    core::mem::size_of::<PfcController>()
}

/// Validates `*cfg` and creates a controller at rest (state estimate zero, last input 0) in
/// the caller's `storage` of `storage_size` bytes: a `PfcControllerStorage`, or any
/// `pfc_controller_size()` bytes aligned to `PFC_CONTROLLER_STORAGE_ALIGN`.
///
/// Returns the controller, a pointer into `storage` that stays valid as long as the storage
/// does, or NULL when `storage` or `cfg` is NULL (`PFC_ERROR_NULL_ARGUMENT`), the storage is
/// too small or misaligned (`PFC_ERROR_INVALID_STORAGE`) or a parameter is invalid
/// (`PFC_ERROR_INVALID_CONFIG`, including an `observer` value that is not a
/// `PfcObserverKind`). On error the storage is not written: a controller it held stays as it
/// was. Initialising storage that holds a controller replaces it; nothing needs freeing.
/// The design runs here, once (pole placement, the law's horizon search when
/// `coincidence_horizon` is 0): call it at start-up, not from the control interrupt.
///
/// `cfg` is borrowed for the call only; the controller keeps its own copy. `err` may be
/// NULL. Otherwise it is caller-owned storage that receives the outcome: the code, and a
/// message naming the refused parameter and its allowed range (empty on success).
#[no_mangle]
pub extern "C" fn pfc_controller_init(
    storage: *mut c_void,
    storage_size: usize,
    cfg: *const PfcConfig,
    err: *mut PfcError,
) -> *mut PfcController {
    if storage.is_null() {
        report(
            err,
            PfcStatus::PfcErrorNullArgument,
            format_args!("argument storage is NULL"),
        );
        return core::ptr::null_mut();
    }
    let controller = match ffi::design(cfg) {
        Ok(controller) => controller,
        Err(DesignError::NullConfig) => {
            report(
                err,
                PfcStatus::PfcErrorNullArgument,
                format_args!("argument cfg is NULL"),
            );
            return core::ptr::null_mut();
        }
        Err(DesignError::Invalid(refusal)) => {
            report(
                err,
                PfcStatus::PfcErrorInvalidConfig,
                format_args!("{refusal}"),
            );
            return core::ptr::null_mut();
        }
    };
    let placed = ffi::place_controller(
        storage,
        storage_size,
        PfcController {
            magic: MAGIC,
            controller,
        },
    );
    match placed {
        Ok(c) => {
            report(err, PfcStatus::PfcOk, format_args!(""));
            c
        }
        Err(StorageError::Null) => {
            report(
                err,
                PfcStatus::PfcErrorNullArgument,
                format_args!("argument storage is NULL"),
            );
            core::ptr::null_mut()
        }
        Err(StorageError::Unusable) => {
            report(
                err,
                PfcStatus::PfcErrorInvalidStorage,
                format_args!(
                    "argument storage ({storage_size} bytes) is unusable: allowed is at least \
                     pfc_controller_size() = {} bytes aligned to {} bytes",
                    pfc_controller_size(),
                    PFC_CONTROLLER_STORAGE_ALIGN
                ),
            );
            core::ptr::null_mut()
        }
    }
}

/// One control update: takes the setpoint `r(k)` and the measured position `y(k)` (mm),
/// writes the applied input `u(k)` (clipped to the input limits) to `*u` and advances the
/// observer with it. Call it once per sample period, for example from the timer interrupt.
/// Bounded time: no loop depends on anything but the model order (at most 8), and it cannot
/// panic.
///
/// `c` is borrowed (still owned by the caller); `u` is caller-owned storage for one double,
/// written only on success. Returns `PFC_OK`; `PFC_ERROR_NULL_ARGUMENT` if `c` or `u` is
/// NULL; `PFC_ERROR_INVALID_INPUT` if `setpoint` or `position` is NaN or infinite (or so
/// large that the state estimate would overflow), in which case the controller's state is
/// unchanged and `*u` is not written; `PFC_ERROR_INVALID_HANDLE` (see `PfcStatus`).
#[no_mangle]
pub extern "C" fn pfc_controller_step(
    c: *mut PfcController,
    setpoint: f64,
    position: f64,
    u: *mut f64,
) -> PfcStatus {
    if u.is_null() {
        return PfcStatus::PfcErrorNullArgument;
    }
    with_controller(c, |controller| {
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
}

/// Returns the controller to its state just after `pfc_controller_init` (state estimate
/// zero, last input 0), keeping its configuration, including an alpha or input limits set
/// since. `c` is borrowed.
///
/// Returns `PFC_OK`, `PFC_ERROR_NULL_ARGUMENT` or `PFC_ERROR_INVALID_HANDLE`.
#[no_mangle]
pub extern "C" fn pfc_controller_reset(c: *mut PfcController) -> PfcStatus {
    with_controller(c, |controller| {
        controller.reset();
        PfcStatus::PfcOk
    })
}

/// Retunes the reference-trajectory pole online, `0 < alpha <= 1`. The running state is
/// kept, so the next `pfc_controller_step` continues smoothly with the new law. The
/// coincidence horizon in force is kept, also when it was chosen automatically. It
/// recomputes the law (about `n1` small matrix products): call it between updates.
///
/// `c` is borrowed. `err` may be NULL; otherwise it is caller-owned storage that receives
/// the outcome. Returns `PFC_OK`; `PFC_ERROR_INVALID_CONFIG` for an invalid alpha, in which
/// case nothing changes; `PFC_ERROR_NULL_ARGUMENT` or `PFC_ERROR_INVALID_HANDLE`.
#[no_mangle]
pub extern "C" fn pfc_controller_set_alpha(
    c: *mut PfcController,
    alpha: f64,
    err: *mut PfcError,
) -> PfcStatus {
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
}

/// Changes the input limits online (finite, `u_min < u_max`); they apply from the next
/// `pfc_controller_step`.
///
/// `c` is borrowed. `err` may be NULL; otherwise it is caller-owned storage that receives
/// the outcome. Returns `PFC_OK`; `PFC_ERROR_INVALID_CONFIG` for invalid limits, in which
/// case nothing changes; `PFC_ERROR_NULL_ARGUMENT` or `PFC_ERROR_INVALID_HANDLE`.
#[no_mangle]
pub extern "C" fn pfc_controller_set_input_limits(
    c: *mut PfcController,
    u_min: f64,
    u_max: f64,
    err: *mut PfcError,
) -> PfcStatus {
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
/// pointer is NULL; `PFC_ERROR_INVALID_HANDLE`.
#[no_mangle]
pub extern "C" fn pfc_controller_state_estimate(
    c: *const PfcController,
    x_hat: *mut f64,
    y_hat: *mut f64,
) -> PfcStatus {
    if y_hat.is_null() {
        return PfcStatus::PfcErrorNullArgument;
    }
    let Some(out) = ffi::array_mut::<f64, PFC_MAX_ORDER>(x_hat) else {
        return PfcStatus::PfcErrorNullArgument;
    };
    with_controller_ref(c, |controller| {
        *out = *controller.state_estimate();
        ffi::write(y_hat, controller.position_estimate());
        PfcStatus::PfcOk
    })
}

/// Writes the input-disturbance estimate `d^(k)` of the last `pfc_controller_step` (units of
/// u) to `*d_hat`: 0 unless the controller was configured with `offset_free`.
///
/// `c` is borrowed and not changed; `d_hat` is caller-owned storage for one double, written
/// only on success. Returns `PFC_OK`, `PFC_ERROR_NULL_ARGUMENT` or
/// `PFC_ERROR_INVALID_HANDLE`.
#[no_mangle]
pub extern "C" fn pfc_controller_disturbance_estimate(
    c: *const PfcController,
    d_hat: *mut f64,
) -> PfcStatus {
    if d_hat.is_null() {
        return PfcStatus::PfcErrorNullArgument;
    }
    with_controller_ref(c, |controller| {
        ffi::write(d_hat, controller.disturbance_estimate());
        PfcStatus::PfcOk
    })
}

/// Writes the coincidence horizon `n1` in force (samples) to `*n1`: the configured one, or
/// the automatic choice when the configuration had 0.
///
/// `c` is borrowed; `n1` is caller-owned storage for one `uint32_t`, written only on
/// success. Returns `PFC_OK`, `PFC_ERROR_NULL_ARGUMENT` or `PFC_ERROR_INVALID_HANDLE`.
#[no_mangle]
pub extern "C" fn pfc_controller_coincidence_horizon(
    c: *const PfcController,
    n1: *mut u32,
) -> PfcStatus {
    if n1.is_null() {
        return PfcStatus::PfcErrorNullArgument;
    }
    with_controller_ref(c, |controller| {
        // The law caps n1 at 1000, so it always fits.
        let value = u32::try_from(controller.coincidence_horizon()).unwrap_or(u32::MAX);
        ffi::write(n1, value);
        PfcStatus::PfcOk
    })
}

/// The static description of a status code.
fn status_text(code: c_int) -> &'static CStr {
    const OK: c_int = PfcStatus::PfcOk as c_int;
    const NULL_ARGUMENT: c_int = PfcStatus::PfcErrorNullArgument as c_int;
    const INVALID_HANDLE: c_int = PfcStatus::PfcErrorInvalidHandle as c_int;
    const INVALID_CONFIG: c_int = PfcStatus::PfcErrorInvalidConfig as c_int;
    const INVALID_INPUT: c_int = PfcStatus::PfcErrorInvalidInput as c_int;
    const INVALID_STORAGE: c_int = PfcStatus::PfcErrorInvalidStorage as c_int;
    match code {
        OK => c"success",
        NULL_ARGUMENT => c"a pointer argument is NULL",
        INVALID_HANDLE => c"the controller pointer does not point to an initialised controller",
        INVALID_CONFIG => c"a parameter is invalid",
        INVALID_INPUT => c"setpoint or position is not a finite number, or too large",
        INVALID_STORAGE => c"the controller storage is too small or misaligned",
        _ => c"unknown status code",
    }
}

/// A static, NUL-terminated English description of a status code (a `PfcStatus` value;
/// any other number gives "unknown status code"). The string is owned by the library,
/// lives for the whole program and must not be modified. Never NULL.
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
/// string is owned by the library, lives for the whole program and must not be modified.
/// Never NULL.
#[no_mangle]
pub extern "C" fn pfc_version() -> *const c_char {
    VERSION.as_ptr()
}
