//! The C configuration: the default `PfcConfig`, reading one out of C memory (its `enum`
//! and `bool` fields checked as the integers C may have stored), and its conversion to the
//! core's `PfcConfig` with the C API's own `order` check.
#![allow(unsafe_code)]

use super::types::{PfcConfig, PfcObserverKind};
use pfc_core::{ConfigError, ObserverKind};
use std::fmt;

/// The default configuration, as a Rust value: `pfc_core::PfcConfig::paper()` in C form.
pub(crate) fn default_config() -> PfcConfig {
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

pub(crate) fn observer_from_c(kind: PfcObserverKind) -> ObserverKind {
    match kind {
        PfcObserverKind::PfcObserverFullOrder => ObserverKind::FullOrder,
        PfcObserverKind::PfcObserverReducedOrder => ObserverKind::ReducedOrder,
    }
}

/// Why a C configuration was refused, with the text for `PfcError::message`.
pub(crate) enum Refusal {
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
pub(crate) fn build(cfg: &PfcConfig) -> Result<pfc_core::PfcController, Refusal> {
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

/// Why `read_config` refused a configuration pointer.
pub(crate) enum ConfigReadError {
    /// The pointer is NULL (or misaligned).
    Null,
    /// `observer` holds this value, which is no `PfcObserverKind`.
    Observer(std::ffi::c_int),
    /// `offset_free` holds this byte, which is neither 0 nor 1.
    OffsetFree(u8),
}

/// Copies a `PfcConfig` out of C memory. C may store any `int` in the `observer` enum field
/// and any byte in the `bool` field (through `memset` or a cast) while a Rust enum or `bool`
/// may only hold its declared values, so those fields are read as integers and checked
/// before the struct is read as a Rust value.
pub(crate) fn read_config(ptr: *const PfcConfig) -> Result<PfcConfig, ConfigReadError> {
    const _: () =
        assert!(std::mem::size_of::<PfcObserverKind>() == std::mem::size_of::<std::ffi::c_int>());
    if ptr.is_null() || !ptr.is_aligned() {
        return Err(ConfigReadError::Null);
    }
    // SAFETY: `ptr` points to a readable `PfcConfig` (the C API's contract); the field is
    // read through a raw pointer as the C `int` it is in C, without making a reference.
    let observer = unsafe {
        std::ptr::addr_of!((*ptr).observer)
            .cast::<std::ffi::c_int>()
            .read()
    };
    let known = [
        PfcObserverKind::PfcObserverFullOrder,
        PfcObserverKind::PfcObserverReducedOrder,
    ];
    if !known.iter().any(|&k| k as std::ffi::c_int == observer) {
        return Err(ConfigReadError::Observer(observer));
    }
    // SAFETY: as above; a `bool` is one byte.
    let offset_free = unsafe { std::ptr::addr_of!((*ptr).offset_free).cast::<u8>().read() };
    if offset_free > 1 {
        return Err(ConfigReadError::OffsetFree(offset_free));
    }
    // SAFETY: as above, and every field now holds a valid value of its Rust type.
    Ok(unsafe { ptr.read() })
}
