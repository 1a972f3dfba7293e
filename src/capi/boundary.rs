//! The panic boundary of every `pfc_*` function: `panic_boundary` runs the body and turns
//! a panic into the function's panic value (`OnPanic`), reporting it in the error record
//! when the function has one. The controller is poisoned on the way (see
//! `handle::with_controller`), so no panic crosses into C and a controller that panicked
//! stays unusable.

use super::handle::PfcController;
use super::message::report;
use super::types::{PfcError, PfcStatus};

/// What a `pfc_*` function returns when a panic was caught in it.
pub(crate) trait OnPanic {
    /// The panic value.
    fn on_panic() -> Self;
}

impl OnPanic for PfcStatus {
    fn on_panic() -> Self {
        PfcStatus::PfcErrorPanic
    }
}

impl OnPanic for () {
    fn on_panic() {}
}

impl OnPanic for *mut PfcController {
    fn on_panic() -> Self {
        std::ptr::null_mut()
    }
}

/// Runs `body`, the body of the export `function`; a panic in it gives `T::on_panic()` and,
/// unless `err` is NULL, `PFC_ERROR_PANIC` in `*err`.
#[inline]
pub(crate) fn panic_boundary<T: OnPanic>(
    function: &str,
    err: *mut PfcError,
    body: impl FnOnce() -> T,
) -> T {
    fmi2_slave::boundary::catch_panic(
        || {
            report(
                err,
                PfcStatus::PfcErrorPanic,
                format_args!("panic caught in {function}"),
            );
            T::on_panic()
        },
        body,
    )
}
