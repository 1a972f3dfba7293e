//! Breakaway pulses: a stuck piston positioned by open-loop pulses of u, through a backlash
//! inverse once play is learned.
//!
//! **Pulses.** Stuck off the setpoint but within [`PULSE_RANGE`] bands of it (the first
//! time only after [`FIRST_STUCK_FACTOR`] stuck inputs of change, so a plant that merely
//! rests a little longer is not pulsed), or held when the setpoint moves by less than that,
//! the law's ramp to breakaway is replaced by open-loop pulses, after the pulse-width
//! control of stiction (Yang and Tomizuka) and the "knocker" of sticky valves (Hägglund): u
//! is held at the input that held the piston and raised (or lowered) by an amplitude `A`
//! for one sample. The pulse is planned, not a reaction to the measurement, so the transport
//! delay does not lengthen it; the piston moves by the impulse of the force beyond friction,
//! a few um. After [`PULSE_WAIT`] samples, and once the measurement has been still for
//! [`QUIET_SAMPLES`], the effect is judged: within [`HOLD_FACTOR`] bands, hold; no motion,
//! the next pulse is [`PULSE_GROWTH`] times larger; carried past the setpoint, or by more
//! than the error left, [`PULSE_SHRINK`] times smaller (and, past it, the other way); a move
//! towards it, [`PULSE_TRIM`] times smaller, which keeps `A` near the breakaway amplitude,
//! where the steps are smallest. The first amplitude is [`FIRST_PULSE`] stuck inputs; later
//! series start from the last amplitude. The held input must not push a piston that a
//! pulse broke loose: if the piston came to rest moving towards the setpoint it starts
//! [`BASE_MARGIN`] stuck inputs back, and while the piston still moves after a pulse
//! (from [`PULSE_WAIT`] samples on, or at once once it is carried more than
//! [`CARRIED_BANDS`] from where the pulse began, further than a pulse moves it) the held
//! input moves against the motion by [`BASE_STEP`] stuck inputs a sample. Pulses end
//! when the setpoint moves (the approach governor of a piston known to stick takes the
//! step, from the input held between pulses, see "Approach": given to the law alone, a
//! step that comes while the pulses are still positioning the piston is not governed;
//! 3 more runs of the grid below meet the bounds with it), or the error exceeds 1.5 pulse
//! ranges (the law takes over), and
//! are given up for good ([`NO_PULSES`]) when the piston is still moving [`PULSE_TIMEOUT`]
//! samples after a pulse.
//!
//! **Play.** Play (backlash) between the input and the valve turns a one-sample pulse into
//! a step: the valve follows the pulse out and stays there when the input comes back inside
//! the play, so a series of growing pulses ratchets the force up until the piston breaks
//! loose and slides on. The logic keeps an estimate `w` of the play's half-width (0 at
//! first) and of the valve behind it (the applied input through a play operator of
//! half-width `w`), and pulses through a backlash inverse (Tao and Kokotović): between
//! pulses in direction `s` the input rests on the far edge of the play, `V - s w` for the
//! valve `V`, and a pulse goes out by its amplitude beyond the near edge, `V + s (A + w)`,
//! and back across the play, so that the valve returns where it was. Alternating between
//! two fixed inputs, the valve cannot ratchet however far `w` is off: it only rests off by
//! the error. `w` is learned from the pulses: a piston still moving on in the pulse's
//! direction [`PULSE_WAIT`] samples after it (the valve did not come back) widens `w` by
//! [`PLAY_LEARN`] times each sample's move of the held input against the motion (only in
//! the samples after the pulse in which that could add up to [`PLAY_LEARN_WINDOW`]
//! amplitudes: a piston without friction drifts on for seconds after the valve moved), and a
//! piston that moves back after a pulse (the resting input pushed it) narrows it by
//! [`PLAY_SHRINK`]. Until then (`w` = 0) the pulses are the plain ones, each followed the
//! next sample by a counter-pulse of [`COUNTER_PULSE`] times its amplitude the other way
//! (a two-sided knocker), on a clean measurement. Without it the first series after a step,
//! which does not know the play, ratchets: in a traced run (0.1 mm down, the valve left 8
//! units above the input by the hold before the step) each growing pulse carried the valve
//! down by its growth and left it there, until the valve had moved 11 units, the piston
//! broke loose and the held input, inside the play, could not stop it. With the
//! counter-pulse, a pulse of amplitude `A` from the held input `h` in direction `s`, which
//! carries a valve resting behind `h + s (A - W)` (a play of half-width `W`) out to there,
//! pulls it back to `h - s (COUNTER_PULSE A - W)` once `A (1 + COUNTER_PULSE) > 2 W`,
//! whatever edge the valve rested on and whatever `W`; from then on the valve's rest moves
//! back as the pulses grow, instead of on with their envelope. Below that the growing pulses
//! still carry a valve resting on their near edge on, as plain pulses do (the traced run is
//! unchanged: its piston broke loose at `A` = 12.5 units, below `2 W / 1.55` = 12.9). On a
//! plant without play the counter-pulse
//! brakes the piston a pulse set moving, so it is kept below the pulse (a full one loses
//! runs on the plants with play and no friction, and on a dead band).
//!
//! Measured by `core/tests/hunting.rs` when the creep was added: on the plants with
//! friction and play 248 of 384 runs met all three bounds without the creep (35 without the
//! logic, 230 with plain pulses in the first series after a step), and the creep, taking
//! over the law's cycles there, raised that to 268 (its friction tests hand the piston
//! back: without the test of a piston resting while u turns it, 238). On the plants without
//! play the counter-pulses left as many runs within the bounds, with a slightly larger mean
//! error (a pulse that set the piston moving is braked by its counter-pulse, so the
//! amplitudes end a little larger).
//!
//! [`FIRST_STUCK_FACTOR`]: super::FIRST_STUCK_FACTOR
//! [`HOLD_FACTOR`]: super::HOLD_FACTOR

use super::{
    hold_factor, HoldConfig, HoldMode, HoldState, ENTRY_FACTOR, NOISE_FLOOR, RELEASE_FACTOR,
};

/// How far from the setpoint, in bands, a stuck piston is positioned by pulses.
pub const PULSE_RANGE: f64 = 50.0;
/// The first pulse's amplitude, as a fraction of the stuck input.
pub const FIRST_PULSE: f64 = 0.5;
/// A new series of pulses starts at this fraction of the last amplitude.
pub const SERIES_START: f64 = 0.5;
/// A pulse that moved nothing is followed by one this much larger.
pub const PULSE_GROWTH: f64 = 1.25;
/// A pulse that carried the piston past the setpoint is followed by one this much smaller.
pub const PULSE_SHRINK: f64 = 0.6;
/// A pulse that moved the piston towards the setpoint is followed by one this much smaller.
pub const PULSE_TRIM: f64 = 0.95;
/// Pulses start from the input that held the piston less this many stuck inputs towards
/// the setpoint, so that the held input does not push a piston that a pulse broke loose on.
pub const BASE_MARGIN: f64 = 1.0;
/// A piston that moves on after a pulse has its held input moved back by this many stuck
/// inputs per sample of motion.
pub const BASE_STEP: f64 = 0.5;
/// The pulse amplitude that marks pulses as given up on (see [`HoldState::amplitude`]).
pub const NO_PULSES: f64 = -1.0;
/// Samples after a pulse before its effect is judged (the piston must also have been still
/// for [`QUIET_SAMPLES`]).
pub const PULSE_WAIT: u32 = 12;
/// A piston carried this many bands from where a pulse began is pushed on by the held input
/// (or the valve, through play), not by the pulse, which moves it by a few um: the held
/// input is moved against the motion at once, without waiting for [`PULSE_WAIT`].
pub const CARRIED_BANDS: f64 = 4.0;
/// Samples the measurement must have stayed still before a pulse's effect is judged.
pub const QUIET_SAMPLES: u32 = 10;
/// A piston still moving this many samples after a pulse is not positioned by pulses: the
/// law takes over again.
pub const PULSE_TIMEOUT: u32 = 200;
/// A piston carried on after a pulse widens the estimated play by this fraction of each
/// sample's move of the held input against the motion.
pub const PLAY_LEARN: f64 = 0.5;
/// After a pulse the play is widened only during the samples in which the widening (one
/// step a sample since the pulse) could add up to this many pulse amplitudes.
pub const PLAY_LEARN_WINDOW: f64 = 2.0;
/// A piston moved back after a pulse narrows the estimated play by this factor.
pub const PLAY_SHRINK: f64 = 0.5;
/// Until play has been learned, each pulse is followed, the next sample, by a
/// counter-pulse of this fraction of its amplitude the other way (see the module doc,
/// "Play"). Measured by `core/tests/hunting.rs` on the stick-slip plants with play: 238,
/// 243, 248, 247 and 234 of 384 runs within the bounds at 0.4, 0.5, 0.55, 0.6 and 1 (230
/// without); above 0.55 the plants with play and no friction lose runs (27 at 0.6, from
/// 33), at 0.5 one.
pub const COUNTER_PULSE: f64 = 0.55;

impl HoldState {
    /// Starts pulsing about the input `base`, which held the piston: the first pulse
    /// comes at once if `now`, else after the piston has come to rest.
    #[cold]
    pub(super) fn start_pulses(
        &mut self,
        config: &HoldConfig,
        setpoint: f64,
        position: f64,
        base: f64,
        now: bool,
    ) -> f64 {
        self.mode = HoldMode::Pulse;
        // A new series: the valve is taken from its estimate (see [`Self::pulse`]).
        self.direction = 0;
        // No dither cycle is timed on a piston known to stick, and a hold the pulses end in
        // is not a free piston's.
        self.cycle = 0;
        // A piston that came to rest moving towards the setpoint may have stopped with an
        // input that would push it on once a pulse breaks it loose: start below that.
        let towards = if setpoint > position { 1.0 } else { -1.0 };
        self.held_u = if f64::from(self.last_motion) == towards {
            base - towards * BASE_MARGIN * config.stuck_input
        } else {
            base
        };
        self.setpoint = setpoint;
        // A new series starts below the last amplitude (the breakaway amplitude depends on
        // the held input and the direction): it grows back within a few pulses.
        let first = FIRST_PULSE * config.stuck_input;
        self.amplitude = if self.amplitude == 0.0 {
            first
        } else {
            (SERIES_START * self.amplitude).max(first)
        };
        if now {
            self.pulse(setpoint, position)
        } else {
            self.phase = 0;
            self.pulse_start = position;
            self.direction = 0;
            self.held_u
        }
    }

    /// A pulse towards the setpoint from `position`: out by the amplitude beyond the
    /// play's edge, and back across the play, so that the valve returns where it was.
    fn pulse(&mut self, setpoint: f64, position: f64) -> f64 {
        let play = f64::from(self.play);
        // The valve the held input leaves in place: with the last pulse's direction, at
        // the edge of the play the held input was put on; before the first, the estimate.
        let valve = match self.direction {
            0 => {
                let lo = self.held_u - play;
                let hi = self.held_u + play;
                self.valve.max(lo).min(hi)
            }
            d => self.held_u + f64::from(d) * play,
        };
        self.phase = 0;
        self.pulse_start = position;
        self.direction = if setpoint > position { 1 } else { -1 };
        let d = f64::from(self.direction);
        // Between pulses the input rests on the far edge of the play: the valve stays.
        self.held_u = valve - d * play;
        self.held_u + d * (self.amplitude + 2.0 * play)
    }

    /// Pulses that carry the piston out of range or do not let it stop (play in the valve
    /// turns a pulse into a step) do not work on this actuator: no more pulses.
    #[cold]
    fn give_up(&mut self, u: f64) -> f64 {
        self.mode = HoldMode::Track;
        self.direction = 0;
        self.amplitude = NO_PULSES;
        u
    }

    /// One sample of pulsing.
    #[cold]
    pub(super) fn pulsing(
        &mut self,
        config: &HoldConfig,
        setpoint: f64,
        position: f64,
        u: f64,
        moved: bool,
        noisy: bool,
    ) -> f64 {
        let band = config.band;
        self.phase = self.phase.saturating_add(1);
        let here = if self.noise > NOISE_FLOOR * band {
            self.position
        } else {
            position
        };
        let error = setpoint - here;
        if (setpoint - self.setpoint).abs() > band
            || error.abs() > RELEASE_FACTOR * PULSE_RANGE * band
        {
            self.mode = HoldMode::Track;
            let moved = (setpoint - self.setpoint).abs() > band;
            let held = self.held_u;
            let u = self.let_go(u);
            if moved {
                // A new setpoint: the approach governor of a piston known to stick, from
                // the input held between pulses (the rest starts again).
                self.rest_setpoint = setpoint;
                self.phase = 0;
                self.anchor = position;
                self.still = 0;
                self.arm(config, setpoint, position, held, noisy, false);
            }
            return u;
        }
        if self.phase < PULSE_WAIT || self.still < QUIET_SAMPLES {
            if moved
                && (self.phase >= PULSE_WAIT
                    || (self.noise <= NOISE_FLOOR * band
                        && (position - self.pulse_start).abs() > CARRIED_BANDS * band))
            {
                // Still moving after the pulse, or carried further than a pulse moves it:
                // the held input (or the valve, through play) pushes the piston on, or it
                // broke away backwards: move the held input against the motion.
                let motion = if position > self.pulse_start {
                    1.0
                } else {
                    -1.0
                };
                self.held_u -= motion * BASE_STEP * config.stuck_input;
                // Carried on in the pulse's direction (a clean measurement: noise does not
                // count as motion): the valve did not come back, the play is wider than
                // estimated. Only for as long as the widening stays within
                // [`PLAY_LEARN_WINDOW`] pulse amplitudes: a piston without friction drifts
                // on for seconds towards wherever the valve was left.
                let step = PLAY_LEARN * BASE_STEP * config.stuck_input;
                if motion == f64::from(self.direction)
                    && self.noise <= NOISE_FLOOR * band
                    && f64::from(self.phase) * step <= PLAY_LEARN_WINDOW * self.amplitude
                {
                    self.play = (f64::from(self.play) + step) as f32;
                }
            }
            if self.phase > PULSE_TIMEOUT {
                return self.give_up(u);
            }
            if self.phase == 1
                && self.play == 0.0
                && self.direction != 0
                && self.noise <= NOISE_FLOOR * band
            {
                // Play not learned yet: the counter-pulse pulls back a valve the pulse
                // carried out through a play of unknown width (see "Play").
                return self.held_u - f64::from(self.direction) * COUNTER_PULSE * self.amplitude;
            }
            return self.held_u;
        }
        if error.abs() <= hold_factor(noisy) * band {
            self.mode = HoldMode::Hold;
            return self.held_u;
        }
        if self.direction != 0 {
            let direction = f64::from(self.direction);
            let progress = (here - self.pulse_start) * direction;
            if progress < -ENTRY_FACTOR * band {
                // Moved back: the input between pulses pushed it, the play is narrower.
                self.play = (f64::from(self.play) * PLAY_SHRINK) as f32;
            }
            if error * direction < 0.0 || progress > error.abs() {
                // Past the setpoint, or a move that would carry it past next time.
                self.amplitude *= PULSE_SHRINK;
            } else if progress < ENTRY_FACTOR * band {
                self.amplitude *= PULSE_GROWTH;
            } else {
                // It moved: the next pulse a little smaller, to stay near the breakaway
                // amplitude, where the steps are smallest.
                self.amplitude *= PULSE_TRIM;
            }
        }
        self.pulse(setpoint, here)
    }
}
