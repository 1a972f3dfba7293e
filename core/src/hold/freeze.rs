//! Freezing u on a piston at rest near the setpoint: the hold of a stuck piston, the free
//! hold on the setpoint's count (with its back-off), the dither hold and the hold of a free
//! piston through the noise.
//!
//! **Hold.** Stuck within [`HOLD_FACTOR`] bands of the setpoint (the filtered error,
//! [`POSITION_FILTER`]): u is frozen at the mean of the inputs at the start and at the end
//! of the rest (both held the piston, u moved monotonically in between, and the mean stays
//! clear of inputs still on their way through a transport delay). The hold ends when the
//! filtered error exceeds [`RELEASE_FACTOR`] bands or the setpoint moves by more than a
//! band. Any plant, stuck or not, that rests [`FREE_SETTLE_SAMPLES`] on the setpoint's
//! count while u moves by at most [`FREE_INPUT`] stuck inputs is frozen there too, so that
//! the encoder's quantization does not make the law's integrator hunt between counts
//! (released as soon as the filtered error leaves [`HOLD_FACTOR`] bands, as such a piston
//! may drift). Such a piston does drift: the law's input settles while the measurement
//! stays on one count, but the actuator's slow mode may still be moving the piston inside
//! the count (in a traced run, 1 mm up at a 30 % gain excess, the input frozen there held
//! the piston 1.3 counts past the setpoint, and it crept over the count's edge 6 samples
//! after the freeze). Positioning practice settles on the near side of a target rather than
//! past it: after a small step (at most [`FREE_GOVERNOR_STEP`] bands) on a piston not known
//! to stick, the frozen input is moved back against the side the setpoint came from by
//! [`FREE_HOLD_BACKOFF`] bands' worth of input at the model's gain, so that a drift ends
//! short of the setpoint (a count short is within the band) rather than a count past it.
//! The long rest guards the first freeze after a step, while the slow mode of the approach
//! may still move the piston; a piston that a free hold on the same setpoint released (it
//! drifted a count off) has already come to rest there once, and is frozen again after a
//! rest of [`FREE_RESETTLE_SAMPLES`], as long as the stuck test's (with the long rest
//! throughout, 1256 runs of the grid, 1257 at 30 samples, 1260 at 20, with 328 runs on the
//! plants without friction or play and 243 on those with play and no friction, from 326 and
//! 241, and 1256 at 15; the short rest for the first freeze too, 1260 at 25, but a run lost
//! that met the bounds without the logic: 10 mm up at a 30 % gain excess and two samples of
//! delay, the piston frozen too early, released and frozen again and again).
//!
//! **Dither.** A free piston need not come to rest at all: with a 30 % gain excess and two
//! samples of delay the law's response to one encoder count (in a traced run, u jumps by
//! about 2 units of input, more than a hundred times the count's equilibrium input) carries
//! the piston back over the count's edge, and it dithers between the setpoint's count and
//! the one next to it, slowly creeping onto the setpoint's (gain +30 %, delay 2, 0.1 mm up,
//! alpha 0.99, reduced-order observer: two counts of dither for 1.6 s before it passed the
//! setpoint by one). Control-loop practice detects such an oscillation by its cycles
//! (Hägglund's detection of oscillating loops) and stops it; on a linear actuator the mean
//! input over one period of a periodic motion is the input that holds its mean position.
//! So, on a piston not known to stick, whose play has not been measured (the creep's
//! measurement, in `hold/creep.rs`, ends the dither hold for good) and with a clean
//! measurement, the
//! logic times the cycles between two entries into the setpoint's count from the same
//! neighbouring count ([`DITHER_BANDS`]), summing the inputs applied; when two successive
//! cycles of [`DITHER_MIN`] to [`DITHER_MAX`] samples have mean inputs within
//! [`DITHER_AGREE`] bands' worth of each other, u is frozen at their mean, moved back
//! against the side the piston came in from by [`FREE_HOLD_BACKOFF`] bands' worth (the
//! dither still creeps towards the setpoint, which takes more than the input holding its
//! mean position), and held as a free piston is. In the traced run the two cycles' mean
//! alone held the piston a count up, over the edge of the setpoint's count; moved back, it
//! left the piston a count short, within the band. Cycles of a few samples, or mean inputs
//! that do not agree, are a piston still on its way (a cycle of 4 samples taken alone, in
//! another run traced, gave an input 5 counts' worth off). A cycle that swings across the
//! setpoint's count (the law's own limit cycle at alpha 0.90 with a 30 % gain excess and
//! two samples of delay: two counts either side, a period of 18 to 27 samples, repeating
//! bit for bit) enters it from both sides in every period; an entry from the other side
//! within [`DITHER_MAX`] samples of the cycle's start does not restart the cycle, so that
//! it is timed over a whole period, between entries from the same side (restarted by each
//! entry, such a cycle was never timed: 1254 runs of the grid, against 1256, and 324
//! against 326 on the plants without friction or play).
//!
//! When the creep was added, the back-off and the dither hold without the creep gave 309,
//! 371, 46, 33 and 248, the creep without them 289, 371, 46, 184 and 268 runs per class,
//! with the same counts per step and direction as the combination. The per-plant figures of
//! the plants with play are those of the creep alone, and those of the plants without play
//! those of the back-off and the dither hold alone but for one run: on the plant with a
//! 30 % gain excess, the dead band and two samples of delay (alpha 0.90, reduced-order
//! observer, 10 mm down) the law's approach looks like a cycle through play, the creep
//! takes it over for 4 samples and gives way, and the run, outside the limit-cycle bound
//! either way, ends with a peak-to-peak of 0.06 mm instead of 0.04 (the plant's worst with
//! the creep alone is 0.06 mm too).
//!
//! **Noise.** A measurement whose slow noise level ([`SLOW_NOISE_FILTER`], which a
//! transient raises little) exceeds [`NOISY_LEVEL`] bands passes its noise to u through the
//! law; its rests are then judged on the filtered position (moved by [`NOISY_MOVE`] times
//! the noise level) and the filtered input ([`INPUT_FILTER`]), a stuck piston is held at
//! the filtered input within half a band, released only beyond [`NOISY_RELEASE`] times the
//! noise level. A free piston is frozen too, as positioners hold the valve once the
//! filtered position is in band: one that has rested [`NOISY_SETTLE_SAMPLES`] through the
//! noise (the law's filtered input moving by at most [`FREE_INPUT`] stuck inputs), its
//! filtered position within [`NOISY_ENTRY`] bands of the setpoint, is frozen at the mean of
//! the law's inputs over the rest: without friction or play the piston settles at the
//! plant's gain times a constant input, and the law's mean input holds the mean position. A
//! rest that begins [`CYCLE_WAIT`] samples or more after the setpoint moved keeps the sum
//! of the law's fast cycle instead (see `hold/cycle.rs`), since a rest through the noise
//! and that cycle cannot be told apart by the noise level: u is then frozen at the mean
//! input since the wait ended, and neither the sum's restart nor the freeze comes while the
//! input lies more than [`FAST_CYCLE_INPUT`] stuck inputs from its filtered value (the fast
//! cycle's swing). Restarting the sum at every rest through the noise instead, also after
//! the wait, let the fast cycle's take-over freeze u at the mean of too short a stretch of
//! it (on a plant with a 30 % gain excess, a dead band, play and two samples of delay,
//! whose fast cycle's mean position swung by 1.2 mm with a period of about 400 samples:
//! taken over 104 samples after a rest through the noise began, u was frozen 7.25 mm off):
//! 1252 of the 1584 runs of the grid, 311 and 257 of the noise test's below. The filtered
//! input is too short an average for it (the law passes the noise to u with a peak-to-peak
//! of 6 to 18 units): frozen there, a piston at a 30 % gain excess and two samples of delay
//! drifted four bands off within 20 samples in the runs traced. The mean is still off by
//! the noise through the law, so the frozen input is corrected slowly, an integrator
//! updated only out of a dead band: each sample by [`NOISY_HOLD_GAIN`] times the input of
//! the filtered error while that error exceeds [`NOISY_DEAD_ZONE`] bands (inside it u stays
//! exactly frozen; the filtered position's noise is a quarter band). A correction of more
//! than [`NOISY_STUCK`] bands' worth of input in all has met a piston that sticks: u stays
//! frozen if the piston is in the dead band, else the law takes over from a new rest (a
//! piston stuck a count off is not held there). The hold ends when the filtered error
//! exceeds [`NOISY_FREE_RELEASE`] bands (a drift the correction did not catch) or the
//! setpoint moves. Measured by the noise test on the family of `core/tests/hunting.rs`
//! (steps of 1 and 0.1 mm up, 396 runs): the Sse bound holds in 313 runs and u's
//! peak-to-peak is at most the plain law's in 258, against 306 and 149 without the free
//! hold through the noise; on the grid without noise, 1254 of 1584 runs met the bounds
//! against 1253 when it was added (one more on a plant with play and no friction). On every
//! plant without play u's peak-to-peak is at most the plain law's in all 12 runs (on those
//! without friction in none before), and u is frozen in all 12 runs of the noise test on
//! two sticky plants (`with_noise`; 11 before). On the plants with play and no friction u
//! still carries the noise in all but one run. Measured and rejected (on the same 396 runs:
//! within the Sse bound, u's peak-to-peak at most the plain law's; 311 and 257 with a dead
//! band of one band, at which the forms below but the first were measured): a first form,
//! frozen at the filtered input and only on a piston never seen stuck, 311 and 203 (the
//! first seconds of noise, before its slow level rises, look like sticking to the rest
//! tests, so most free pistons count as sticky); frozen at the filtered input rather than
//! the rest's mean, 307 and 258 against 309 and 258 (both at a gain of 0.002, without the
//! limit on the correction), a plant without friction or play losing a run the law keeps; a
//! dead band of half a band, 311 and 250, and u frozen in only 7 of the 12 runs of
//! `with_noise` (stuck pistons' u corrected on the noise in the hold phase); a correction
//! used up against friction ending in pulses from the frozen input, 310 and 257, with two
//! of those runs held a count off; no pulses at all under noise, 275 and 211 (the pulses
//! position the stick-slip plants with play); the counter-pulses of "Play" (in
//! `hold/pulses.rs`) under noise, 296 and 249. Rests of 60 or 100 samples, corrections of
//! at most 3 bands' worth, a gain of 0.003, dead bands of 0.75 and 0.8 bands or an entry
//! within 0.15 bands gave 310 to 313 and 254 to 258.
//!
//! [`HOLD_FACTOR`]: super::HOLD_FACTOR
//! [`POSITION_FILTER`]: super::POSITION_FILTER
//! [`RELEASE_FACTOR`]: super::RELEASE_FACTOR
//! [`SLOW_NOISE_FILTER`]: super::SLOW_NOISE_FILTER
//! [`NOISY_LEVEL`]: super::NOISY_LEVEL
//! [`NOISY_MOVE`]: super::NOISY_MOVE
//! [`INPUT_FILTER`]: super::INPUT_FILTER
//! [`NOISY_RELEASE`]: super::NOISY_RELEASE
//! [`CYCLE_WAIT`]: super::CYCLE_WAIT
//! [`FAST_CYCLE_INPUT`]: super::FAST_CYCLE_INPUT

use super::approach::FREE_GOVERNOR_STEP;
use super::{HoldConfig, HoldMode, HoldState};

/// Samples a piston not known to be stuck must rest on the setpoint's count, with u all but
/// constant, before u is frozen there.
pub const FREE_SETTLE_SAMPLES: u32 = 40;
/// Samples a piston not known to stick must rest on the setpoint's count to be frozen
/// again once a free hold on the same setpoint has released it (see the module doc,
/// "Hold").
pub const FREE_RESETTLE_SAMPLES: u32 = 20;
/// How little u may have moved over that rest, in stuck inputs.
pub const FREE_INPUT: f64 = 0.5;
/// After a small step (at most [`FREE_GOVERNOR_STEP`] bands) on a piston not known to
/// stick, the input frozen on the setpoint's count is the law's moved back, against the
/// side the setpoint came from, by this many bands' worth of input at the model's gain
/// (see the module doc, "Hold"; the dither hold moves its input back by as much).
/// Measured by `core/tests/hunting.rs` on the plants without friction or play, before the
/// dither hold: 295, 298 and 300 of 384 runs within the bounds at 0.5, 0.75 and 1 (289
/// without); with it, 309, 309 and 310; but at 0.5 and 1 a run that met the bounds without
/// the logic loses them. On steps of more than [`FREE_GOVERNOR_STEP`] bands (the
/// governor's, and the 10 mm approach from rest at start-up) it lost runs on the plants
/// with friction and play (245 of 384, from 248).
pub const FREE_HOLD_BACKOFF: f64 = 0.75;
/// A dither cycle ends with the measurement entering the setpoint's count (within
/// [`ENTRY_FACTOR`] bands) from a rest within this many bands of the setpoint: the count
/// next to it (see the module doc, "Dither").
///
/// [`ENTRY_FACTOR`]: super::ENTRY_FACTOR
pub const DITHER_BANDS: f64 = 1.5;
/// The shortest dither cycle, in samples, whose mean input is taken. Measured by
/// `core/tests/hunting.rs` on the plants without friction or play: 309 of 384 runs within
/// the bounds at 8 and 10, 308 at 12; taking single cycles of at least 10, 12, 15 or 20
/// samples instead of two that agree lost runs that met the bounds without the logic (4 to
/// 25 of them).
pub const DITHER_MIN: u16 = 10;
/// The longest dither cycle, in samples (a longer rest on the setpoint's count is frozen
/// by the free hold, [`FREE_SETTLE_SAMPLES`]); 308 runs at 60.
pub const DITHER_MAX: u16 = 40;
/// Two successive dither cycles agree when their mean inputs differ by at most this many
/// bands' worth of input at the model's gain; 309 runs at 0.15, 0.25 and 0.5.
pub const DITHER_AGREE: f64 = 0.25;
/// Samples a free piston must rest through the noise on the setpoint before u is frozen at
/// the mean of the law's inputs over the rest (see the module doc, "Noise"); 310 and 312 of
/// the 396 runs of the noise test on the family within the Sse bound at 60 and 100 (311 at
/// 40; all three with a dead band of one band, [`NOISY_DEAD_ZONE`]). With the sum shared
/// with the fast cycle's take-over and a dead band of 0.9 bands: 313 at 40, 311 at 100 (and
/// u frozen in only 11 of the 12 runs of the noise test on two sticky plants).
pub const NOISY_SETTLE_SAMPLES: u32 = 40;
/// A free piston at rest through the noise is frozen once its filtered error is within this
/// many bands (about one standard deviation of the filtered position for white noise of a
/// band). Within half a band, a piston stuck a count off was frozen again and again, its
/// filtered position brought within half a band by the noise.
pub const NOISY_ENTRY: f64 = 0.25;
/// A free piston frozen through the noise is released when the filtered error exceeds this
/// many bands: a drift its correction did not catch.
pub const NOISY_FREE_RELEASE: f64 = 4.0;
/// The value of [`HoldState::cycle`] that marks a hold as that of a free piston through the
/// noise (the dither cycles are only timed while tracking).
pub(super) const NOISY_FREE_HOLD: i8 = 1;
/// The most a free piston's frozen input is corrected through the noise, in bands' worth of
/// input at the model's gain: a free piston follows such a correction visibly, so a larger
/// one meets a piston that sticks.
pub const NOISY_STUCK: f64 = 4.0;
/// The dead band, in bands of filtered error, within which a free piston's frozen input is
/// not corrected through the noise (u stays exactly frozen there): 312 of the 396 runs of
/// the noise test on the family within the Sse bound and 258 calm, 311 and 257 at 0.8 and
/// at 1, 311 and 258 at 0.75 (before the sum was shared with the fast cycle's take-over;
/// with it, 313 and 258 at 0.9 and at 0.8).
pub const NOISY_DEAD_ZONE: f64 = 0.9;
/// The correction of a free piston's frozen input through the noise: this fraction of the
/// input of the filtered error, each sample (a time constant of 200 samples at the model's
/// gain, about twice the actuator's slow one). 313 of the 396 runs of the noise test on the
/// family within the Sse bound and 254 calm at 0.003, 311 and 257 at 0.005 (with a dead band
/// of one band, [`NOISY_DEAD_ZONE`]).
pub const NOISY_HOLD_GAIN: f64 = 0.005;

impl HoldState {
    /// A free piston's measurement has entered the setpoint's count at `here` from the
    /// count next to it (tracking, the governor not armed): ends a dither cycle begun by
    /// the last such entry the same way, and, if the cycle before it agrees, freezes u
    /// at the mean input of the two (returned); else a new cycle begins here (an entry
    /// the other way within [`DITHER_MAX`] samples of its start leaves it under way). While a
    /// cycle is under way `held_u` sums the inputs applied (see [`Self::govern`]).
    #[cold]
    pub(super) fn dither(
        &mut self,
        config: &HoldConfig,
        setpoint: f64,
        here: f64,
        last_u: f64,
    ) -> Option<f64> {
        let side: i8 = if here > self.anchor { 1 } else { -1 };
        // The phase modulo 2^16: ample for cycles of at most DITHER_MAX samples.
        let phase = self.phase as u16;
        let length = phase.wrapping_sub(self.cycle_start);
        // A cycle across the setpoint's count enters it from both sides: timed between
        // entries from the same side.
        if self.cycle.signum() == -side && length <= DITHER_MAX {
            return None;
        }
        let complete = self.cycle.signum() == side && (DITHER_MIN..=DITHER_MAX).contains(&length);
        if complete {
            let mean = self.held_u / f64::from(length);
            if self.cycle.abs() == 2
                && (mean - self.pulse_start).abs()
                    <= DITHER_AGREE * config.band * config.inv_gain.abs()
            {
                // The mean of the two cycles, moved back against the side the piston came
                // in from, as a free piston's frozen input is (see [`Self::backoff`]): a
                // dither that still creeps towards the setpoint needs more than the input
                // that holds its mean position.
                let held = 0.5 * (mean + self.pulse_start) - f64::from(side) * config.backoff();
                self.last_motion = side;
                self.anchor = here;
                self.still = 0;
                self.rest_u = last_u;
                return Some(self.freeze_free(setpoint, held));
            }
            self.pulse_start = mean;
            self.cycle = 2 * side;
        } else {
            self.cycle = side;
        }
        self.restart_sum(phase);
        None
    }

    /// How far the input frozen on a free piston at rest on the setpoint's count is moved
    /// back from the law's (units of u): [`FREE_HOLD_BACKOFF`] bands' worth of input at the
    /// model's gain, against the side the setpoint came from, after a step of at most
    /// [`FREE_GOVERNOR_STEP`] bands from where the piston was last held (`self.setpoint`)
    /// on a piston not known to stick; 0 otherwise.
    pub(super) fn backoff(&self, config: &HoldConfig, setpoint: f64) -> f64 {
        let step = setpoint - self.setpoint;
        let band = config.band;
        if self.amplitude != 0.0 || step.abs() <= band || step.abs() > FREE_GOVERNOR_STEP * band {
            return 0.0;
        }
        config.backoff() * step.signum()
    }

    /// Freezes the input of a free piston (one not known to stick) at `held` for `setpoint`:
    /// the free hold at rest on the setpoint's count and the dither hold end here.
    pub(super) fn freeze_free(&mut self, setpoint: f64, held: f64) -> f64 {
        self.mode = HoldMode::Hold;
        self.held_u = held;
        self.cycle = 0;
        self.setpoint = setpoint;
        held
    }

    /// One sample of the hold of a free piston through the noise (module doc, "Noise";
    /// `pulse_start` is the input it was frozen at): released when the filtered error leaves
    /// [`NOISY_FREE_RELEASE`] bands, or leaves the dead band once the correction is used up
    /// ([`NOISY_STUCK`]), else the frozen input, corrected slowly on the filtered error
    /// beyond [`NOISY_DEAD_ZONE`] bands.
    #[cold]
    pub(super) fn hold_free_noisy(&mut self, config: &HoldConfig, setpoint: f64, u: f64) -> f64 {
        let band = config.band;
        let error = setpoint - self.position;
        let capped =
            (self.held_u - self.pulse_start).abs() > NOISY_STUCK * band * config.inv_gain.abs();
        if error.abs() > NOISY_FREE_RELEASE * band
            || (capped && error.abs() > NOISY_DEAD_ZONE * band)
        {
            // Drifted off, or held off by friction against the correction: the law takes
            // over, from a new rest, and the sum of its inputs starts again.
            self.mode = HoldMode::Track;
            self.direction = 0;
            self.cycle = 0;
            self.rest_u = self.held_u;
            self.still = 0;
            self.restart_sum((self.phase as u16).wrapping_add(1));
            return u;
        }
        if !capped && error.abs() > NOISY_DEAD_ZONE * band {
            self.held_u += NOISY_HOLD_GAIN * error * config.inv_gain;
        }
        self.held_u
    }
}
