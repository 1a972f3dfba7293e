//! The one-sided creep across play: a piston free of friction behind play positioned by a
//! monotonic creep of u, the play measured on its first arrival.
//!
//! **Creep.** On a piston free of friction behind play the law limit-cycles: at each
//! reversal its disturbance estimate has to swing across the whole play while the valve
//! stands still, and the valve overshoots again. The piston never rests, so none of the other
//! mechanisms acts on it. Machine-tool practice against backlash is unidirectional positioning: the
//! target is always approached from one side, slowly in the last part (the final creep), and
//! a piston that passed it is backed off beyond the play and brought in again. Without
//! friction the piston settles at the model's gain times the valve, and a valve pushed
//! monotonically stays where the push left it once u stops, so such an approach ends at rest
//! with no reversal and no play crossed. The logic takes the law's cycle over
//! ([`HoldMode::Creep`]) when, at least [`CYCLE_WAIT`] samples after the setpoint moved and
//! within [`CREEP_RANGE`] bands of it, a piston not at rest moves away past the setpoint
//! while the law's input swings back against the motion by more than [`CYCLE_INPUT`] stuck
//! inputs from its filtered value (the valve, behind the play, has not followed it). u then
//! ramps on the way the law turned it ([`ENGAGE_RATE`] a sample) until the piston turns
//! towards the setpoint: for a first-order piston the valve's equilibrium is where it turns,
//! so nothing is left to come. From there u creeps monotonically towards the setpoint: each
//! sample by [`CREEP_GAIN`] times the input of the error left after the motion still to come,
//! which is the model's lag (the valve's travel at the model's gain, decaying with
//! [`LAG_POLE`]) scaled by the plant's gain as the motion seen since the valve engaged shows
//! it against the model's (a count's allowance for the quantization, at most [`GAIN_HIGH`]
//! times the model's gain), and at least the measured speed times the slow time constant.
//! The creep aims [`CREEP_MARGIN`] bands short of the setpoint, stops on its count, and
//! holds the piston there once it has rested [`ARRIVE_SAMPLES`]. A piston carried a band past
//! is turned back across the play and brought in from the other side; on a piston with no
//! play to speak of (see [`FREE_BACK`]) u steps back instead and the piston returns.
//!
//! The first arrival measures the play: u ramps back from the input the creep left
//! ([`ENGAGE_RATE`]) until the piston moves a count; the input's travel is the play's width
//! (the valve rested on one edge, and moves once u reaches the other) plus the valve's travel
//! before the piston shows it ([`SHOWN_FACTOR`], the parabola of the slow pole at the
//! smallest gain, [`GAIN_LOW`], plus [`LAG_SAMPLES`] of lag: an upper bound, so the play is
//! not overestimated). u then goes straight back to the input the creep left: pushed from the
//! other side now, the valve returns exactly where it held the piston, whatever it
//! travelled beyond, and the piston returns there and is held. With the play measured (at
//! least [`PLAY_MIN`] units; [`PLAY_NONE`] marks a measurement that found less), a step from
//! a hold (of at most [`CREEP_STEP`] bands) and a new setpoint during the creep are crept
//! from the valve estimate: at once if u rests on the edge of the play towards the
//! setpoint (within [`ENGAGED_GAP`]), else after a jump to [`PLAY_MARGIN`] short of the
//! play's far edge and a ramp, from rest, slow enough that the valve's travel before the
//! piston shows it moves the piston by at most [`SHOWN_SHARE`] of the distance at the largest
//! gain. A new setpoint while the play is being measured goes back to the input the creep
//! left (the valve has not moved), which creeps on towards it, if it lies on the side the
//! creep came from; on the side the measurement crosses towards, the measurement goes on
//! (the piston then returns, and is crept in across the measured play). A new setpoint for
//! a creep at rest whose play is not measured yet (and that is not creeping its way
//! already) makes the crossing towards it the measurement, as on arrival, rather than a
//! ramp from rest across an unknown play (a measurement that moves the piston towards the
//! setpoint before any play is crossed found the valve engaged its way, and the creep goes
//! on from there; the arrival's measurement turns such a piston back, as it moves away
//! from its setpoint): that ramp, slow enough for a small step's distance, could not
//! cross 20 units of play within the creep's time (in a traced run, 0.1 mm up from a creep
//! resting a count above the old setpoint, it had moved u by 1.4 units when it timed out
//! 30 s later, and the law then cycled with a peak-to-peak of 0.78 mm). The same crossing
//! measures the play of a piston held after pulses that drifts back out of the band, away
//! from the side the pulses pushed it to, with u frozen: a piston that sticks stays where
//! the pulses left it, one free of friction returns to where the valve holds it whatever
//! the pulses do (in a traced run, 10 mm up at alpha 0.99 with a 30 % gain shortfall, the
//! pulses' play estimate 10.9 units against 10, each series kicked the piston a count or
//! two up, it drifted back and the hold released it two counts short, the law's ramp
//! inside the play looked like sticking, and the pulses began again, all run long). Such a
//! piston is marked as not sticking, its pulse-learned play set aside, and it is crept in
//! across the play it measures. Only a drift out of the band on the measurement, moving
//! away, counts: right after the hold begins the filtered position may still lag outside
//! the band, and taken as a drift that lost 14 runs on the stick-slip plants with play and
//! 2 on those without. The pulses and the hold are otherwise unchanged.
//!
//! Friction gives itself away in the creep: a piston that moves by more than [`JUMP_BANDS`]
//! in a sample, and by more than [`JUMP_FACTOR`] times its recent speed, broke away, and one
//! that rests [`TURN_REST`] samples while u ramps to turn it sticks; either way the creep
//! gives way to the law and the pulses (the piston is marked as sticking). A creep whose
//! measurement turns noisy gives way too. The creep hands the piston back to the law for
//! good on its setpoint ([`CREEP_GIVEN_UP`]: the law's cycle is not taken over again until
//! the setpoint moves) when it has not finished a sub-phase within [`CREEP_TIMEOUT`]
//! samples, and when a piston known to stick, its play learned, is carried more than
//! [`TURN_GUARD`] bands from the setpoint while being turned (or further than it was when the
//! turn began): a positioner that cannot bring the piston in within a time, or that lets
//! it run away, leaves it to the loop that keeps it near the setpoint rather than try again.
//! A piston never seen stuck is then left to the law alone (no pulses: a piston free of
//! friction inside the play only looks stuck to them). Without this, in the runs traced,
//! the creep took the law's cycle over again and again: a creep across an unmeasured play
//! from rest ramps so slowly that it timed out 30 s after the step, and the law's cycle
//! taken over again a few seconds before the end of the run, its turn across the play
//! (20 units at [`ENGAGE_RATE`]) carried the piston 7 mm away; on a stick-slip plant with
//! play each new turn carried the piston 2.7 mm away before it stuck. The cycle is taken
//! over only while the noise level stays within
//! [`NOISE_FLOOR`] bands (under measurement noise of a count the creep would lose runs the
//! law keeps: with it taken over at any noise level below [`NOISY_LEVEL`], 297 of the 396
//! runs of the noise test on the family meet the Sse bound, against 308). The creep acts on
//! the stick-slip plants with play as well, when the law's cycle there looks like the one
//! above. The law's swing counts from [`CYCLE_INPUT`] stuck inputs: a law that ramps u
//! slowly (alpha 0.99) swings it across the play with its filtered value close behind, and
//! at two stuck inputs its slow cycles were not taken over (1178 runs of the family, 1200 at
//! one; a new setpoint during the creep crosses the play from rest as soon as the piston
//! has rested [`QUIET_SAMPLES`], not [`ARRIVE_SAMPLES`]: 1202). It costs one run on the
//! plant without friction or play with a 30 % gain excess and two samples of delay, outside
//! the bounds either way: the law's approach there is taken for a cycle and the turn
//! carries the piston a millimetre past (that plant's worst overshoot 1010 % of the step
//! instead of 30 %, its worst peak-to-peak 0.08 mm instead of 0.04). Part of that was a
//! step taken while the piston moved, whose samples were counted from the step before: the
//! cycle test fired 3 samples after it. A setpoint that moves while the piston moves now
//! restarts the count since the step at the next sample the decisions take (the short path
//! of the law in motion leaves `rest_setpoint` at the step's), and with that the plant's
//! worst peak-to-peak is 0.04 mm again, its runs within the bounds unchanged. While no play
//! is estimated (none learned by pulses or measured by the creep) the swing counts from
//! [`FREE_CYCLE_INPUT`], half a stuck input: at alpha 0.99 the law's slow cycles through
//! play ramp u with its filtered value within a stuck input of it (1285 runs against 1277
//! at one stuck input; on the plants without friction or play 329 against 324, though the
//! two with a 30 % gain excess and two samples of delay then overshot by up to 92 and 340 %
//! of the step and ended with a peak-to-peak of up to 0.10 mm, their law's approach taken
//! for a cycle more often; the creep's own cycle on a piston without play, since stepped
//! back instead, see [`FREE_BACK`]: 32 and 27 of their 48 runs, from 28 and 25, a worst
//! peak-to-peak of 0.03 and 0.06 mm).
//!
//! **Fail safe.** Two exits hand the piston back to the law rather than leave it far from
//! the setpoint. A piston known to stick whose play is not measured, that the creep carries
//! a band past the setpoint faster than [`PASS_SPEED`] bands a sample, broke away: it is left
//! to the law and the pulses (marked as sticking) instead of being turned across the play.
//! The turn, at [`ENGAGE_RATE`] across an unknown play, carried such a piston 2.7 mm away
//! before it stuck, again at every take-over: in a traced run (0.1 mm down at alpha 0.90,
//! full-order observer, a 30 % gain excess, a dead band and two samples of delay) the run
//! ended 0.59 mm off its setpoint with a peak-to-peak of 2.4 mm; with the exit, that plant's
//! worst |Sse| is 0.041 mm and its worst peak-to-peak 0.57 mm, and the family gains 2 runs
//! (1329, all on the stick-slip plants with play: 291). A creep that times out
//! ([`CREEP_TIMEOUT`]) leaves the piston to the law without pulses: a piston that the creep
//! could not bring in within that time is one free of friction behind a play it
//! underestimated, which pulses kick about the setpoint (in a traced run, 0.1 mm up at
//! alpha 0.99 with a 30 % gain excess and no delay, the play measured at 2.6 units against
//! 10, the creep timed out 35 s after the step and the pulses that followed left the run
//! 0.46 mm off). The count is unchanged; the worst |Sse| of that plant is 0.22 mm, and the
//! worst peak-to-peak with a 30 % gain shortfall and no delay or dead band 0.35 mm instead
//! of 1.65. Measured and rejected for the first exit: the hand-back for good
//! ([`TURN_GUARD`]) also for a piston whose play is not measured (1322 runs: pistons free of
//! friction that only looked stuck are handed back too); the hand-back for good when a
//! turned piston rests [`TURN_REST`] samples (1322), or when it sticks further than
//! [`TURN_GUARD`] bands away (1326: a later series of pulses ends the hand-back, and the next
//! take-over turns the piston away again); leaving every piston passed at speed to the law
//! whatever is known of it (1311), or every piston known to stick whatever its speed (1320:
//! 272 with play and no friction); a pass speed of 1, 1.5 or 3 bands a sample (1327, 1328
//! and 1328 runs, the first two with 279 and 280 runs with play and no friction, the third
//! leaving the 0.59 mm run as it was). For the second: pulses that carry the piston out of
//! their range also given up (1316 runs, one ending 2.8 mm off); the creep's settling
//! timeout without pulses as well (no run changes).
//!
//! **Measured.** On play without friction the creep brought 267 of 384 runs within all
//! three bounds when [`FREE_CYCLE_INPUT`] was added (33 with the logic before the creep, 18
//! without the logic; 184 before the fast cycle's take-over and the lower [`CYCLE_INPUT`],
//! 240 before the free hold through the noise, 241 before the play was measured on a new
//! setpoint and from a drifted hold, 264 before [`FREE_CYCLE_INPUT`]; on the 0.1 mm steps
//! up and down 30 and 28 of 48, 18 and 20 before those measurements; on the two plants with
//! a 30 % gain excess and two samples of delay 37 and 43 of 48, from 15 and 14). Measured
//! and rejected, before [`FREE_CYCLE_INPUT`]: the one-sided approach's stage that the
//! piston does not follow, on a piston never seen stuck and the play not measured, going on
//! by the creep's ramp across the play instead of the law (268 runs on this class, but 268
//! with stick-slip and play, from 269: a breakaway under the ramp, not a jump in one
//! sample, slid the piston past); that with a creep also handing a piston that moves
//! further than the valve's travel can take it at the largest gain to the law (241 and
//! 267); a faster ramp across the rest of the play after it was measured from a drifted
//! hold ([`SHOWN_SHARE`] 0.75 or 1) or a smaller [`PLAY_MARGIN`] (0.1 or 0): the same
//! counts (the runs it would reach, on the 100 mm steps, still do not finish in time).
//!
//! The worst |Sse| on the 8 plants with play and no friction was 0.39 mm at most before
//! [`FREE_CYCLE_INPUT`] and 0.09 to 0.60 mm before the fast cycle's take-over; before the
//! hand-back for good, up to 7 mm (the mean up to 0.16 mm), with as many runs within the
//! bounds. On the 8 stick-slip plants with play, when the hand-back was added, the worst
//! |Sse| was a count except 0.05 and 0.59 mm on two plants with +30 % gain and two samples
//! of delay (2.09 and 2.15 mm before the hand-back), for as many runs within all three
//! bounds (1158 of 1584). Measured and rejected: the hand-back when any turned piston is
//! carried more than 1, 2 or 4 mm away (1066, 1111 and 1144 runs; it also hands back
//! pistons free of friction that the turn would have brought in); a faster turn across the
//! play, 0.07 to 0.2 units a sample (1114 to 1150 runs, and runs still ending up to 2.7 mm
//! off at 0.07); not taking the law's cycle over on a piston pulses were used on (1127);
//! the hand-back for good also when a turned piston sticks, which leaves no run 0.59 mm off
//! but loses one run with stick-slip and play (1157: 267 there). Variants measured and
//! rejected: freezing u when the cycle is detected and starting from the rest (the valve is
//! left wherever the law's last push put it, up to 0.9 mm off; 53 runs); a creep whose lag
//! assumes the largest gain throughout, without judging the plant's gain from the motion
//! (too slow to finish: 47); measuring the play from every hold, also the law's own (206 to
//! 216 runs on this class, but the measurement changes the state at the step on the plants
//! without play, 2 to 5 of their runs lost, and on the stick-slip plants without play,
//! whose first hold may come before any sticking shows, 12 to 27 lost); creep speeds of
//! 0.005, 0.02 and 0.04 (1130, 1142 and 1142 runs of the family, against 1158 with 0.01); a
//! turning rest of 30, 40, 60, 80 or 200 samples before a piston counts as stuck (1108,
//! 1140, 1145, 1147 and 1149 runs, against 1150 with 120, measured before the last change,
//! the re-aimed play measurement).
//!
//! A play inverse inside the law's loop would be undone by the disturbance estimate (an
//! argument, not a measurement: with the inverse the valve follows the law's input, the
//! input the observer sees differs from it by the play's half-width on the side of the last
//! motion, and at each reversal the estimate has to swing by the whole width of the play,
//! which the law's input, and now the valve, follows; without the inverse the valve stands
//! still through the same swing).
//!
//! [`CYCLE_WAIT`]: super::CYCLE_WAIT
//! [`CREEP_RANGE`]: super::CREEP_RANGE
//! [`CYCLE_INPUT`]: super::CYCLE_INPUT
//! [`FREE_CYCLE_INPUT`]: super::FREE_CYCLE_INPUT
//! [`NOISY_LEVEL`]: super::NOISY_LEVEL

use super::pulses::{FIRST_PULSE, NO_PULSES, QUIET_SAMPLES};
use super::{sqrt, HoldConfig, HoldMode, HoldState, NOISE_FLOOR, POSITION_FILTER};

/// The largest step, in bands, a piston whose play has been learned is moved by the creep.
pub const CREEP_STEP: f64 = 15000.0;
/// The fastest ramp of u, units per sample, while crossing the play.
pub const ENGAGE_RATE: f64 = 0.05;
/// The valve's travel before a piston at rest shows it by a count grows as the root of this
/// factor times the band, the ramp and the model's inverse gain: twice the slow time
/// constant (100 samples) over the smallest gain of the family ([`GAIN_LOW`]).
pub const SHOWN_FACTOR: f64 = 2.0 * 100.0 / GAIN_LOW;
/// The share of the distance to the setpoint the valve's travel before the piston shows it
/// may move the piston by, at the largest gain, when the play is crossed from rest.
pub const SHOWN_SHARE: f64 = 0.5;
/// How close, units of u, the input must lie to the estimated edge of the play for the valve
/// to count as engaged.
pub const ENGAGED_GAP: f64 = 0.05;
/// The margin, units of u, left short of the learned play when the input jumps across it.
pub const PLAY_MARGIN: f64 = 0.2;
/// Creep speed: u moves by this fraction of the predicted error left's input each sample.
pub const CREEP_GAIN: f64 = 0.01;
/// The fastest creep, units of u per sample.
pub const CREEP_RATE: f64 = 0.2;
/// The creep aims this many bands short of the setpoint (the measurement's rounding).
pub const CREEP_MARGIN: f64 = 0.3;
/// The gain the creep's prediction assumes, as a multiple of the model's: the largest of the
/// family, so that the motion still to come is never underestimated.
pub const GAIN_HIGH: f64 = 1.4;
/// The smallest gain, as a multiple of the model's, for the valve's travel before the
/// piston shows it.
pub const GAIN_LOW: f64 = 0.6;
/// The pole the creep's prediction lets its motion still to come decay with (a little
/// slower than the model's slow pole, 0.989).
pub const LAG_POLE: f64 = 0.99;
/// Samples of lag beyond the slow pole (the fast pole and the transport delay) in the
/// valve's travel before the piston shows it.
pub const LAG_SAMPLES: f64 = 6.0;
/// A move of more than this many bands in one sample while u ramps across the play is a
/// breakaway: the piston sticks, and the creep gives way.
pub const JUMP_BANDS: f64 = 3.0;
/// The least play, units of u, the creep counts as play: below it, steps are left to the law.
pub const PLAY_MIN: f64 = 2.0;
/// The play estimate that marks the play as measured and found below [`PLAY_MIN`] (or not
/// yet found: the probe is under way).
pub const PLAY_NONE: f32 = f32::MIN_POSITIVE;
/// How far back, in bands' worth of input at the model's gain, u is stepped when a piston
/// with no play to speak of ([`PLAY_NONE`]) passes the setpoint's count while crept.
///
/// On the plants without play with a 30 % gain excess and two samples of delay the law's
/// own cycle after arrival (a period of some 15 samples, decaying) passes the take-over's
/// test for a cycle through play ([`FREE_CYCLE_INPUT`]: the piston moves on past the
/// setpoint while u has swung back). The creep then had no play to cross: each time the
/// piston passed the setpoint's count, u ramped back across a play that is not there, and
/// the transport delay and the lag let the ramp run on before the piston showed the turn,
/// so the piston passed the other way (in a traced run, 100 mm down, reduced-order
/// observer, alpha 0.90: a creep cycle of about 68 samples, u between 12.56 and 13.36, the
/// piston between -0.03 and +0.04 mm of the setpoint, to the end). Positioning practice on
/// a drive without backlash needs no one-sided approach: u steps back by this much and the
/// piston is left to return, as after the play's measurement (held once it rests on the
/// setpoint's count, crept on from where it rests). The play is known to be none once it
/// was measured below [`PLAY_MIN`], or once a turn from a passed count turned the piston
/// before u had moved by [`PLAY_MIN`] (through play the valve needs the play's width; the
/// turn of the take-over itself does not count, u may then lie partway across the play
/// already). Measured by `core/tests/hunting.rs` (1327 runs of the family within the
/// bounds before, 334 without friction or play; those two plants 28 and 25 of 48, worst
/// peak-to-peak 0.10 mm): with the step back only after a measured play 1331 (338; 30
/// and 27), 1330 at 0 bands and 1331 at 2; with the short turn as a measurement as
/// well 1333 (340; 32 and 27, worst peak-to-peak 0.03 and 0.06 mm), at a short turn's
/// limit of 1.5 units the same, at 3 units 1322. Rejected: the piston left to the law for
/// good on the pass (1326: the cycle's peak-to-peak under 0.02 mm, but the next step under
/// the law overshoots by 8 %), u frozen there (1324), a creep on from the pass the other
/// way (1325), the short turn counted from the take-over's turn as well (1289: 236 runs
/// with play and no friction), any pass with the play not measured stepped back (1274:
/// 248), and, in the take-over's test, a noise level under 0.5, 0.7 or 0.85 bands asked
/// of the free piston (1287, 1309, 1322).
///
/// [`FREE_CYCLE_INPUT`]: super::FREE_CYCLE_INPUT
pub const FREE_BACK: f64 = 1.0;
/// Samples a piston the creep brought onto the setpoint's count must rest there before it is
/// held.
pub const ARRIVE_SAMPLES: u32 = 30;
/// Samples a piston returning after the play's measurement may rest off the setpoint's count
/// before it is crept on from there.
pub const RETURN_SAMPLES: u32 = 100;
/// A breakaway moves the piston by more than this multiple of its recent speed in a sample.
pub const JUMP_FACTOR: f64 = 2.0;
/// A piston known to stick, its play not measured, that the creep carries a band past the
/// setpoint faster than this many bands a sample broke away: it is left to the law and the
/// pulses rather than turned across the play.
pub const PASS_SPEED: f64 = 2.0;
/// Samples a piston may rest while u ramps to turn it before it counts as stuck (a piston
/// free of friction turning under the ramp stays within a count for about 20).
pub const TURN_REST: u32 = 120;
/// A creep that has not finished after this many samples gives way to the law.
pub const CREEP_TIMEOUT: u32 = 3000;
/// A piston being turned by the creep that is carried further than this many bands from the
/// setpoint (or than it was when the turn began, if further) is handed back to the law for
/// good on this setpoint.
pub const TURN_GUARD: f64 = 200.0;
/// The tracking phase that marks the creep as given up on the current setpoint: the law's
/// cycle is not taken over again until the setpoint moves.
pub const CREEP_GIVEN_UP: u32 = u32::MAX;
/// Sub-phases of [`HoldMode::Creep`], the magnitude of [`HoldState::direction`] (its sign the
/// side the setpoint is approached towards): creeping with the valve engaged; crossing the
/// play from rest; crossing it while the piston still moves the other way; crossing it the
/// other way from a piston brought in by the creep, which measures the play; u back where
/// the creep left it, the piston returning to where it rested; u frozen at the mean input
/// of the law's fast cycle, the piston settling (the sign 1 until it rests).
const CREEPING: i8 = 1;
const ENGAGING: i8 = 2;
pub(super) const TURNING: i8 = 3;
const LEARNING: i8 = 4;
const RETURNING: i8 = 5;
/// u frozen at the mean input of the law's fast cycle taken over, until the piston rests.
pub(super) const SETTLING: i8 = 6;
/// The largest sub-phase of [`HoldMode::Creep`].
pub(super) const CREEP_PHASES: i8 = SETTLING;

/// The creep's sub-phase `sub` as kept in `direction`: signed with the side `s` (±1) the
/// creep moves the valve to.
fn signed(sub: i8, s: f64) -> i8 {
    if s > 0.0 {
        sub
    } else {
        -sub
    }
}

impl HoldState {
    /// Whether a piston at rest, held, is moved to `setpoint` by the creep: free of friction
    /// (never seen stuck), its play measured, a clean measurement, a step of at most
    /// [`CREEP_STEP`] bands.
    pub(super) fn creeps_to(
        &self,
        config: &HoldConfig,
        setpoint: f64,
        position: f64,
        noisy: bool,
    ) -> bool {
        self.amplitude == 0.0
            && f64::from(self.play) >= PLAY_MIN
            && !noisy
            && (setpoint - position).abs() <= CREEP_STEP * config.band
    }

    /// Starts the creep from a piston held at `position` to the new `setpoint`, the play
    /// measured: at once if the valve rests on the edge of the play towards it, else across
    /// the play (a jump to [`PLAY_MARGIN`] short of its estimated edge, then the ramp).
    #[cold]
    pub(super) fn start_creep(&mut self, setpoint: f64, position: f64) -> f64 {
        self.mode = HoldMode::Creep;
        self.cycle = 0;
        self.setpoint = setpoint;
        self.phase = 0;
        let s = if setpoint > position { 1.0 } else { -1.0 };
        let play = f64::from(self.play);
        let edge = self.valve + s * play;
        if (edge - self.held_u) * s <= ENGAGED_GAP {
            self.direction = signed(CREEPING, s);
            self.rest_setpoint = position;
            self.rest_u = self.held_u;
            self.pulse_start = 0.0;
        } else {
            self.direction = signed(ENGAGING, s);
            self.jump_to_edge(s);
        }
        self.held_u
    }

    /// A new setpoint during the creep: on towards it if the valve is engaged its way, else
    /// across the play (from [`PLAY_MARGIN`] short of its estimated edge, once the play is
    /// measured) until the piston turns towards it.
    #[cold]
    fn retarget(&mut self, setpoint: f64, position: f64) -> f64 {
        let s = if setpoint > position { 1.0 } else { -1.0 };
        self.setpoint = setpoint;
        self.phase = 0;
        // Creeping its way, or crossing the play its way to measure it: on as before.
        if self.direction == signed(CREEPING, s) || self.direction == signed(LEARNING, s) {
            return self.held_u;
        }
        if self.direction == signed(LEARNING, -s) {
            // Crossing the play back to measure it, the valve not moved yet: back to the
            // input the creep left, which has the valve engaged towards the new setpoint.
            self.held_u = self.rest_u;
            self.direction = signed(CREEPING, s);
            self.rest_setpoint = position;
            self.pulse_start = 0.0;
            return self.held_u;
        }
        if self.play == 0.0 && self.still >= QUIET_SAMPLES {
            // The play not measured yet, the piston at rest, the valve not known to be
            // engaged towards the new setpoint: the crossing towards it measures the play,
            // as on arrival, and the piston is then crept in across the measured play (or on
            // at once, if the valve was engaged its way after all).
            return self.measure_play(s);
        }
        // From rest across the play as from a hold; a piston still moving is turned.
        let sub = if self.still >= QUIET_SAMPLES {
            ENGAGING
        } else {
            TURNING
        };
        self.direction = signed(sub, s);
        self.pulse_start = (setpoint - position).abs();
        if f64::from(self.play) >= PLAY_MIN {
            self.jump_to_edge(s);
        }
        self.held_u
    }

    /// A piston held after pulses drifted off, back against the pulses' direction, with u
    /// frozen: it is free of friction (a sticking piston stays where the pulses left it),
    /// and returns where the valve holds it whatever the pulses do. The play the pulses
    /// learned is set aside; the crossing towards the setpoint measures it, as on arrival,
    /// and the piston is crept in across it.
    #[cold]
    pub(super) fn drifted(&mut self, setpoint: f64) -> f64 {
        let s = f64::from(self.direction);
        self.mode = HoldMode::Creep;
        self.amplitude = 0.0;
        self.setpoint = setpoint;
        self.measure_play(s)
    }

    /// Starts the play's measurement: u crosses the play towards `towards` from where it
    /// is (`rest_u`, the valve on the far edge), and the play is marked as measured (none
    /// so far), so that the measurement is made once.
    fn measure_play(&mut self, towards: f64) -> f64 {
        self.direction = signed(LEARNING, towards);
        self.phase = 0;
        self.rest_u = self.held_u;
        self.play = PLAY_NONE;
        self.held_u
    }

    /// Moves the input across the measured play towards `s`, to [`PLAY_MARGIN`] short of the
    /// play's estimated edge, if that lies ahead of it.
    fn jump_to_edge(&mut self, s: f64) {
        let near = self.valve + s * (f64::from(self.play) - PLAY_MARGIN);
        if (near - self.held_u) * s > 0.0 {
            self.held_u = near;
        }
    }

    /// Leaves the creep to the law: the rest references are those of the creep's setpoint
    /// and input, so that a new setpoint counts as one.
    #[cold]
    fn end_creep(&mut self, u: f64) -> f64 {
        self.mode = HoldMode::Track;
        self.direction = 0;
        self.phase = 0;
        self.rest_setpoint = self.setpoint;
        self.rest_u = self.held_u;
        u
    }

    /// Leaves the creep to the law for good on this setpoint ([`CREEP_GIVEN_UP`]).
    #[cold]
    fn give_up_creep(&mut self, u: f64) -> f64 {
        let u = self.end_creep(u);
        self.phase = CREEP_GIVEN_UP;
        if self.amplitude == 0.0 {
            self.amplitude = NO_PULSES;
        }
        u
    }

    /// The creep holds the piston at the setpoint: u frozen, the rest references its own.
    #[cold]
    fn hold_here(&mut self) -> f64 {
        self.mode = HoldMode::Hold;
        self.direction = 0;
        self.rest_setpoint = self.setpoint;
        self.rest_u = self.held_u;
        self.held_u
    }

    /// The end of a creep at the setpoint, approached towards `s`: held there, or, the
    /// first time, before the play is measured, u is brought back across the play, which
    /// measures it, and the piston in again the same way (see "Creep").
    #[cold]
    fn arrive(&mut self, s: f64) -> f64 {
        if self.play != 0.0 {
            return self.hold_here();
        }
        self.measure_play(-s)
    }

    /// Whether the piston moved by more than [`JUMP_BANDS`] over the last sample, and by
    /// more than [`JUMP_FACTOR`] times its recent speed (from the lag of the filtered
    /// position), while u ramps across the play: a breakaway, not the smooth motion of a
    /// piston free of friction.
    fn jumped(&self, config: &HoldConfig, position: f64) -> bool {
        let step = (position - self.last_position[1]).abs();
        step > JUMP_BANDS * config.band && step > JUMP_FACTOR * self.speed(position)
    }

    /// The piston's recent speed, mm a sample, from the lag of the filtered position behind
    /// the measurement `position`.
    fn speed(&self, position: f64) -> f64 {
        (position - self.position).abs() * POSITION_FILTER / (1.0 - POSITION_FILTER)
    }

    /// The piston broke away: it sticks, and is left to the law and the pulses.
    #[cold]
    fn sticks(&mut self, config: &HoldConfig, u: f64) -> f64 {
        self.amplitude = FIRST_PULSE * config.stuck_input;
        self.end_creep(u)
    }

    /// The valve's travel, units of u, before a piston at rest shows it by a count, when u
    /// ramps at `rate`: at most (the smallest gain) the travel of the slow pole's parabola
    /// to one count, plus the lag beyond it.
    fn shown_travel(config: &HoldConfig, rate: f64) -> f64 {
        sqrt(SHOWN_FACTOR * config.band * rate * config.inv_gain.abs()) + LAG_SAMPLES * rate
    }

    /// The ramp across the play from rest at `distance` (mm) from the setpoint: at most
    /// [`ENGAGE_RATE`], and slow enough that the valve's travel before the piston shows it
    /// moves the piston, at the largest gain, by at most [`SHOWN_SHARE`] of the distance.
    fn engage_rate(config: &HoldConfig, distance: f64) -> f64 {
        // shown_travel(rate) = a x + LAG_SAMPLES x^2 with x = sqrt(rate).
        let a = sqrt(SHOWN_FACTOR * config.band * config.inv_gain.abs());
        let most = SHOWN_SHARE * distance * config.inv_gain.abs() / GAIN_HIGH;
        let x = (-a + sqrt(a * a + 4.0 * LAG_SAMPLES * most)) / (2.0 * LAG_SAMPLES);
        (x * x).min(ENGAGE_RATE)
    }

    /// One sample of the creep.
    #[cold]
    pub(super) fn creeping(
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
        let sub = self.direction.abs();
        if sub == SETTLING {
            if self.phase > CREEP_TIMEOUT {
                return self.give_up_creep(u);
            }
            if self.still >= ARRIVE_SAMPLES && self.noise > NOISE_FLOOR * band {
                // At rest and still noisy: the measurement's own noise, left to the law.
                return self.give_up_creep(u);
            }
            if self.still >= ARRIVE_SAMPLES {
                // At rest: across the play from here, as from a hold.
                let s = if setpoint > position { 1.0 } else { -1.0 };
                self.direction = signed(ENGAGING, s);
                self.phase = 0;
                self.setpoint = setpoint;
                self.pulse_start = (setpoint - position).abs();
            }
            return self.held_u;
        }
        if noisy && self.noise > NOISE_FLOOR * band {
            // Its motion could not be told from the noise: left to the law (the slow level
            // alone may still show the fast cycle taken over).
            return self.end_creep(u);
        }
        if (setpoint - self.setpoint).abs() > band {
            if (setpoint - position).abs() > CREEP_STEP * band {
                return self.end_creep(u);
            }
            return self.retarget(setpoint, position);
        }
        if self.phase > CREEP_TIMEOUT {
            // A creep that could not bring the piston in leaves it to the law alone: pulses
            // on a piston that only looked stuck kick it about the setpoint (see "Creep").
            self.amplitude = NO_PULSES;
            return self.give_up_creep(u);
        }
        let s = if self.direction < 0 { -1.0 } else { 1.0 };
        let gain = config.gain.abs();
        if sub == CREEPING {
            if (position - setpoint) * s >= band
                && self.amplitude > 0.0
                && self.play == 0.0
                && self.speed(position) > PASS_SPEED * band
            {
                // Passed at speed, a piston known to stick whose play is not measured:
                // it broke away, and a turn across the unknown play would carry it far
                // (see "Creep"); left to the law and the pulses.
                return self.sticks(config, u);
            }
            if (position - setpoint) * s >= band {
                if self.play == PLAY_NONE {
                    self.held_u -= s * FREE_BACK * band * config.inv_gain.abs();
                    self.direction = signed(RETURNING, -s);
                    self.phase = 0;
                    return self.held_u;
                }
                // Passed: u turns back across the play, and the piston comes in again from
                // this side.
                // Where the turn starts: a turn by less than [`PLAY_MIN`] finds no play.
                self.rest_u = self.held_u;
                self.direction = signed(TURNING, -s);
                self.phase = 0;
                self.pulse_start = (setpoint - position).abs();
                return self.held_u;
            }
            if (setpoint - position) * s <= 0.5 * band {
                // On the setpoint's count: u stays, and the piston is held once it rests.
                if self.still >= ARRIVE_SAMPLES {
                    return self.arrive(s);
                }
                return self.held_u;
            }
            return self.creep_step(config, setpoint, position, s);
        }
        if sub == RETURNING {
            if (setpoint - position).abs() <= 0.5 * band && self.still >= ARRIVE_SAMPLES {
                return self.hold_here();
            }
            if self.still >= RETURN_SAMPLES {
                // At rest off the setpoint's count: crept on from here.
                return self.start_creep(setpoint, position);
            }
            return self.held_u;
        }
        // A piston turned across the play comes to rest only where it turns, briefly; one
        // that rests longer while u ramps sticks. From rest, one that jumps broke away.
        if self.jumped(config, position) || (sub == TURNING && self.still >= TURN_REST) {
            return self.sticks(config, u);
        }
        if sub == TURNING
            && self.amplitude > 0.0
            && self.play > 0.0
            && (setpoint - position) * s > (TURN_GUARD * band).max(self.pulse_start)
        {
            return self.give_up_creep(u);
        }
        let rate = if sub == ENGAGING {
            Self::engage_rate(config, (setpoint - position).abs())
        } else {
            ENGAGE_RATE
        };
        if moved && f64::from(self.last_motion) == s {
            // The valve moves the piston towards `s`: from rest, it has travelled a little
            // before the piston showed it; turning a moving piston, the piston turns where
            // it stands at the valve's equilibrium (nothing left to come).
            let shown = if sub == TURNING {
                0.0
            } else {
                Self::shown_travel(config, rate)
            };
            if sub == LEARNING {
                let travel = (self.held_u - self.rest_u) * s;
                let play = 0.5 * (travel - shown);
                if play >= PLAY_MIN {
                    self.play = play as f32;
                    // Back to the input the creep left: the valve, pushed from the other
                    // side now, returns exactly where the piston rested, whatever it
                    // travelled beyond, and the piston returns there.
                    self.held_u = self.rest_u;
                    self.valve = self.held_u + s * play;
                    self.direction = signed(RETURNING, -s);
                    self.phase = 0;
                    return self.held_u;
                }
                if (setpoint - position) * s > band {
                    // Moved towards the setpoint before any play was crossed: the valve was
                    // engaged its way, and the creep goes on from here.
                    self.direction = signed(CREEPING, s);
                    self.phase = 0;
                    self.rest_setpoint = position - s * band;
                    self.rest_u = self.held_u - s * shown;
                    self.pulse_start = gain * shown;
                    return self.creep_step(config, setpoint, position, s);
                }
                // No play to speak of: the piston comes in again the other way.
                self.direction = signed(TURNING, -s);
                self.phase = 0;
                self.pulse_start = (setpoint - position).abs();
                return self.held_u;
            }
            if sub == TURNING && self.play == 0.0 && (self.held_u - self.rest_u) * s < PLAY_MIN {
                // Turned by less than the least play from where it passed the setpoint's
                // count: no play to speak of (see [`FREE_BACK`]).
                self.play = PLAY_NONE;
            }
            self.direction = signed(CREEPING, s);
            self.phase = 0;
            self.rest_setpoint = position - s * band;
            self.rest_u = self.held_u - s * shown;
            self.pulse_start = gain * shown;
            return self.creep_step(config, setpoint, position, s);
        }
        // (A move the other way is the piston still settling, or moving on: the valve,
        // inside the play, has not turned it yet.)
        self.held_u += s * rate;
        self.held_u
    }

    /// One step of the creep in direction `s`, the valve engaged: u moves towards the
    /// setpoint while the position predicted with the motion still to come is short of it.
    /// The motion still to come (`pulse_start`) is the model's, at its gain, for the valve's
    /// travel; the plant's gain is judged from the motion seen since the valve engaged
    /// against the model's (with a count's allowance for the quantization, at most
    /// [`GAIN_HIGH`] times the model's), so that the motion to come is not underestimated.
    fn creep_step(&mut self, config: &HoldConfig, setpoint: f64, position: f64, s: f64) -> f64 {
        let gain = config.gain.abs();
        self.pulse_start *= LAG_POLE;
        let expected = gain * (self.held_u - self.rest_u) * s - self.pulse_start;
        let seen = (position - self.rest_setpoint) * s + config.band;
        let ratio = if seen < GAIN_HIGH * expected {
            seen / expected
        } else {
            GAIN_HIGH
        };
        // The motion still to come, also as the measured speed shows it (a free piston
        // covers its speed times the slow time constant; the filtered position lags the
        // measurement by its speed times `1 / POSITION_FILTER - 1` samples).
        let speed = (position - self.position) * s * POSITION_FILTER / (1.0 - POSITION_FILTER);
        let to_come = (ratio * self.pulse_start).max(speed / (1.0 - LAG_POLE));
        let predicted = position + s * to_come;
        let left = (setpoint - predicted) * s - CREEP_MARGIN * config.band;
        if left > 0.0 {
            let du = (CREEP_GAIN * left * config.inv_gain.abs()).min(CREEP_RATE);
            self.held_u += s * du;
            self.pulse_start += gain * du;
        }
        self.held_u
    }
}
