//! The C configuration: the default `PfcConfig`, reading one out of C memory (its `enum`
//! and `bool` fields checked as the integers C may have stored), and its conversion to the
//! core's `PfcConfig` with the C API's own `order` check.
#![allow(unsafe_code)]

use super::types::{PfcConfig, PfcObserverKind, PFC_MAX_ORDER};
use pfc_core::params::{ParamValue, PARAMETERS};
use pfc_core::{ConfigError, ObserverKind};
use std::fmt;

/// The default configuration, as a Rust value: every parameter of the table at its default
/// (`pfc_core::PfcConfig::paper()`), and `order`, which only the C API has, at the paper
/// model's 3.
pub(crate) fn default_config() -> PfcConfig {
    let mut cfg = PfcConfig {
        alpha: 0.0,
        coincidence_horizon: 0,
        observer: PfcObserverKind::PfcObserverReducedOrder,
        observer_pole: 0.0,
        u_min: 0.0,
        u_max: 0.0,
        sample_period: 0.0,
        offset_free: false,
        order: 3,
        a: [0.0; PFC_MAX_ORDER],
        b: [0.0; PFC_MAX_ORDER],
        hold_band: 0.0,
    };
    for p in &PARAMETERS {
        for i in 0..p.len() {
            put_c_value(&mut cfg, p.c_field, i, p.default_value(i));
        }
    }
    cfg
}

// The C enum's values are the table's observer codes.
const _: () = assert!(
    PfcObserverKind::PfcObserverFullOrder as i32 == ObserverKind::FullOrder.code()
        && PfcObserverKind::PfcObserverReducedOrder as i32 == ObserverKind::ReducedOrder.code()
);

/// Entry `index` of the C struct's field `c_field` (a [`Parameter::c_field`] of the table)
/// as the table's value type; `None` for a name the C struct does not have.
///
/// [`Parameter::c_field`]: pfc_core::params::Parameter::c_field
pub(crate) fn c_value(cfg: &PfcConfig, c_field: &str, index: usize) -> Option<ParamValue> {
    let real = |v: f64| Some(ParamValue::Real(v));
    match c_field {
        "alpha" => real(cfg.alpha),
        "coincidence_horizon" => Some(ParamValue::Integer(
            i32::try_from(cfg.coincidence_horizon).unwrap_or(i32::MAX),
        )),
        "observer" => Some(ParamValue::Integer(cfg.observer as i32)),
        "observer_pole" => real(cfg.observer_pole),
        "u_min" => real(cfg.u_min),
        "u_max" => real(cfg.u_max),
        "sample_period" => real(cfg.sample_period),
        "offset_free" => Some(ParamValue::Boolean(cfg.offset_free)),
        "hold_band" => real(cfg.hold_band),
        "a" => cfg.a.get(index).copied().and_then(real),
        "b" => cfg.b.get(index).copied().and_then(real),
        _ => None,
    }
}

/// Stores `value` (a default of the table, so of the field's type and range) in the C
/// struct's field `c_field`.
fn put_c_value(cfg: &mut PfcConfig, c_field: &str, index: usize, value: ParamValue) {
    match (c_field, value) {
        ("alpha", ParamValue::Real(v)) => cfg.alpha = v,
        ("coincidence_horizon", ParamValue::Integer(n)) => {
            cfg.coincidence_horizon = u32::try_from(n).unwrap_or(0)
        }
        ("observer", ParamValue::Integer(code)) => {
            if let Some(kind) = ObserverKind::from_code(code) {
                cfg.observer = observer_to_c(kind);
            }
        }
        ("observer_pole", ParamValue::Real(v)) => cfg.observer_pole = v,
        ("u_min", ParamValue::Real(v)) => cfg.u_min = v,
        ("u_max", ParamValue::Real(v)) => cfg.u_max = v,
        ("sample_period", ParamValue::Real(v)) => cfg.sample_period = v,
        ("offset_free", ParamValue::Boolean(v)) => cfg.offset_free = v,
        ("hold_band", ParamValue::Real(v)) => cfg.hold_band = v,
        ("a", ParamValue::Real(v)) => cfg.a[index] = v,
        ("b", ParamValue::Real(v)) => cfg.b[index] = v,
        _ => {}
    }
}

fn observer_to_c(kind: ObserverKind) -> PfcObserverKind {
    match kind {
        ObserverKind::FullOrder => PfcObserverKind::PfcObserverFullOrder,
        ObserverKind::ReducedOrder => PfcObserverKind::PfcObserverReducedOrder,
    }
}

/// The core's `PfcConfig` of a C configuration: every parameter of the table read from its
/// C field and stored through the table, which checks it on its own (the first value out
/// of its range is the error, naming the parameter and its range, as
/// `pfc_core::PfcConfig::validate` words it).
pub(crate) fn to_core(cfg: &PfcConfig) -> Result<pfc_core::PfcConfig, ConfigError> {
    let mut core = pfc_core::PfcConfig::paper();
    for p in &PARAMETERS {
        for i in 0..p.len() {
            // Every c_field of the table is a field of the C struct (tested below).
            if let Some(value) = c_value(cfg, p.c_field, i) {
                p.set(&mut core, i, value)?;
            }
        }
    }
    Ok(core)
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
    let core = to_core(cfg).map_err(Refusal::Core)?;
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_parameter_of_the_table_has_its_c_field() {
        let cfg = default_config();
        for p in &PARAMETERS {
            for i in 0..p.len() {
                assert_eq!(
                    c_value(&cfg, p.c_field, i),
                    Some(p.default_value(i)),
                    "C field {} [{i}] of {}",
                    p.c_field,
                    p.name
                );
            }
        }
    }

    #[test]
    fn the_default_c_configuration_converts_to_the_papers() {
        assert_eq!(to_core(&default_config()), Ok(pfc_core::PfcConfig::paper()));
    }
}
