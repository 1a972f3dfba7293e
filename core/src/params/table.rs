//! The rows of the parameter table: one [`Parameter`] per controller parameter, in
//! `modelDescription.xml`'s order, each with its names, type, range, unit, description and
//! its accessors in [`super::PfcConfig`].

use super::{Bound, EnumItem, InFile, ParamType, ParamValue, Parameter, Range};
use crate::model::{A_NAMES, B_NAMES, COEFFICIENT_RANGE};
use crate::observer::ObserverKind;

/// Index of `alpha` in [`PARAMETERS`].
pub(super) const ALPHA: usize = 0;
/// Index of `u_min` in [`PARAMETERS`].
pub(super) const U_MIN: usize = 4;
/// Index of `u_max` in [`PARAMETERS`].
pub(super) const U_MAX: usize = 5;

fn real(value: ParamValue) -> f64 {
    match value {
        ParamValue::Real(v) => v,
        // `Parameter::set` checks the type first.
        _ => f64::NAN,
    }
}

fn integer(value: ParamValue) -> i32 {
    match value {
        ParamValue::Integer(n) => n,
        _ => 0,
    }
}

const ALL_REALS: Range = Range {
    min: Bound::Unbounded,
    max: Bound::Unbounded,
    allowed: COEFFICIENT_RANGE,
};
const INPUT_LIMIT: Range = Range {
    min: Bound::Unbounded,
    max: Bound::Unbounded,
    allowed: "finite u_min < u_max",
};
pub(super) const OBSERVER_ITEMS: [EnumItem; 2] = [
    EnumItem {
        code: ObserverKind::FullOrder.code(),
        xml_name: "full_order",
        toml_name: "full",
    },
    EnumItem {
        code: ObserverKind::ReducedOrder.code(),
        xml_name: "reduced_order",
        toml_name: "reduced",
    },
];

/// Every controller parameter, in `modelDescription.xml`'s order.
pub static PARAMETERS: [Parameter; 11] = [
    Parameter {
        name: "alpha",
        field: "alpha",
        c_field: "alpha",
        toml_key: "alpha",
        in_file: InFile::Optional,
        toml_comment: "reference-trajectory pole, 0 < alpha <= 1",
        fmu_names: &["alpha"],
        ty: ParamType::Real,
        range: Range {
            min: Bound::Exclusive(0.0),
            max: Bound::Inclusive(1.0),
            allowed: "0 < alpha <= 1",
        },
        items: &[],
        unit: None,
        description: "Reference-trajectory pole, 0 < alpha <= 1 (1 holds the actuator at rest)",
        get: |c, _| ParamValue::Real(c.alpha),
        put: |c, _, v| c.alpha = real(v),
    },
    Parameter {
        name: "coincidence_horizon",
        field: "coincidence_horizon",
        c_field: "coincidence_horizon",
        toml_key: "coincidence_horizon",
        in_file: InFile::Optional,
        toml_comment: "n1 in samples, 0 = automatic",
        fmu_names: &["coincidence_horizon"],
        ty: ParamType::Integer,
        range: Range {
            min: Bound::Inclusive(0.0),
            max: Bound::Inclusive(crate::law::MAX_COINCIDENCE_HORIZON as f64),
            allowed: crate::law::COINCIDENCE_HORIZON_RANGE,
        },
        items: &[],
        unit: None,
        description: "Coincidence horizon n1 in samples, 0 (automatic) or 1 <= n1 <= 1000; \
                      0 = Rossiter's search with the no-ringing rule",
        get: |c, _| ParamValue::Integer(i32::try_from(c.coincidence_horizon).unwrap_or(i32::MAX)),
        // Checked first: 0 <= n <= 1000.
        put: |c, _, v| c.coincidence_horizon = usize::try_from(integer(v)).unwrap_or(0),
    },
    Parameter {
        name: "observer",
        field: "observer",
        c_field: "observer",
        toml_key: "observer",
        in_file: InFile::Optional,
        toml_comment: "",
        fmu_names: &["observer"],
        ty: ParamType::Enumeration,
        range: Range {
            min: Bound::Inclusive(1.0),
            max: Bound::Inclusive(2.0),
            allowed: "1 (full order) or 2 (reduced order)",
        },
        items: &OBSERVER_ITEMS,
        unit: None,
        description: "State observer: 1 (full order) or 2 (reduced order)",
        get: |c, _| ParamValue::Integer(c.observer.code()),
        put: |c, _, v| {
            if let Some(kind) = ObserverKind::from_code(integer(v)) {
                c.observer = kind;
            }
        },
    },
    Parameter {
        name: "observer_pole",
        field: "observer_pole",
        c_field: "observer_pole",
        toml_key: "observer_pole",
        in_file: InFile::Optional,
        toml_comment: "every observer pole, 0 <= p < 1",
        fmu_names: &["observer_pole"],
        ty: ParamType::Real,
        range: Range {
            min: Bound::Inclusive(0.0),
            max: Bound::Exclusive(1.0),
            allowed: "0 <= observer_pole < 1",
        },
        items: &[],
        unit: None,
        description: "Every observer pole, 0 <= observer_pole < 1 (0 = deadbeat)",
        get: |c, _| ParamValue::Real(c.observer_pole),
        put: |c, _, v| c.observer_pole = real(v),
    },
    Parameter {
        name: "u_min",
        field: "u_min",
        c_field: "u_min",
        toml_key: "u_min",
        in_file: InFile::Optional,
        toml_comment: "input limits: set your valve's command range",
        fmu_names: &["u_min"],
        ty: ParamType::Real,
        range: INPUT_LIMIT,
        items: &[],
        unit: None,
        description:
            "Lower input limit, finite u_min < u_max (inferred default, see documentation)",
        get: |c, _| ParamValue::Real(c.u_min),
        put: |c, _, v| c.u_min = real(v),
    },
    Parameter {
        name: "u_max",
        field: "u_max",
        c_field: "u_max",
        toml_key: "u_max",
        in_file: InFile::Optional,
        toml_comment: "",
        fmu_names: &["u_max"],
        ty: ParamType::Real,
        range: INPUT_LIMIT,
        items: &[],
        unit: None,
        description:
            "Upper input limit, finite u_min < u_max (inferred default, see documentation)",
        get: |c, _| ParamValue::Real(c.u_max),
        put: |c, _, v| c.u_max = real(v),
    },
    Parameter {
        name: "sample_period",
        field: "sample_period",
        c_field: "sample_period",
        toml_key: "sample_period",
        in_file: InFile::Required,
        toml_comment: "s",
        fmu_names: &["sample_period"],
        ty: ParamType::Real,
        range: Range {
            min: Bound::Exclusive(0.0),
            max: Bound::Unbounded,
            allowed: "sample_period > 0 s",
        },
        items: &[],
        unit: Some("s"),
        description: "Controller sample period Ts, sample_period > 0 s",
        get: |c, _| ParamValue::Real(c.sample_period),
        put: |c, _, v| c.sample_period = real(v),
    },
    Parameter {
        name: "a",
        field: "a",
        c_field: "a",
        toml_key: "a",
        in_file: InFile::Required,
        toml_comment: "",
        fmu_names: &A_NAMES,
        ty: ParamType::Real,
        range: ALL_REALS,
        items: &[],
        unit: None,
        description: "ARX denominator coefficient a{i} of A = 1 + a1 z^-1 + ..., a finite \
                      number (0 for an unused coefficient); paper's model by default",
        get: |c, i| ParamValue::Real(c.a[i]),
        put: |c, i, v| c.a[i] = real(v),
    },
    Parameter {
        name: "b",
        field: "b",
        c_field: "b",
        toml_key: "b",
        in_file: InFile::Required,
        toml_comment: "",
        fmu_names: &B_NAMES,
        ty: ParamType::Real,
        range: ALL_REALS,
        items: &[],
        unit: None,
        description: "ARX numerator coefficient b{i}, multiplies u(k-{i}), a finite number \
                      (0 for an unused coefficient); paper's model by default",
        get: |c, i| ParamValue::Real(c.b[i]),
        put: |c, i, v| c.b[i] = real(v),
    },
    Parameter {
        name: "offset_free",
        field: "offset_free",
        c_field: "offset_free",
        toml_key: "offset_free",
        in_file: InFile::Optional,
        toml_comment: "estimate and cancel a constant input disturbance",
        fmu_names: &["offset_free"],
        ty: ParamType::Boolean,
        range: Range {
            min: Bound::Unbounded,
            max: Bound::Unbounded,
            allowed: "false or true",
        },
        items: &[],
        unit: None,
        description: "Offset-free control, false or true: estimate a constant input disturbance \
                      (dead band, friction, gain error) with the observer and compensate it; \
                      false reproduces the paper",
        get: |c, _| ParamValue::Boolean(c.offset_free),
        put: |c, _, v| {
            if let ParamValue::Boolean(b) = v {
                c.offset_free = b;
            }
        },
    },
    Parameter {
        name: "hold_band",
        field: "hold_band",
        c_field: "hold_band",
        toml_key: "hold_band",
        in_file: InFile::Optional,
        toml_comment: "offset-free hold band, mm (0 = off)",
        fmu_names: &["hold_band"],
        ty: ParamType::Real,
        range: Range {
            min: Bound::Inclusive(0.0),
            max: Bound::Inclusive(1000.0),
            allowed: "0 <= hold_band <= 1000 mm",
        },
        items: &[],
        unit: Some("mm"),
        description: "Hold band of offset-free control, 0 <= hold_band <= 1000 mm (0 = off): \
                      near the setpoint a piston held by static friction is kept there with u \
                      frozen, or moved onto it by input pulses; set it to the encoder's \
                      resolution",
        get: |c, _| ParamValue::Real(c.hold_band),
        put: |c, _, v| c.hold_band = real(v),
    },
];
