//! The C configuration: its default and its design into a controller, both shared with the
//! microcontroller library (`pfc_capi_common`), here inside `pfc_controller_new`'s panic
//! boundary with the test-only fault hook.

pub(crate) use pfc_capi_common::default_config;
use pfc_capi_common::DesignError;

use super::types::PfcConfig;

/// Reads `*cfg` (NULL refused), checks it and designs the controller
/// ([`pfc_capi_common::design`]).
pub(crate) fn build(cfg: *const PfcConfig) -> Result<pfc_core::PfcController, DesignError> {
    // Inside pfc_controller_new's panic boundary.
    #[cfg(feature = "fault-injection")]
    fmi2_slave::fault::trip("pfc_controller_new");
    // SAFETY: the C API requires `cfg` to be NULL or to point to a readable `PfcConfig`;
    // `design` reads its enum and bool fields as integers before the struct.
    unsafe { pfc_capi_common::design(cfg) }
}
