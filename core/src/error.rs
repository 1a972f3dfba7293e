//! Configuration and input errors. Every way a configuration can be wrong is a value of
//! [`ConfigError`]; nothing in this crate panics on bad parameters.

use core::fmt;

/// Why a controller configuration was refused.
///
/// The `Display` text names the parameter and the range it must lie in, so it can be shown
/// to a user as it is (the FMU logs it, the C API copies it into `PfcError::message`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ConfigError {
    /// A parameter is NaN or infinite.
    NotFinite {
        /// The parameter's name, as in the FMU's variable list (`a[2]`, `alpha`, ...).
        parameter: &'static str,
        /// The allowed range, written for people (`0 < alpha <= 1`).
        allowed: &'static str,
    },
    /// A parameter lies outside its allowed range.
    OutOfRange {
        /// The parameter's name.
        parameter: &'static str,
        /// The value that was given.
        value: f64,
        /// The allowed range, written for people (`0 < alpha <= 1`).
        allowed: &'static str,
    },
    /// A parameter was given a value of another type (a boolean for a real, ...).
    WrongType {
        /// The parameter's name.
        parameter: &'static str,
        /// The type it has (`Real`, `Integer`, `Enumeration`, `Boolean`).
        expected: &'static str,
    },
    /// `u_min` is not below `u_max`.
    InputLimitsEmpty {
        /// The lower limit given.
        u_min: f64,
        /// The upper limit given.
        u_max: f64,
    },
    /// More ARX coefficients than [`crate::MAX_ORDER`] are non-zero.
    OrderTooHigh {
        /// The order the coefficients ask for.
        order: usize,
    },
    /// All ARX coefficients are zero: there is no model to control.
    EmptyModel,
    /// The input has no effect on the predicted output at the coincidence point
    /// (`H = sum C A^i B = 0`), so the PFC law cannot be solved for `u`.
    ZeroPredictionGain {
        /// The coincidence horizon `n1` for which `H` vanished.
        coincidence_horizon: usize,
    },
    /// The pair (A, C) the observer is designed for is not observable.
    Unobservable,
    /// Pole placement succeeded on paper but the placed poles are not where they were asked to
    /// be (the observability matrix is too badly conditioned for this order and pole).
    IllConditionedPlacement,
    /// The automatic coincidence-horizon search found no admissible `n1`
    /// (see [`crate::horizon`] for the rule).
    NoAdmissibleHorizon,
}

impl fmt::Display for ConfigError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            ConfigError::NotFinite { parameter, allowed } => write!(
                f,
                "parameter {parameter} is not a finite number: allowed is {allowed}"
            ),
            ConfigError::OutOfRange {
                parameter,
                value,
                allowed,
            } => write!(
                f,
                "parameter {parameter} = {value} is out of range: allowed is {allowed}"
            ),
            ConfigError::WrongType {
                parameter,
                expected,
            } => write!(
                f,
                "parameter {parameter} is given a value of another type: allowed is a {expected}"
            ),
            ConfigError::InputLimitsEmpty { u_min, u_max } => write!(
                f,
                "input limits u_min = {u_min}, u_max = {u_max} are invalid: allowed is u_min < u_max"
            ),
            ConfigError::OrderTooHigh { order } => write!(
                f,
                "ARX model order {order} is too high: allowed is 1 <= order <= {}",
                crate::MAX_ORDER
            ),
            ConfigError::EmptyModel => write!(
                f,
                "ARX model a[1..8], b[1..8] is all zero: allowed is at least one non-zero coefficient"
            ),
            ConfigError::ZeroPredictionGain {
                coincidence_horizon,
            } => write!(
                f,
                "parameter coincidence_horizon = {coincidence_horizon} gives prediction gain H = 0 \
                 (the input does not reach the output within n1 samples): allowed is an n1 with H != 0"
            ),
            ConfigError::Unobservable => write!(
                f,
                "model (a[i], b[i]) is not observable: allowed is an observable model \
                 (the observer cannot be designed)"
            ),
            ConfigError::IllConditionedPlacement => write!(
                f,
                "parameter observer_pole cannot be placed reliably for this model \
                 (ill-conditioned observability matrix): try a lower order or another pole"
            ),
            ConfigError::NoAdmissibleHorizon => write!(
                f,
                "parameter coincidence_horizon = 0 (automatic) found no admissible n1 in 1..={}: \
                 set coincidence_horizon explicitly",
                crate::MAX_SEARCHED_HORIZON
            ),
        }
    }
}

#[cfg(feature = "std")]
impl std::error::Error for ConfigError {}

/// Why one control update was refused. The controller's state is unchanged when this is
/// returned.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum InputError {
    /// The setpoint is NaN or infinite.
    SetpointNotFinite,
    /// The measured position is NaN or infinite.
    PositionNotFinite,
    /// The update's arithmetic overflows: the unconstrained control or the state estimate
    /// would not be finite, because the inputs or the parameters are too large (a setpoint
    /// of 1e308 mm and a position of -1e308 mm, say).
    StateOverflow,
}

impl fmt::Display for InputError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            InputError::SetpointNotFinite => write!(f, "input setpoint must be a finite number"),
            InputError::PositionNotFinite => write!(f, "input position must be a finite number"),
            InputError::StateOverflow => write!(
                f,
                "inputs setpoint and position are too large: the control or the state \
                 estimate would not be a finite number"
            ),
        }
    }
}

#[cfg(feature = "std")]
impl std::error::Error for InputError {}
