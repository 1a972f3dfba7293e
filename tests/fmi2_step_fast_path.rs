//! fmi2DoStep takes a fast path for a step of the size of the last step of its full path
//! (at most one sample period), reusing values that path computed. These tests drive two
//! instances through the same calls: one as a master drives it, the other sent to the full
//! path at every step (fmi2SetFMUstate of its own state before each step empties what the
//! fast path reuses). Every step must give the same status, the same messages, the same
//! communication point and the same outputs, bit for bit, through every way out of the fast
//! path: a step of another size, a communication point off the current time, a step over
//! several samples, a step shorter than a sample, a refused sample, invalid arguments,
//! fmi2Reset and fmi2SetFMUstate.
#![allow(unsafe_code)]

#[path = "support/mod.rs"]
mod support;

use fmi::fmi2::binding as fmi2;
use pneumatic_pfc::fmi2::exports::*;
use support::vr;

const OK: fmi2::fmi2Status = fmi2::fmi2Status_fmi2OK;
const WARNING: fmi2::fmi2Status = fmi2::fmi2Status_fmi2Warning;
const ERROR: fmi2::fmi2Status = fmi2::fmi2Status_fmi2Error;

#[path = "support/log_capture.rs"]
mod log_capture;

/// The messages logged on this thread since the last call, with their level.
fn take_log() -> Vec<(log::Level, String)> {
    log_capture::install_capture();
    log_capture::take_log()
}

use support::Running as Fmu;

/// Puts `f` back into its own current state: nothing changes but what the fast path of
/// fmi2DoStep reuses, which is emptied, so the next step takes the full path.
fn forget(f: &Fmu) {
    let s = f.snapshot();
    f.restore(s);
    f.free(s);
}

/// The pair: `fast` stepped as a master steps it, `full` sent to the full path at every
/// step.
struct Pair {
    fast: Fmu,
    full: Fmu,
}

impl Pair {
    fn new() -> Self {
        take_log();
        Pair {
            fast: Fmu::named("step", false),
            full: Fmu::named("step", false),
        }
    }

    fn inputs(&self, setpoint: f64, position: f64) {
        self.fast.inputs(setpoint, position);
        self.full.inputs(setpoint, position);
    }

    /// The current time, the same in both (bit for bit).
    fn time(&self) -> f64 {
        let t = self.fast.time();
        assert_eq!(
            t.to_bits(),
            self.full.time().to_bits(),
            "communication points"
        );
        t
    }

    /// fmi2DoStep(t, h) on both; the same status, messages, time and outputs. Returns the
    /// status.
    fn step_at(&self, t: f64, h: f64) -> fmi2::fmi2Status {
        take_log();
        forget(&self.full);
        let fast = unsafe { fmi2DoStep(self.fast.c, t, h, 1) };
        let fast_log = take_log();
        let full = unsafe { fmi2DoStep(self.full.c, t, h, 1) };
        let full_log = take_log();
        assert_eq!(fast, full, "status of fmi2DoStep({t:e}, {h:e})");
        assert_eq!(fast_log, full_log, "messages of fmi2DoStep({t:e}, {h:e})");
        self.time();
        assert_eq!(
            self.fast.outputs(),
            self.full.outputs(),
            "outputs after fmi2DoStep({t:e}, {h:e})"
        );
        fast
    }

    /// A step of `h` from the current time.
    fn step(&self, h: f64) -> fmi2::fmi2Status {
        self.step_at(self.time(), h)
    }

    /// `n` closed-loop steps of `h` against a crude first-order plant from `y`, with the
    /// communication points `t0 + k * h` a master computes (a few ulps off the time the
    /// FMU accumulates); every one accepted. Returns the last position.
    fn run(&self, n: usize, h: f64, mut y: f64) -> f64 {
        let t0 = self.time();
        for k in 0..n {
            self.inputs(100.0, y);
            let t = if k == 0 { t0 } else { t0 + k as f64 * h };
            assert_eq!(self.step_at(t, h), OK, "step {k} of {h}");
            let mut u = [0.0];
            let vu = [vr("u")];
            assert_eq!(
                unsafe { fmi2GetReal(self.fast.c, vu.as_ptr(), 1, u.as_mut_ptr()) },
                OK
            );
            y += 0.05 * u[0];
        }
        y
    }
}

#[test]
fn steps_of_one_sample_period_match_the_full_path() {
    let p = Pair::new();
    let y = p.run(300, 0.01, 0.0);
    // Communication points a little off the current time, within its tolerance.
    p.inputs(100.0, y);
    let t = p.time();
    assert_eq!(p.step_at(t + 1e-12, 0.01), OK);
    assert_eq!(p.step_at(p.time() - 1e-12, 0.01), OK);
    p.run(50, 0.01, y);
}

#[test]
fn steps_shorter_than_a_sample_and_of_other_sizes_match_the_full_path() {
    let p = Pair::new();
    let mut y = p.run(20, 0.01, 0.0);
    // Shorter than a sample: steps with no sample and steps with one, off the sample grid.
    y = p.run(25, 0.004, y);
    // Back to one sample period, now between the sample instants.
    y = p.run(20, 0.01, y);
    // Another size in every step.
    for (k, h) in [0.01, 0.007, 0.01, 0.003, 0.003, 0.01, 0.01 * (1.0 + 1e-15)]
        .into_iter()
        .enumerate()
    {
        p.inputs(100.0, y + k as f64);
        assert_eq!(p.step(h), OK, "step of {h}");
    }
    p.run(20, 0.01, y);
}

#[test]
fn a_step_over_several_samples_warns_once_then_the_fast_path_resumes() {
    let p = Pair::new();
    let y = p.run(10, 0.01, 0.0);
    p.inputs(100.0, y);
    assert_eq!(p.step(0.03), WARNING);
    assert_eq!(p.step(0.05), OK);
    let y = p.run(10, 0.01, y);
    assert_eq!(p.step(0.02), OK);
    p.run(10, 0.01, y);
}

#[test]
fn refused_steps_match_the_full_path_and_change_nothing() {
    let p = Pair::new();
    let y = p.run(10, 0.01, 0.0);
    let t = p.time();
    // Off the current time, and invalid arguments, after a step the fast path could repeat.
    for (t_step, h) in [
        (t + 1e-3, 0.01),
        (t - 1e-3, 0.01),
        (f64::NAN, 0.01),
        (f64::INFINITY, 0.01),
        (t, f64::NAN),
        (t, -0.01),
        (t, 0.0),
        (t, -0.0),
        (t, f64::INFINITY),
        (t, 1e300),
    ] {
        assert_eq!(p.step_at(t_step, h), ERROR, "fmi2DoStep({t_step:e}, {h:e})");
        assert_eq!(p.time().to_bits(), t.to_bits());
    }
    // A sample the controller refuses: the step is refused, then repeated with valid inputs.
    p.inputs(1e308, -1e308);
    assert_eq!(p.step(0.01), ERROR);
    assert_eq!(p.time().to_bits(), t.to_bits());
    let y = p.run(10, 0.01, y);
    // Steps of half a sample period: the first half of each sample period performs its
    // sample, which refuses the step; the second half performs none, so the same inputs do
    // not refuse it.
    let y = p.run(4, 0.005, y);
    p.inputs(1e308, -1e308);
    assert_eq!(p.step(0.005), ERROR);
    p.inputs(100.0, y);
    assert_eq!(p.step(0.005), OK);
    p.inputs(1e308, -1e308);
    assert_eq!(p.step(0.005), OK);
    p.run(10, 0.005, y);
}

#[test]
fn reset_and_restored_states_match_the_full_path() {
    let p = Pair::new();
    let y = p.run(20, 0.01, 0.0);
    let (fast_state, full_state) = (p.fast.snapshot(), p.full.snapshot());
    let y2 = p.run(20, 0.01, y);
    // Back to an earlier state: the next sample instants are those of that state.
    p.fast.restore(fast_state);
    p.full.restore(full_state);
    p.run(20, 0.01, y);
    p.fast.free(fast_state);
    p.full.free(full_state);
    // fmi2Reset, and a start time of 5 s.
    for f in [&p.fast, &p.full] {
        assert_eq!(unsafe { fmi2Reset(f.c) }, OK);
        unsafe {
            assert_eq!(fmi2SetupExperiment(f.c, 0, 0.0, 5.0, 0, 0.0), OK);
            assert_eq!(fmi2EnterInitializationMode(f.c), OK);
            assert_eq!(fmi2ExitInitializationMode(f.c), OK);
        }
    }
    assert_eq!(p.time(), 5.0);
    p.run(30, 0.01, y2);
}
