//! fmi2SetReal and fmi2GetReal take a fast path for Real inputs and outputs when the call
//! is legal and `logCalls` is off, and their full path otherwise. These tests drive, through
//! the FMU's C exports, every way out of the fast path (an output, a non-finite value, a
//! value reference given twice, a parameter, more values than the fast path takes, logging
//! on, NULL and misaligned arrays) and check that the result is the full path's: the same
//! status, the same message, and a refused set changing nothing.
#![allow(unsafe_code)]

#[path = "support/mod.rs"]
mod support;

use fmi::fmi2::binding as fmi2;
use pneumatic_pfc::fmi2::exports::*;
use support::vr;

const OK: fmi2::fmi2Status = fmi2::fmi2Status_fmi2OK;
const ERROR: fmi2::fmi2Status = fmi2::fmi2Status_fmi2Error;

#[path = "support/log_capture.rs"]
mod log_capture;

/// The messages logged since the last call, with their level.
fn take_log() -> Vec<(log::Level, String)> {
    log_capture::install_capture();
    log_capture::take_log()
}

/// The error messages logged since the last call.
fn errors() -> Vec<String> {
    take_log()
        .into_iter()
        .filter(|(level, _)| *level == log::Level::Error)
        .map(|(_, m)| m)
        .collect()
}

use support::Running;

/// An initialised instance "fast" with `logging_on`, read by value-reference names.
struct Fmu {
    running: Running,
}

impl Fmu {
    /// Instantiated with `logging_on`, set up at t = 0 and initialised; the log read.
    fn running(logging_on: bool) -> Self {
        take_log();
        let running = Running::named("fast", logging_on);
        take_log();
        Fmu { running }
    }

    fn set(&self, names: &[&str], values: &[f64]) -> fmi2::fmi2Status {
        let vrs: Vec<u32> = names.iter().map(|n| vr(n)).collect();
        assert_eq!(vrs.len(), values.len());
        unsafe { fmi2SetReal(self.running.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
    }

    fn get(&self, names: &[&str]) -> Vec<f64> {
        let vrs: Vec<u32> = names.iter().map(|n| vr(n)).collect();
        let mut out = vec![f64::NAN; vrs.len()];
        let s = unsafe { fmi2GetReal(self.running.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        assert_eq!(s, OK, "fmi2GetReal of {names:?}");
        out
    }

    fn inputs(&self) -> Vec<u64> {
        self.get(&["setpoint", "position"])
            .iter()
            .map(|v| v.to_bits())
            .collect()
    }
}

#[test]
fn inputs_set_and_read_back_on_the_fast_path() {
    let f = Fmu::running(false);
    assert_eq!(f.set(&["setpoint", "position"], &[12.5, -3.25]), OK);
    assert_eq!(f.get(&["setpoint", "position"]), [12.5, -3.25]);
    assert_eq!(f.set(&["position"], &[7.0]), OK);
    assert_eq!(
        f.get(&["position", "setpoint", "position"]),
        [7.0, 12.5, 7.0]
    );
    assert!(errors().is_empty());
    // A value reference given twice: the last value stands, as on the full path.
    assert_eq!(f.set(&["setpoint", "setpoint"], &[1.0, 2.0]), OK);
    assert_eq!(f.get(&["setpoint"]), [2.0]);
    // More values than the fast path takes at once: the full path, same rule.
    let names = ["setpoint", "position", "setpoint", "position", "setpoint"];
    assert_eq!(f.set(&names, &[1.0, 2.0, 3.0, 4.0, 5.0]), OK);
    assert_eq!(f.get(&["setpoint", "position"]), [5.0, 4.0]);
    // Zero values: nothing to do, and NULL arrays are fine then.
    let s = unsafe { fmi2SetReal(f.running.c, std::ptr::null(), 0, std::ptr::null()) };
    assert_eq!(s, OK);
    let s = unsafe { fmi2GetReal(f.running.c, std::ptr::null(), 0, std::ptr::null_mut()) };
    assert_eq!(s, OK);
    assert!(errors().is_empty());
}

#[test]
fn a_refused_value_after_accepted_ones_changes_nothing() {
    let f = Fmu::running(false);
    assert_eq!(f.set(&["setpoint", "position"], &[10.0, 20.0]), OK);
    let before = f.inputs();
    // Valid inputs checked by the fast path, then an output it does not take: nothing is
    // stored and the full path refuses the call with its message.
    assert_eq!(
        f.set(&["setpoint", "position", "u"], &[1.0, 2.0, 3.0]),
        ERROR
    );
    assert_eq!(errors(), ["fmi2SetReal: u (output) cannot be set"]);
    assert_eq!(f.inputs(), before);
    // The same with a non-finite value, and with a value reference given twice before it.
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        assert_eq!(
            f.set(&["setpoint", "setpoint", "position"], &[1.0, 2.0, bad]),
            ERROR
        );
        assert_eq!(
            errors(),
            [format!(
                "fmi2SetReal: position = {bad} refused: the value must be finite"
            )]
        );
        assert_eq!(f.inputs(), before);
    }
    // One and two values (the fast path's own cases): a non-finite value or an output in
    // each place is refused by the full path, with nothing stored.
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let message = |name: &str| {
            [format!(
                "fmi2SetReal: {name} = {bad} refused: the value must be finite"
            )]
        };
        assert_eq!(f.set(&["position"], &[bad]), ERROR);
        assert_eq!(errors(), message("position"));
        assert_eq!(f.set(&["setpoint", "position"], &[bad, 2.0]), ERROR);
        assert_eq!(errors(), message("setpoint"));
        assert_eq!(f.set(&["setpoint", "position"], &[1.0, bad]), ERROR);
        assert_eq!(errors(), message("position"));
        assert_eq!(f.inputs(), before);
    }
    assert_eq!(f.set(&["u"], &[1.0]), ERROR);
    assert_eq!(errors(), ["fmi2SetReal: u (output) cannot be set"]);
    assert_eq!(f.set(&["u", "position"], &[1.0, 2.0]), ERROR);
    assert_eq!(errors(), ["fmi2SetReal: u (output) cannot be set"]);
    assert_eq!(f.set(&["setpoint", "u"], &[1.0, 2.0]), ERROR);
    assert_eq!(errors(), ["fmi2SetReal: u (output) cannot be set"]);
    assert_eq!(f.inputs(), before);
    // A value reference given twice in two values: the last value stays.
    assert_eq!(f.set(&["position", "position"], &[7.0, 8.0]), OK);
    assert_eq!(f.get(&["setpoint", "position"]), [10.0, 8.0]);
    assert_eq!(f.set(&["position"], &[20.0]), OK);
    assert_eq!(f.inputs(), before);
    // An unknown value reference after a valid input.
    let vrs = [vr("setpoint"), 1_000_000];
    let values = [5.0, 6.0];
    let s = unsafe { fmi2SetReal(f.running.c, vrs.as_ptr(), 2, values.as_ptr()) };
    assert_eq!(s, ERROR);
    assert_eq!(errors(), ["fmi2SetReal: unknown value reference 1000000"]);
    assert_eq!(f.inputs(), before);
}

#[test]
fn parameters_outputs_and_logging_take_the_full_path() {
    let f = Fmu::running(false);
    // A tunable parameter with the inputs while stepping: retuned on the full path.
    assert_eq!(f.set(&["setpoint", "alpha"], &[50.0, 0.5]), OK);
    assert_eq!(f.get(&["alpha", "setpoint"]), [0.5, 50.0]);
    // A value the parameter's range refuses: the call changes nothing.
    assert_eq!(f.set(&["setpoint", "alpha"], &[60.0, 2.0]), ERROR);
    let errors = errors();
    assert_eq!(errors.len(), 1, "{errors:?}");
    assert!(errors[0].starts_with("fmi2SetReal: alpha = "), "{errors:?}");
    assert_eq!(f.get(&["alpha", "setpoint"]), [0.5, 50.0]);
    // A fixed parameter while stepping is refused; a Real read of it is answered.
    assert_eq!(f.set(&["position", "sample_period"], &[1.0, 0.02]), ERROR);
    assert_eq!(f.get(&["sample_period"]), [0.01]);
    // Reading an Integer with fmi2GetReal is refused with the type in the message.
    let (n1, mut out) = (vr("coincidence_horizon_used"), f64::NAN);
    assert_eq!(unsafe { fmi2GetReal(f.running.c, &n1, 1, &mut out) }, ERROR);
    assert!(out.is_nan(), "nothing written");
    take_log();

    // With logging on, every call is logged in logCalls, before its refusal if any.
    let f = Fmu::running(true);
    assert_eq!(f.set(&["setpoint"], &[1.0]), OK);
    assert_eq!(f.get(&["setpoint"]), [1.0]);
    let log: Vec<String> = take_log().into_iter().map(|(_, m)| m).collect();
    assert_eq!(log, ["fmi2SetReal", "fmi2GetReal"]);
    assert_eq!(f.set(&["u"], &[1.0]), ERROR);
    let log: Vec<String> = take_log().into_iter().map(|(_, m)| m).collect();
    assert_eq!(
        log,
        ["fmi2SetReal", "fmi2SetReal: u (output) cannot be set"]
    );
}

#[test]
fn null_and_misaligned_arrays_and_illegal_calls_are_refused_as_before() {
    let f = Fmu::running(false);
    let vrs = [vr("setpoint"), vr("position")];
    let values = [1.0, 2.0];
    let s = unsafe { fmi2SetReal(f.running.c, vrs.as_ptr(), 2, std::ptr::null()) };
    assert_eq!(s, ERROR);
    assert_eq!(errors(), ["fmi2SetReal: argument vr or value is NULL"]);
    let s = unsafe { fmi2GetReal(f.running.c, std::ptr::null(), 2, [0.0; 2].as_mut_ptr()) };
    assert_eq!(s, ERROR);
    assert_eq!(errors(), ["fmi2GetReal: argument vr or value is NULL"]);
    // A misaligned value array is refused as NULL is (and nothing is read through it).
    let bytes = [0u8; 24];
    let misaligned = bytes.as_ptr().wrapping_add(1).cast::<f64>();
    let misaligned = if misaligned.is_aligned() {
        bytes.as_ptr().wrapping_add(2).cast::<f64>()
    } else {
        misaligned
    };
    let s = unsafe { fmi2SetReal(f.running.c, vrs.as_ptr(), 2, misaligned) };
    assert_eq!(s, ERROR);
    assert_eq!(errors(), ["fmi2SetReal: argument vr or value is NULL"]);
    assert_eq!(f.set(&["setpoint", "position"], &values), OK);
    // After fmi2Terminate, fmi2SetReal is illegal (and reported as such before its
    // arguments); fmi2GetReal is still legal.
    assert_eq!(unsafe { fmi2Terminate(f.running.c) }, OK);
    let s = unsafe { fmi2SetReal(f.running.c, vrs.as_ptr(), 2, std::ptr::null()) };
    assert_eq!(s, ERROR);
    assert_eq!(
        errors(),
        ["fmi2SetReal: illegal call sequence: not allowed in state terminated"]
    );
    assert_eq!(f.get(&["setpoint", "position"]), values);
    // NULL instance.
    let s = unsafe { fmi2SetReal(std::ptr::null_mut(), vrs.as_ptr(), 2, values.as_ptr()) };
    assert_eq!(s, ERROR);
}

/// The fast paths follow the log categories and the state as they change on a running
/// instance: with `logCalls` switched on by fmi2SetDebugLogging, fmi2SetReal, fmi2GetReal
/// (of one value and of several) and fmi2DoStep are logged, so they take their full paths;
/// switched off, none is. After fmi2Reset (logging as instantiated, so on) the state's rules
/// hold again: fmi2SetReal is legal and logged, fmi2GetReal and fmi2DoStep are refused.
#[test]
fn logging_and_state_changes_open_and_close_the_fast_paths() {
    let f = Fmu::running(true);
    let set_logging = |on: bool, categories: &[&std::ffi::CStr]| {
        let ptrs: Vec<fmi2::fmi2String> = categories.iter().map(|c| c.as_ptr()).collect();
        let s = unsafe { fmi2SetDebugLogging(f.running.c, on.into(), ptrs.len(), ptrs.as_ptr()) };
        assert_eq!(s, OK);
        take_log();
    };
    let (h, mut t) = (0.01, 0.0);
    let mut cycle = |expected: &[&str]| {
        assert_eq!(f.set(&["setpoint", "position"], &[5.0, 1.0]), OK);
        assert_eq!(f.get(&["position"]), [1.0]);
        assert_eq!(f.get(&["setpoint", "position"]), [5.0, 1.0]);
        assert_eq!(unsafe { fmi2DoStep(f.running.c, t, h, 1) }, OK);
        t += h;
        let log: Vec<String> = take_log().into_iter().map(|(_, m)| m).collect();
        assert_eq!(log, expected);
    };
    set_logging(false, &[]);
    cycle(&[]);
    set_logging(true, &[c"logCalls"]);
    cycle(&["fmi2SetReal", "fmi2GetReal", "fmi2GetReal", "fmi2DoStep"]);
    set_logging(false, &[c"logCalls"]);
    cycle(&[]);
    assert_eq!(unsafe { fmi2Reset(f.running.c) }, OK);
    take_log();
    assert_eq!(f.set(&["setpoint"], &[2.0]), OK);
    let (vu, mut u) = (vr("u"), f64::NAN);
    assert_eq!(unsafe { fmi2GetReal(f.running.c, &vu, 1, &mut u) }, ERROR);
    assert!(u.is_nan(), "nothing written");
    assert_eq!(unsafe { fmi2DoStep(f.running.c, 0.0, h, 1) }, ERROR);
    let log: Vec<String> = take_log().into_iter().map(|(_, m)| m).collect();
    assert_eq!(
        log,
        [
            "fmi2SetReal",
            "fmi2GetReal",
            "fmi2GetReal: illegal call sequence: not allowed in state instantiated",
            "fmi2DoStep",
            "fmi2DoStep: illegal call sequence: not allowed in state instantiated",
        ]
    );
}
