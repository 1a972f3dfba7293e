//! The offset-free hold logic (`pfc_core::hold`) on the plant family of the hunting
//! requirement: issue 6's offset-free law ("before", `hold_band = 0`) beside the same law
//! with the hold logic ("after", `hold_band = 0.01` mm, one encoder count).
//!
//! `cargo test --release -p pneumatic-pfc-core --test hunting -- --nocapture --test-threads 1`
//! prints every table. The family: the 32 corners of gain -30/+30 %, dead band 0/20,
//! friction none / Coulomb 4 with static 8 (twice Coulomb), play 0/10, delay 0/2 samples,
//! all with the 0.01 mm encoder, plus the realistic preset; alpha 0.90, 0.95 and 0.99, both
//! observers, steps of 100, 10, 1 and 0.1 mm up and down (48 runs per plant). Each run holds
//! its start position for 20 s, steps, and runs 40 s; the hold phase is the last 2 s.
//!
//! The bounds of the requirement: Sse (setpoint minus the mean measured position) at most
//! 0.01 mm, peak-to-peak of the measured position at most 0.02 mm, overshoot of the
//! measured position at most 0.3 % of the step. Overshoot is judged on the measurement (the
//! true position is printed beside it): for a 0.1 mm step the bound is 0.3 um, a thirtieth
//! of a count, so it means "never one count past the setpoint".

#[path = "common/lcg.rs"]
mod lcg;

use lcg::Lcg;
use pfc_core::actuator::{ActuatorEffects, ActuatorPlant};
use pfc_core::sim::Plant;
use pfc_core::{ArxModel, ObserverKind, PfcConfig, PfcController};

const OBSERVERS: [ObserverKind; 2] = [ObserverKind::ReducedOrder, ObserverKind::FullOrder];
const ALPHAS: [f64; 3] = [0.90, 0.95, 0.99];
const STEPS: [f64; 4] = [100.0, 10.0, 1.0, 0.1];
/// The position the steps start from (up) or end at (down), mm.
const BASE: f64 = 10.0;
/// Samples before the step (20 s) and after it (40 s).
const BEFORE_STEP: usize = 2000;
const AFTER_STEP: usize = 4000;
/// The last 2 s, where the hold phase is judged.
const TAIL: usize = 200;
/// The hold band of the "after" runs, mm: one count of the 0.01 mm encoder.
const BAND: f64 = 0.01;
/// The encoder's resolution, mm.
const COUNT: f64 = 0.01;

/// One plant of the family: its name, the factor on b, the effects.
struct FamilyPlant {
    name: String,
    gain: f64,
    effects: ActuatorEffects,
}

impl FamilyPlant {
    fn sticks(&self) -> bool {
        self.effects.static_friction > 0.0
    }
    fn has_play(&self) -> bool {
        self.effects.hysteresis > 0.0
    }
    fn actuator(&self) -> ActuatorPlant {
        let b: Vec<f64> = ArxModel::PAPER_B.iter().map(|b| b * self.gain).collect();
        ActuatorPlant::new(&ArxModel::PAPER_A, &b, self.effects)
    }
}

fn family() -> Vec<FamilyPlant> {
    let mut plants = Vec::new();
    for gain in [0.7, 1.3] {
        for dead_band in [0.0, 20.0] {
            for (coulomb_friction, static_friction) in [(0.0, 0.0), (4.0, 8.0)] {
                for hysteresis in [0.0, 10.0] {
                    for delay_samples in [0, 2] {
                        plants.push(FamilyPlant {
                            name: format!(
                                "gain {gain:.1} db {dead_band:>2} fric {coulomb_friction}/{static_friction} \
                                 play {hysteresis:>2} delay {delay_samples}"
                            ),
                            gain,
                            effects: ActuatorEffects {
                                dead_band,
                                coulomb_friction,
                                static_friction,
                                hysteresis,
                                delay_samples,
                                quantization: COUNT,
                                ..ActuatorEffects::NONE
                            },
                        });
                    }
                }
            }
        }
    }
    plants.push(FamilyPlant {
        name: "realistic preset".into(),
        gain: 1.0,
        effects: ActuatorEffects::REALISTIC,
    });
    plants
}

/// What a run shows in its hold phase.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
struct HoldFigures {
    /// Setpoint minus the mean measured position over the last 2 s, mm.
    sse: f64,
    /// Peak-to-peak of the measured position over the last 2 s, mm.
    limit_cycle: f64,
    /// Largest excursion of the measured position beyond the setpoint, % of the step.
    overshoot: f64,
    /// Largest excursion of the true position beyond the setpoint, % of the step.
    true_overshoot: f64,
    /// Peak-to-peak of u over the last 2 s.
    u_peak_to_peak: f64,
    /// Whether u had stayed unchanged for [`FROZEN_SAMPLES`] samples after the step (frozen
    /// by the hold logic, or at its limit on a large step) when the measured position first
    /// passed the setpoint by more than the overshoot bound (false when it never did).
    passed_after_freeze: bool,
}

/// Samples of an unchanged u after which u counts as held (the law's own u, off its limits,
/// does not stay bit for bit the same).
const FROZEN_SAMPLES: usize = 5;

impl HoldFigures {
    fn meets_the_bounds(&self) -> bool {
        // The requirement's bounds; 1e-9 mm for the floating-point sum of quantized positions.
        self.sse.abs() <= 0.01 + 1e-9 && self.limit_cycle <= 0.02 + 1e-9 && self.overshoot <= 0.3
    }
}

fn peak_to_peak(v: &[f64]) -> f64 {
    v.iter().fold(f64::NEG_INFINITY, |m, &x| m.max(x))
        - v.iter().fold(f64::INFINITY, |m, &x| m.min(x))
}

/// A deterministic approximately normal sequence (sum of 12 uniforms), standard deviation 1.
struct Noise(Lcg);

impl Noise {
    fn next(&mut self) -> f64 {
        let mut sum = 0.0;
        for _ in 0..12 {
            sum += self.0.next_uniform();
        }
        sum - 6.0
    }
}

/// Holds `from` for 20 s, steps to `to` and runs 40 s; `noise` is the 1-sigma measurement
/// noise in mm.
fn run(config: &PfcConfig, plant: &FamilyPlant, from: f64, to: f64, noise: f64) -> HoldFigures {
    let mut actuator = plant.actuator();
    let mut pfc = PfcController::new(config).expect("valid configuration");
    let mut rng = Noise(Lcg(0x5eed));
    let (mut y, mut u) = (Vec::new(), Vec::new());
    let (mut beyond, mut true_beyond) = (0.0f64, 0.0f64);
    let direction = (to - from).signum();
    let (mut unchanged, mut frozen, mut passed_after_freeze) = (0, false, false);
    for k in 0..BEFORE_STEP + AFTER_STEP {
        let setpoint = if k < BEFORE_STEP { from } else { to };
        let measured = actuator.output() + noise * rng.next();
        let uk = pfc.update(setpoint, measured).expect("finite");
        if k >= BEFORE_STEP {
            unchanged = if u.last() == Some(&uk) {
                unchanged + 1
            } else {
                0
            };
            frozen |= unchanged >= FROZEN_SAMPLES;
            if 100.0 * beyond / (to - from).abs() <= 0.3
                && 100.0 * (actuator.output() - to) * direction / (to - from).abs() > 0.3
            {
                passed_after_freeze = frozen;
            }
            y.push(measured);
            u.push(uk);
            beyond = beyond.max((actuator.output() - to) * direction);
            true_beyond = true_beyond.max((actuator.true_position() - to) * direction);
        }
        actuator.advance(uk);
    }
    let tail = &y[y.len() - TAIL..];
    HoldFigures {
        sse: to - tail.iter().sum::<f64>() / TAIL as f64,
        limit_cycle: peak_to_peak(tail),
        overshoot: 100.0 * beyond / (to - from).abs(),
        true_overshoot: 100.0 * true_beyond / (to - from).abs(),
        u_peak_to_peak: peak_to_peak(&u[u.len() - TAIL..]),
        passed_after_freeze,
    }
}

fn config(alpha: f64, observer: ObserverKind, hold_band: f64) -> PfcConfig {
    PfcConfig {
        alpha,
        observer,
        offset_free: true,
        hold_band,
        ..PfcConfig::paper()
    }
}

/// Every run of one plant (alphas, observers, steps up and down) with one hold band.
fn runs(plant: &FamilyPlant, hold_band: f64) -> Vec<HoldFigures> {
    let mut out = Vec::new();
    for alpha in ALPHAS {
        for observer in OBSERVERS {
            for step in STEPS {
                for (from, to) in [(BASE, BASE + step), (BASE + step, BASE)] {
                    out.push(run(
                        &config(alpha, observer, hold_band),
                        plant,
                        from,
                        to,
                        0.0,
                    ));
                }
            }
        }
    }
    out
}

/// A plant's figures over its runs.
#[derive(Debug, Clone, Copy)]
struct Summary {
    worst_sse: f64,
    worst_limit_cycle: f64,
    worst_overshoot: f64,
    mean_abs_sse: f64,
    mean_limit_cycle: f64,
    /// Runs that meet all three bounds.
    met: usize,
}

fn summary(runs: &[HoldFigures]) -> Summary {
    let n = runs.len() as f64;
    let worst_sse = runs
        .iter()
        .map(|f| f.sse)
        .fold(0.0f64, |w, s| if s.abs() > w.abs() { s } else { w });
    Summary {
        worst_sse,
        worst_limit_cycle: runs.iter().map(|f| f.limit_cycle).fold(0.0, f64::max),
        worst_overshoot: runs.iter().map(|f| f.overshoot).fold(0.0, f64::max),
        mean_abs_sse: runs.iter().map(|f| f.sse.abs()).sum::<f64>() / n,
        mean_limit_cycle: runs.iter().map(|f| f.limit_cycle).sum::<f64>() / n,
        met: runs.iter().filter(|f| f.meets_the_bounds()).count(),
    }
}

/// The classes of plant the family table sums the runs meeting the bounds over.
const CLASSES: [&str; 5] = [
    "no friction, no play",
    "stick-slip, no play",
    "realistic preset",
    "play, no friction",
    "stick-slip and play",
];

/// The fewest runs per class of [`CLASSES`] that must meet all three bounds with the hold
/// logic (of 384, 384, 48, 384 and 384 runs): what the logic achieves now. A change may
/// raise these, never lower them.
const MINIMUM_MET: [usize; 5] = [340, 375, 48, 281, 291];

/// The index in [`CLASSES`] of a plant's class.
fn class_of(plant: &FamilyPlant) -> usize {
    if plant.name == "realistic preset" {
        2
    } else {
        match (plant.sticks(), plant.has_play()) {
            (false, false) => 0,
            (true, false) => 1,
            (false, true) => 3,
            (true, true) => 4,
        }
    }
}

/// The family table, before and after, and what the hold logic must do on it:
///
/// - on a plant without static friction or play (where only the hold at rest on the
///   setpoint's count acts), every run that met the bounds before meets them after;
/// - on every stick-slip plant without play, and on the realistic preset, more runs meet the
///   bounds and the mean limit cycle and the mean |Sse| are smaller than before;
/// - on those 9 plants (432 runs) the Sse and limit-cycle bounds hold on every run: the
///   pulses put the piston within a count of the setpoint. The overshoot bound is not
///   asserted run by run: it is missed on part of the 10 and 100 mm steps, where the law's
///   own approach carries the piston past before it first sticks (see `pfc_core::hold`,
///   "Limits"); on each of those plants at least five runs in six meet all three bounds.
///
/// - on every plant with static friction and play in the valve, more runs meet the bounds
///   than before (the pulses' play inverse, `core/src/hold/pulses.rs`, "Play").
///
/// - in each class, at least [`MINIMUM_MET`] runs meet all three bounds.
///
/// - on every plant, the worst |Sse| with the logic is at most the worst without it, or two
///   counts if that is more, and on a plant with play the worst limit cycle without it if
///   that is more (issue 6's law never rests there): no run ends further off than issue 6's
///   law leaves the piston.
///
/// On the plants with play but no friction the one-sided creep (`core/src/hold/creep.rs`, "Creep")
/// positions the piston; their runs are held to [`MINIMUM_MET`] only, as the law's own
/// limit cycle (30 % gain excess, two samples of delay) is not taken over. A breakdown per
/// class, step and direction prints which bounds the runs miss.
#[test]
fn the_hold_logic_on_the_hunting_family() {
    let per_plant = ALPHAS.len() * OBSERVERS.len() * STEPS.len() * 2;
    println!(
        "Worst and mean over alpha {ALPHAS:?}, both observers, steps {STEPS:?} mm up and down \
         ({per_plant} runs per plant); met = runs meeting Sse <= 0.01 mm, p-p <= 0.02 mm and \
         %OS <= 0.3"
    );
    println!(
        "{:<40} | before: Sse mm  p-p mm   %OS | mean|Sse| mean p-p | met | after: Sse mm  p-p mm   %OS | mean|Sse| mean p-p | met",
        "plant"
    );
    let (mut met_before, mut met_after) = (0, 0);
    let (mut sticky_runs, mut sse_pp_misses) = (0, 0);
    let mut failures = Vec::new();
    // Runs meeting the bounds per class of plant: [before, after, runs].
    let mut classes = [[0usize; 3]; 5];
    // After, per class, step and direction (up, down): [runs, all three met, Sse missed,
    // p-p missed, overshoot missed, overshoot missed first after u was frozen].
    let mut breakdown = [[[[0usize; 6]; 2]; STEPS.len()]; 5];
    for plant in family() {
        let before_runs = runs(&plant, 0.0);
        let after_runs = runs(&plant, BAND);
        let (b, a) = (summary(&before_runs), summary(&after_runs));
        met_before += b.met;
        met_after += a.met;
        for (i, f) in after_runs.iter().enumerate() {
            // `runs` orders the runs alpha, observer, step, direction.
            let cell = &mut breakdown[class_of(&plant)][(i / 2) % STEPS.len()][i % 2];
            cell[0] += 1;
            cell[1] += usize::from(f.meets_the_bounds());
            cell[2] += usize::from(f.sse.abs() > 0.01 + 1e-9);
            cell[3] += usize::from(f.limit_cycle > 0.02 + 1e-9);
            cell[4] += usize::from(f.overshoot > 0.3);
            cell[5] += usize::from(f.overshoot > 0.3 && f.passed_after_freeze);
        }
        if plant.sticks() && plant.has_play() && a.met <= b.met {
            failures.push(format!(
                "{}: with friction and play, {} runs within the bounds, {} before",
                plant.name, a.met, b.met
            ));
        }
        let class = &mut classes[class_of(&plant)];
        class[0] += b.met;
        class[1] += a.met;
        class[2] += after_runs.len();
        println!(
            "{:<40} | {:>13.4} {:>7.3} {:>5.0} | {:>9.4} {:>8.4} | {:>3} | {:>12.4} {:>7.3} {:>5.0} | {:>9.4} {:>8.4} | {:>3}",
            plant.name,
            b.worst_sse,
            b.worst_limit_cycle,
            b.worst_overshoot,
            b.mean_abs_sse,
            b.mean_limit_cycle,
            b.met,
            a.worst_sse,
            a.worst_limit_cycle,
            a.worst_overshoot,
            a.mean_abs_sse,
            a.mean_limit_cycle,
            a.met,
        );
        // No plant ends further off with the logic than issue 6's law leaves it: the worst
        // |Sse| after is at most the worst before, or two counts (a held piston rests within
        // a count of the setpoint, and its quantized measurement may read a count further).
        // With play, the law never comes to rest: its limit cycle spans the worst
        // peak-to-peak before, and a piston within that span of the setpoint is no further
        // off than the law's own cycle takes it.
        let cycle = if plant.has_play() {
            b.worst_limit_cycle
        } else {
            0.0
        };
        if a.worst_sse.abs() > b.worst_sse.abs().max(cycle).max(2.0 * COUNT) + 1e-9 {
            failures.push(format!(
                "{}: worst Sse {:.4} mm after, {:.4} mm before",
                plant.name, a.worst_sse, b.worst_sse
            ));
        }
        if !plant.sticks() && !plant.has_play() {
            let lost = before_runs
                .iter()
                .zip(&after_runs)
                .filter(|(b, a)| b.meets_the_bounds() && !a.meets_the_bounds())
                .count();
            if lost > 0 || a.met < b.met {
                failures.push(format!(
                    "{}: without friction or play, {lost} runs lost the bounds",
                    plant.name
                ));
            }
        }
        if plant.sticks() && !plant.has_play() {
            sticky_runs += after_runs.len();
            sse_pp_misses += after_runs
                .iter()
                .filter(|f| f.sse.abs() > 0.01 + 1e-9 || f.limit_cycle > 0.02 + 1e-9)
                .count();
        }
        if plant.sticks()
            && !plant.has_play()
            && !(a.met > b.met
                && a.mean_limit_cycle < b.mean_limit_cycle
                && a.mean_abs_sse < b.mean_abs_sse)
        {
            failures.push(format!("{}: not better: {b:?} -> {a:?}", plant.name));
        }
        if plant.sticks() && !plant.has_play() && a.met * 6 < after_runs.len() * 5 {
            failures.push(format!(
                "{}: only {} of {} runs within all three bounds",
                plant.name,
                a.met,
                after_runs.len()
            ));
        }
    }
    let total = per_plant * family().len();
    println!(
        "runs meeting the bounds: before {met_before} of {total}, after {met_after} of {total}"
    );
    for ((name, [before, after, n]), minimum) in CLASSES.iter().zip(classes).zip(MINIMUM_MET) {
        println!("{name:<32} before {before:>3} of {n}, after {after:>3} of {n}");
        if after < minimum {
            failures.push(format!(
                "{name}: {after} of {n} runs within all three bounds, at least {minimum} required"
            ));
        }
    }
    println!(
        "after, per class, step and direction: runs meeting all three bounds of the runs, \
         and runs missing Sse / p-p / %OS (of those, how many first passed the bound after u \
         had stayed unchanged {FROZEN_SAMPLES} samples: frozen, or at its limit)"
    );
    for (name, steps) in CLASSES.iter().zip(&breakdown) {
        for (step, directions) in STEPS.iter().zip(steps) {
            for (direction, c) in ["up", "down"].iter().zip(directions) {
                println!(
                    "{name:<32} {step:>5} mm {direction:<4} met {:>3} of {:>3} | Sse {:>3} p-p {:>3} %OS {:>3} (after u held {:>3})",
                    c[1], c[0], c[2], c[3], c[4], c[5]
                );
            }
        }
    }
    println!(
        "stick-slip plants without play and the realistic preset: Sse or p-p out of bounds \
         in {sse_pp_misses} of {sticky_runs} runs, all three bounds met in {}",
        classes[1][1] + classes[2][1]
    );
    assert_eq!(
        sse_pp_misses, 0,
        "Sse or p-p out of bounds in {sse_pp_misses} runs"
    );
    assert!(failures.is_empty(), "{failures:#?}");
}

/// The smallest move a breakaway can make, whatever the controller: from rest, u creeps up
/// (0.001 units per sample) until static friction gives; the controller is assumed to see
/// the first encoder count of motion at once and to brake with the full opposite input at
/// the same sample, which stops the piston as soon as it reaches the valve (the model's
/// piston sticks where its velocity reverses). What the piston travels meanwhile, after
/// the delay and the sample of the command, is the smallest step a causal controller can
/// place it by on that plant (smallest and largest over ten start positions across one
/// encoder count).
fn smallest_breakaway_step(plant: &FamilyPlant) -> (f64, f64) {
    let (mut least, mut most) = (f64::INFINITY, 0.0f64);
    for i in 0..10 {
        let start = 10.0 + COUNT * (f64::from(i) / 10.0 - 0.5);
        let mut actuator = plant.actuator();
        // The piston stuck at `start`, with the command that puts no net force on it
        // (through the dead band and with the play taken up) already on its way.
        let gain = ArxModel::PAPER_B.iter().sum::<f64>() * plant.gain
            / (1.0 + ArxModel::PAPER_A.iter().sum::<f64>());
        let mut u = start / gain + plant.effects.dead_band;
        let mut state = actuator.state();
        state.y_past = [start; 8];
        state.u_past = [start / gain; 8];
        state.delay_line = [u; 64];
        state.play_output = u;
        state.position = start;
        state.previous = start;
        state.stuck = true;
        actuator.restore(&state).expect("valid state");
        let rest = actuator.true_position();
        let seen = actuator.output();
        let mut braking = false;
        for _ in 0..20_000 {
            if !braking && actuator.output() != seen {
                braking = true;
            }
            if braking {
                u = -315.0;
            } else {
                u += 0.001;
            }
            let before = actuator.true_position();
            actuator.advance(u);
            if braking && actuator.true_position() == before {
                break;
            }
        }
        let step = (actuator.true_position() - rest).abs();
        least = least.min(step);
        most = most.max(step);
    }
    (least, most)
}

/// Why the hold logic pulses instead of braking a ramped breakaway: with two samples of
/// delay, even an ideal brake (at the first count of motion, full opposite input) lets a
/// breakaway reached by a slow ramp move the piston by more than one count (0.022 to
/// 0.065 mm on the family), while a planned one-sample pulse moves it by a few um whatever
/// the delay.
#[test]
fn a_breakaway_moves_the_piston_by_at_least_this_much() {
    println!("smallest step a breakaway can make with an ideal brake (mm, min and max over the start position in one count)");
    for plant in family().into_iter().filter(|p| p.sticks()) {
        let (least, most) = smallest_breakaway_step(&plant);
        println!("{:<40} {least:>8.4} {most:>8.4}", plant.name);
        assert!(least > 0.0 && most >= least, "{}", plant.name);
        if plant.effects.delay_samples == 2 {
            assert!(
                least > BAND,
                "{}: an ideal brake stops a breakaway within {least} mm",
                plant.name
            );
        }
    }
}

/// With 0.01 mm (1 sigma) measurement noise: Sse and u's peak-to-peak in the hold phase of
/// the plain paper law, issue 6's offset-free law and the hold logic, on the realistic
/// preset and a stick-slip plant, 10 -> 11 mm. The hold logic must freeze u (its
/// peak-to-peak 0, below the plain law's) in all 12 runs, as it does today, with the Sse
/// bound met wherever it does, and u must nowhere chatter more than with issue 6's law.
/// (Before the free hold through the noise, `core/src/hold/freeze.rs`, "Noise", the piston of the
/// realistic preset at alpha 0.99 with the full-order observer was never seen stuck through
/// the noise, and that run was issue 6's.)
#[test]
fn with_noise() {
    let plants = [
        FamilyPlant {
            name: "realistic preset".into(),
            gain: 1.0,
            effects: ActuatorEffects::REALISTIC,
        },
        FamilyPlant {
            name: "stick-slip 4/8".into(),
            gain: 1.0,
            effects: ActuatorEffects {
                coulomb_friction: 4.0,
                static_friction: 8.0,
                quantization: COUNT,
                ..ActuatorEffects::NONE
            },
        },
    ];
    println!("noise 0.01 mm (1 sigma), 10 -> 11 mm: Sse mm and u peak-to-peak over the last 2 s");
    println!("plant             alpha observer      | paper law Sse  u p-p | before Sse  u p-p | after Sse  u p-p");
    let (mut held, mut failures) = (0, Vec::new());
    for plant in &plants {
        for alpha in ALPHAS {
            for observer in OBSERVERS {
                let paper = PfcConfig {
                    alpha,
                    observer,
                    ..PfcConfig::paper()
                };
                let plain = run(&paper, plant, BASE, BASE + 1.0, 0.01);
                let before = run(&config(alpha, observer, 0.0), plant, BASE, BASE + 1.0, 0.01);
                let after = run(
                    &config(alpha, observer, BAND),
                    plant,
                    BASE,
                    BASE + 1.0,
                    0.01,
                );
                println!(
                    "{:<17} {alpha:.2}  {observer:<13?} | {:>8.4} {:>7.3} | {:>9.4} {:>6.3} | {:>8.4} {:>6.3}",
                    plant.name,
                    plain.sse,
                    plain.u_peak_to_peak,
                    before.sse,
                    before.u_peak_to_peak,
                    after.sse,
                    after.u_peak_to_peak
                );
                if after.u_peak_to_peak > before.u_peak_to_peak {
                    failures.push(format!(
                        "{} {alpha} {observer:?}: u chatters more than without the logic",
                        plant.name
                    ));
                }
                if after.u_peak_to_peak == 0.0 {
                    held += 1;
                    if after.sse.abs() > 0.01 + 1e-9 {
                        failures.push(format!("{} {alpha} {observer:?}: {after:?}", plant.name));
                    }
                }
            }
        }
    }
    println!("u frozen in {held} of 12 runs");
    assert!(failures.is_empty(), "{failures:#?}");
    assert!(held >= 12, "u frozen in only {held} of 12 runs");
}

/// The fewest of the 396 runs of [`with_noise_on_the_family`] that must meet the Sse bound
/// with the hold logic.
const NOISE_MINIMUM_SSE: usize = 313;
/// The fewest of those runs in which u's peak-to-peak with the hold logic must be at most the
/// plain paper law's.
const NOISE_MINIMUM_CALM: usize = 258;

/// With 0.01 mm (1 sigma) measurement noise on the whole family: steps of 1 and 0.1 mm up,
/// alpha 0.90, 0.95, 0.99, both observers (12 runs per plant); per plant, the runs within
/// the Sse bound for issue 6's law ("before") and with the hold logic ("after"), and the
/// runs where u's peak-to-peak in the hold phase is at most the plain paper law's. On every
/// plant without play, at least as many runs meet the Sse bound after as before; over the
/// family, at least [`NOISE_MINIMUM_SSE`] runs meet it after and u's peak-to-peak is at most
/// the plain law's in at least [`NOISE_MINIMUM_CALM`] (what the logic achieves now: a change
/// may raise these, never lower them).
#[test]
fn with_noise_on_the_family() {
    println!("noise 0.01 mm (1 sigma), steps 1 and 0.1 mm up, 12 runs per plant");
    println!(
        "{:<40} | Sse <= 0.01: before after | u p-p <= paper law's: before after",
        "plant"
    );
    let mut failures = Vec::new();
    let mut totals = [0usize; 4];
    for plant in family() {
        let mut counts = [0usize; 4];
        for alpha in ALPHAS {
            for observer in OBSERVERS {
                for step in [1.0, 0.1] {
                    let paper = PfcConfig {
                        alpha,
                        observer,
                        ..PfcConfig::paper()
                    };
                    let plain = run(&paper, &plant, BASE, BASE + step, 0.01);
                    let before = run(
                        &config(alpha, observer, 0.0),
                        &plant,
                        BASE,
                        BASE + step,
                        0.01,
                    );
                    let after = run(
                        &config(alpha, observer, BAND),
                        &plant,
                        BASE,
                        BASE + step,
                        0.01,
                    );
                    for (i, f) in [before, after].iter().enumerate() {
                        if f.sse.abs() <= 0.01 + 1e-9 {
                            counts[i] += 1;
                        }
                        if f.u_peak_to_peak <= plain.u_peak_to_peak {
                            counts[2 + i] += 1;
                        }
                    }
                }
            }
        }
        println!(
            "{:<40} | {:>18} {:>5} | {:>28} {:>5}",
            plant.name, counts[0], counts[1], counts[2], counts[3]
        );
        if !plant.has_play() && counts[1] < counts[0] {
            failures.push(format!("{}: {counts:?}", plant.name));
        }
        for (t, c) in totals.iter_mut().zip(counts) {
            *t += c;
        }
    }
    let runs = 12 * family().len();
    println!(
        "of {runs} runs: Sse within the bound before {}, after {}; u p-p at most the paper law's before {}, after {}",
        totals[0], totals[1], totals[2], totals[3]
    );
    if totals[1] < NOISE_MINIMUM_SSE {
        failures.push(format!(
            "Sse within the bound in {} of {runs} runs, at least {NOISE_MINIMUM_SSE} required",
            totals[1]
        ));
    }
    if totals[3] < NOISE_MINIMUM_CALM {
        failures.push(format!(
            "u p-p at most the paper law's in {} of {runs} runs, at least {NOISE_MINIMUM_CALM} required",
            totals[3]
        ));
    }
    assert!(failures.is_empty(), "{failures:#?}");
}

/// A refused update leaves the hold logic's state as it was, as every other part of the
/// controller's state.
#[test]
fn a_refused_update_changes_no_hold_state() {
    let mut pfc = PfcController::new(&config(0.95, ObserverKind::FullOrder, BAND)).expect("valid");
    let mut plant = FamilyPlant {
        name: "realistic".into(),
        gain: 1.0,
        effects: ActuatorEffects::REALISTIC,
    }
    .actuator();
    for k in 0..3000 {
        let u = pfc
            .update(if k < 1500 { 10.0 } else { 10.1 }, plant.output())
            .expect("finite");
        plant.advance(u);
    }
    let before = pfc.dynamic_state();
    assert!(
        pfc.update(1e308, -1e308).is_err(),
        "the overflow is refused"
    );
    assert!(pfc.update(f64::NAN, 10.0).is_err());
    assert_eq!(pfc.dynamic_state(), before);
}
