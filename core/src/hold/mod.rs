//! Hold logic of offset-free control: stop the hunting of an actuator whose piston sticks
//! (static friction, play in the valve linkage) once it has come near the setpoint.
//!
//! **Why.** With offset-free control the observer estimates a constant input disturbance
//! `d^` and the law applies `u - d^`: in effect an integrator on the model error. While the
//! piston sticks a count or two away from the setpoint that integrator keeps ramping u until
//! the piston breaks away; friction drops from static to sliding, the piston jumps past the
//! setpoint, sticks on the other side, and the same happens in reverse. This is the hunting
//! known from integral control of sticky positioners and valves. Positioner practice treats
//! it with a tolerance band (a piston at rest inside the band is left there, the input
//! frozen) and with stiction compensation that keeps each breakaway short. This module does
//! both, without a model of the friction: everything it needs is the band and the model's
//! static gain.
//!
//! **Stuck.** The logic watches the measurement. The piston is *at rest* when the
//! measurement has stayed within half a band of where it stopped for [`SETTLE_SAMPLES`]
//! samples (within [`NOISE_FACTOR`] times the noise level instead when the measurement is
//! noisier than [`NOISE_FLOOR`] bands: the running mean of its second difference, which a
//! smooth motion hardly raises), and *stuck* when, over that rest, the law has moved u by
//! more than [`STUCK_FACTOR`] bands' worth of input (the *stuck input*, `STUCK_FACTOR *
//! hold_band / |G|`, `G` the model's static gain): a piston free to move would have
//! followed such a change visibly. Once the piston has shown that it sticks, a rest of
//! [`QUIET_SAMPLES`] with [`STICKY_FACTOR`] stuck inputs is enough. Just after the setpoint
//! moves, a piston that has not moved for [`STEP_SETTLE_SAMPLES`] while the law moved u by
//! the stuck input is stuck too (within [`STEP_WINDOW`] samples of the change).
//!
//! **Mechanisms.** Each lives in a private module of its own, whose doc explains it, with
//! its justification from positioning-control practice and the variants measured and
//! rejected:
//! - `decide` (`hold/decide.rs`): one sample: the filters, the rest test, the law's short
//!   path while the piston moves ([`HoldState::apply`]), and the decisions that hand the
//!   sample to the mechanism in charge;
//! - `freeze` (`hold/freeze.rs`): "Hold", "Dither" and "Noise": u frozen on a stuck piston
//!   near the setpoint, on a free piston at rest on the setpoint's count (with the back-off),
//!   at the mean input of a dither about that count, and through a noisy measurement;
//! - `pulses` (`hold/pulses.rs`): "Pulses" and "Play": a stuck piston positioned by
//!   breakaway pulses, through a backlash inverse once the play is learned;
//! - `approach` (`hold/approach.rs`): "Approach": the approach governor and the one-sided
//!   approach, which cap u on the last part of an approach after a step;
//! - `creep` (`hold/creep.rs`): "Creep": a piston free of friction behind play positioned by
//!   a one-sided creep of u, the play measured on its first arrival;
//! - `cycle` (`hold/cycle.rs`): the take-over of the law's limit cycle through play by the
//!   creep (the slow cycle, and the fast one frozen at its mean input), and the sum of
//!   inputs those means are taken from;
//! - `fields` (`hold/fields.rs`): the saved state ([`HoldFields`]) and its validity checks.
//!
//! This module holds the types ([`HoldMode`], [`HoldConfig`], [`HoldState`]), the constants
//! that several mechanisms use (the rest tests, the filters, the bands), and the small
//! helpers; each mechanism's own constants live in its module and are re-exported here, as
//! `pneumatic_pfc_core::hold::NAME`. The modules import downward only: `pulses` from this
//! module alone; `creep` from `pulses`; `approach` from `pulses` and `creep`
//! ([`GAIN_HIGH`], [`GAIN_LOW`]); `freeze` from `approach`; `cycle` from `creep`; `fields`
//! from `pulses`, `creep` and `approach`; `decide` from `pulses`, `freeze` and `cycle`.
//! They call each other's methods on [`HoldState`], which needs no import.
//!
//! **Shared fields.** The approach governor, the dither hold and the creep keep their
//! references in the same fields, each only in its own mode: tracking with the governor
//! armed (`direction` not 0), `held_u` is the estimated equilibrium and `pulse_start` where
//! the step began; tracking with it not armed, `held_u` sums the dither cycle's inputs and
//! `pulse_start` is the last complete cycle's mean (with no dither cycle under way,
//! `held_u` sums the inputs from `cycle_start` on, for the mean of a fast cycle and of the
//! free hold through the noise); creeping, `direction` carries the
//! sub-phase, `rest_setpoint` and `rest_u` where the valve engaged, `pulse_start` the
//! motion still to come and `held_u` the creep's input. The sum from `cycle_start` restarts
//! every sample until [`CYCLE_WAIT`] samples after the setpoint moved, except through a
//! rest through the noise (where the dither is not timed), which restarts it at its first
//! sample; after the wait it runs on for both, restarted only by a dither cycle, or when
//! the law takes over again from the governor, a hold or the pulses (whose inputs are no
//! sum); the count is kept modulo 2^16 and trusted only up to that many samples after the
//! setpoint moved. Holding a free piston through the noise,
//! `cycle` is 1 and `pulse_start` the input it was frozen at. Every entry into the creep ends any
//! dither cycle (a saved state that creeps with one under way is refused), as do a new
//! setpoint and a freeze. Where each acts: the back-off
//! and the dither hold on a piston never seen stuck whose play is not measured, the creep
//! on the law's cycle near the setpoint of a piston never seen stuck, and from a hold once
//! the play is measured; when the creep was added, each class, step and direction of the
//! grid of `core/tests/hunting.rs` kept the count of the mechanism that acts there alone
//! (see "Dither" in `hold/freeze.rs`).
//!
//! The observer runs on the applied input throughout, so the law resumes from a consistent
//! estimate.
//!
//! **Cost.** The common case, the law tracking a piston in motion, runs the filters, the
//! motion test and the governor's test of whether it is armed (not armed, it adds the input
//! to the dither cycle's sum), and returns; the decisions are in a function of their own.
//!
//! **Limits** (measured by `core/tests/hunting.rs`, which prints a breakdown per class of
//! plant, step and direction; what each mechanism gained when it was added, and the
//! variants measured and rejected, are in its module's doc). Over the family 1335 of 1584
//! runs meet all three bounds (388 without the logic): 340, 375, 48, 281 and 291 of the
//! runs without friction or play, stick-slip without play, the realistic preset, play
//! without friction, and stick-slip with play (263, 61, 11, 18 and 35 without the logic).
//!
//! On the stick-slip plants without play and the realistic preset the Sse and limit-cycle
//! bounds of issue 16 hold on all 432 runs, and 423 of them meet the overshoot bound too
//! (0.3 % of the step, under one count on steps of 1 mm and less). The 9 left overshoot on
//! the 100 mm steps down (5) and on the 10 mm steps (2 up, 2 down): the law's own approach
//! carries the piston past before it first sticks, or before it comes within the governor's
//! range.
//!
//! On the plants without friction or play no run that met the bounds without the logic
//! loses them, and 340 of 384 meet all three (48 and 47 of 48 on the 100 mm steps up and
//! down, 45 and 46 on the 10 mm steps, 39 and 38 on the 1 mm steps, 38 and 39 on the 0.1 mm
//! steps). Of the 44 runs left, 38 overshoot on the 1 and 0.1 mm steps (18 of those first
//! after u was held): with a 30 % gain excess and two samples of delay at alpha 0.90 the
//! law itself overshoots by several counts on arrival (its limit cycle across the
//! setpoint's count after that is frozen by the dither hold), at 0.95 the dither passes the
//! setpoint within its first cycles; on the other plants a piston frozen at rest still
//! drifts a count past now and then (the back-off is 0.75 bands' worth at the model's gain,
//! half a count's worth at a 30 % gain shortfall). The two plants with a 30 % gain excess
//! and two samples of delay keep 32 and 27 of their 48 runs (17 and 19 without the logic),
//! with a worst peak-to-peak of 0.03 and 0.06 mm and a worst overshoot of 20 % of the step
//! (their law's decaying cycle is taken for one through play, and the creep that takes it
//! over finds no play: see [`FREE_BACK`]).
//!
//! On play without friction 281 of 384 runs meet all three bounds: 44 and 37 of 48 on the
//! 100 mm steps up and down, 37 and 34 on the 10 mm steps, 33 and 36 on the 1 mm steps, 31
//! and 29 on the 0.1 mm steps; per plant 29 to 47 of 48 (the two with a 30 % gain excess
//! and two samples of delay 45 and 47, their law's fast cycle caught at the reversals, see
//! `hold/cycle.rs`). Of the 103 runs left, 28 miss the limit-cycle bound (cycles not taken
//! over, mostly alpha 0.99's slow ones, or taken over too late to finish), and 100 the
//! overshoot bound (a run whose piston the law
//! held at rest before the step, the play not yet measured, takes the step under the law,
//! which overshoots through the play before the creep takes its cycle over; at alpha 0.99
//! the law's slow ramp inside the play looks like sticking, and pulses act on a piston that
//! only looks stuck). The worst |Sse| on these 8 plants is 0.010 to 0.39 mm and the mean
//! 0.0002 to 0.032 mm (issue 6's law, never resting there: 0.08 to 0.17 mm, its cycle
//! spanning a peak-to-peak of 0.58 to 2.79 mm).
//!
//! On the plants with friction and play 291 of 384 runs meet all three bounds: 42 and 40 of
//! 48 on the 100 mm steps up and down, 35 and 33 on the 10 mm steps, 35 and 31 on the 1 mm
//! steps, 43 and 32 on the 0.1 mm steps. The play inverse makes the pulses work once the
//! play is learned, the counter-pulses keep the first series after a step, which does not
//! know the play yet, from ratcheting the valve, the creep takes the law's cycles over, and
//! the approach governor of a piston known to stick stays armed through a breakaway. All 93
//! runs left overshoot (53 of them first after u was held; 2 miss the Sse bound too, 3 the
//! limit-cycle bound). The worst |Sse| is a count on every plant but two with a 30 % gain
//! excess and two samples of delay: 0.014 mm without a dead band, 0.041 mm with one (0.59
//! mm before a creep that carries such a piston past the setpoint at speed left it to the
//! law and the pulses, see `hold/creep.rs`; 0.05 mm with issue 6's law on both); those two
//! plants end runs with a peak-to-peak of up to 0.95 and 0.57 mm, within their law's own
//! (0.96 and 0.97 mm).
//!
//! Under measurement noise of a count (the noise test on the family: steps of 1 and 0.1 mm
//! up, 396 runs) 315 runs meet the Sse bound (248 without the logic) and u's peak-to-peak
//! is at most the plain law's in 258 (none without); on the plants with play and no
//! friction u carries the noise in all but one run.

mod approach;
mod creep;
mod cycle;
mod decide;
mod fields;
mod freeze;
mod pulses;
#[cfg(test)]
mod tests;

pub use approach::{
    FREE_GOVERNOR_STEP, GOVERNOR_GAIN, GOVERNOR_RANGE, GOVERNOR_STEP, GOVERNOR_VALVE_STEP, SIDED,
    SIDED_GAIN, SIDED_MARGIN, SIDED_PROGRESS, SIDED_REST, SIDED_STEP, SIDED_STUCK,
};
pub use creep::{
    ARRIVE_SAMPLES, CREEP_GAIN, CREEP_GIVEN_UP, CREEP_MARGIN, CREEP_RATE, CREEP_STEP,
    CREEP_TIMEOUT, ENGAGED_GAP, ENGAGE_RATE, FREE_BACK, GAIN_HIGH, GAIN_LOW, JUMP_BANDS,
    JUMP_FACTOR, LAG_POLE, LAG_SAMPLES, PASS_SPEED, PLAY_MARGIN, PLAY_MIN, PLAY_NONE,
    RETURN_SAMPLES, SHOWN_FACTOR, SHOWN_SHARE, TURN_GUARD, TURN_REST,
};
pub use cycle::{
    CREEP_RANGE, CYCLE_INPUT, CYCLE_WAIT, FAST_CYCLE_INPUT, FAST_LEAD, FAST_SPAN, FAST_WINDOW,
    FREE_CYCLE_INPUT,
};
pub use fields::{HoldFields, HoldStateError};
pub use freeze::{
    DITHER_AGREE, DITHER_BANDS, DITHER_MAX, DITHER_MIN, FREE_HOLD_BACKOFF, FREE_INPUT,
    FREE_RESETTLE_SAMPLES, FREE_SETTLE_SAMPLES, NOISY_DEAD_ZONE, NOISY_ENTRY, NOISY_FREE_RELEASE,
    NOISY_HOLD_GAIN, NOISY_SETTLE_SAMPLES, NOISY_STUCK,
};
pub use pulses::{
    BASE_MARGIN, BASE_STEP, CARRIED_BANDS, COUNTER_PULSE, FIRST_PULSE, NO_PULSES, PLAY_LEARN,
    PLAY_LEARN_WINDOW, PLAY_SHRINK, PULSE_GROWTH, PULSE_RANGE, PULSE_SHRINK, PULSE_TIMEOUT,
    PULSE_TRIM, PULSE_WAIT, QUIET_SAMPLES, SERIES_START,
};

/// Samples the position must stay still before the piston counts as at rest (0.2 s at the
/// paper's sample period).
pub const SETTLE_SAMPLES: u32 = 20;
/// Weight of a new measurement in the filtered position the band decisions use
/// (`p += POSITION_FILTER (y - p)`, a time constant of 8 samples).
pub const POSITION_FILTER: f64 = 0.125;
/// Weight of a new sample in the running mean of `|y(k) - 2 y(k-1) + y(k-2)|`, the
/// measurement noise level the rest decisions allow for (a smooth motion adds little to it).
pub const NOISE_FILTER: f64 = 0.02;
/// Weight of a new input in the filtered input a noisy measurement's rests are judged and
/// held with (a time constant of 20 samples).
pub const INPUT_FILTER: f64 = 0.05;
/// Noise levels up to this fraction of the band are ignored (encoder counts of a motion).
pub const NOISE_FLOOR: f64 = 1.0;
/// Weight of a new sample in the slow running mean of `|y(k) - 2 y(k-1) + y(k-2)|` (a time
/// constant of 5 s at the paper's sample period), which a transient raises little.
pub const SLOW_NOISE_FILTER: f64 = 0.002;
/// Above this slow noise level, in bands, the measurement counts as noisy: rests are judged
/// on the filtered position and held with the filtered input; pulses are still made, judged
/// on the filtered position once the noise level exceeds [`NOISE_FLOOR`] bands (white noise
/// of one band's standard deviation gives a level of about two bands; a quantized motion
/// stays under one).
pub const NOISY_LEVEL: f64 = 1.5;
/// With a noisy measurement, the filtered position counts as moved when it leaves the rest
/// position by more than this multiple of the noise level (about four standard deviations
/// of the filtered position for white noise).
pub const NOISY_MOVE: f64 = 0.5;
/// With a noisy measurement, holding ends only when the filtered error also exceeds this
/// multiple of the noise level.
pub const NOISY_RELEASE: f64 = 1.5;
/// With a noise level above the floor, the measurement counts as moved when it leaves the
/// rest position by more than this multiple of the level.
pub const NOISE_FACTOR: f64 = 2.0;
/// The error band in which the piston is held, as a fraction of `hold_band`.
pub const ENTRY_FACTOR: f64 = 0.5;
/// The piston is held when it stops within this many bands of the setpoint (a little over
/// one, for the rounding of quantized positions).
pub const HOLD_FACTOR: f64 = 1.05;
/// Holding ends when the filtered error exceeds `RELEASE_FACTOR * hold_band`.
pub const RELEASE_FACTOR: f64 = 1.5;
/// How much the input must have moved during a rest, in bands of position at the model's
/// static gain, for the piston to count as stuck.
pub const STUCK_FACTOR: f64 = 200.0;
/// Once the piston has shown that it sticks, this fraction of the stuck input is enough.
pub const STICKY_FACTOR: f64 = 0.5;
/// The first series of pulses needs this many stuck inputs of change during the rest.
pub const FIRST_STUCK_FACTOR: f64 = 2.0;
/// Samples after a setpoint change during which a piston that has not moved is checked
/// for sticking.
pub const STEP_WINDOW: u32 = 30;
/// Samples after a setpoint change a piston must not have moved (while the law moved u by
/// the stuck input) to count as stuck.
pub const STEP_SETTLE_SAMPLES: u32 = 8;

/// The square root, correctly rounded, with or without `std` (libm's without it).
fn sqrt(x: f64) -> f64 {
    <f64 as nalgebra::ComplexField>::sqrt(x)
}

/// `x` rounded towards zero to a whole number, with or without `std`.
fn trunc(x: f64) -> f64 {
    <f64 as nalgebra::ComplexField>::trunc(x)
}

/// The error, in bands, within which a stuck piston is held: a little over one band (the
/// rounding of quantized positions), or half a band with a noisy measurement, whose mean
/// error is not that of the quantized count.
fn hold_factor(noisy: bool) -> f64 {
    if noisy {
        ENTRY_FACTOR
    } else {
        HOLD_FACTOR
    }
}

/// What the hold logic does.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum HoldMode {
    /// The law's input.
    Track,
    /// The piston is stuck near the setpoint: u is held and pulsed to move it by steps.
    Pulse,
    /// Stuck at the setpoint: u is frozen.
    Hold,
    /// A piston free of friction behind play: positioned by a one-sided creep of u (see
    /// the doc of `hold/creep.rs`, "Creep").
    Creep,
}

impl HoldMode {
    /// The mode's code in a saved state: 0 track, 1 pulse, 2 hold, 3 creep.
    pub const fn code(self) -> u32 {
        match self {
            HoldMode::Track => 0,
            HoldMode::Pulse => 1,
            HoldMode::Hold => 2,
            HoldMode::Creep => 3,
        }
    }

    /// The mode of a code from [`HoldMode::code`]; `None` for any other value.
    pub const fn from_code(code: u32) -> Option<Self> {
        match code {
            0 => Some(HoldMode::Track),
            1 => Some(HoldMode::Pulse),
            2 => Some(HoldMode::Hold),
            3 => Some(HoldMode::Creep),
            _ => None,
        }
    }
}

/// The hold parameters, fixed when the controller is designed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HoldConfig {
    /// The hold band, mm (`> 0`; 0 switches the logic off).
    pub band: f64,
    /// The input change during a rest that shows the piston is stuck (units of u).
    pub stuck_input: f64,
    /// The model's static gain, mm per unit of u.
    pub gain: f64,
    /// Its inverse, units of u per mm.
    pub inv_gain: f64,
}

impl HoldConfig {
    /// The parameters for `band` (mm) and a model of static gain `gain` (mm per unit of u).
    /// Off (band 0) for a model without a finite, non-zero static gain.
    pub fn new(band: f64, gain: f64) -> Self {
        let stuck_input = STUCK_FACTOR * band / gain.abs();
        if band > 0.0 && stuck_input.is_finite() {
            HoldConfig {
                band,
                stuck_input,
                gain,
                inv_gain: 1.0 / gain,
            }
        } else {
            HoldConfig::OFF
        }
    }

    /// The logic switched off.
    pub const OFF: HoldConfig = HoldConfig {
        band: 0.0,
        stuck_input: 0.0,
        gain: 0.0,
        inv_gain: 0.0,
    };

    /// Whether the logic runs.
    pub fn is_on(&self) -> bool {
        self.band > 0.0
    }

    /// How far a free piston's frozen input is moved back against the side it came in from
    /// (units of u, signed with the model's gain): [`FREE_HOLD_BACKOFF`] bands' worth of
    /// input.
    fn backoff(&self) -> f64 {
        FREE_HOLD_BACKOFF * self.band * self.inv_gain
    }
}

/// The hold logic's running state (part of [`crate::DynamicState`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HoldState {
    /// What the logic does.
    pub mode: HoldMode,
    /// Samples since the last pulse (pulsing) or since the setpoint last moved (tracking).
    pub phase: u32,
    /// The measured position where the last pulse began, mm; while tracking with the
    /// approach governor armed, where the step began; while tracking with it not armed and
    /// a dither cycle complete ([`HoldState::cycle`] 2 or -2), that cycle's mean input; while
    /// holding a free piston through the noise, the input it was frozen at.
    pub pulse_start: f64,
    /// The amplitude of the next pulse (units of u; 0 before the first, [`NO_PULSES`] once
    /// pulses have failed).
    pub amplitude: f64,
    /// The direction of the last pulse: 1 up, -1 down (0 before the first of a series).
    /// While tracking: the side of the setpoint the approach governor acts towards (0: not
    /// armed; 2 or -2, the one-sided approach on that side, [`SIDED`], which a freeze
    /// leaves in place while holding). While creeping: the side the setpoint is approached
    /// towards (its sign) and the creep's sub-phase (its magnitude, 1 to 6: creeping,
    /// crossing the play from rest, crossing it while the piston moves the other way,
    /// crossing it back to measure it, the piston returning, the piston settling after the
    /// law's fast cycle was taken over; see the constants `CREEPING` to `SETTLING`).
    pub direction: i8,
    /// The direction of the last measured motion: 1 up, -1 down, 0 none yet.
    pub last_motion: i8,
    /// The setpoint in force when the current rest began, mm. While creeping: the measured
    /// position where the valve engaged.
    pub rest_setpoint: f64,
    /// Whether `position` and `anchor` have been set by a first measurement.
    pub started: bool,
    /// The filtered measured position, mm.
    pub position: f64,
    /// The last two measurements, mm.
    pub last_position: [f64; 2],
    /// Running mean of `|y(k) - 2 y(k-1) + y(k-2)|`, mm.
    pub noise: f64,
    /// The same mean over a longer time ([`SLOW_NOISE_FILTER`]), mm. Single precision, as
    /// `play` (a level compared with a multiple of the band), which leaves room in 128
    /// bytes for the dither cycle's fields.
    pub slow_noise: f32,
    /// The measured position where the current rest began, mm.
    pub anchor: f64,
    /// Samples the measurement has stayed within half a band of `anchor`.
    pub still: u32,
    /// The input applied when the current rest began (its filtered value when the
    /// measurement is noisy). While creeping: the input when the valve engaged (when the play
    /// is crossed back to measure it, the input the creep left).
    pub rest_u: f64,
    /// The applied input, low-pass filtered ([`INPUT_FILTER`]).
    pub u_filtered: f64,
    /// The input held while holding or between pulses; while tracking with the approach
    /// governor armed, the estimated equilibrium input at the setpoint; while tracking with
    /// it not armed, the sum of the inputs applied since the current dither cycle began (with
    /// none under way, since `cycle_start`: through the noise, since the current rest began
    /// if it began less than [`CYCLE_WAIT`] samples after the setpoint moved).
    pub held_u: f64,
    /// The setpoint in force when holding or pulsing began, mm.
    pub setpoint: f64,
    /// The estimated valve position: the applied input through a play operator of
    /// half-width `play` (units of u).
    pub valve: f64,
    /// The estimated half-width of the play between the input and the valve (units of u; 0
    /// until a pulse has shown play). Single precision, ample for it, keeps the state
    /// within 128 bytes, which the update copies in registers rather than by a call (a
    /// state of 136 bytes cost some 50 instructions an update, measured by
    /// `bench/update_instructions.sh`).
    pub play: f32,
    /// The phase at which the current dither cycle began, modulo 2^16 (see
    /// [`HoldState::cycle`]); in the one-sided approach ([`SIDED`]), the stages since the
    /// piston last moved (see the doc of `hold/approach.rs`, "Approach"); with neither under
    /// way, at which
    /// the sum of the inputs in `held_u` began.
    pub cycle_start: u16,
    /// The dither cycles of a free piston about the setpoint's count (the doc of
    /// `hold/freeze.rs`, "Dither"):
    /// 0 none under way; 1 or -1, a cycle under way, begun when the measurement entered
    /// the setpoint's count upwards or downwards; 2 or -2, the same, the cycle before it
    /// (the same way) complete, its mean input in `pulse_start`. While holding: 1 marks the
    /// hold of a free piston through the noise (the doc of `hold/freeze.rs`, "Noise"), 0 any other.
    pub cycle: i8,
}

impl HoldState {
    /// Before the first update: not holding, nothing measured.
    pub const AT_REST: HoldState = HoldState {
        mode: HoldMode::Track,
        phase: 0,
        pulse_start: 0.0,
        amplitude: 0.0,
        direction: 0,
        last_motion: 0,
        rest_setpoint: 0.0,
        started: false,
        position: 0.0,
        last_position: [0.0; 2],
        noise: 0.0,
        slow_noise: 0.0,
        anchor: 0.0,
        still: 0,
        rest_u: 0.0,
        u_filtered: 0.0,
        held_u: 0.0,
        setpoint: 0.0,
        valve: 0.0,
        play: 0.0,
        cycle_start: 0,
        cycle: 0,
    };
}
