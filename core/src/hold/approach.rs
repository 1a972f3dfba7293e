//! The approach governor and the one-sided approach: u capped on the last part of an
//! approach after a step, so that the piston does not land past the setpoint.
//!
//! **Approach.** Positioning practice slows the last part of an approach (a creep zone
//! before the target) so that a piston does not land past it. After a step of at most
//! [`GOVERNOR_STEP`] bands on a piston known to stick (pulses have been used on it), or of
//! more than [`FREE_GOVERNOR_STEP`] bands on one not known to stick that was frozen at rest
//! before the step, from a rest with input `u0` at `y0`, the logic estimates the
//! setpoint's equilibrium input `u0 + (r - y0) / G`. Within [`GOVERNOR_RANGE`] bands of the
//! setpoint, u may lie beyond that estimate (towards the setpoint) only by the input of
//! [`GOVERNOR_GAIN`] times the error left, at the model's gain. The estimate is off by the
//! gain error times the step, so the governor may stop the piston short: it lets go for the
//! rest of the approach as soon as the piston rests [`QUIET_SAMPLES`], moves back (judged
//! on a sample of motion: until the piston first moves after the step, the last motion is
//! the one that ended the rest before it) or passes the setpoint. The pulses then finish
//! the positioning; a piston the governor stops at the edge of its range, an estimate far
//! off, rests beyond the pulses' [`PULSE_RANGE`] and is left to the law. A piston known to
//! stick that rests while its valve estimate has moved by more than [`BREAKAWAY_VALVE`]
//! stuck inputs since the step is being broken loose: static friction holds it while the
//! law's input builds up, and a law let go there ramps on through the breakaway, its
//! integrator charged, and carries the piston past (in a traced run, 1 mm up at a 30 % gain
//! shortfall with a dead band, play and two samples of delay, the governor let go 10
//! samples after the step with the piston still stuck, and the law's ramp, the valve
//! following it only across the play, took the piston 0.41 mm past). Stiction compensation
//! in positioners keeps the approach's limit through the breakaway instead: the governor
//! stays armed over such a rest, and lets go only once the piston has rested
//! [`GOVERNOR_STUCK_REST`] samples with u on its cap (the estimate stopped it short). Larger steps (an
//! estimate further off than the pulses reach) and noisy measurements are not governed.
//! A piston that never came to rest before the step (the law's limit cycle through play)
//! gives no input that held it, and is not governed unless known to stick.
//!
//! A small step (at most [`SIDED_STEP`] bands, the grid's 0.1 mm steps) on a piston not
//! known to stick and frozen at rest before it is governed as well, with the estimate at
//! the family's largest gain ([`GAIN_HIGH`] times the model's), as the one-sided approach's
//! below: the law's own arrival there, with a 30 % gain error and two samples of delay,
//! lands a count past, and the cap, whose equilibrium lies short of the setpoint at any
//! gain of the family, slows the last counts of the approach (the creep zone); the governor
//! lets go as above (a rest of [`QUIET_SAMPLES`], a move back, the setpoint passed), and
//! the law, the free hold and the back-off finish. When it was added it raised the runs
//! within the bounds on the plants without friction or play from 328 to 331 of 384 (0.1 mm
//! steps up and down 37 and 37 of 48, from 36 and 35), and over the family from 1260 to
//! 1263, the other classes unchanged (measured by `core/tests/hunting.rs`); with the
//! estimate at the model's gain, 330 (and a run lost on the plant with a 30 % gain excess
//! and neither dead band nor delay that met the bounds without the logic), at the one-sided
//! approach's input (aimed half a band short as well), 330 with the same run lost. The
//! count is sensitive to the gain assumed: at 1.2, 1.3, 1.5 and 1.7 times the model's 1260,
//! 1264, 1259 and 1263 runs (at 1.2 and 1.5 a run lost); [`GAIN_HIGH`] is kept as the one
//! bound on the family's gain that the one-sided approach uses too. Also measured and
//! rejected, each losing a run that met the bounds without the logic: an allowance of 2, 6
//! or 10 times the error left on those steps (1263, 1262 and 1259 runs), and the governor
//! on small steps from the law's rests too, not only from a free hold (1261).
//!
//! On a piston not known to stick and whose play is not measured, the estimate at the
//! model's gain would carry a plant of larger gain past the setpoint (the law itself, with
//! a 30 % gain excess and two samples of delay, lands a count or several past on the small
//! steps). Positioning practice approaches such a target from one side, in stages that each
//! end short of it (a reference governor whose admissible set holds for every plant of the
//! family): after a step of more than [`SIDED_STEP`] bands from a rest (frozen on the
//! count before the step, or, on a step of at most [`FREE_GOVERNOR_STEP`] bands, the law's
//! rest), u may lie beyond the input that moves the piston by the step less
//! [`SIDED_MARGIN`] bands *at the family's largest gain* ([`GAIN_HIGH`] times the model's),
//! only by [`SIDED_GAIN`] times the input of the error left, on the whole approach, not
//! only within [`GOVERNOR_RANGE`]. At any gain of the family the equilibrium of that cap
//! lies short of the setpoint; a slower plant stops further short. Each rest of
//! [`SIDED_REST`] samples with u on the cap starts the next stage from there, from the
//! input that holds the piston (the cap): the distance left shrinks geometrically (by at
//! least the ratio of the smallest gain to the largest a stage), always from the same side.
//! A stage the piston does not follow (less than [`SIDED_PROGRESS`] of the distance it aimed
//! at) adds its input to the last one; once those stages would have moved a free piston by
//! [`SIDED_STUCK`] bands at the smallest gain ([`GAIN_LOW`]), the piston sticks: pulses
//! from the cap take over if it has moved since the step (the stage before stopped it
//! where the breakaway left it), else the approach governor of a piston known to stick,
//! its estimate the cap's input plus the step's at the model's gain, with the law's ramp
//! breaking the piston loose (behind play, or friction the law's ramp breaks) and the
//! governor's cap limiting the approach after the breakaway (handed to the law alone, in a
//! traced run, 1 mm up at a 30 % gain shortfall with play, the law's ramp carried the
//! piston 0.29 mm past; 0.14 mm with the governor). A rest with the law's own input within the cap is the law's, and a piston
//! past the setpoint's count, or moving back, is left to the law as well. On the
//! setpoint's count the free hold freezes it (see "Hold" in `hold/freeze.rs`).
//!
//! Measured by `core/tests/hunting.rs` when the one-sided approach was added, together with
//! the fast cycle's take-over of `hold/cycle.rs`, which reaches different runs: the
//! approach alone gave 1197 runs of the family within the bounds (324, 373, 47, 184 and 269
//! per class), the take-over alone 1234 (309, 371, 46, 240 and 268), the combination their
//! sum, and neither 1178 (309, 371, 46, 184 and 268). The approach gained on the plants
//! without friction or play on the 1, 10 and 100 mm steps (38 and 37 of 48 on the 1 mm
//! steps up and down, from 30 and 34; 44 and 45 on the 10 and 100 mm steps down, from 43
//! and 42), no run there that had met the bounds without the logic losing them; it ends a
//! count short more often (the mean |Sse| of the first stick-slip plant without play,
//! 0.0083 mm before it, became 0.0096 mm, within the bound). Measured and rejected, each
//! breaking a class's count or losing a run that met the bounds without the logic: an
//! allowance of 3, 4, 5, 7 or 8 times the error left (1193, 1195, 1191, 1193 and 1190 runs;
//! at 4, 182 on play without friction, at 7, 265 with stick-slip and play); an aim 0.25 or
//! 1 band short (1189, 1192); stage rests of 10 or 40 samples (1187, 1189); the 0.1 mm
//! steps too (1199, but a run lost on a plant without friction or play; from frozen rests
//! only, 1197 with the same run lost); from the law's rests on every step (1199, but 182 on
//! play without friction) or only on the larger ones (1196, 182 there as well); a stage
//! that the piston does not follow always followed by another (1166: the Sse bound missed
//! on 17 stick-slip runs without play). On an earlier form (frozen rests only, steps of at
//! most 1.5 mm, an allowance of 4): such a stage left to the law at once (357 to 364
//! stick-slip runs without play, from 371), and a one-sided approach that does not let go
//! when the piston moves back (197 on the plants without friction or play, from 312: the
//! quantized measurement flickers back a count, and the stages then stall short).
//!
//! With play learned (`w` > 0), on a step of at most [`GOVERNOR_VALVE_STEP`] bands, the
//! governor caps the valve, not the input:
//! the law's input moves the valve only once it has crossed the play, so a cap on the input
//! would leave the valve wherever the law's first push put it, and the valve would keep
//! pushing the piston on while the law's input comes back through the play. This is the
//! creep zone through the backlash inverse of the pulses: the equilibrium estimate is the
//! valve's (`V0 + (r - y0) / G`, `V0` the valve estimate at the rest), the input is left as
//! the law has it while it keeps the valve within the cap (a reversal inside the play moves
//! nothing), is held on the play's edge where it would carry the valve past the cap, and is
//! brought across the play to put the valve back on the cap when the shrinking cap has
//! passed it, across [`GOVERNOR_PLAY_MARGIN`] times the play estimate (learned from
//! pulses, it errs short, and a valve left past the cap carries the piston past).
//!
//! Capping the valve over the whole approach, not only its last 0.5 mm, or on the 10 mm
//! steps too, lost runs on the plants with friction and play. The governor of a piston
//! known to stick, as it is (armed through a breakaway, taking over a stalled one-sided
//! approach, the input brought back across [`GOVERNOR_PLAY_MARGIN`] times the play
//! estimate, armed by a new setpoint while pulsing), raised the runs within the bounds from
//! 1290 to 1312 of 1584 when it was added (373 to 375 on the stick-slip plants without
//! play, 47 to 48 on the realistic preset, 270 to 289 on the stick-slip plants with play;
//! measured by `core/tests/hunting.rs`).

use super::creep::{GAIN_HIGH, GAIN_LOW};
use super::pulses::{FIRST_PULSE, PULSE_RANGE, QUIET_SAMPLES};
use super::{HoldConfig, HoldState, ENTRY_FACTOR, HOLD_FACTOR};

/// Distance from the setpoint, in bands, within which the approach governor acts: a little
/// beyond [`PULSE_RANGE`], so that a piston the governor stops at the edge of its range (an
/// estimate far off) rests out of the pulses' reach and is left to the law.
pub const GOVERNOR_RANGE: f64 = 55.0;
/// The largest step, in bands, the approach governor acts on.
pub const GOVERNOR_STEP: f64 = 1500.0;
/// When the shrinking cap of the approach governor through play ([`GOVERNOR_VALVE_STEP`])
/// has passed the valve estimate, the input is brought back across this many times the
/// play estimate beyond the cap, not once: the estimate learned from pulses errs short
/// (in a traced run, 1 mm up at a 30 % gain shortfall with a dead band, play of 10 units
/// and two samples of delay, alpha 0.99, an estimate of 5.9 units left the valve 2 units
/// past the cap and the piston ran 4 counts past the setpoint; with the margin it ends
/// without passing it). Measured by `core/tests/hunting.rs`, with the valve capped on steps
/// of at most [`GOVERNOR_VALVE_STEP`] bands: 1311, 1314, 1313, 1312, 1311, 1312, 1311,
/// 1312 and 1312 of 1584 runs within the bounds at 1, 1.05, 1.1, 1.15, 1.2, 1.25, 1.3, 1.4
/// and 1.5 (288 to 291 of them with stick-slip and play, 269 or 270 on play without
/// friction), flat within three runs, and the margin is kept in its middle at 1.25. (On
/// an earlier stage of the logic, 1274, 1273, 1273, 1268 and 1263 at 1.1, 1.25, 1.5,
/// 1.75 and 2, 1271 at 1; with the valve capped on every governed step, 1270, 1274, 1278,
/// 1274, 1275, 1276, 1268 and 1261 at 1, 1.05, 1.1, 1.15, 1.2, 1.25, 1.5 and 1.75.)
pub const GOVERNOR_PLAY_MARGIN: f64 = 1.25;
/// How far the valve estimate of a piston known to stick must have moved since the step,
/// in stuck inputs, for a rest in the governed approach to count as the piston being
/// broken loose (the governor stays armed; see the module doc, "Approach").
pub const BREAKAWAY_VALVE: f64 = 0.5;
/// Samples a piston in the governed approach must rest with u on the cap before the
/// governor lets go, when the piston is being broken loose (see [`BREAKAWAY_VALVE`]).
pub const GOVERNOR_STUCK_REST: u32 = 100;
/// The smallest step, in bands, the approach governor acts on for a piston not known to stick
/// (one frozen at rest on the setpoint's count before the step: its input held it) whose
/// play estimate is not 0 (the creep's measurement; with the estimate 0 the one-sided
/// approach acts instead, [`SIDED_STEP`]). The largest step, too, the one-sided approach
/// takes from a rest of the law's own, not frozen (on larger ones it lost runs on the
/// plants with play and no friction, measured by `core/tests/hunting.rs`), and on which a
/// free piston's frozen input is moved back ([`FREE_HOLD_BACKOFF`]). Steps of at most
/// [`SIDED_STEP`] bands from such a hold are governed too, with the estimate at the
/// family's largest gain (see the module doc, "Approach").
///
/// [`FREE_HOLD_BACKOFF`]: super::FREE_HOLD_BACKOFF
pub const FREE_GOVERNOR_STEP: f64 = 150.0;
/// The approach governor's allowance, as a multiple of the input of the error left.
pub const GOVERNOR_GAIN: f64 = 4.0;
/// The magnitude of [`HoldState::direction`] while tracking that marks the one-sided
/// approach on a free piston (see the module doc, "Approach").
pub const SIDED: i8 = 2;
/// The one-sided approach's allowance, as a multiple of the input of the error left (see
/// the module doc, "Approach", for the values measured).
pub const SIDED_GAIN: f64 = 6.0;
/// The smallest step, in bands, of the one-sided approach: the 0.1 mm steps of the grid of
/// `core/tests/hunting.rs` are left to the approach governor from a free hold (at the
/// family's largest gain), the law, the dither hold and the back-off (with the one-sided
/// approach on them, a run that met the bounds without the logic lost them).
pub const SIDED_STEP: f64 = 20.0;
/// Samples a piston in the one-sided approach must rest, u on the cap, before the next
/// stage.
pub const SIDED_REST: u32 = 20;
/// The least share of the distance a stage of the one-sided approach aimed at that it must
/// cover for the next stage to follow (a free piston covers at least the smallest gain's
/// share over the largest's).
pub const SIDED_PROGRESS: f64 = 0.25;
/// A stage of the one-sided approach that would have moved a free piston by at least this
/// many bands at the smallest gain ([`GAIN_LOW`]) and did not move it shows that the
/// piston sticks: pulses take over.
pub const SIDED_STUCK: f64 = 2.0;
/// The one-sided approach aims this many bands short of the setpoint.
pub const SIDED_MARGIN: f64 = 0.5;

/// The input change that takes a piston by `step` (mm, towards side `s`) less
/// [`SIDED_MARGIN`] bands at the family's largest gain ([`GAIN_HIGH`] times the model's):
/// at any gain of the family it ends short of the setpoint.
fn sided_input(config: &HoldConfig, step: f64, s: f64) -> f64 {
    (step - s * SIDED_MARGIN * config.band) * config.inv_gain / GAIN_HIGH
}

// The approach governor through play.

/// The largest step, in bands, on which the approach governor, with play learned, caps the
/// valve behind the play rather than the input. On larger steps the cap is on the input:
/// there the valve's equilibrium estimate is off by the gain error times the step (0.6 mm
/// at 30 % on 2 mm), more than the governor's range. A piston shows that it sticks by
/// pulses having been used on it, and on a plant with play and no friction the pulses are
/// used too (the valve must cross the play before the piston moves): the piston is "known
/// to stick" there by its play alone, and drifts on after the valve moved. A cap on the
/// valve on every governed step (the 10 mm steps of the grid too), as measured by
/// `core/tests/hunting.rs`, wins and loses runs about evenly on the 10 mm steps and costs
/// the plants with play and no friction: 1312 of 1584 runs within the bounds either way,
/// 268 on play without friction and 290 with stick-slip and play on every governed step
/// (at 30 % gain shortfall without dead band or delay, 27 of 48 runs on that plant instead
/// of 29: at alpha 0.99, full-order observer, 10 mm up and down, the governor let go after
/// bringing the valve back across the play and the law carried the piston 0.13 mm past up,
/// 0.04 mm past down, where it ended 4 counts past), 269 and 289 with the cap on the valve
/// up to this step.
pub const GOVERNOR_VALVE_STEP: f64 = 200.0;

impl HoldState {
    /// Arms the approach governor for a step to `setpoint` from a piston at rest at
    /// `position` with the input `base` (`held`: the input it was frozen at).
    pub(super) fn arm(
        &mut self,
        config: &HoldConfig,
        setpoint: f64,
        position: f64,
        base: f64,
        noisy: bool,
        held: bool,
    ) {
        let step = setpoint - position;
        // A small step (the one-sided approach's smallest and below) from a free hold.
        let small = self.amplitude == 0.0 && step.abs() <= SIDED_STEP * config.band;
        if step.abs() > SIDED_STEP * config.band
            && (held || step.abs() <= FREE_GOVERNOR_STEP * config.band)
            && self.amplitude == 0.0
            && self.play == 0.0
            && !noisy
        {
            let s: i8 = if step > 0.0 { 1 } else { -1 };
            self.direction = SIDED * s;
            self.pulse_start = position;
            self.cycle_start = 0;
            self.held_u = base + sided_input(config, step, f64::from(s));
        } else if step.abs() > config.band
            && step.abs() <= GOVERNOR_STEP * config.band
            && (self.amplitude > 0.0
                || (held
                    && self.amplitude == 0.0
                    && (step.abs() > FREE_GOVERNOR_STEP * config.band || small)))
            && !noisy
        {
            self.direction = if step > 0.0 { 1 } else { -1 };
            // After a small step from a free hold, the estimate at the family's largest
            // gain, as the one-sided approach's: at any gain of the family it lies at or
            // short of the setpoint.
            let gain = if small { GAIN_HIGH } else { 1.0 };
            self.held_u = base + step * config.inv_gain / gain;
            // Where the step began (unused by the pulses until they start).
            self.pulse_start = position;
            if self.play > 0.0 && step.abs() <= GOVERNOR_VALVE_STEP * config.band {
                // With play, the estimate is the valve's (see [`Self::govern_valve`]).
                self.held_u = self.valve + step * config.inv_gain;
            }
        } else {
            self.direction = 0;
        }
    }

    /// The one-sided approach at a rest of the piston at `position` (the governor armed
    /// with [`SIDED`], `held_u` the stage's equilibrium estimate, `pulse_start` where the
    /// piston was when the stage began, `cycle_start` the stages since it last moved),
    /// while the law's input `u` pushes beyond the cap: the next stage starts from the
    /// input that holds the piston here, aimed [`SIDED_MARGIN`] bands short of the setpoint
    /// at the family's largest gain. A stage the piston does not follow adds its input to
    /// the last one; once those would have moved a free piston by [`SIDED_STUCK`] bands at
    /// the smallest gain, the piston sticks: pulses from the input that held it if it
    /// moved since the step and is within their range, the approach governor of a piston
    /// known to stick if it did not move, else the law (see the module doc, "Approach").
    /// Returns the
    /// input.
    #[cold]
    fn restage(&mut self, config: &HoldConfig, setpoint: f64, position: f64, u: f64) -> f64 {
        let s = f64::from(self.direction.signum());
        let left = (setpoint - position) * s;
        let band = config.band;
        let cap = self.held_u + s * SIDED_GAIN * left.max(0.0) * config.inv_gain;
        if left < ENTRY_FACTOR * band || (u - cap) * config.gain * s <= 0.0 {
            // On the setpoint's count (the free hold freezes it there), or the law's input
            // within the cap (the law's own approach: its rests are the law's).
            return self.sided_cap(config, s, left, u);
        }
        // The cap held the piston at this rest.
        let base = cap;
        let aimed = (setpoint - self.pulse_start) * s - SIDED_MARGIN * band;
        let progress = (position - self.pulse_start) * s;
        if progress < (SIDED_PROGRESS * aimed).max(ENTRY_FACTOR * band) {
            self.cycle_start = self.cycle_start.saturating_add(1);
            let aim = (left - SIDED_MARGIN * band).max(0.0) * GAIN_LOW / GAIN_HIGH;
            if f64::from(self.cycle_start) * aim >= SIDED_STUCK * band && left > HOLD_FACTOR * band
            {
                self.direction = 0;
                self.cycle_start = 0;
                let moved = (self.pulse_start - self.setpoint).abs() > HOLD_FACTOR * band;
                if moved && left <= PULSE_RANGE * band {
                    return self.start_pulses(config, setpoint, position, base, true);
                }
                if !moved {
                    // Not moved since the step (play, or friction the law's ramp breaks):
                    // the law's ramp breaks it loose, under the governor of a piston known
                    // to stick, its estimate from the cap.

                    self.amplitude = FIRST_PULSE * config.stuck_input;
                    self.direction = s as i8;
                    self.pulse_start = position;
                    self.held_u = base + (setpoint - position) * config.inv_gain;
                    return u;
                }
                return self.let_go(u);
            }
            self.held_u += sided_input(config, setpoint - position, s);
        } else {
            self.cycle_start = 0;
            self.pulse_start = position;
            self.held_u = base + sided_input(config, setpoint - position, s);
        }
        self.still = 0;
        self.anchor = position;
        self.sided_cap(config, s, left, u)
    }

    /// The law's input `u` within the one-sided approach's cap: the stage's equilibrium
    /// estimate `held_u` plus [`SIDED_GAIN`] times the input of the error `left` (towards
    /// side `s`).
    fn sided_cap(&self, config: &HoldConfig, s: f64, left: f64, u: f64) -> f64 {
        let allowed = SIDED_GAIN * left.max(0.0);
        if (u - self.held_u) * config.gain * s > allowed {
            self.held_u + s * allowed * config.inv_gain
        } else {
            u
        }
    }

    /// The law's input `u` from here on, the governor not armed: when the governor lets go,
    /// or a hold releases the piston to the law. `held_u`, the governor's equilibrium
    /// estimate or the held input until now, sums the inputs from here on (see
    /// [`Self::fast_cycle`]).
    #[cold]
    pub(super) fn let_go(&mut self, u: f64) -> f64 {
        self.direction = 0;
        self.restart_sum(self.phase as u16);
        u
    }

    /// The approach governor: in an approach after a setpoint change (`direction` the
    /// side the setpoint lies on), within [`GOVERNOR_RANGE`] bands of the setpoint, u may
    /// push beyond the estimated equilibrium input `held_u` only by the input of
    /// [`GOVERNOR_GAIN`] times the error left.
    #[inline(always)]
    pub(super) fn govern(
        &mut self,
        config: &HoldConfig,
        setpoint: f64,
        position: f64,
        u: f64,
    ) -> f64 {
        if self.direction == 0 {
            // Not armed: `held_u` sums the inputs of a dither cycle (see [`Self::dither`]).
            self.held_u += u;
            return u;
        }
        // The one-sided approach goes on by stages from each rest (see [`Self::restage`]).
        let sided = self.direction.abs() == SIDED;
        if sided && self.still >= SIDED_REST {
            return self.restage(config, setpoint, position, u);
        }
        // At rest, unless being broken loose; moved back: judged only on a sample of
        // motion, as the last motion before the piston first moves may be that of the
        // approach before the step.
        if (self.still >= QUIET_SAMPLES && !sided && !self.breaking_away(config, setpoint))
            || (self.still == 0 && self.last_motion == -self.direction.signum())
        {
            return self.let_go(u);
        }
        // The error left towards the setpoint: passed, the governor lets go (the one-sided
        // approach once past the setpoint's count); outside its range, it waits (the
        // one-sided approach has no range).
        let s = f64::from(self.direction.signum());
        let left = (setpoint - position) * s;
        if left < -ENTRY_FACTOR * config.band || (left <= 0.0 && !sided) {
            return self.let_go(u);
        }
        if sided {
            return self.sided_cap(config, s, left, u);
        }
        if left > GOVERNOR_RANGE * config.band {
            return u;
        }
        let capped = if self.play > 0.0
            && (setpoint - self.pulse_start).abs() <= GOVERNOR_VALVE_STEP * config.band
        {
            self.govern_valve(config, s, left, u)
        } else {
            // Where u would hold the piston, at the model's gain, beyond the estimate's
            // setpoint (mm): at most GOVERNOR_GAIN times the error left.
            let allowed = GOVERNOR_GAIN * left;
            if (u - self.held_u) * config.gain * s > allowed {
                self.held_u + s * allowed * config.inv_gain
            } else {
                u
            }
        };
        if self.still >= GOVERNOR_STUCK_REST && capped != u {
            // Held at rest by the cap: the estimate stopped it short, the pulses or the
            // law finish the positioning.
            return self.let_go(u);
        }
        capped
    }

    /// Whether a piston known to stick is being broken loose in the governed approach: the
    /// valve estimate has moved by more than half a stuck input from where it was at the
    /// step (`held_u` less the step's input at the model's gain). Its rest is then the
    /// friction holding it while the law's input builds up, no reason to let go (see the
    /// module doc, "Approach").
    #[cold]
    fn breaking_away(&self, config: &HoldConfig, setpoint: f64) -> bool {
        let base = self.held_u - (setpoint - self.pulse_start) * config.inv_gain;
        self.amplitude > 0.0 && (self.valve - base).abs() > BREAKAWAY_VALVE * config.stuck_input
    }

    /// The approach governor on a plant with play: the cap of [`Self::govern`] on the
    /// valve behind the play (estimate `valve`, half-width `play`), `held_u` the valve's
    /// estimated equilibrium, `s` the side of the setpoint and `left` the error left
    /// (within the governor's range). The law's input moves the valve only once it has
    /// crossed the play, so a cap on the input would leave the valve wherever the law's
    /// first push put it: the input is kept where the valve stays within the cap, and
    /// brought across the play to put the valve back on the cap when the cap has moved
    /// past it.
    #[cold]
    fn govern_valve(&self, config: &HoldConfig, s: f64, left: f64, u: f64) -> f64 {
        let play = f64::from(self.play);
        let cap = self.held_u + s * GOVERNOR_GAIN * left * config.inv_gain;
        if (self.valve - cap) * s > 0.0 {
            // Brought back across the play as the estimate has it and a margin beyond:
            // learned from pulses, the estimate errs short of the play.
            cap - s * GOVERNOR_PLAY_MARGIN * play
        } else if (u - cap) * s > play {
            cap + s * play
        } else {
            u
        }
    }
}
