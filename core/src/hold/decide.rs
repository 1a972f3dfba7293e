//! One sample of the hold logic: the filters, the rest test and the short path of the law
//! tracking a piston in motion ([`HoldState::apply`]), and the decisions after them, which
//! hand the sample to the mechanism in charge ([`HoldState::decide`]).

use super::cycle::{CYCLE_WAIT, FAST_CYCLE_INPUT};
use super::freeze::{
    DITHER_BANDS, FREE_INPUT, FREE_RESETTLE_SAMPLES, FREE_SETTLE_SAMPLES, NOISY_ENTRY,
    NOISY_FREE_HOLD, NOISY_SETTLE_SAMPLES,
};
use super::pulses::{FIRST_PULSE, NO_PULSES, PULSE_RANGE, QUIET_SAMPLES};
use super::{
    hold_factor, HoldConfig, HoldMode, HoldState, ENTRY_FACTOR, FIRST_STUCK_FACTOR, HOLD_FACTOR,
    INPUT_FILTER, NOISE_FACTOR, NOISE_FILTER, NOISE_FLOOR, NOISY_LEVEL, NOISY_MOVE, NOISY_RELEASE,
    POSITION_FILTER, RELEASE_FACTOR, SETTLE_SAMPLES, SLOW_NOISE_FILTER, STEP_SETTLE_SAMPLES,
    STEP_WINDOW, STICKY_FACTOR,
};

impl HoldState {
    /// The first measurement: the filters and the rest start there.
    #[cold]
    fn start(&mut self, setpoint: f64, position: f64, last_u: f64) {
        self.position = position;
        self.last_position = [position; 2];
        self.anchor = position;
        self.rest_u = last_u;
        self.u_filtered = last_u;
        self.valve = last_u;
        self.rest_setpoint = setpoint;
        self.started = true;
    }

    /// The input to apply this sample: the law's (clipped) input `u`, or the frozen one.
    /// `last_u` is the input applied the sample before. Updates the state.
    ///
    /// The common case, the law tracking a piston in motion, takes a short path: the
    /// filters, the motion test, the new rest and the approach governor; everything else
    /// is decided in a function of its own.
    #[inline]
    pub fn apply(
        &mut self,
        config: &HoldConfig,
        setpoint: f64,
        position: f64,
        u: f64,
        last_u: f64,
    ) -> f64 {
        let band = config.band;
        if !self.started {
            self.start(setpoint, position, last_u);
        }
        self.position += POSITION_FILTER * (position - self.position);
        let curvature = (position - 2.0 * self.last_position[0] + self.last_position[1]).abs();
        self.noise += NOISE_FILTER * (curvature - self.noise);
        let slow_noise = f64::from(self.slow_noise);
        let slow_noise = slow_noise + SLOW_NOISE_FILTER * (curvature - slow_noise);
        self.slow_noise = slow_noise as f32;
        self.last_position = [position, self.last_position[0]];
        self.u_filtered += INPUT_FILTER * (last_u - self.u_filtered);
        // The valve behind the play (not `clamp`, which panics on NaN bounds): two selects,
        // without branches (the lower edge `lo` never exceeds the upper one, so the second
        // leaves a valve the first moved where it is).
        let play = f64::from(self.play);
        let (lo, hi) = (last_u - play, last_u + play);
        let valve = if lo > self.valve { lo } else { self.valve };
        self.valve = if hi < valve { hi } else { valve };
        // A noisy measurement passes its noise to u through the law: rests are then judged
        // on the filtered position and held with the filtered input. Pulses are still made
        // (they position the stick-slip plants with play), judged on the filtered position
        // once the noise level exceeds NOISE_FLOOR bands.
        let noisy = slow_noise > NOISY_LEVEL * band;
        let (here, threshold, last_u) = if noisy {
            (self.position, NOISY_MOVE * self.noise, self.u_filtered)
        } else if self.noise > NOISE_FLOOR * band {
            (position, NOISE_FACTOR * self.noise, last_u)
        } else {
            (position, ENTRY_FACTOR * band, last_u)
        };
        let moved = (here - self.anchor).abs() > threshold;
        // Tracking a piston that moved this sample and the one before: it was not stuck
        // (no rest of even [`QUIET_SAMPLES`]), and nothing is decided but the new rest.
        // `rest_setpoint` stays the step's: a setpoint moved meanwhile is seen, and the
        // count since the step restarted, by the decisions at the next sample they take. A
        // reversal of the motion goes to the decisions too (the fast cycle's test).
        let motion = if here > self.anchor { 1 } else { -1 };
        if moved && self.still == 0 && self.mode == HoldMode::Track && motion == self.last_motion {
            self.anchor = here;
            self.rest_u = last_u;
            self.phase = self.phase.saturating_add(1);
            return self.govern(config, setpoint, position, u);
        }
        self.decide(config, setpoint, position, u, last_u, here, noisy, moved)
    }

    /// The decisions of [`Self::apply`] after the filters: `last_u` is the input the rests
    /// are judged with (filtered when the measurement is noisy), how the measurement was
    /// judged against the current rest: `here` the position the rest is judged on (the
    /// filtered one when `noisy`, see [`NOISY_LEVEL`]), `moved` whether it left the rest
    /// this sample. (Passed one by one, in registers: gathered in a struct they were passed
    /// through memory, some 6 instructions more a call, `bench/update_instructions.sh`.)
    #[inline(never)]
    #[allow(
        clippy::too_many_arguments,
        reason = "the judged rest in registers rather than a struct passed through memory"
    )]
    fn decide(
        &mut self,
        config: &HoldConfig,
        setpoint: f64,
        position: f64,
        u: f64,
        last_u: f64,
        here: f64,
        noisy: bool,
        moved: bool,
    ) -> f64 {
        let band = config.band;
        // Before this sample: was the piston stuck (at rest while u moved), and where.
        // Once the piston has shown that it sticks (pulses have begun: a pulse amplitude),
        // a shorter rest is enough.
        // (The stuck input of the shorter rest is computed only once that rest is long enough.)
        let was_stuck = if self.amplitude > 0.0 {
            self.still >= QUIET_SAMPLES
                && (last_u - self.rest_u).abs() > STICKY_FACTOR * config.stuck_input
        } else {
            self.still >= SETTLE_SAMPLES && (last_u - self.rest_u).abs() > config.stuck_input
        } && (setpoint - self.rest_setpoint).abs() <= band;
        let stuck_u = self.rest_u;
        if moved
            && self.mode == HoldMode::Track
            && self.direction == 0
            && !noisy
            && self.amplitude == 0.0
            && self.play == 0.0
            && (setpoint - position).abs() <= ENTRY_FACTOR * band
            && (setpoint - self.anchor).abs() <= DITHER_BANDS * band
            && (setpoint - self.rest_setpoint).abs() <= band
        {
            if let Some(mean) = self.dither(config, setpoint, here, last_u) {
                return mean;
            }
        }
        if moved {
            let motion = if here > self.anchor { 1 } else { -1 };
            let reversed = motion != self.last_motion;
            self.last_motion = motion;
            self.anchor = here;
            self.still = 0;
            // A setpoint that moved while the piston was moving (the short path above
            // leaves `rest_setpoint` where the step began): the count since the step, the
            // governor and the sum of inputs start again from this sample.
            if self.mode == HoldMode::Track && (setpoint - self.rest_setpoint).abs() > band {
                self.phase = 0;
                self.cycle = 0;
                self.direction = 0;
                self.restart_sum(0);
            }
            // (The creep keeps its own references in these.)
            if self.mode != HoldMode::Creep {
                self.rest_u = last_u;
                self.rest_setpoint = setpoint;
            }
            if self.mode == HoldMode::Track && !was_stuck {
                self.phase = self.phase.saturating_add(1);
                // (The fast cycle's lead is that of the filtered position: judged on it only.)
                if reversed && noisy && self.fast_reversal(config, setpoint, position) {
                    return self.take_cycle(setpoint, last_u, true);
                }
                return self.govern(config, setpoint, position, u);
            }
        } else {
            self.still = self.still.saturating_add(1);
            if noisy
                && self.still == 1
                && self.mode == HoldMode::Track
                && self.direction == 0
                && self.phase < CYCLE_WAIT
                && (self.u_filtered - self.valve).abs() <= FAST_CYCLE_INPUT * config.stuck_input
            {
                // A rest through the noise begins before the fast cycle's wait is over:
                // `held_u` sums the law's inputs from here on (see [`Self::govern`]), for the
                // free hold's mean input. After the wait, and in the law's fast cycle through
                // play, the sum from `cycle_start` runs on (see [`Self::fast_cycle`]): the
                // mean of a fast cycle must span whole periods of it.
                self.cycle = 0;
                self.restart_sum((self.phase as u16).wrapping_add(1));
            }
        }
        let error = (setpoint - self.position).abs();
        match self.mode {
            HoldMode::Hold => {
                if self.cycle == NOISY_FREE_HOLD {
                    if noisy && (setpoint - self.setpoint).abs() <= band {
                        return self.hold_free_noisy(config, setpoint, u);
                    }
                    self.cycle = 0;
                }
                if (setpoint - self.setpoint).abs() > band {
                    // A new setpoint near a piston known to stick (pulses have worked): on
                    // by pulses from the held input, without the law's breakaway.
                    if self.amplitude > 0.0 && (setpoint - position).abs() <= PULSE_RANGE * band {
                        let held = self.held_u;
                        return self.start_pulses(config, setpoint, position, held, true);
                    }
                    // A piston free of friction whose play has been learned: on by the creep.
                    if self.creeps_to(config, setpoint, position, noisy) {
                        self.still = 0;
                        self.anchor = position;
                        return self.start_creep(setpoint, position);
                    }
                    let held = self.held_u;
                    self.mode = HoldMode::Track;
                    self.rest_setpoint = setpoint;
                    self.phase = 0;
                    self.cycle = 0;
                    self.anchor = position;
                    self.still = 0;
                    self.arm(config, setpoint, position, held, noisy, true);
                    return u;
                }
                // A piston not known to stick may drift off with u frozen: it is released
                // as soon as it leaves the band.
                let release = if self.amplitude > 0.0 {
                    RELEASE_FACTOR
                } else {
                    HOLD_FACTOR
                };
                // A noisy measurement needs a margin over its noise, or the noise releases.
                let margin = if noisy {
                    NOISY_RELEASE * self.noise
                } else {
                    0.0
                };
                if error > (release * band).max(margin) {
                    if self.amplitude > 0.0
                        && self.play > 0.0
                        && !noisy
                        && self.last_motion == -self.direction
                        && (setpoint - position) * f64::from(self.direction) > release * band
                    {
                        return self.drifted(setpoint);
                    }
                    self.mode = HoldMode::Track;
                    return self.let_go(u);
                }
                self.held_u
            }
            HoldMode::Pulse => self.pulsing(config, setpoint, position, u, moved, noisy),
            HoldMode::Creep => self.creeping(config, setpoint, position, u, moved, noisy),
            HoldMode::Track => {
                // A new setpoint: the rest starts again, with the input that held the piston.
                if (setpoint - self.rest_setpoint).abs() > band {
                    self.phase = 0;
                    self.cycle = 0;
                    self.anchor = position;
                    self.still = 0;
                    self.rest_setpoint = setpoint;
                    self.arm(config, setpoint, position, last_u, noisy, false);
                    return u;
                }
                self.phase = self.phase.saturating_add(1);
                // Just after the setpoint moved, a piston that does not follow while the law
                // moves u by the stuck input is stuck: pulses from the input that held it,
                // before the law's ramp breaks it loose past a near setpoint.
                if self.phase <= STEP_WINDOW
                    && self.phase == self.still
                    && self.still >= STEP_SETTLE_SAMPLES
                    && (last_u - self.rest_u).abs() > config.stuck_input
                    && (setpoint - position).abs() <= PULSE_RANGE * band
                    && self.amplitude != NO_PULSES
                {
                    let base = self.rest_u;
                    return self.start_pulses(config, setpoint, position, base, true);
                }
                if !was_stuck
                    && !noisy
                    && self.still
                        >= if (setpoint - self.setpoint).abs() > band {
                            FREE_SETTLE_SAMPLES
                        } else {
                            FREE_RESETTLE_SAMPLES
                        }
                    && (last_u - self.rest_u).abs() <= FREE_INPUT * config.stuck_input
                    && (setpoint - self.rest_setpoint).abs() <= band
                    && (setpoint - position).abs() <= ENTRY_FACTOR * band
                    && (setpoint - self.position).abs() <= ENTRY_FACTOR * band
                {
                    // At rest on the setpoint's count: frozen there, so that the
                    // quantization does not make the law hunt between counts.
                    let held = last_u - self.backoff(config, setpoint);
                    return self.freeze_free(setpoint, held);
                }
                if self.phase < CYCLE_WAIT
                    && self.cycle == 0
                    && self.direction == 0
                    && !(noisy && self.still > 0)
                {
                    // The sum of the inputs the fast cycle's mean is taken from starts again.
                    self.restart_sum(self.phase as u16);
                }
                if noisy
                    && !was_stuck
                    && self.direction == 0
                    && self.still >= NOISY_SETTLE_SAMPLES
                    && (self.u_filtered - self.valve).abs() <= FAST_CYCLE_INPUT * config.stuck_input
                    && self.summed() >= NOISY_SETTLE_SAMPLES as u16 - 1
                    && (last_u - self.rest_u).abs() <= FREE_INPUT * config.stuck_input
                    && (setpoint - self.rest_setpoint).abs() <= band
                    && error <= NOISY_ENTRY * band
                {
                    // A free piston at rest through the noise on the setpoint: frozen at the
                    // mean of the law's inputs summed in `held_u` since `cycle_start` (the
                    // rest's first sample, or, for a rest begun after the fast cycle's wait,
                    // the wait's end), corrected slowly on the filtered error (see "Noise" in
                    // `hold/freeze.rs`).
                    self.mode = HoldMode::Hold;
                    self.held_u /= f64::from(self.summed());
                    self.rest_u = self.held_u;
                    self.pulse_start = self.held_u;
                    self.cycle = NOISY_FREE_HOLD;
                    self.setpoint = setpoint;
                    return self.held_u;
                }
                if !was_stuck && self.in_play_cycle(config, setpoint, position, last_u, noisy) {
                    return self.take_cycle(setpoint, last_u, false);
                }
                if !was_stuck && self.fast_cycle(config, setpoint) {
                    return self.take_cycle(setpoint, last_u, true);
                }
                if !was_stuck || (setpoint - position).abs() > PULSE_RANGE * band {
                    return self.govern(config, setpoint, position, u);
                }
                if !moved && error <= hold_factor(noisy) * band {
                    self.mode = HoldMode::Hold;
                    self.cycle = 0;
                    // The piston is known to stick: pulses may come next.
                    if self.amplitude == 0.0 {
                        self.amplitude = FIRST_PULSE * config.stuck_input;
                    }
                    self.held_u = if noisy {
                        last_u
                    } else {
                        0.5 * (stuck_u + last_u)
                    };
                    self.setpoint = setpoint;
                    return self.held_u;
                }
                // Pulses need a clear sign of sticking the first time: twice the stuck input.
                if self.amplitude == NO_PULSES
                    || (self.amplitude == 0.0
                        && (last_u - stuck_u).abs() <= FIRST_STUCK_FACTOR * config.stuck_input)
                {
                    return self.govern(config, setpoint, position, u);
                }
                // Stuck off the setpoint (or just broken away): pulses from the input that
                // held the piston when the rest began.
                self.start_pulses(config, setpoint, position, stuck_u, !moved)
            }
        }
    }
}
