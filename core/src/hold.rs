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
//! **Hold.** Stuck within [`HOLD_FACTOR`] bands of the setpoint (the filtered error,
//! [`POSITION_FILTER`]): u is frozen at the mean of the inputs at the start and at the end
//! of the rest (both held the piston, u moved monotonically in between, and the mean stays
//! clear of inputs still on their way through a transport delay). The hold ends when the
//! filtered error exceeds [`RELEASE_FACTOR`] bands or the setpoint moves by more than a band.
//! Any plant, stuck or not, that rests [`FREE_SETTLE_SAMPLES`] on the setpoint's count while
//! u moves by at most [`FREE_INPUT`] stuck inputs is frozen there too, so that the encoder's
//! quantization does not make the law's integrator hunt between counts (released as soon as
//! the filtered error leaves [`HOLD_FACTOR`] bands, as such a piston may drift). Such a
//! piston does drift: the law's input settles while the measurement stays on one count,
//! but the actuator's slow mode may still be moving the piston inside the count (in a
//! traced run, 1 mm up at a 30 % gain excess, the input frozen there held the piston
//! 1.3 counts past the setpoint, and it crept over the count's edge 6 samples after the
//! freeze). Positioning practice settles on the near side of a target rather than past it:
//! after a small step (at most [`FREE_GOVERNOR_STEP`] bands) on a piston not known to
//! stick, the frozen input is moved back against the side the setpoint came from by
//! [`FREE_HOLD_BACKOFF`] bands' worth of input at the model's gain, so that a drift ends
//! short of the setpoint (a count short is within the band) rather than a count past it.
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
//! measurement, below, ends the dither hold for good) and with a clean measurement, the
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
//! another run traced, gave an input 5 counts' worth off).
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
//! when the setpoint moves, or the error exceeds 1.5 pulse ranges (the law takes over), and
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
//! **Noise.** A measurement whose slow noise level ([`SLOW_NOISE_FILTER`], which a
//! transient raises little) exceeds [`NOISY_LEVEL`] bands passes its noise to u through the
//! law; its rests are then judged on the filtered position (moved by [`NOISY_MOVE`] times
//! the noise level) and the filtered input ([`INPUT_FILTER`]), a stuck piston is held at the
//! filtered input within half a band, released only beyond [`NOISY_RELEASE`] times the
//! noise level. A free piston is frozen too, as positioners hold the valve once the
//! filtered position is in band: one that has rested [`NOISY_SETTLE_SAMPLES`] through the
//! noise (the law's filtered input moving by at most [`FREE_INPUT`] stuck inputs), its
//! filtered position within [`NOISY_ENTRY`] bands of the setpoint, is frozen at the mean of
//! the law's inputs over the rest: without friction or play the piston settles at the
//! plant's gain times a constant input, and the law's mean input holds the mean position.
//! A rest that begins [`CYCLE_WAIT`] samples or more after the setpoint moved keeps the sum
//! of the law's fast cycle instead (see "Creep"), since a rest through the noise and that
//! cycle cannot be told apart by the noise level: u is then frozen at the mean input since
//! the wait ended, and neither the sum's restart nor the freeze comes while the input lies
//! more than [`FAST_CYCLE_INPUT`] stuck inputs from its filtered value (the fast cycle's
//! swing). Restarting the sum at every rest through the noise instead, also after the wait,
//! let the fast cycle's take-over freeze u at the mean of too short a stretch of it (on a
//! plant with a 30 % gain excess, a dead band, play and two samples of delay, whose fast
//! cycle's mean position swung by 1.2 mm with a period of about 400 samples: taken over
//! 104 samples after a rest through the noise began, u was frozen 7.25 mm off):
//! 1252 of the 1584 runs of the grid, 311 and 257 of the noise test's below.
//! The filtered input is too short an average for it (the law passes the noise to u with a
//! peak-to-peak of 6 to 18 units): frozen there, a piston at a 30 % gain excess and two
//! samples of delay drifted four bands off within 20 samples in the runs traced. The mean
//! is still off by the noise through the law, so the frozen input is corrected slowly, an
//! integrator updated only out of a dead band: each sample by [`NOISY_HOLD_GAIN`] times the
//! input of the filtered error while that error exceeds [`NOISY_DEAD_ZONE`] bands (inside
//! it u stays exactly frozen; the filtered position's noise is a quarter band). A
//! correction of more than [`NOISY_STUCK`] bands' worth of input in all has met a piston
//! that sticks: u stays frozen if the piston is in the dead band, else the law takes over
//! from a new rest (a piston stuck a count off is not held there). The hold ends when the
//! filtered error exceeds [`NOISY_FREE_RELEASE`] bands (a drift the correction did not
//! catch) or the setpoint moves. Measured by the noise test on the family of
//! `core/tests/hunting.rs` (steps of 1 and 0.1 mm up, 396 runs): the Sse bound holds in
//! 313 runs and u's peak-to-peak is at most the plain law's in 258, against 306 and 149
//! without the free hold through the noise; on the grid without noise, 1254 of 1584 runs
//! meet the bounds against 1253 (one more on a plant with play and no friction). On every
//! plant without play u's peak-to-peak is at most the plain law's in all 12 runs (on those
//! without friction in none before), and u is frozen in all 12 runs of the noise test on two
//! sticky plants (`with_noise`; 11 before). On the plants with play and no friction u still
//! carries the noise in all but one run. Measured and
//! rejected (on the same 396 runs: within the Sse bound, u's peak-to-peak at most the
//! plain law's; 311 and 257 with a dead band of one band, at which the forms below but the
//! first were measured): a first form, frozen at the filtered input and only on a piston never
//! seen stuck, 311 and 203 (the first seconds of noise, before its slow level rises, look
//! like sticking to the rest tests, so most free pistons count as sticky); frozen at the
//! filtered input rather than the rest's mean, 307 and 258 against 309 and 258 (both at a
//! gain of 0.002, without the limit on the correction), a plant without friction or play
//! losing a run the law keeps; a dead band of half a band, 311 and 250, and u frozen in only 7 of the 12
//! runs of `with_noise` (stuck pistons' u corrected on the noise in the hold phase); a
//! correction used up against friction ending in pulses from the frozen input, 310 and 257,
//! with two of those runs held a count off; no pulses at all under noise, 275 and 211 (the
//! pulses position the stick-slip plants with play); the counter-pulses of "Play" under
//! noise, 296 and 249. Rests of 60 or 100 samples, corrections of at most 3 bands' worth, a
//! gain of 0.003, dead bands of 0.75 and 0.8 bands or an entry within 0.15 bands gave 310 to
//! 313 and 254 to 258.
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
//! off, rests beyond the pulses' [`PULSE_RANGE`] and is left to the law. Larger steps (an
//! estimate further off than the pulses reach) and noisy measurements are not governed.
//! A piston that never came to rest before the step (the law's limit cycle through play)
//! gives no input that held it, and is not governed unless known to stick.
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
//! where the breakaway left it), else the law (behind play, or friction the law's ramp
//! breaks). A rest with the law's own input within the cap is the law's, and a piston
//! past the setpoint's count, or moving back, is left to the law as well. On the
//! setpoint's count the free hold freezes it (above).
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
//! passed it.
//!
//! **Creep.** On a piston free of friction behind play the law limit-cycles: at each
//! reversal its disturbance estimate has to swing across the whole play while the valve
//! stands still, and the valve overshoots again. The piston never rests, so nothing above
//! acts on it. Machine-tool practice against backlash is unidirectional positioning: the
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
//! is turned back across the play and brought in from the other side.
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
//! left (the valve has not moved), which creeps on towards it. The pulses and the hold above
//! are otherwise unchanged.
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
//! instead of 30 %, its worst peak-to-peak 0.08 mm instead of 0.04).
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
//! the play is measured; on the grid of `core/tests/hunting.rs` each class, step and
//! direction keeps the count of the mechanism that acts there alone (below).
//!
//! The observer runs on the applied input throughout, so the law resumes from a consistent
//! estimate.
//!
//! **Cost.** The common case, the law tracking a piston in motion, runs the filters, the
//! motion test and the governor's test of whether it is armed (not armed, it adds the input
//! to the dither cycle's sum), and returns; the decisions are in a function of their own.
//!
//! **Limits** (measured by `core/tests/hunting.rs`, which prints a breakdown per class of
//! plant, step and direction). Over the family 1253 of 1584 runs meet all three bounds
//! (388 without the logic): 324, 373, 47, 240 and 269 of the runs without friction or
//! play, stick-slip without play, the realistic preset, play without friction, and
//! stick-slip with play. The one-sided approach and the fast cycle's take-over (see
//! "Creep") reach different runs: the approach alone gave 1197 (324, 373, 47, 184 and
//! 269), the take-over alone 1234 (309, 371, 46, 240 and 268), and the combination is
//! their sum. Without either (figures measured before them, below) 1178: 309, 371, 46,
//! 184 and 268. The one-sided approach gains on the plants
//! without friction or play on the 1, 10 and 100 mm steps (38 and 37 of 48 on the 1 mm
//! steps up and down, from 30 and 34; 44 and 45 on the 10 and 100 mm steps down, from 43
//! and 42), no run there that met the bounds without the logic losing them; it ends a count
//! short more often (the mean |Sse| of the first stick-slip plant without play, 0.0083 mm
//! before it, is 0.0096 mm, within the bound). Measured and rejected, each breaking a
//! class's count or losing a run that met the bounds without the logic: an allowance of 3,
//! 4, 5, 7 or 8 times the error left (1193, 1195, 1191, 1193 and 1190 runs; at 4, 182 on
//! play without friction, at 7, 265 with stick-slip and play); an aim 0.25 or 1 band short
//! (1189, 1192); stage rests of 10 or 40 samples (1187, 1189); the 0.1 mm steps too (1199,
//! but a run lost on a plant without friction or play; from frozen rests only, 1197 with the
//! same run lost); from the
//! law's rests on every step (1199, but 182 on play without friction) or only on the larger
//! ones (1196, 182 there as well); a stage that the piston does not follow always followed
//! by another (1166: the Sse bound missed on 17 stick-slip runs without play). On an earlier
//! form (frozen rests only, steps of at most 1.5 mm, an allowance of 4): such a stage left to
//! the law at once (357 to 364 stick-slip runs without play, from 371), and a one-sided
//! approach that does not let go when the piston moves back (197 on the plants without
//! friction or play, from 312: the quantized measurement flickers back a
//! count, and the stages then stall short). Before it, the back-off and the dither hold without the creep gave 309, 371,
//! 46, 33 and 248, the creep without them 289, 371, 46, 184 and 268, with the same counts
//! per step and direction as the combination. The per-plant figures of the plants with
//! play are those of the creep alone, and those of the plants without play those of the
//! back-off and the dither hold alone but for one run: on the plant with a 30 % gain
//! excess, the dead band and two samples of delay (alpha 0.90, reduced-order observer,
//! 10 mm down) the law's approach looks like a cycle through play, the creep takes it over
//! for 4 samples and gives way, and the run, outside the limit-cycle bound either way, ends
//! with a peak-to-peak of 0.06 mm instead of 0.04 (the plant's worst with the creep alone
//! is 0.06 mm too). On the stick-slip plants without play and the realistic
//! preset the Sse and limit-cycle bounds of issue 16 hold on all 432 runs, and 420 of them
//! meet the overshoot bound too (0.3 % of the step, under one count on steps of 1 mm and
//! less). It is still missed on part of the 10 and 100 mm steps down and of the small
//! steps: the law's own approach carries the piston past before it first sticks, or before
//! it comes within the governor's range. On the plants without friction or play no run that
//! met the bounds loses them (324 of 384 runs within all three bounds, 263 without the
//! logic, 289 without the back-off and the dither hold); the one-sided approach acts there
//! on the steps of more than [`SIDED_STEP`] bands (the 0.1 mm steps are left to the law, the
//! dither hold and the back-off). Most of the 60 runs left there overshoot on the 1 and
//! 0.1 mm steps (47 of them): with a 30 % gain excess and two
//! samples of delay at alpha 0.90 the law itself overshoots by several counts on arrival
//! and limit-cycles with a peak-to-peak of four counts (no cycle of two counts to stop), at
//! 0.95 the dither passes the setpoint within its first cycles; on the other plants a
//! piston frozen at rest still drifts a count past now and then (the back-off is 0.75 bands'
//! worth at the model's gain, half a count's worth at a 30 % gain shortfall). On the
//! plants with friction and play the play inverse makes the pulses work once the play is
//! learned, and the counter-pulses keep the first series after a step, which does not know
//! the play yet, from ratcheting the valve (248 of 384 runs within all three bounds without
//! the creep, 35 without the logic, 230 with plain pulses in that first series); the creep,
//! taking over the law's cycles there, raises that to 268 (its friction tests hand the piston
//! back: without the test of a piston resting while u turns it, 238). Most of the runs
//! left there overshoot, mostly on the 1 mm steps and the 0.1 mm steps down. On the plants
//! without play the counter-pulses leave as many runs within the bounds, with a slightly
//! larger mean error (a pulse that set the piston moving is braked by its counter-pulse, so
//! the amplitudes end a little larger). Capping the valve over the whole approach, not only
//! its last 0.5 mm, or on the 10 mm steps too, loses runs there.
//!
//! On play without friction the creep brings 241 of 384 runs within all three bounds (33
//! with the logic before it, 18 without the logic; 184 before the fast cycle's take-over
//! and the lower [`CYCLE_INPUT`], 240 before the free hold through the noise): 42 and 32 of
//! 48 on the 100 mm steps up and down, 35 and 30 on the 10 mm steps, 32 and 32 on the 1 mm
//! steps, 18 and 20 on the 0.1 mm steps; per plant 22 to 40 of 48 (the two with a 30 % gain
//! excess and two samples of delay 37 and 40, from 15 and 14). What is left (143 runs): 68
//! miss the limit-cycle bound (cycles
//! not taken over, or taken over too late to finish), and most of the others only the
//! overshoot bound (a run whose piston the law held at rest before the step, the play not
//! yet measured, takes the step under the law, which overshoots through the play before
//! the creep takes its cycle over); on the 0.1 mm steps the creep across an unmeasured play
//! from rest ramps slowly and does not always finish.
//! On the 8 plants with play and no friction no run ends further off than with the logic
//! before the creep: the worst |Sse| is 0.03 to 0.34 mm (0.09 to 0.60 mm before the fast
//! cycle's take-over; the pulses there act on a piston that only looks stuck; 0.08 to
//! 0.17 mm with issue 6's law, whose cycle spans a peak-to-peak of 0.58 to 2.79 mm) and the
//! mean 0.003 to 0.037 mm (before the hand-back for good, up to 7 mm and 0.16 mm, with as
//! many runs within the bounds). Under measurement noise of a count (the noise test on the
//! family) 306 of its 396 runs meet the Sse bound, against 308 before the fast cycle's
//! take-over: on the plant with a 30 % gain excess, no dead band and two samples of delay
//! 8 of its 12 instead of 10, runs whose law still cycles through the play at the end with
//! or without the take-over (under noise the creep gives way once the piston rests), so
//! that their mean over the last 2 s falls within a count or not by the cycle's phase; the
//! plants without play keep their counts. On the 8 stick-slip plants with play
//! the worst |Sse| is a count except 0.04 and 0.59 mm on two plants with +30 % gain and
//! two samples of delay (2.09 and 2.15 mm before the hand-back, 0.05 mm with issue 6's
//! law), for as many runs within all three bounds (1158 of 1584). Measured and rejected:
//! the hand-back when any turned piston is carried more than 1, 2 or 4 mm away (1066, 1111
//! and 1144 runs; it also hands back pistons free of friction that the turn would have
//! brought in); a faster turn across the play, 0.07 to 0.2 units a sample (1114 to 1150
//! runs, and runs still ending up to 2.7 mm off at 0.07); not taking the law's cycle over on
//! a piston pulses were used on (1127); the hand-back for good also when a turned piston
//! sticks, which leaves no run 0.59 mm off but loses one run with stick-slip and play (1157:
//! 267 there). Variants measured and rejected: freezing u when
//! the cycle is detected and starting from the rest (the valve is left wherever the law's
//! last push put it, up to 0.9 mm off; 53 runs); a creep whose lag assumes the largest gain
//! throughout, without judging the plant's gain from the motion (too slow to finish: 47);
//! measuring the play from every hold, also the law's own (206 to 216 runs on this class,
//! but the measurement changes the state at the step on the plants without play, 2 to 5 of
//! their runs lost, and on the stick-slip plants without play, whose first hold may come
//! before any sticking shows, 12 to 27 lost); creep speeds of 0.005, 0.02 and 0.04 (1130,
//! 1142 and 1142 runs of the family, against 1158 with 0.01); a turning rest of 30, 40, 60,
//! 80 or 200 samples before a piston counts as stuck (1108, 1140, 1145, 1147 and 1149 runs,
//! against 1150 with 120, measured before the last change, the re-aimed play measurement). A play inverse inside the law's loop would
//! be undone by the disturbance estimate (an argument, not a measurement: with the inverse
//! the valve follows the law's input, the input the observer sees differs from it by the
//! play's half-width on the side of the last motion, and at each reversal the estimate has
//! to swing by the whole width of the play, which the law's input, and now the valve,
//! follows; without the inverse the valve stands still through the same swing).

/// Distance from the setpoint, in bands, within which the approach governor acts: a little
/// beyond [`PULSE_RANGE`], so that a piston the governor stops at the edge of its range (an
/// estimate far off) rests out of the pulses' reach and is left to the law.
pub const GOVERNOR_RANGE: f64 = 55.0;
/// The largest step, in bands, the approach governor acts on.
pub const GOVERNOR_STEP: f64 = 1500.0;
/// The smallest step, in bands, the approach governor acts on for a piston not known to stick
/// (one frozen at rest on the setpoint's count before the step: its input held it) whose
/// play estimate is not 0 (the creep's measurement; with the estimate 0 the one-sided
/// approach acts instead, [`SIDED_STEP`]). The largest step, too, the one-sided approach
/// takes from a rest of the law's own, not frozen (on larger ones it lost runs on the
/// plants with play and no friction, measured by `core/tests/hunting.rs`), and on which a
/// free piston's frozen input is moved back ([`FREE_HOLD_BACKOFF`]).
pub const FREE_GOVERNOR_STEP: f64 = 150.0;
/// The approach governor's allowance, as a multiple of the input of the error left.
pub const GOVERNOR_GAIN: f64 = 4.0;
/// The magnitude of [`HoldState::direction`] while tracking that marks the one-sided
/// approach on a free piston (see the module doc, "Approach").
pub const SIDED: i8 = 2;
/// The one-sided approach's allowance, as a multiple of the input of the error left (see
/// the module doc, "Approach", and "Limits" for the values measured).
pub const SIDED_GAIN: f64 = 6.0;
/// The smallest step, in bands, of the one-sided approach: the 0.1 mm steps of the grid of
/// `core/tests/hunting.rs` are left to the law, the dither hold and the back-off (with them,
/// a run that met the bounds without the logic lost them).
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
/// at 30 % on 2 mm), more than the governor's range, and in the runs traced a cap on the
/// valve there lost runs (the pulses did not finish where it stopped the piston).
pub const GOVERNOR_VALVE_STEP: f64 = 200.0;

/// Samples the position must stay still before the piston counts as at rest (0.2 s at the
/// paper's sample period).
pub const SETTLE_SAMPLES: u32 = 20;
/// Samples a piston not known to be stuck must rest on the setpoint's count, with u all but
/// constant, before u is frozen there.
pub const FREE_SETTLE_SAMPLES: u32 = 40;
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
const NOISY_FREE_HOLD: i8 = 1;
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

// The one-sided creep through play (see the module doc, "Creep").

/// Samples after a setpoint change before the law's motion near it counts as a limit cycle
/// through play.
pub const CYCLE_WAIT: u32 = 300;
/// How far the applied input must lie from its filtered value ([`INPUT_FILTER`]), in stuck
/// inputs, for a piston moving near the setpoint to count as in a limit cycle through play:
/// the law swings u across the play while the valve stands still.
pub const CYCLE_INPUT: f64 = 1.0;
/// How far the applied input must lie from its filtered value, in stuck inputs, for the law's
/// motion near the setpoint to count as its fast cycle through play, whatever the noise level
/// (see the module doc, "Creep"). Under measurement noise of one count the law's own input
/// stays within about three stuck inputs of its filtered value (a peak-to-peak of at most
/// 18 units in the noise runs of `core/tests/hunting.rs`); in the fast cycle it swings across
/// the valve's range. Measured there: 1228, 1234 and 1235 runs of the family within the bounds at 7.5, 7 and
/// 6.5 (1202 without the fast cycle's take-over), 1210 at 10 and none gained from 15 on.
pub const FAST_CYCLE_INPUT: f64 = 7.0;
/// The fewest samples the mean input of a fast cycle is taken over (a few of its periods).
pub const FAST_WINDOW: u16 = 100;
/// Distance from the setpoint, in bands, within which the limit cycle is taken over.
pub const CREEP_RANGE: f64 = 50.0;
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
/// Samples a piston the creep brought onto the setpoint's count must rest there before it is
/// held.
pub const ARRIVE_SAMPLES: u32 = 30;
/// Samples a piston returning after the play's measurement may rest off the setpoint's count
/// before it is crept on from there.
pub const RETURN_SAMPLES: u32 = 100;
/// A breakaway moves the piston by more than this multiple of its recent speed in a sample.
pub const JUMP_FACTOR: f64 = 2.0;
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
    /// the module doc, "Creep").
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
    /// piston last moved (see the module doc, "Approach"); with neither under way, at which
    /// the sum of the inputs in `held_u` began.
    pub cycle_start: u16,
    /// The dither cycles of a free piston about the setpoint's count (module doc, "Dither"):
    /// 0 none under way; 1 or -1, a cycle under way, begun when the measurement entered
    /// the setpoint's count upwards or downwards; 2 or -2, the same, the cycle before it
    /// (the same way) complete, its mean input in `pulse_start`. While holding: 1 marks the
    /// hold of a free piston through the noise (module doc, "Noise"), 0 any other.
    pub cycle: i8,
}

/// How [`HoldState::apply`] judged this sample's measurement against the current rest, for
/// the decisions after the filters. Small enough (16 bytes) to be passed in registers.
#[derive(Debug, Clone, Copy)]
struct Rest {
    /// The position the rest is judged on (the filtered one when `noisy`), mm.
    here: f64,
    /// Whether the measurement counts as noisy (see [`NOISY_LEVEL`]).
    noisy: bool,
    /// Whether `here` left the rest this sample.
    moved: bool,
}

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

    /// Starts pulsing about the input `base`, which held the piston: the first pulse
    /// comes at once if `now`, else after the piston has come to rest.
    #[cold]
    fn start_pulses(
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
    fn pulsing(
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
            return self.let_go(u);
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
        // The valve behind the play (not `clamp`, which panics on NaN bounds).
        let play = f64::from(self.play);
        if self.valve < last_u - play {
            self.valve = last_u - play;
        } else if self.valve > last_u + play {
            self.valve = last_u + play;
        }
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
        if moved && self.still == 0 && self.mode == HoldMode::Track {
            self.last_motion = if here > self.anchor { 1 } else { -1 };
            self.anchor = here;
            self.rest_u = last_u;
            self.rest_setpoint = setpoint;
            self.phase = self.phase.saturating_add(1);
            return self.govern(config, setpoint, position, u);
        }
        let rest = Rest { here, noisy, moved };
        self.decide(config, setpoint, position, u, last_u, rest)
    }

    /// Arms the approach governor for a step to `setpoint` from a piston at rest at
    /// `position` with the input `base` (`held`: the input it was frozen at).
    fn arm(
        &mut self,
        config: &HoldConfig,
        setpoint: f64,
        position: f64,
        base: f64,
        noisy: bool,
        held: bool,
    ) {
        let step = setpoint - position;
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
                || (held && self.amplitude == 0.0 && step.abs() > FREE_GOVERNOR_STEP * config.band))
            && !noisy
        {
            self.direction = if step > 0.0 { 1 } else { -1 };
            self.held_u = base + step * config.inv_gain;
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
    /// moved since the step, else the law (see the module doc, "Approach"). Returns the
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
                // Not moved since the step (play, or friction the law breaks): the law's.
                let moved = (self.pulse_start - self.setpoint).abs() > HOLD_FACTOR * band;
                if moved && left <= PULSE_RANGE * band {
                    return self.start_pulses(config, setpoint, position, base, true);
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
    fn let_go(&mut self, u: f64) -> f64 {
        self.direction = 0;
        self.restart_sum(self.phase as u16);
        u
    }

    /// The approach governor: in an approach after a setpoint change (`direction` the
    /// side the setpoint lies on), within [`GOVERNOR_RANGE`] bands of the setpoint, u may
    /// push beyond the estimated equilibrium input `held_u` only by the input of
    /// [`GOVERNOR_GAIN`] times the error left.
    #[inline(always)]
    fn govern(&mut self, config: &HoldConfig, setpoint: f64, position: f64, u: f64) -> f64 {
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
        // Moved back: judged only on a sample of motion, as the last motion before the
        // piston first moves may be that of the approach before the step.
        if (self.still >= QUIET_SAMPLES && !sided)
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
        if self.play > 0.0
            && (setpoint - self.pulse_start).abs() <= GOVERNOR_VALVE_STEP * config.band
        {
            return self.govern_valve(config, s, left, u);
        }
        // Where u would hold the piston, at the model's gain, beyond the estimate's
        // setpoint (mm): at most GOVERNOR_GAIN times the error left.
        let allowed = GOVERNOR_GAIN * left;
        if (u - self.held_u) * config.gain * s > allowed {
            self.held_u + s * allowed * config.inv_gain
        } else {
            u
        }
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
            cap - s * play
        } else if (u - cap) * s > play {
            cap + s * play
        } else {
            u
        }
    }

    /// A free piston's measurement has entered the setpoint's count at `here` from the
    /// count next to it (tracking, the governor not armed): ends a dither cycle begun by
    /// the last such entry the same way, and, if the cycle before it agrees, freezes u
    /// at the mean input of the two (returned); else a new cycle begins here. While a
    /// cycle is under way `held_u` sums the inputs applied (see [`Self::govern`]).
    #[cold]
    fn dither(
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
    fn backoff(&self, config: &HoldConfig, setpoint: f64) -> f64 {
        let step = setpoint - self.setpoint;
        let band = config.band;
        if self.amplitude != 0.0 || step.abs() <= band || step.abs() > FREE_GOVERNOR_STEP * band {
            return 0.0;
        }
        config.backoff() * step.signum()
    }

    /// Freezes the input of a free piston (one not known to stick) at `held` for `setpoint`:
    /// the free hold at rest on the setpoint's count and the dither hold end here.
    fn freeze_free(&mut self, setpoint: f64, held: f64) -> f64 {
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
    fn hold_free_noisy(&mut self, config: &HoldConfig, setpoint: f64, u: f64) -> f64 {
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

    /// The decisions of [`Self::apply`] after the filters: `last_u` is the input the rests
    /// are judged with (filtered when the measurement is noisy), `rest` how the measurement
    /// was judged.
    #[inline(never)]
    fn decide(
        &mut self,
        config: &HoldConfig,
        setpoint: f64,
        position: f64,
        u: f64,
        last_u: f64,
        rest: Rest,
    ) -> f64 {
        let Rest { here, noisy, moved } = rest;
        let band = config.band;
        // Before this sample: was the piston stuck (at rest while u moved), and where.
        // Once the piston has shown that it sticks (pulses have begun: a pulse amplitude),
        // a shorter rest is enough.
        let (settle, stuck_input) = if self.amplitude > 0.0 {
            (QUIET_SAMPLES, STICKY_FACTOR * config.stuck_input)
        } else {
            (SETTLE_SAMPLES, config.stuck_input)
        };
        let was_stuck = self.still >= settle
            && (last_u - self.rest_u).abs() > stuck_input
            && (setpoint - self.rest_setpoint).abs() <= band;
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
            self.last_motion = if here > self.anchor { 1 } else { -1 };
            self.anchor = here;
            self.still = 0;
            // (The creep keeps its own references in these.)
            if self.mode != HoldMode::Creep {
                self.rest_u = last_u;
                self.rest_setpoint = setpoint;
            }
            if self.mode == HoldMode::Track && !was_stuck {
                self.phase = self.phase.saturating_add(1);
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
                    && self.still >= FREE_SETTLE_SAMPLES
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
                    // the wait's end), corrected slowly on the filtered error (see "Noise").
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

/// Sub-phases of [`HoldMode::Creep`], the magnitude of [`HoldState::direction`] (its sign the
/// side the setpoint is approached towards): creeping with the valve engaged; crossing the
/// play from rest; crossing it while the piston still moves the other way; crossing it the
/// other way from a piston brought in by the creep, which measures the play; u back where
/// the creep left it, the piston returning to where it rested; u frozen at the mean input
/// of the law's fast cycle, the piston settling (the sign 1 until it rests).
const CREEPING: i8 = 1;
const ENGAGING: i8 = 2;
const TURNING: i8 = 3;
const LEARNING: i8 = 4;
const RETURNING: i8 = 5;
/// u frozen at the mean input of the law's fast cycle taken over, until the piston rests.
const SETTLING: i8 = 6;
/// The largest sub-phase of [`HoldMode::Creep`].
const CREEP_PHASES: i8 = SETTLING;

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
    fn creeps_to(&self, config: &HoldConfig, setpoint: f64, position: f64, noisy: bool) -> bool {
        self.amplitude == 0.0
            && f64::from(self.play) >= PLAY_MIN
            && !noisy
            && (setpoint - position).abs() <= CREEP_STEP * config.band
    }

    /// Whether the law's motion near the setpoint is its limit cycle through play: long
    /// after the setpoint moved, a piston never seen stuck, moving slowly away past the
    /// setpoint, near it, while u swings back against the motion far from its filtered
    /// value (the valve, behind the play, has not followed it yet).
    fn in_play_cycle(
        &self,
        config: &HoldConfig,
        setpoint: f64,
        position: f64,
        last_u: f64,
        noisy: bool,
    ) -> bool {
        self.phase >= CYCLE_WAIT
            && (self.phase != CREEP_GIVEN_UP || (setpoint - self.setpoint).abs() > config.band)
            && self.still < SETTLE_SAMPLES
            && (setpoint - position).abs() <= CREEP_RANGE * config.band
            && (setpoint - self.position).abs() <= CREEP_RANGE * config.band
            && (position - setpoint) * f64::from(self.last_motion) > 0.0
            && !noisy
            && self.noise <= NOISE_FLOOR * config.band
            && (self.u_filtered - last_u) * f64::from(self.last_motion)
                > CYCLE_INPUT * config.stuck_input
    }

    /// How many inputs the sum in `held_u` holds since `cycle_start` (while tracking, the
    /// governor not armed and no dither cycle under way), or 0 once the phase has passed
    /// `u16::MAX`: the count is kept modulo 2^16, so after that it no longer tells how many
    /// inputs were summed, and the means taken from the sum (the fast cycle's, the free hold
    /// through the noise) are not taken and the law goes on. [`CREEP_GIVEN_UP`], a phase
    /// past `u16::MAX`, gives 0 as well.
    fn summed(&self) -> u16 {
        if self.phase <= u32::from(u16::MAX) {
            (self.phase as u16).wrapping_sub(self.cycle_start)
        } else {
            0
        }
    }

    /// Restarts the sum of inputs in `held_u` (see [`Self::summed`]): empty, counted from
    /// phase `at` (modulo 2^16).
    #[inline]
    fn restart_sum(&mut self, at: u16) {
        self.held_u = 0.0;
        self.cycle_start = at;
    }

    /// Whether the law's motion is its fast cycle through play, which the noise level cannot
    /// tell from measurement noise: long after the setpoint moved (the inputs summed over
    /// at least [`FAST_WINDOW`] samples, the governor not armed and no dither cycle under
    /// way), the filtered position near the setpoint, the play not measured, the applied
    /// input (the valve estimate, with no play estimated) further from its filtered value
    /// than the law's noise takes it ([`FAST_CYCLE_INPUT`]).
    fn fast_cycle(&self, config: &HoldConfig, setpoint: f64) -> bool {
        let swing = self.u_filtered - self.valve;
        self.play == 0.0
            && self.direction == 0
            && self.cycle == 0
            && self.summed() >= FAST_WINDOW
            && self.phase >= CYCLE_WAIT
            && (setpoint - self.position).abs() <= CREEP_RANGE * config.band
            && swing.abs() > FAST_CYCLE_INPUT * config.stuck_input
    }

    /// Takes the law's limit cycle over: u goes on the way the law has turned it, across
    /// the play, until the piston turns back towards the setpoint; the `fast` cycle: u is
    /// frozen at the mean input since the sum began, and the piston, once at rest, is
    /// crept in from there.
    #[cold]
    fn take_cycle(&mut self, setpoint: f64, last_u: f64, fast: bool) -> f64 {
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
        self.direction = -TURNING * self.last_motion;
        self.phase = 0;
        // The distance the turn began at, for its guard.
        self.pulse_start = (setpoint - self.last_position[0]).abs();
        self.held_u
    }

    /// Starts the creep from a piston held at `position` to the new `setpoint`, the play
    /// measured: at once if the valve rests on the edge of the play towards it, else across
    /// the play (a jump to [`PLAY_MARGIN`] short of its estimated edge, then the ramp).
    #[cold]
    fn start_creep(&mut self, setpoint: f64, position: f64) -> f64 {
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
        if self.direction == signed(CREEPING, s) {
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
        self.direction = signed(LEARNING, -s);
        self.phase = 0;
        // Where the crossing starts, the valve on the edge towards `s`.
        self.rest_u = self.held_u;
        // Marks the play as measured (none so far): the measurement is made once.
        self.play = PLAY_NONE;
        self.held_u
    }

    /// Whether the piston moved by more than [`JUMP_BANDS`] over the last sample, and by
    /// more than [`JUMP_FACTOR`] times its recent speed (from the lag of the filtered
    /// position), while u ramps across the play: a breakaway, not the smooth motion of a
    /// piston free of friction.
    fn jumped(&self, config: &HoldConfig, position: f64) -> bool {
        let step = (position - self.last_position[1]).abs();
        let speed = (position - self.position).abs() * POSITION_FILTER / (1.0 - POSITION_FILTER);
        step > JUMP_BANDS * config.band && step > JUMP_FACTOR * speed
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
    fn creeping(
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
            return self.give_up_creep(u);
        }
        let s = if self.direction < 0 { -1.0 } else { 1.0 };
        let gain = config.gain.abs();
        if sub == CREEPING {
            if (position - setpoint) * s >= band {
                // Passed: u turns back across the play, and the piston comes in again from
                // this side.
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
                // No play to speak of: the piston comes in again the other way.
                self.direction = signed(TURNING, -s);
                self.phase = 0;
                self.pulse_start = (setpoint - position).abs();
                return self.held_u;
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

#[cfg(test)]
mod tests {
    use super::*;

    /// A state with every field set apart from the others.
    fn sample_state() -> HoldState {
        HoldState {
            mode: HoldMode::Pulse,
            phase: 7,
            pulse_start: 1.25,
            amplitude: 0.375,
            direction: -1,
            last_motion: 1,
            rest_setpoint: 2.5,
            started: true,
            position: 3.125,
            last_position: [3.1, 3.2],
            noise: 0.001,
            slow_noise: 0.001953125,
            anchor: 3.0,
            still: 11,
            rest_u: 0.3,
            u_filtered: 0.31,
            held_u: -0.0,
            setpoint: 2.75,
            valve: 0.33,
            play: 0.1,
            cycle_start: 9,
            cycle: -2,
        }
    }

    #[test]
    fn fields_round_trip() {
        for mode in [
            HoldMode::Track,
            HoldMode::Pulse,
            HoldMode::Hold,
            HoldMode::Creep,
        ] {
            for amplitude in [0.0, 0.375, NO_PULSES] {
                // No dither cycle is under way while creeping.
                let cycle = if mode == HoldMode::Creep { 0 } else { -2 };
                let state = HoldState {
                    mode,
                    amplitude,
                    cycle,
                    ..sample_state()
                };
                let fields = state.fields();
                let back = HoldState::from_fields(&fields).unwrap();
                assert_eq!(back, state);
                // Bit for bit, -0.0 included.
                let bits = |f: &HoldFields| f.reals.map(f64::to_bits);
                assert_eq!(bits(&back.fields()), bits(&fields));
            }
        }
        let fields = HoldState::AT_REST.fields();
        assert_eq!(HoldState::from_fields(&fields), Ok(HoldState::AT_REST));
    }

    /// A measurement dithering between the setpoint's count and the one below it, 6
    /// samples at 12.5 units on the setpoint's and 8 at 13.5 below: at the third entry
    /// into the setpoint's count (two agreeing cycles of 14 samples) u is frozen at the
    /// cycles' mean input, moved back by [`FREE_HOLD_BACKOFF`] bands' worth.
    #[test]
    fn a_dither_is_frozen_at_the_mean_input_of_two_agreeing_cycles() {
        let config = HoldConfig::new(0.01, 0.596);
        let setpoint = 10.1;
        let mut state = HoldState::AT_REST;
        let mut last_u = 13.5;
        let mut sample = |state: &mut HoldState, position: f64, u: f64| {
            let applied = state.apply(&config, setpoint, position, u, last_u);
            last_u = applied;
            applied
        };
        // At rest a count below the setpoint, u steady: neither stuck nor frozen.
        for _ in 0..100 {
            assert_eq!(sample(&mut state, 10.09, 13.5), 13.5);
        }
        assert_eq!(state.mode, HoldMode::Track);
        for cycle in 0..2 {
            for _ in 0..6 {
                assert_eq!(sample(&mut state, 10.1, 12.5), 12.5);
            }
            for _ in 0..8 {
                assert_eq!(sample(&mut state, 10.09, 13.5), 13.5);
            }
            assert_eq!(state.mode, HoldMode::Track, "cycle {cycle}");
        }
        let mean = (6.0 * 12.5 + 8.0 * 13.5) / 14.0;
        let expected = mean - FREE_HOLD_BACKOFF * 0.01 / 0.596;
        let held = sample(&mut state, 10.1, 12.5);
        assert!((held - expected).abs() < 1e-9, "{held} != {expected}");
        assert_eq!(state.mode, HoldMode::Hold);
        assert_eq!(sample(&mut state, 10.1, 12.0), held);
    }

    /// A free piston frozen at rest on 10 mm, the setpoint moved to 11 mm: while the law
    /// asks for more, u is capped at the input that moves the piston by the step less
    /// [`SIDED_MARGIN`] bands at the family's largest gain, plus [`SIDED_GAIN`] times the
    /// input of the error left; a rest short of the setpoint with u on the cap starts the
    /// next stage from the cap.
    #[test]
    fn letting_go_to_the_law_restarts_the_sum_of_inputs() {
        let config = HoldConfig::new(0.01, 0.596);
        let mut state = HoldState::AT_REST;
        // Armed long after the setpoint moved, `held_u` its equilibrium estimate and
        // `cycle_start` left from before the step.
        state.direction = 1;
        state.held_u = 30.0;
        state.phase = CYCLE_WAIT + 200;
        state.cycle_start = 7;
        state.still = QUIET_SAMPLES;
        // At rest short of the setpoint: it lets go, and the law's input passes.
        assert_eq!(state.govern(&config, 10.0, 9.0, 12.0), 12.0);
        assert_eq!(state.direction, 0);
        assert_eq!(state.summed(), 0);
        // From here the sum is the inputs', its mean theirs.
        for u in [4.0, 5.0, 6.0] {
            state.govern(&config, 10.0, 9.0, u);
            state.phase += 1;
        }
        assert_eq!(state.summed(), 3);
        assert_eq!(state.held_u / f64::from(state.summed()), 5.0);
    }

    #[test]
    fn the_sum_of_inputs_is_not_used_once_its_count_has_wrapped() {
        let config = HoldConfig::new(0.01, 0.596);
        let mut state = HoldState::AT_REST;
        state.play = 0.0;
        state.direction = 0;
        state.cycle = 0;
        state.position = 10.0;
        state.valve = 16.0;
        // The law's input far from its filtered value, as in the fast cycle through play.
        state.u_filtered = 16.0 + 2.0 * FAST_CYCLE_INPUT * config.stuck_input;
        state.held_u = 1000.0 * 16.0;
        state.phase = 1000 + u32::from(FAST_WINDOW);
        state.cycle_start = 1000;
        assert_eq!(state.summed(), FAST_WINDOW);
        assert!(state.fast_cycle(&config, 10.0));
        // The same count modulo 2^16 after more than 65 535 samples: not a count any more.
        state.phase += 1 << 16;
        assert_eq!(state.summed(), 0);
        assert!(!state.fast_cycle(&config, 10.0));
        state.phase = CREEP_GIVEN_UP;
        assert!(!state.fast_cycle(&config, 10.0));
    }

    #[test]
    fn the_one_sided_approach_caps_u_and_goes_on_by_stages() {
        let config = HoldConfig::new(0.01, 0.596);
        let mut state = HoldState::AT_REST;
        let mut last_u = 16.0;
        let mut sample = |state: &mut HoldState, setpoint: f64, position: f64, u: f64| {
            let applied = state.apply(&config, setpoint, position, u, last_u);
            last_u = applied;
            applied
        };
        for _ in 0..100 {
            sample(&mut state, 10.0, 10.0, 16.0);
        }
        assert_eq!(state.mode, HoldMode::Hold);
        let held = state.held_u;
        // The setpoint moves: the governor is armed, the law's input passes this sample.
        assert_eq!(sample(&mut state, 11.0, 10.0, 40.0), 40.0);
        assert_eq!(state.direction, SIDED);
        let estimate = held + (1.0 - 0.005) / 0.596 / GAIN_HIGH;
        let cap = |estimate: f64, left: f64| estimate + SIDED_GAIN * left / 0.596;
        let capped = sample(&mut state, 11.0, 10.5, 40.0);
        assert!((capped - cap(estimate, 0.5)).abs() < 1e-9, "{capped}");
        // Within the cap, the law's own input.
        assert_eq!(sample(&mut state, 11.0, 10.6, 20.0), 20.0);
        // At rest 0.2 mm short with u on the cap for SIDED_REST samples: the next stage.
        for _ in 0..=SIDED_REST - 1 {
            let applied = sample(&mut state, 11.0, 10.8, 40.0);
            assert!((applied - cap(estimate, 0.2)).abs() < 1e-9, "{applied}");
        }
        let next = cap(estimate, 0.2) + (0.2 - 0.005) / 0.596 / GAIN_HIGH;
        let applied = sample(&mut state, 11.0, 10.8, 40.0);
        assert!((applied - cap(next, 0.2)).abs() < 1e-9, "{applied}");
        assert_eq!(state.direction, SIDED);
        assert_eq!(state.mode, HoldMode::Track);
    }

    #[test]
    fn from_fields_refuses_invalid_states() {
        let good = sample_state().fields();
        let with = |i: usize, v: f64| {
            let mut f = good;
            f.reals[i] = v;
            HoldState::from_fields(&f)
        };
        let mut f = good;
        f.mode = 4;
        assert_eq!(
            HoldState::from_fields(&f),
            Err(HoldStateError::UnknownMode(4))
        );
        // Creeping, the direction carries the sub-phase: whole numbers up to 6 either way.
        let mut f = good;
        f.mode = HoldMode::Creep.code();
        // A dither cycle under way while creeping: refused (the creep uses its fields).
        for v in [-2.0, -1.0, 1.0, 2.0] {
            f.reals[18] = v;
            assert_eq!(
                HoldState::from_fields(&f),
                Err(HoldStateError::InvalidDither)
            );
        }
        f.reals[18] = 0.0;
        for v in [-6.0, -5.0, -2.0, 0.0, 3.0, 5.0, 6.0] {
            f.reals[2] = v;
            assert_eq!(HoldState::from_fields(&f).map(|s| s.direction), Ok(v as i8));
        }
        for v in [7.0, -7.0, 2.5, 1e9] {
            f.reals[2] = v;
            assert_eq!(
                HoldState::from_fields(&f),
                Err(HoldStateError::InvalidDirection)
            );
        }
        // Tracking or holding, the direction may also mark the one-sided approach (2 or -2),
        // nothing beyond; the last motion stays -1, 0 or 1 (pulsing: see below).
        for mode in [HoldMode::Track, HoldMode::Hold] {
            let mut f = good;
            f.mode = mode.code();
            for v in [-2.0, 2.0] {
                f.reals[2] = v;
                assert_eq!(HoldState::from_fields(&f).map(|s| s.direction), Ok(v as i8));
            }
            for v in [-3.0, 3.0, 1.5] {
                f.reals[2] = v;
                assert_eq!(
                    HoldState::from_fields(&f),
                    Err(HoldStateError::InvalidDirection)
                );
            }
            f.reals[2] = 1.0;
            f.reals[3] = 2.0;
            assert_eq!(
                HoldState::from_fields(&f),
                Err(HoldStateError::InvalidDirection)
            );
        }
        for i in 0..HoldFields::REALS {
            for v in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
                assert_eq!(
                    with(i, v),
                    Err(HoldStateError::NotFinite(HoldFields::REAL_NAMES[i]))
                );
            }
        }
        for i in [2, 3] {
            for v in [0.5, 2.0, -2.0, -0.5] {
                assert_eq!(with(i, v), Err(HoldStateError::InvalidDirection));
            }
            assert!(with(i, 0.0).is_ok() && with(i, -1.0).is_ok() && with(i, 1.0).is_ok());
        }
        for v in [-0.5, -2.0, -1e-300] {
            assert_eq!(with(1, v), Err(HoldStateError::InvalidPulse));
        }
        for v in [-0.1, 1e39] {
            assert_eq!(with(16, v), Err(HoldStateError::InvalidPlay));
        }
        assert_eq!(with(16, f64::from(f32::MAX)).map(|s| s.play), Ok(f32::MAX));
        assert_eq!(
            with(9, 1e39),
            Err(HoldStateError::NotFinite(HoldFields::REAL_NAMES[9]))
        );
        for v in [-1.0, 0.5, 65536.0] {
            assert_eq!(with(17, v), Err(HoldStateError::InvalidDither));
        }
        for v in [-3.0, 0.5, 3.0] {
            assert_eq!(with(18, v), Err(HoldStateError::InvalidDither));
        }
        assert_eq!(with(17, 65535.0).map(|s| s.cycle_start), Ok(u16::MAX));
        assert_eq!(with(18, 2.0).map(|s| s.cycle), Ok(2));
    }
}
