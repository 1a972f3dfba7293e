//! What the two C libraries of PneumaticPFC share: the host library (`pneumatic-pfc`,
//! header `include/pneumatic_pfc.h`) and the microcontroller library
//! (`pneumatic-pfc-embedded`, header `embedded/include/pneumatic_pfc_embedded.h`).
//!
//! - the C types both headers declare alike: [`PFC_MAX_ORDER`], [`PFC_ERROR_MESSAGE_SIZE`],
//!   [`PfcObserverKind`] and [`PfcConfig`] (cbindgen reads this file for both headers);
//! - the C configuration's default, read from the parameter table
//!   (`pfc_core::params::PARAMETERS`), and its conversion to the core's `PfcConfig`;
//! - [`design`]: reading a `PfcConfig` out of C memory, checking it and designing the
//!   controller, with the refusal's text;
//! - [`write_message`]: the bounded, NUL-terminated text of an error record.
//!
//! Each library keeps its own `PfcStatus` and `PfcError` (their codes differ: the host
//! library catches panics, the microcontroller library checks caller-provided storage) and
//! its own exports. `no_std`, no allocation.
#![no_std]
#![deny(missing_docs, unsafe_op_in_unsafe_fn)]

use core::ffi::{c_char, c_int};
use core::fmt::{self, Write as _};
use core::mem::size_of;
use pfc_core::params::{ParamValue, PARAMETERS};
use pfc_core::{ConfigError, ObserverKind};

/// Largest supported ARX model order: the length of `PfcConfig::a`, `PfcConfig::b` and of
/// the state estimate copied out by `pfc_controller_state_estimate`.
pub const PFC_MAX_ORDER: usize = 8;

/// Size of `PfcError::message` in bytes, the terminating NUL included.
pub const PFC_ERROR_MESSAGE_SIZE: usize = 256;

// The C constant is a literal (cbindgen copies literals only); it must equal the core's.
const _: () = assert!(PFC_MAX_ORDER == pfc_core::MAX_ORDER);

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

// The C enum's values are the table's observer codes.
const _: () = assert!(
    PfcObserverKind::PfcObserverFullOrder as i32 == ObserverKind::FullOrder.code()
        && PfcObserverKind::PfcObserverReducedOrder as i32 == ObserverKind::ReducedOrder.code()
);

/// Every parameter of a controller: the same set as the FMU's parameters, plus `order`.
///
/// Fill it with `pfc_config_default` (the paper's set-up) and change what you need. The
/// struct is plain data owned by the caller; `pfc_controller_new` (the host library) or
/// `pfc_controller_init` (the microcontroller library) copies it.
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
    /// frozen, or moved onto it by input pulses. Set it to the encoder's resolution. No
    /// effect unless `offset_free`.
    pub hold_band: f64,
}

/// The default configuration: `pfc_core::PfcConfig::paper()`, every parameter of the table
/// at its default (the test `every_parameter_of_the_table_has_its_c_field` compares each
/// field with the table's default), and `order`, which only the C APIs have, at the paper
/// model's 3. A plain field copy, without the table's accessors, so that the
/// microcontroller library's `pfc_config_default` provably cannot panic.
pub fn default_config() -> PfcConfig {
    let paper = pfc_core::PfcConfig::paper();
    PfcConfig {
        alpha: paper.alpha,
        coincidence_horizon: u32::try_from(paper.coincidence_horizon).unwrap_or(0),
        observer: match paper.observer {
            ObserverKind::FullOrder => PfcObserverKind::PfcObserverFullOrder,
            ObserverKind::ReducedOrder => PfcObserverKind::PfcObserverReducedOrder,
        },
        observer_pole: paper.observer_pole,
        u_min: paper.u_min,
        u_max: paper.u_max,
        sample_period: paper.sample_period,
        offset_free: paper.offset_free,
        order: 3,
        a: paper.a,
        b: paper.b,
        hold_band: paper.hold_band,
    }
}

/// Entry `index` of the C struct's field `c_field` (a [`Parameter::c_field`] of the table)
/// as the table's value type; `None` for a name the C struct does not have.
///
/// [`Parameter::c_field`]: pfc_core::params::Parameter::c_field
pub fn c_value(cfg: &PfcConfig, c_field: &str, index: usize) -> Option<ParamValue> {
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

/// The core's `PfcConfig` of a C configuration: every parameter of the table read from its
/// C field and stored through the table, which checks it on its own (the first value out
/// of its range is the error, naming the parameter and its range, as
/// `pfc_core::PfcConfig::validate` words it).
pub fn to_core(cfg: &PfcConfig) -> Result<pfc_core::PfcConfig, ConfigError> {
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

/// Why [`design`] made no controller.
#[derive(Debug, Clone, PartialEq)]
pub enum DesignError {
    /// The configuration pointer is NULL (or misaligned): `PFC_ERROR_NULL_ARGUMENT`.
    NullConfig,
    /// A parameter is invalid: `PFC_ERROR_INVALID_CONFIG`, with this text.
    Invalid(Refusal),
}

/// Why a C configuration was refused, with the text for `PfcError::message`.
#[derive(Debug, Clone, PartialEq)]
pub enum Refusal {
    /// `observer` holds this value, which is no `PfcObserverKind`.
    Observer(c_int),
    /// `offset_free` holds this byte, which is neither 0 nor 1.
    OffsetFree(u8),
    /// The core refused a value or the combination.
    Core(ConfigError),
    /// `order` is neither 0 nor the order `a` and `b` imply.
    OrderMismatch {
        /// The configuration's `order`.
        given: u32,
        /// The order implied by `a` and `b`.
        implied: usize,
    },
}

impl fmt::Display for Refusal {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Refusal::Observer(value) => write!(
                f,
                "parameter observer = {value} is out of range: allowed is \
                 PFC_OBSERVER_FULL_ORDER (1) or PFC_OBSERVER_REDUCED_ORDER (2)"
            ),
            Refusal::OffsetFree(value) => write!(
                f,
                "parameter offset_free = {value} is out of range: allowed is 0 or 1"
            ),
            Refusal::Core(e) => e.fmt(f),
            Refusal::OrderMismatch { given, implied } => write!(
                f,
                "parameter order = {given} does not match the order {implied} implied by \
                 a[1..8], b[1..8]: allowed is 0 (not checked) or {implied}"
            ),
        }
    }
}

/// Reads the configuration at `cfg`, checks it and designs the controller (pole placement,
/// the law; the horizon search when `coincidence_horizon` is 0).
///
/// # Safety
///
/// `cfg` is NULL, or points to `size_of::<PfcConfig>()` readable bytes (the C APIs'
/// contract). Its `observer` and `offset_free` fields may hold any integer: they are read
/// as integers and checked before the struct is read as a Rust value.
pub unsafe fn design(cfg: *const PfcConfig) -> Result<pfc_core::PfcController, DesignError> {
    // SAFETY: forwarded from the caller.
    let cfg = unsafe { read_config(cfg) }?;
    let core = to_core(&cfg).map_err(|e| DesignError::Invalid(Refusal::Core(e)))?;
    let model = core
        .validate()
        .map_err(|e| DesignError::Invalid(Refusal::Core(e)))?;
    if cfg.order != 0 && usize::try_from(cfg.order).ok() != Some(model.order()) {
        return Err(DesignError::Invalid(Refusal::OrderMismatch {
            given: cfg.order,
            implied: model.order(),
        }));
    }
    pfc_core::PfcController::new(&core).map_err(|e| DesignError::Invalid(Refusal::Core(e)))
}

/// Copies a `PfcConfig` out of C memory. C may store any number in the `observer` enum
/// field and any byte in the `bool` field while a Rust enum or `bool` may only hold its
/// declared values, so those fields are read as integers and checked before the struct is
/// read. The enum is as wide as C makes it: an `int` on the host, one byte on the
/// arm-none-eabi targets (their C ABI has short enums, and rustc follows it).
///
/// # Safety
///
/// As [`design`].
unsafe fn read_config(ptr: *const PfcConfig) -> Result<PfcConfig, DesignError> {
    const ENUM_SIZE: usize = size_of::<PfcObserverKind>();
    const _: () = assert!(ENUM_SIZE == 1 || ENUM_SIZE == size_of::<c_int>());
    if ptr.is_null() || !ptr.is_aligned() {
        return Err(DesignError::NullConfig);
    }
    // SAFETY: `ptr` points to a readable `PfcConfig` (the caller's contract); the field is
    // read through a raw pointer as the integer of its size, without making a reference.
    let observer = unsafe {
        let field = core::ptr::addr_of!((*ptr).observer);
        if ENUM_SIZE == 1 {
            c_int::from(field.cast::<u8>().read())
        } else {
            field.cast::<c_int>().read()
        }
    };
    let known = [
        PfcObserverKind::PfcObserverFullOrder,
        PfcObserverKind::PfcObserverReducedOrder,
    ];
    if !known.iter().any(|&k| k as c_int == observer) {
        return Err(DesignError::Invalid(Refusal::Observer(observer)));
    }
    // SAFETY: as above; a `bool` is one byte.
    let offset_free = unsafe { core::ptr::addr_of!((*ptr).offset_free).cast::<u8>().read() };
    if offset_free > 1 {
        return Err(DesignError::Invalid(Refusal::OffsetFree(offset_free)));
    }
    // SAFETY: as above, and every field now holds a valid value of its Rust type.
    Ok(unsafe { ptr.read() })
}

/// Writes `message` into an error record's text, truncated at a character boundary so that
/// the terminating NUL always fits; the rest of `buf` is zero. Cannot panic.
pub fn write_message(buf: &mut [c_char; PFC_ERROR_MESSAGE_SIZE], message: fmt::Arguments<'_>) {
    *buf = [0; PFC_ERROR_MESSAGE_SIZE];
    let mut writer = MessageWriter {
        buf,
        len: 0,
        full: false,
    };
    // MessageWriter never fails; a failing Display impl just leaves the message short.
    let _ = writer.write_fmt(message);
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
            let end = self.len + bytes.len();
            match self.buf.get_mut(self.len..end) {
                Some(room) if !self.full && end < PFC_ERROR_MESSAGE_SIZE => {
                    for (slot, &b) in room.iter_mut().zip(bytes) {
                        *slot = b as c_char;
                    }
                    self.len = end;
                }
                _ => {
                    self.full = true; // truncated: drop the rest
                    return Ok(());
                }
            }
        }
        Ok(())
    }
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

    #[test]
    fn a_message_is_truncated_at_a_character_boundary_with_its_nul() {
        let mut buf = [1 as c_char; PFC_ERROR_MESSAGE_SIZE];
        // 300 two-byte characters: 254 bytes fit (127 characters), then the NUL.
        let long = "é".repeat(300);
        write_message(&mut buf, format_args!("{long}"));
        let len = buf.iter().position(|&c| c == 0).unwrap();
        assert_eq!(len, 254);
        assert!(buf[len..].iter().all(|&c| c == 0));
        write_message(&mut buf, format_args!("short"));
        assert_eq!(
            &buf[..6],
            &[b's', b'h', b'o', b'r', b't', 0].map(|b| b as c_char)
        );
    }
}
