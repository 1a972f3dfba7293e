//! The C API: `pfc_*` functions over the controller core, declared in
//! `include/pneumatic_pfc.h`.
//!
//! cbindgen generates that header from [`types`], [`handle`] and [`exports`], and from the
//! types shared with the microcontroller library in `capi-common/` (see `build.rs` and
//! `cbindgen.toml`), so every public item there is C-facing and every doc comment is
//! copied into the header. The checked-in header must equal the generated one
//! (`tests/c_header.rs`). The files, by job:
//!
//! - [`types`]: the C types (status, observer kind, configuration, error record);
//! - [`message`]: the error record's text and each status's description;
//! - [`config`]: the default configuration and the design of a controller from one in C
//!   memory (both from `pfc_capi_common`, shared with the microcontroller library);
//! - [`handle`]: the controller handle, its live marker and poison flag;
//! - [`boundary`]: the one panic boundary of every function;
//! - [`exports`]: the `pfc_*` functions.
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
//! The exports contain no `unsafe` code: the raw-pointer operations are the generic ones of
//! `fmi2_slave::boundary` and the C API's own in [`handle`] and [`config`].

pub mod boundary;
pub mod config;
pub mod exports;
pub mod handle;
pub mod message;
pub mod types;

pub use exports::*;
pub use handle::PfcController;
pub use types::*;

#[cfg(test)]
mod tests {
    use super::boundary::panic_boundary;
    use super::config::default_config;
    use super::handle::with_controller;
    use super::message::{error_record, status_text};
    use super::*;
    use std::ffi::c_int;

    #[test]
    fn default_config_is_the_paper_set_up() {
        let cfg = default_config();
        let paper = pfc_core::PfcConfig::paper();
        assert_eq!(cfg.alpha, paper.alpha);
        assert_eq!(cfg.coincidence_horizon as usize, paper.coincidence_horizon);
        assert_eq!(cfg.observer as c_int, paper.observer.code());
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
        // SAFETY: a controller of this test, freed at the end; live pointers to locals.
        unsafe {
            let c = pfc_controller_new(&default_config(), std::ptr::null_mut());
            assert!(!c.is_null());
            let status = panic_boundary("test", std::ptr::null_mut(), || {
                with_controller(c, |_| panic!("deliberate test panic"))
            });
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
