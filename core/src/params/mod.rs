//! The controller's parameters: [`PfcConfig`] and [`PARAMETERS`], the one table that
//! declares, for each parameter, its names (FMU variable, `PfcConfig` field, C struct field,
//! `params.toml` key), type, allowed range, unit and description, and how to read and write
//! it in a `PfcConfig`. The defaults are [`PfcConfig::paper`].
//!
//! Every layer reads its parameter list from here: the FMU's get/set and its FMU-state
//! bytes, the C API's conversion, `pfc`'s parameter file and its FMU start values, and
//! [`PfcConfig::validate`]'s per-value checks. `modelDescription.xml` is checked against this
//! table by a test (names, types, min/max, start values and the ranges in the descriptions).
//!
//! A value that is invalid on its own is refused by [`Parameter::set`] (and
//! [`Parameter::check`]) with the same [`ConfigError`] that [`PfcConfig::validate`] returns
//! for it; what only a combination decides (`u_min < u_max`, the model, the horizon's
//! prediction gain, observability) is checked when the controller is designed.

use crate::error::ConfigError;
use crate::model::ArxModel;
use crate::observer::ObserverKind;
use crate::MAX_ORDER;

mod table;
pub use table::PARAMETERS;
use table::{ALPHA, U_MAX, U_MIN};

/// Every parameter of the controller. [`PfcConfig::default`] is the paper's set-up; the
/// table of the parameters is [`PARAMETERS`].
///
/// The paper states neither its input limits nor its coincidence horizon. The defaults
/// `u_min = -315`, `u_max = 315` and `coincidence_horizon = 8` are **inferred**: they are the
/// values for which the closed loop on the paper's model reproduces its Table 1 (rise and
/// settling times within 3 % for alpha 0.90..0.99; see `tests/table1.rs`). The observer pole
/// 0.5 is this crate's choice; the paper does not give its observer gains, and in the
/// linear simulation from rest the estimate is exact whatever the pole.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PfcConfig {
    /// ARX denominator `a[1..=8]` (`A = 1 + a1 z^-1 + ...`).
    pub a: [f64; MAX_ORDER],
    /// ARX numerator `b[1..=8]` (`b[i]` multiplies `u(k-i)`).
    pub b: [f64; MAX_ORDER],
    /// Reference-trajectory pole, `0 < alpha <= 1`.
    pub alpha: f64,
    /// Coincidence horizon `n1` in samples, at most [`crate::law::MAX_COINCIDENCE_HORIZON`];
    /// 0 chooses it automatically (see [`crate::horizon`]).
    pub coincidence_horizon: usize,
    /// Which observer estimates the state.
    pub observer: ObserverKind,
    /// Every observer pole, `0 <= p < 1` (0 = deadbeat).
    pub observer_pole: f64,
    /// Lower input limit.
    pub u_min: f64,
    /// Upper input limit.
    pub u_max: f64,
    /// Sample period Ts in seconds (> 0). The law itself is discrete; this records the
    /// period the model was identified at.
    pub sample_period: f64,
    /// Offset-free control: the observer also estimates a constant input disturbance `d`
    /// (what a dead band, friction or a gain error look like to the controller) and the law
    /// applies `u - d^`, so the steady-state error vanishes under such mismatch. The
    /// disturbance pole is placed at `observer_pole` with the others. Off by default, so the
    /// paper's results stay reproducible.
    pub offset_free: bool,
    /// Hold band of offset-free control, mm, `0 <= hold_band <= 1000`; 0 (the default)
    /// switches the hold logic off and gives issue 6's offset-free law exactly. With a band
    /// (set it to the encoder's resolution) the logic of [`crate::hold`] stops the hunting of
    /// an actuator whose piston sticks: a piston held by static friction within a band of
    /// the setpoint is kept there with u frozen, one stuck further off (within 50 bands) is
    /// moved onto it by open-loop input pulses, and a piston of any plant resting on the
    /// setpoint's count is frozen there. Without `offset_free` it has no effect.
    pub hold_band: f64,
}

impl PfcConfig {
    /// Inferred default input limit magnitude (see the type's docs).
    pub const DEFAULT_U_LIMIT: f64 = 315.0;
    /// Inferred default coincidence horizon (see the type's docs).
    pub const DEFAULT_COINCIDENCE_HORIZON: usize = 8;
    /// Default hold band, mm: 0, the hold logic off (see [`PfcConfig::hold_band`]).
    pub const DEFAULT_HOLD_BAND: f64 = 0.0;

    /// The paper's set-up: its model, alpha = 0.9, reduced-order observer, inferred limits
    /// and horizon, Ts = 0.01 s. These are the defaults of every parameter (the FMU's start
    /// values, the C API's `pfc_config_default`, the parameter file's omitted keys).
    pub const fn paper() -> Self {
        let mut a = [0.0; MAX_ORDER];
        let mut b = [0.0; MAX_ORDER];
        let mut i = 0;
        while i < 3 {
            a[i] = ArxModel::PAPER_A[i];
            b[i] = ArxModel::PAPER_B[i];
            i += 1;
        }
        PfcConfig {
            a,
            b,
            alpha: 0.9,
            coincidence_horizon: Self::DEFAULT_COINCIDENCE_HORIZON,
            observer: ObserverKind::ReducedOrder,
            observer_pole: 0.5,
            u_min: -Self::DEFAULT_U_LIMIT,
            u_max: Self::DEFAULT_U_LIMIT,
            sample_period: 0.01,
            offset_free: false,
            hold_band: Self::DEFAULT_HOLD_BAND,
        }
    }

    /// Checks every parameter and returns the model they describe: each value against its
    /// range in [`PARAMETERS`], in the table's order, then `u_min < u_max` and the model.
    pub fn validate(&self) -> Result<ArxModel, ConfigError> {
        for p in &PARAMETERS {
            for i in 0..p.len() {
                p.check(i, p.get(self, i))?;
            }
        }
        check_limits(self.u_min, self.u_max)?;
        ArxModel::new(&self.a, &self.b)
    }
}

impl Default for PfcConfig {
    fn default() -> Self {
        Self::paper()
    }
}

/// Checks a new `alpha` on its own (online retuning).
pub(crate) fn check_alpha(alpha: f64) -> Result<(), ConfigError> {
    PARAMETERS[ALPHA].check(0, ParamValue::Real(alpha))
}

/// Checks new input limits: each on its own, then `u_min < u_max`.
pub(crate) fn check_limits(u_min: f64, u_max: f64) -> Result<(), ConfigError> {
    PARAMETERS[U_MIN].check(0, ParamValue::Real(u_min))?;
    PARAMETERS[U_MAX].check(0, ParamValue::Real(u_max))?;
    if u_min < u_max {
        Ok(())
    } else {
        Err(ConfigError::InputLimitsEmpty { u_min, u_max })
    }
}

impl ObserverKind {
    /// The observer's code: the FMU's `observer` value and the C API's `PfcObserverKind`
    /// (1 = full order, 2 = reduced order).
    pub const fn code(self) -> i32 {
        match self {
            ObserverKind::FullOrder => 1,
            ObserverKind::ReducedOrder => 2,
        }
    }

    /// The observer of a code, `None` for any other number than 1 and 2.
    pub const fn from_code(code: i32) -> Option<Self> {
        match code {
            1 => Some(ObserverKind::FullOrder),
            2 => Some(ObserverKind::ReducedOrder),
            _ => None,
        }
    }
}

/// A parameter's value as the FMU and the C API carry it (an enumeration as its code).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ParamValue {
    /// A real (`fmi2Real`, `double`).
    Real(f64),
    /// An integer or an enumeration code (`fmi2Integer`).
    Integer(i32),
    /// A boolean (`fmi2Boolean`, `bool`).
    Boolean(bool),
}

/// A parameter's type, as its element in `modelDescription.xml`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ParamType {
    /// `<Real>`.
    Real,
    /// `<Integer>`.
    Integer,
    /// `<Enumeration>`: an integer code, one of [`Parameter::items`].
    Enumeration,
    /// `<Boolean>`.
    Boolean,
}

impl ParamType {
    /// The type element's tag in `modelDescription.xml`.
    pub const fn xml_element(self) -> &'static str {
        match self {
            ParamType::Real => "Real",
            ParamType::Integer => "Integer",
            ParamType::Enumeration => "Enumeration",
            ParamType::Boolean => "Boolean",
        }
    }
}

/// One end of a range.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Bound {
    /// No limit on this side (finite values only).
    Unbounded,
    /// The value may equal the bound.
    Inclusive(f64),
    /// The value must differ from the bound.
    Exclusive(f64),
}

impl Bound {
    /// The bound's number, `None` when unbounded (the XML's `min`/`max`).
    pub const fn value(self) -> Option<f64> {
        match self {
            Bound::Unbounded => None,
            Bound::Inclusive(v) | Bound::Exclusive(v) => Some(v),
        }
    }
}

/// The values a parameter may take on its own.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Range {
    /// The lower end.
    pub min: Bound,
    /// The upper end.
    pub max: Bound,
    /// The range written for people, as error messages, the XML descriptions and the README
    /// state it (`0 < alpha <= 1`); a test checks it states `min` and `max`.
    pub allowed: &'static str,
}

impl Range {
    /// Whether finite `v` lies in the range (NaN never does).
    pub fn contains(&self, v: f64) -> bool {
        let above = match self.min {
            Bound::Unbounded => v.is_finite(),
            Bound::Inclusive(m) => v >= m,
            Bound::Exclusive(m) => v > m,
        };
        let below = match self.max {
            Bound::Unbounded => v.is_finite(),
            Bound::Inclusive(m) => v <= m,
            Bound::Exclusive(m) => v < m,
        };
        above && below
    }
}

/// One value of an enumeration parameter.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct EnumItem {
    /// The code (FMU value, C enum value).
    pub code: i32,
    /// The item's name in `modelDescription.xml`'s `TypeDefinitions`.
    pub xml_name: &'static str,
    /// The value in `params.toml`.
    pub toml_name: &'static str,
}

/// Whether a parameter file must give a parameter.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum InFile {
    /// The key is required (the model: it has no sensible default for another actuator).
    Required,
    /// The key may be left out; the default is then [`PfcConfig::paper`]'s.
    Optional,
}

/// One row of the parameter table. A parameter is a scalar or an array of
/// [`Parameter::len`] values (`a[1]`..`a[8]`); `index` below is 0-based.
#[derive(Debug, Clone, Copy)]
pub struct Parameter {
    /// The FMU variable name (the base name of an array: `a` for `a[1]`..`a[8]`).
    pub name: &'static str,
    /// The field of [`PfcConfig`].
    pub field: &'static str,
    /// The field of the C API's `PfcConfig` struct (`include/pneumatic_pfc.h`).
    pub c_field: &'static str,
    /// The key in `params.toml` (an array is written as a TOML array).
    pub toml_key: &'static str,
    /// Whether the parameter file must give it.
    pub in_file: InFile,
    /// The comment after the key in a written parameter file (empty: none; an
    /// enumeration's lists its values).
    pub toml_comment: &'static str,
    /// The FMU variable names of the values: one for a scalar, one per entry of an array.
    pub fmu_names: &'static [&'static str],
    /// The type.
    pub ty: ParamType,
    /// The values allowed on their own.
    pub range: Range,
    /// The values of an enumeration (empty otherwise).
    pub items: &'static [EnumItem],
    /// The unit (`modelDescription.xml`'s `unit`), if any.
    pub unit: Option<&'static str>,
    /// The description, as in `modelDescription.xml`; it states the range. In an array's
    /// description `{i}` stands for the 1-based index.
    pub description: &'static str,
    get: fn(&PfcConfig, usize) -> ParamValue,
    put: fn(&mut PfcConfig, usize, ParamValue),
}

impl Parameter {
    /// The number of values: 1 for a scalar, the array length otherwise.
    pub fn len(&self) -> usize {
        self.fmu_names.len()
    }

    /// Whether the parameter has no value at all (never, for a row of [`PARAMETERS`]).
    pub fn is_empty(&self) -> bool {
        self.fmu_names.is_empty()
    }

    /// The value at `index` in `config` (panics if `index >= self.len()`).
    pub fn get(&self, config: &PfcConfig, index: usize) -> ParamValue {
        (self.get)(config, index)
    }

    /// The default value at `index`: [`PfcConfig::paper`]'s.
    pub fn default_value(&self, index: usize) -> ParamValue {
        self.get(&PfcConfig::paper(), index)
    }

    /// Checks `value` for the entry at `index` on its own: its type, and that it lies in
    /// [`Parameter::range`] (an enumeration: that it is an item's code). The error names the
    /// FMU variable and the range, as [`PfcConfig::validate`] does.
    pub fn check(&self, index: usize, value: ParamValue) -> Result<(), ConfigError> {
        let parameter = self.fmu_names[index];
        let allowed = self.range.allowed;
        let number = match (self.ty, value) {
            (ParamType::Real, ParamValue::Real(v)) => v,
            (ParamType::Integer, ParamValue::Integer(n)) => f64::from(n),
            (ParamType::Enumeration, ParamValue::Integer(n)) => {
                return if self.items.iter().any(|item| item.code == n) {
                    Ok(())
                } else {
                    Err(ConfigError::OutOfRange {
                        parameter,
                        value: f64::from(n),
                        allowed,
                    })
                };
            }
            (ParamType::Boolean, ParamValue::Boolean(_)) => return Ok(()),
            _ => {
                return Err(ConfigError::WrongType {
                    parameter,
                    expected: self.ty.xml_element(),
                })
            }
        };
        if !number.is_finite() {
            Err(ConfigError::NotFinite { parameter, allowed })
        } else if self.range.contains(number) {
            Ok(())
        } else {
            Err(ConfigError::OutOfRange {
                parameter,
                value: number,
                allowed,
            })
        }
    }

    /// Checks `value` ([`Parameter::check`]) and stores it at `index` of `config`; on error
    /// `config` is unchanged.
    pub fn set(
        &self,
        config: &mut PfcConfig,
        index: usize,
        value: ParamValue,
    ) -> Result<(), ConfigError> {
        self.check(index, value)?;
        (self.put)(config, index, value);
        Ok(())
    }
}

/// The parameter and the index of FMU variable `name` (`"alpha"`, `"a[3]"`).
pub fn find(name: &str) -> Option<(&'static Parameter, usize)> {
    PARAMETERS
        .iter()
        .find_map(|p| p.fmu_names.iter().position(|n| *n == name).map(|i| (p, i)))
}

/// The parameter whose `params.toml` key is `key`.
pub fn find_toml_key(key: &str) -> Option<&'static Parameter> {
    PARAMETERS.iter().find(|p| p.toml_key == key)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn named_indices_point_at_their_rows() {
        assert_eq!(PARAMETERS[ALPHA].name, "alpha");
        assert_eq!(PARAMETERS[U_MIN].name, "u_min");
        assert_eq!(PARAMETERS[U_MAX].name, "u_max");
    }

    #[test]
    fn every_default_is_valid_on_its_own_and_set_round_trips() {
        for p in &PARAMETERS {
            for i in 0..p.len() {
                let v = p.default_value(i);
                assert_eq!(p.check(i, v), Ok(()), "{}", p.fmu_names[i]);
                let mut c = PfcConfig::paper();
                p.set(&mut c, i, v).unwrap();
                assert_eq!(c, PfcConfig::paper(), "{}", p.fmu_names[i]);
            }
        }
    }

    #[test]
    fn set_refuses_out_of_range_values_and_changes_nothing() {
        let (p, i) = find("alpha").unwrap();
        let mut c = PfcConfig::paper();
        assert!(p.set(&mut c, i, ParamValue::Real(1.5)).is_err());
        assert!(p.set(&mut c, i, ParamValue::Integer(1)).is_err());
        let (h, j) = find("coincidence_horizon").unwrap();
        assert!(h.set(&mut c, j, ParamValue::Integer(1001)).is_err());
        assert!(h.set(&mut c, j, ParamValue::Integer(-1)).is_err());
        let (o, k) = find("observer").unwrap();
        assert!(o.set(&mut c, k, ParamValue::Integer(3)).is_err());
        assert_eq!(c, PfcConfig::paper());
        h.set(&mut c, j, ParamValue::Integer(1000)).unwrap();
        o.set(&mut c, k, ParamValue::Integer(1)).unwrap();
        assert_eq!(c.coincidence_horizon, 1000);
        assert_eq!(c.observer, ObserverKind::FullOrder);
    }

    #[test]
    fn observer_codes_round_trip() {
        for kind in [ObserverKind::FullOrder, ObserverKind::ReducedOrder] {
            assert_eq!(ObserverKind::from_code(kind.code()), Some(kind));
        }
        assert_eq!(ObserverKind::from_code(0), None);
        assert_eq!(ObserverKind::from_code(3), None);
        let codes: Vec<i32> = table::OBSERVER_ITEMS.iter().map(|i| i.code).collect();
        assert_eq!(codes, [1, 2]);
    }

    /// Each finite bound is written in the range's text with its number and operator.
    #[test]
    fn range_texts_state_the_bounds() {
        for p in &PARAMETERS {
            let r = &p.range;
            let text = r.allowed;
            let states = |forms: &[String]| forms.iter().any(|f| text.contains(f.as_str()));
            match r.min {
                Bound::Unbounded => {}
                Bound::Inclusive(m) => assert!(
                    states(&[format!("{m} <="), format!(">= {m}"), format!("{m} (")]),
                    "{}: {text:?} does not state min {m} (inclusive)",
                    p.name
                ),
                Bound::Exclusive(m) => assert!(
                    states(&[format!("{m} < "), format!("> {m}")]),
                    "{}: {text:?} does not state min {m} (exclusive)",
                    p.name
                ),
            }
            match r.max {
                Bound::Unbounded => {}
                Bound::Inclusive(m) => assert!(
                    states(&[format!("<= {m}"), format!("or {m} (")]),
                    "{}: {text:?} does not state max {m} (inclusive)",
                    p.name
                ),
                Bound::Exclusive(m) => assert!(
                    states(&[format!("< {m}")]) && !states(&[format!("<= {m}")]),
                    "{}: {text:?} does not state max {m} (exclusive)",
                    p.name
                ),
            }
            assert!(
                p.description.contains(text),
                "{}: the description does not state the range {text:?}",
                p.name
            );
        }
    }

    #[test]
    fn names_are_unique_and_array_names_are_indexed() {
        for (k, p) in PARAMETERS.iter().enumerate() {
            for q in &PARAMETERS[k + 1..] {
                assert_ne!(p.name, q.name);
                assert_ne!(p.toml_key, q.toml_key);
                assert_ne!(p.c_field, q.c_field);
            }
            if p.len() > 1 {
                for (i, n) in p.fmu_names.iter().enumerate() {
                    assert_eq!(*n, format!("{}[{}]", p.name, i + 1));
                }
            } else {
                assert_eq!(p.fmu_names, [p.name]);
            }
        }
    }
}
