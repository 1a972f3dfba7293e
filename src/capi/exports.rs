//! The `pfc_*` functions. Each one runs inside the C API's one panic boundary
//! (`panic_boundary`) and reaches the controller only through `with_controller`;
//! none contains `unsafe` code.
//!
//! # Safety
//!
//! The functions that take pointers are `unsafe`: each pointer must be NULL or valid as
//! the function's documentation (copied into the C header) says — a controller from
//! `pfc_controller_new` not yet freed, caller-owned storage of the stated size. The
//! documentation stays as it is in the header, so the lint asking for a `# Safety` section
//! in each is allowed here.
#![allow(clippy::missing_safety_doc)]

use super::boundary::panic_boundary;
use super::config::{build, default_config};
use super::handle::{free_handle, into_handle, with_controller, PfcController};
use super::message::{report, report_status, status_text};
use super::types::{PfcConfig, PfcError, PfcStatus, PFC_MAX_ORDER};
use fmi2_slave::boundary;
use pfc_capi_common::DesignError;
use pfc_core::{ConfigError, InputError};
use std::ffi::{c_char, c_int, CStr};

/// Writes the paper's configuration into `*out`: alpha 0.9, coincidence horizon 8,
/// reduced-order observer with pole 0.5, input limits -315..315, Ts 0.01 s, order 3 and the
/// paper's ARX model.
///
/// `out` is caller-owned storage for one `PfcConfig`; it is overwritten completely.
/// Returns `PFC_OK`, or `PFC_ERROR_NULL_ARGUMENT` when `out` is NULL.
#[no_mangle]
pub unsafe extern "C" fn pfc_config_default(out: *mut PfcConfig) -> PfcStatus {
    panic_boundary("pfc_config_default", std::ptr::null_mut(), || {
        if boundary::write(out, default_config()) {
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
pub unsafe extern "C" fn pfc_controller_new(
    cfg: *const PfcConfig,
    err: *mut PfcError,
) -> *mut PfcController {
    panic_boundary("pfc_controller_new", err, || match build(cfg) {
        Ok(controller) => {
            report(err, PfcStatus::PfcOk, format_args!(""));
            into_handle(controller)
        }
        Err(DesignError::NullConfig) => {
            report(
                err,
                PfcStatus::PfcErrorNullArgument,
                format_args!("argument cfg is NULL"),
            );
            std::ptr::null_mut()
        }
        Err(DesignError::Invalid(refusal)) => {
            report(
                err,
                PfcStatus::PfcErrorInvalidConfig,
                format_args!("{refusal}"),
            );
            std::ptr::null_mut()
        }
    })
}

/// Releases a controller made by `pfc_controller_new`. After the call `c` is dangling and
/// must not be used again. NULL is a no-op; a pointer that is not a live controller is
/// ignored (best effort: freeing twice is undefined behaviour).
#[no_mangle]
pub unsafe extern "C" fn pfc_controller_free(c: *mut PfcController) {
    panic_boundary("pfc_controller_free", std::ptr::null_mut(), || {
        free_handle(c);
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
pub unsafe extern "C" fn pfc_controller_step(
    c: *mut PfcController,
    setpoint: f64,
    position: f64,
    u: *mut f64,
) -> PfcStatus {
    panic_boundary("pfc_controller_step", std::ptr::null_mut(), || {
        if u.is_null() {
            return PfcStatus::PfcErrorNullArgument;
        }
        with_controller(c, |controller| {
            #[cfg(feature = "fault-injection")]
            fmi2_slave::fault::trip("pfc_controller_step");
            match controller.update(setpoint, position) {
                Ok(value) => {
                    boundary::write(u, value);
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
pub unsafe extern "C" fn pfc_controller_reset(c: *mut PfcController) -> PfcStatus {
    panic_boundary("pfc_controller_reset", std::ptr::null_mut(), || {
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
pub unsafe extern "C" fn pfc_controller_set_alpha(
    c: *mut PfcController,
    alpha: f64,
    err: *mut PfcError,
) -> PfcStatus {
    panic_boundary("pfc_controller_set_alpha", err, || {
        retune(c, err, |controller| controller.set_alpha(alpha))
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
pub unsafe extern "C" fn pfc_controller_set_input_limits(
    c: *mut PfcController,
    u_min: f64,
    u_max: f64,
    err: *mut PfcError,
) -> PfcStatus {
    panic_boundary("pfc_controller_set_input_limits", err, || {
        retune(c, err, |controller| {
            controller.set_input_limits(u_min, u_max)
        })
    })
}

/// Shared body of the online changes: applies `change` to the controller behind `c` and
/// fills `*err` (unless NULL) with the outcome; a refused change changes nothing.
fn retune(
    c: *mut PfcController,
    err: *mut PfcError,
    change: impl FnOnce(&mut pfc_core::PfcController) -> Result<(), ConfigError>,
) -> PfcStatus {
    let mut refusal = None;
    let status = with_controller(c, |controller| match change(controller) {
        Ok(()) => PfcStatus::PfcOk,
        Err(e) => {
            refusal = Some(e);
            PfcStatus::PfcErrorInvalidConfig
        }
    });
    report_status(err, status, refusal);
    status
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
pub unsafe extern "C" fn pfc_controller_state_estimate(
    c: *const PfcController,
    x_hat: *mut f64,
    y_hat: *mut f64,
) -> PfcStatus {
    panic_boundary(
        "pfc_controller_state_estimate",
        std::ptr::null_mut(),
        || {
            if y_hat.is_null() {
                return PfcStatus::PfcErrorNullArgument;
            }
            let Some(out) = boundary::slice_mut(x_hat, PFC_MAX_ORDER) else {
                return PfcStatus::PfcErrorNullArgument;
            };
            with_controller(c.cast_mut(), |controller| {
                out.copy_from_slice(controller.state_estimate());
                boundary::write(y_hat, controller.position_estimate());
                PfcStatus::PfcOk
            })
        },
    )
}

/// Writes the input-disturbance estimate `d^(k)` of the last `pfc_controller_step` (units of
/// u) to `*d_hat`: 0 unless the controller was configured with `offset_free`.
///
/// `c` is borrowed and not changed; `d_hat` is caller-owned storage for one double, written
/// only on success. Returns `PFC_OK`, `PFC_ERROR_NULL_ARGUMENT`, `PFC_ERROR_INVALID_HANDLE`
/// or `PFC_ERROR_PANIC`.
#[no_mangle]
pub unsafe extern "C" fn pfc_controller_disturbance_estimate(
    c: *const PfcController,
    d_hat: *mut f64,
) -> PfcStatus {
    panic_boundary(
        "pfc_controller_disturbance_estimate",
        std::ptr::null_mut(),
        || {
            if d_hat.is_null() {
                return PfcStatus::PfcErrorNullArgument;
            }
            with_controller(c.cast_mut(), |controller| {
                boundary::write(d_hat, controller.disturbance_estimate());
                PfcStatus::PfcOk
            })
        },
    )
}

/// Writes the coincidence horizon `n1` in force (samples) to `*n1`: the configured one, or
/// the automatic choice when the configuration had 0.
///
/// `c` is borrowed; `n1` is caller-owned storage for one `uint32_t`, written only on
/// success. Returns `PFC_OK`, `PFC_ERROR_NULL_ARGUMENT`, `PFC_ERROR_INVALID_HANDLE` or
/// `PFC_ERROR_PANIC`.
#[no_mangle]
pub unsafe extern "C" fn pfc_controller_coincidence_horizon(
    c: *const PfcController,
    n1: *mut u32,
) -> PfcStatus {
    panic_boundary(
        "pfc_controller_coincidence_horizon",
        std::ptr::null_mut(),
        || {
            if n1.is_null() {
                return PfcStatus::PfcErrorNullArgument;
            }
            with_controller(c.cast_mut(), |controller| {
                // The law caps n1 at 1000, so it always fits.
                let value = u32::try_from(controller.coincidence_horizon()).unwrap_or(u32::MAX);
                boundary::write(n1, value);
                PfcStatus::PfcOk
            })
        },
    )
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
