//! The saved hold state: [`HoldFields`], the one list of a [`HoldState`]'s fields in the
//! order of a saved state (the FMU state's bytes), and the validity checks that refuse
//! states the logic cannot leave.

use super::approach::SIDED;
use super::creep::CREEP_PHASES;
use super::pulses::NO_PULSES;
use super::{trunc, HoldMode, HoldState};

/// A [`HoldState`] as plain words, in the order of a saved state (the FMU state's bytes):
/// the one list of its fields, from [`HoldState::fields`] and back by
/// [`HoldState::from_fields`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HoldFields {
    /// [`HoldState::mode`] as its [`HoldMode::code`].
    pub mode: u32,
    /// [`HoldState::phase`].
    pub phase: u32,
    /// [`HoldState::still`].
    pub still: u32,
    /// [`HoldState::started`].
    pub started: bool,
    /// The real fields, in the order of [`HoldFields::REAL_NAMES`]: the directions as -1,
    /// 0 or 1 (the pulse direction -6 to 6 while creeping, -2 to 2 while tracking or
    /// holding), the play and the slow noise
    /// level widened to `f64`, the dither cycle's start and state as whole numbers.
    pub reals: [f64; HoldFields::REALS],
}

impl HoldFields {
    /// How many real fields a [`HoldState`] has.
    pub const REALS: usize = 19;

    /// What each of [`HoldFields::reals`] is, for messages: [`HoldState::pulse_start`],
    /// `amplitude`, `direction`, `last_motion`, `rest_setpoint`, `position`,
    /// `last_position[0]`, `last_position[1]`, `noise`, `slow_noise`, `anchor`, `rest_u`,
    /// `u_filtered`, `held_u`, `setpoint`, `valve`, `play`, `cycle_start`, `cycle`.
    pub const REAL_NAMES: [&'static str; HoldFields::REALS] = [
        "hold pulse start",
        "hold pulse amplitude",
        "hold pulse direction",
        "hold last motion",
        "hold rest setpoint",
        "hold position",
        "hold last position",
        "hold position before last",
        "hold noise level",
        "hold slow noise level",
        "hold anchor",
        "hold rest input",
        "hold filtered input",
        "hold input",
        "hold setpoint",
        "hold valve estimate",
        "hold play estimate",
        "hold dither cycle start",
        "hold dither cycle",
    ];
}

/// Why [`HoldState::from_fields`] refused its fields: none of these is a state the hold
/// logic can leave.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum HoldStateError {
    /// A mode code that [`HoldMode::from_code`] does not know.
    UnknownMode(u32),
    /// A real field that is not finite (named from [`HoldFields::REAL_NAMES`]).
    NotFinite(&'static str),
    /// A direction or last motion other than -1, 0 or 1 (a direction other than a whole
    /// number from -6 to 6 while creeping, or from -2 to 2 while tracking or holding).
    InvalidDirection,
    /// A pulse amplitude below 0 other than [`NO_PULSES`].
    InvalidPulse,
    /// A play estimate below 0 or beyond the range of `f32`.
    InvalidPlay,
    /// A dither cycle start that is not a whole number in `0..=65535`, or a dither cycle
    /// state other than -2, -1, 0, 1 or 2 (other than 0 while creeping, as the creep uses
    /// the fields that carry a cycle's sums).
    InvalidDither,
}

impl core::fmt::Display for HoldStateError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match *self {
            HoldStateError::UnknownMode(code) => write!(f, "an unknown hold mode {code}"),
            HoldStateError::NotFinite(what) => write!(f, "a non-finite {what}"),
            HoldStateError::InvalidDirection => write!(f, "an invalid hold direction"),
            HoldStateError::InvalidPulse => write!(f, "an invalid hold pulse"),
            HoldStateError::InvalidPlay => write!(f, "an invalid hold play estimate"),
            HoldStateError::InvalidDither => write!(f, "an invalid hold dither cycle"),
        }
    }
}

impl HoldState {
    /// The fields as plain words, in the order of [`HoldFields`].
    pub fn fields(&self) -> HoldFields {
        HoldFields {
            mode: self.mode.code(),
            phase: self.phase,
            still: self.still,
            started: self.started,
            reals: [
                self.pulse_start,
                self.amplitude,
                f64::from(self.direction),
                f64::from(self.last_motion),
                self.rest_setpoint,
                self.position,
                self.last_position[0],
                self.last_position[1],
                self.noise,
                f64::from(self.slow_noise),
                self.anchor,
                self.rest_u,
                self.u_filtered,
                self.held_u,
                self.setpoint,
                self.valve,
                f64::from(self.play),
                f64::from(self.cycle_start),
                f64::from(self.cycle),
            ],
        }
    }

    /// The state of `fields` from [`HoldState::fields`], refused unless the mode is known,
    /// every real finite, the directions -1, 0 or 1 (while creeping, the direction a whole
    /// number from -6 to 6; while tracking or holding, also -2 or 2), the pulse amplitude
    /// at least 0 or [`NO_PULSES`], the play at
    /// least 0 and within `f32`, the slow noise level within `f32`, and the dither cycle's
    /// start a whole number in `0..=65535` and its state -2, -1, 0, 1 or 2 (0 while
    /// creeping).
    pub fn from_fields(fields: &HoldFields) -> Result<Self, HoldStateError> {
        let mode =
            HoldMode::from_code(fields.mode).ok_or(HoldStateError::UnknownMode(fields.mode))?;
        if let Some(i) = fields.reals.iter().position(|v| !v.is_finite()) {
            return Err(HoldStateError::NotFinite(HoldFields::REAL_NAMES[i]));
        }
        let [pulse_start, amplitude, direction, last_motion, rest_setpoint, position, last_position, before_last, noise, slow_noise, anchor, rest_u, u_filtered, held_u, setpoint, valve, play, cycle_start, cycle] =
            fields.reals;
        let sign = |v: f64| match v {
            -1.0 => Ok(-1),
            0.0 => Ok(0),
            1.0 => Ok(1),
            _ => Err(HoldStateError::InvalidDirection),
        };
        // Creeping, the direction also carries the creep's sub-phase (its magnitude).
        let creep_direction = |v: f64| {
            let limit = f64::from(CREEP_PHASES);
            if v == trunc(v) && (-limit..=limit).contains(&v) {
                Ok(v as i8)
            } else {
                Err(HoldStateError::InvalidDirection)
            }
        };
        let direction = if mode == HoldMode::Creep {
            creep_direction(direction)?
        } else if matches!(mode, HoldMode::Track | HoldMode::Hold)
            && direction.abs() == f64::from(SIDED)
        {
            direction as i8
        } else {
            sign(direction)?
        };
        if amplitude < 0.0 && amplitude != NO_PULSES {
            return Err(HoldStateError::InvalidPulse);
        }
        if !(0.0..=f64::from(f32::MAX)).contains(&play) {
            return Err(HoldStateError::InvalidPlay);
        }
        if !(slow_noise as f32).is_finite() {
            return Err(HoldStateError::NotFinite(HoldFields::REAL_NAMES[9]));
        }
        let whole = |v: f64, lo: f64, hi: f64| v == trunc(v) && (lo..=hi).contains(&v);
        if !whole(cycle_start, 0.0, f64::from(u16::MAX))
            || !whole(cycle, -2.0, 2.0)
            || (mode == HoldMode::Creep && cycle != 0.0)
        {
            return Err(HoldStateError::InvalidDither);
        }
        Ok(HoldState {
            mode,
            phase: fields.phase,
            pulse_start,
            amplitude,
            direction,
            last_motion: sign(last_motion)?,
            rest_setpoint,
            started: fields.started,
            position,
            last_position: [last_position, before_last],
            noise,
            slow_noise: slow_noise as f32,
            anchor,
            still: fields.still,
            rest_u,
            u_filtered,
            held_u,
            setpoint,
            valve,
            play: play as f32,
            cycle_start: cycle_start as u16,
            cycle: cycle as i8,
        })
    }
}
