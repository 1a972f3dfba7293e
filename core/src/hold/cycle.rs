//! The take-over of the law's limit cycle through play: the slow cycle that the creep
//! turns, and the fast cycle whose mean input is frozen; the sum of inputs those means are
//! taken from (`held_u` from `cycle_start`).
//!
//! With a 30 % gain excess and two samples of delay the law's own cycle through play is
//! fast (a period of about 20 samples, the valve swinging across its whole range, not
//! only the play): its curvature raises the noise level as a noisy measurement would, and
//! its position never comes near enough for the test above. Loop-monitoring practice tells
//! such a cycle from noise by its structure rather than its level: it is periodic, and the
//! input swings with it far beyond what the measurement's noise makes the law do. So, on a
//! piston whose play is not measured, once the law's input lies more than
//! [`FAST_CYCLE_INPUT`] stuck inputs from its filtered value with the filtered position
//! within [`CREEP_RANGE`] bands of the setpoint, at least [`CYCLE_WAIT`] samples after the
//! setpoint moved, the cycle is taken over whatever the noise level: u is frozen at the
//! mean input applied since [`CYCLE_WAIT`] samples after the setpoint moved, or since a
//! rest through the noise that began before then and lasted past it (at least
//! [`FAST_WINDOW`] samples, several periods; the mean input over whole periods of a periodic
//! motion is the one that holds its mean position), the piston comes to rest within the
//! play's width of the setpoint, and, once it has rested [`ARRIVE_SAMPLES`] with the noise
//! level within [`NOISE_FLOOR`] bands, is crept in across the play from there as from a
//! hold (still noisy at rest, it is the measurement's noise: the creep gives way for good).
//! While the slow noise level still shows the cycle taken over, the creep gives way to the
//! law only when the fast level shows noise too.
//!
//! Under measurement noise of a count (the noise test on the family of
//! `core/tests/hunting.rs`) 306 of its 396 runs met the Sse bound when the take-over was
//! added, against 308 before it: on the plant with a 30 % gain excess, no dead band and two
//! samples of delay 8 of its 12 instead of 10, runs whose law still cycles through the play
//! at the end with or without the take-over (under noise the creep gives way once the
//! piston rests), so that their mean over the last 2 s falls within a count or not by the
//! cycle's phase; the plants without play keep their counts.
//!
//! The samples that test sees are those where the piston is judged at rest or near it:
//! with the cycle's curvature taken for noise, the rest is judged on the filtered position,
//! whose reversals fall a quarter of a period after the measurement's, where u crosses its
//! mean (in a traced run without the test below, 100 mm up on the plant without dead band,
//! reduced-order observer, alpha 0.95: u swings from 109 to 174 units with a period of 18
//! samples, but lies within 18 units of its filtered value on those samples, under
//! [`FAST_CYCLE_INPUT`]'s 23). What shows the cycle there is the lag of the filter itself:
//! at a reversal of the judged motion the measurement has already moved back by most of the
//! swing, 0.2-0.25 mm from the filtered position, where a count of measurement noise leaves
//! it a few counts from it (the sum of 12 uniforms is bounded at six sigma) and the law's
//! approach reverses only once it has slowed down. So at each reversal (rare: the short
//! path of a piston moving on the same way has no test) the cycle is taken over the same
//! way when the measurement lies more than [`FAST_LEAD`] bands from its filtered value,
//! under the conditions of the test above but the input's swing
//! ([`HoldState::fast_reversal`]). The test is taken only while the rest is judged on the
//! filtered position (the measurement noisy, see [`NOISY_LEVEL`]), whose lag it reads: on
//! the raw measurement a reversal shows no such lead (taken there as well, it changes no
//! noise-free run and costs a noise run: 314 within the Sse bound, 315 without). And only while the inputs have been summed over at
//! most [`FAST_SPAN`] samples: a mean over a longer sum is not the cycle's.
//!
//! [`ARRIVE_SAMPLES`]: super::ARRIVE_SAMPLES
//! [`NOISY_LEVEL`]: super::NOISY_LEVEL

use super::creep::{CREEP_GIVEN_UP, PLAY_MIN, SETTLING, TURNING};
use super::{HoldConfig, HoldMode, HoldState, NOISE_FLOOR, SETTLE_SAMPLES};

/// Samples after a setpoint change before the law's motion near it counts as a limit cycle
/// through play.
pub const CYCLE_WAIT: u32 = 300;
/// How far the applied input must lie from its filtered value ([`INPUT_FILTER`]), in stuck
/// inputs, for a piston moving near the setpoint to count as in a limit cycle through play:
/// the law swings u across the play while the valve stands still.
///
/// [`INPUT_FILTER`]: super::INPUT_FILTER
pub const CYCLE_INPUT: f64 = 1.0;
/// [`CYCLE_INPUT`] while no play is estimated (neither learned by pulses nor measured by
/// the creep): the law's slow cycles at alpha 0.99 ramp u across the play with its filtered
/// value within a stuck input of it (in a traced run, 1 mm down at a 30 % gain excess and
/// a dead band, half a unit, a cycle of 800 samples and 0.5 mm peak-to-peak to the end).
/// Measured by `core/tests/hunting.rs`: 1285 runs of the family within the bounds at 0.5
/// (329, 373, 47, 267 and 269 per class) against 1277 at 1; 1278 at 0.6 and 1275 at 0.75
/// (259 and 262 with play and no friction), 1268 at 0.4 (9 runs lost on the plants without
/// friction or play); at 0.5 for every piston 1289, but a run lost with stick-slip and play
/// (268), and only for pistons never seen stuck 1281 (264 with play and no friction).
pub const FREE_CYCLE_INPUT: f64 = 0.5;
/// How far the applied input must lie from its filtered value, in stuck inputs, for the law's
/// motion near the setpoint to count as its fast cycle through play, whatever the noise level
/// (see the module doc). Under measurement noise of one count the law's own input
/// stays within about three stuck inputs of its filtered value (a peak-to-peak of at most
/// 18 units in the noise runs of `core/tests/hunting.rs`); in the fast cycle it swings across
/// the valve's range. Measured there: 1228, 1234 and 1235 runs of the family within the bounds at 7.5, 7 and
/// 6.5 (1202 without the fast cycle's take-over), 1210 at 10 and none gained from 15 on.
pub const FAST_CYCLE_INPUT: f64 = 7.0;
/// How far the measured position must lie from its filtered value ([`POSITION_FILTER`]), in
/// bands, at a reversal of the judged motion, for the law's motion near the setpoint to count
/// as its fast cycle through play (see the module doc). Measured by `core/tests/hunting.rs`
/// (1290 runs of the family within the bounds without it): 1302 runs (281 with play and no
/// friction, from 269) at 10, 12, 15, 18 and 20 bands, 1291 at 25. With the test taken only
/// on the filtered position and over at most [`FAST_SPAN`] samples (on the day's hold logic,
/// 1315 runs without the test, 1327 with it, 281 with play and no friction), the noise runs
/// within the Sse bound are 310, 313, 312, 315, 315, 311, 311 and 312 at 10, 12, 13, 14, 15,
/// 16, 18 and 20 bands (313 without the test; 1326 runs of the family at 20, 1327 at the
/// others): the noise runs it changes are those of the plants without friction with play,
/// which cycle under noise by 0.5 to 3 mm with or without the test, and meet the Sse bound or
/// not by the cycle's phase over the last 2 s. Testing the input's swing there as well
/// ([`FAST_CYCLE_INPUT`]) changes no run.
///
/// [`POSITION_FILTER`]: super::POSITION_FILTER
pub const FAST_LEAD: f64 = 15.0;
/// The most samples the mean input of a fast cycle caught at a reversal of the judged
/// motion (see the module doc) is taken over: a sum begun long before (the creep's wait,
/// a slow approach at alpha 0.99) holds inputs of the approach, not of the cycle, and u
/// frozen at its mean drives the piston millimetres away, which the creep under noise, giving
/// way to the law, does not bring back. In the noise-free runs of `core/tests/hunting.rs` on
/// the plants with play and no friction the cycle is caught after 100 to 145 summed samples;
/// under noise also after some 600 and 3000 (two runs there 0.26 and 0.49 mm off after 4 s
/// of drift at the frozen input). The noise runs within the Sse bound (with [`FAST_LEAD`]
/// 15): 312, 313, 312, 313, 315, 315, 314, 314 and 313 at 150, 200, 250, 300, 400, 500, 800,
/// 1000 and 1500 (312 without the bound); the runs of the family within the bounds 1327 at
/// each.
pub const FAST_SPAN: u16 = 500;
/// The fewest samples the mean input of a fast cycle is taken over (a few of its periods).
pub const FAST_WINDOW: u16 = 100;
/// Distance from the setpoint, in bands, within which the limit cycle is taken over.
pub const CREEP_RANGE: f64 = 50.0;

impl HoldState {
    /// Whether the law's motion near the setpoint is its limit cycle through play: long
    /// after the setpoint moved, a piston never seen stuck, moving slowly away past the
    /// setpoint, near it, while u swings back against the motion far from its filtered
    /// value (the valve, behind the play, has not followed it yet).
    pub(super) fn in_play_cycle(
        &self,
        config: &HoldConfig,
        setpoint: f64,
        position: f64,
        last_u: f64,
        noisy: bool,
    ) -> bool {
        !noisy
            && self.phase >= CYCLE_WAIT
            && (self.phase != CREEP_GIVEN_UP || (setpoint - self.setpoint).abs() > config.band)
            && self.still < SETTLE_SAMPLES
            && (setpoint - position).abs() <= CREEP_RANGE * config.band
            && (setpoint - self.position).abs() <= CREEP_RANGE * config.band
            && (position - setpoint) * f64::from(self.last_motion) > 0.0
            && self.noise <= NOISE_FLOOR * config.band
            && (self.u_filtered - last_u) * f64::from(self.last_motion)
                > if self.play == 0.0 {
                    FREE_CYCLE_INPUT
                } else {
                    CYCLE_INPUT
                } * config.stuck_input
    }

    /// How many inputs the sum in `held_u` holds since `cycle_start` (while tracking, the
    /// governor not armed and no dither cycle under way), or 0 once the phase has passed
    /// `u16::MAX`: the count is kept modulo 2^16, so after that it no longer tells how many
    /// inputs were summed, and the means taken from the sum (the fast cycle's, the free hold
    /// through the noise) are not taken and the law goes on. [`CREEP_GIVEN_UP`], a phase
    /// past `u16::MAX`, gives 0 as well.
    pub(super) fn summed(&self) -> u16 {
        if self.phase <= u32::from(u16::MAX) {
            (self.phase as u16).wrapping_sub(self.cycle_start)
        } else {
            0
        }
    }

    /// Restarts the sum of inputs in `held_u` (see [`Self::summed`]): empty, counted from
    /// phase `at` (modulo 2^16).
    #[inline]
    pub(super) fn restart_sum(&mut self, at: u16) {
        self.held_u = 0.0;
        self.cycle_start = at;
    }

    /// Whether the law's motion is its fast cycle through play, which the noise level cannot
    /// tell from measurement noise: long after the setpoint moved (the inputs summed over
    /// at least [`FAST_WINDOW`] samples, the governor not armed and no dither cycle under
    /// way), the filtered position near the setpoint, the play not measured, the applied
    /// input (the valve estimate, with no play estimated) further from its filtered value
    /// than the law's noise takes it ([`FAST_CYCLE_INPUT`]).
    pub(super) fn fast_cycle(&self, config: &HoldConfig, setpoint: f64) -> bool {
        let swing = self.u_filtered - self.valve;
        self.may_take_fast_cycle(config, setpoint)
            && swing.abs() > FAST_CYCLE_INPUT * config.stuck_input
    }

    /// What both tests of the fast cycle ask first: the play not measured, no governor
    /// armed and no dither cycle under way, the inputs summed over at least
    /// [`FAST_WINDOW`] samples, long after the setpoint moved ([`CYCLE_WAIT`]), and the
    /// filtered position near the setpoint ([`CREEP_RANGE`]).
    #[inline]
    fn may_take_fast_cycle(&self, config: &HoldConfig, setpoint: f64) -> bool {
        // (`play` is never below 0 nor NaN: `<= 0.0` is `== 0.0`, in one comparison.)
        self.play <= 0.0
            && self.direction == 0
            && self.cycle == 0
            && self.summed() >= FAST_WINDOW
            && self.phase >= CYCLE_WAIT
            && (setpoint - self.position).abs() <= CREEP_RANGE * config.band
    }

    /// Whether a reversal of the judged motion (at `position`, the measurement) is one of
    /// the law's fast cycle through play: the conditions of [`Self::fast_cycle`] (long after
    /// the setpoint moved, the inputs summed over at least [`FAST_WINDOW`] samples, the
    /// governor not armed, no dither cycle under way, the filtered position near the
    /// setpoint, the play not measured), but, instead of the input's swing, the measurement
    /// more than [`FAST_LEAD`] bands from the filtered position, and the inputs summed over
    /// at most [`FAST_SPAN`] samples. (Taken only while the measurement is judged noisy.)
    #[cold]
    pub(super) fn fast_reversal(&self, config: &HoldConfig, setpoint: f64, position: f64) -> bool {
        self.may_take_fast_cycle(config, setpoint)
            && self.summed() <= FAST_SPAN
            && (position - self.position).abs() > FAST_LEAD * config.band
    }

    /// Takes the law's limit cycle over: u goes on the way the law has turned it, across
    /// the play, until the piston turns back towards the setpoint; the `fast` cycle: u is
    /// frozen at the mean input since the sum began, and the piston, once at rest, is
    /// crept in from there.
    #[cold]
    pub(super) fn take_cycle(&mut self, setpoint: f64, last_u: f64, fast: bool) -> f64 {
        if fast {
            self.mode = HoldMode::Creep;
            self.cycle = 0;
            self.setpoint = setpoint;
            let samples = self.summed();
            self.held_u /= f64::from(samples);
            self.direction = SETTLING;
            self.phase = 0;
            return self.held_u;
        }
        self.mode = HoldMode::Creep;
        // The creep uses `held_u` and `pulse_start`: no dither cycle is under way after it.
        self.cycle = 0;
        self.setpoint = setpoint;
        self.held_u = last_u;
        // The turn is counted as begun at least the least play back: the law's input may
        // already lie partway across the play, so that this turn measures nothing.
        self.rest_u = last_u + f64::from(self.last_motion) * PLAY_MIN;
        self.direction = -TURNING * self.last_motion;
        self.phase = 0;
        // The distance the turn began at, for its guard.
        self.pulse_start = (setpoint - self.last_position[0]).abs();
        self.held_u
    }
}
