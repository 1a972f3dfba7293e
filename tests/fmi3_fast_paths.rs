//! fmi3SetFloat64, fmi3GetFloat64 and fmi3DoStep take a fast path for scalars (each
//! variable's FMI 3 value reference its FMI 2 one, `nValues` equal to their count, arrays
//! not NULL, the call legal in the FMI 3 state and not in a configuration mode), which hands
//! them to the FMI 2 instance's own fast accessors, and their full path otherwise. These tests
//! drive, through the FMU's C exports, every way out of those paths (the FMI 3 ones: a wrong
//! `nValues`, an array, `time`, another type, an unknown value reference, NULL and misaligned
//! arrays, an illegal state, a configuration mode; and the FMI 2 instance's: an output, a
//! non-finite value, a value reference given twice, a parameter, more values than its fast
//! path takes, logging on) and check the result: the same status and message as before the
//! fast paths, and a refused call changing nothing.
#![allow(unsafe_code)]

use fmi::fmi3::binding::{fmi3Instance, fmi3Status};
use fmi3_slave::state::Fmi3State;
use pneumatic_pfc::fmi2::fmi3_exports::*;
use pneumatic_pfc::fmi2::fmi3_variables::INSTANTIATION_TOKEN;
use pneumatic_pfc::fmi2::PfcModel;
use std::cell::RefCell;
use std::ffi::{c_char, c_void, CStr, CString};

const OK: fmi3Status = 0;
const ERROR: fmi3Status = 3;

// The value references of fmi3/modelDescription.xml.
const TIME: u32 = 0;
const SETPOINT: u32 = 1;
const POSITION: u32 = 2;
const U: u32 = 3;
const X_HAT: u32 = 5;
const ALPHA: u32 = 13;
const COINCIDENCE_HORIZON: u32 = 14;
const SAMPLE_PERIOD: u32 = 20;

thread_local! {
    static LOG: RefCell<Vec<(fmi3Status, String, String)>> = const { RefCell::new(Vec::new()) };
}

/// The FMU's logger: keeps every message of this thread with its status and category.
unsafe extern "C" fn log_message(
    _env: *mut c_void,
    status: fmi3Status,
    category: *const c_char,
    message: *const c_char,
) {
    // SAFETY: the FMU passes NUL-terminated strings.
    let (category, message) = unsafe {
        (
            CStr::from_ptr(category).to_string_lossy().into_owned(),
            CStr::from_ptr(message).to_string_lossy().into_owned(),
        )
    };
    LOG.with(|l| l.borrow_mut().push((status, category, message)));
}

/// The messages logged since the last call, with their status and category.
fn take_log() -> Vec<(fmi3Status, String, String)> {
    LOG.with(|l| std::mem::take(&mut *l.borrow_mut()))
}

/// The messages logged since the last call.
fn messages() -> Vec<String> {
    take_log().into_iter().map(|(_, _, m)| m).collect()
}

/// The error messages logged since the last call.
fn errors() -> Vec<String> {
    take_log()
        .into_iter()
        .filter(|(status, _, _)| *status == ERROR)
        .map(|(_, _, m)| m)
        .collect()
}

struct Fmu {
    i: fmi3Instance,
}

impl Fmu {
    /// Instantiated with `logging_on`, without event mode.
    fn instantiated(logging_on: bool) -> Self {
        let name = CString::new("fast").unwrap();
        let token = CString::new(INSTANTIATION_TOKEN).unwrap();
        // SAFETY: valid strings and a valid logger.
        let i = unsafe {
            fmi3InstantiateCoSimulation(
                name.as_ptr(),
                token.as_ptr(),
                std::ptr::null(),
                false,
                logging_on,
                false,
                false,
                std::ptr::null(),
                0,
                std::ptr::null_mut(),
                Some(log_message),
                None,
            )
        };
        assert!(!i.is_null());
        take_log();
        Fmu { i }
    }

    /// Instantiated with `logging_on` and initialised at t = 0 (in StepMode).
    fn stepping(logging_on: bool) -> Self {
        let f = Self::instantiated(logging_on);
        // SAFETY: a live instance.
        unsafe {
            assert_eq!(
                fmi3EnterInitializationMode(f.i, false, 0.0, 0.0, false, 0.0),
                OK
            );
            assert_eq!(fmi3ExitInitializationMode(f.i), OK);
        }
        take_log();
        f
    }

    fn set(&self, vrs: &[u32], values: &[f64]) -> fmi3Status {
        // SAFETY: a live instance, arrays of their lengths.
        unsafe {
            fmi3SetFloat64(
                self.i,
                vrs.as_ptr(),
                vrs.len(),
                values.as_ptr(),
                values.len(),
            )
        }
    }

    /// fmi3GetFloat64 of `vrs` with `n` values: the status and the values (NaN where
    /// nothing was written).
    fn get_n(&self, vrs: &[u32], n: usize) -> (fmi3Status, Vec<f64>) {
        let mut out = vec![f64::NAN; n];
        // SAFETY: a live instance, arrays of their lengths.
        let s = unsafe { fmi3GetFloat64(self.i, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), n) };
        (s, out)
    }

    fn get(&self, vrs: &[u32]) -> Vec<f64> {
        let (s, out) = self.get_n(vrs, vrs.len());
        assert_eq!(s, OK, "fmi3GetFloat64 of {vrs:?}");
        out
    }

    fn inputs(&self) -> Vec<u64> {
        self.get(&[SETPOINT, POSITION])
            .iter()
            .map(|v| v.to_bits())
            .collect()
    }

    /// fmi3DoStep from `t` by `h` with the out-arguments given (NULL where `None`): the
    /// status and `lastSuccessfulTime`.
    fn step_with(&self, t: f64, h: f64, last: Option<&mut f64>) -> fmi3Status {
        let (mut event, mut stop, mut early) = (true, true, true);
        let last = last.map_or(std::ptr::null_mut(), |l| l as *mut f64);
        // SAFETY: a live instance, pointers to locals (or NULL).
        let s = unsafe { fmi3DoStep(self.i, t, h, true, &mut event, &mut stop, &mut early, last) };
        if s == OK {
            assert!(!event && !stop && !early, "flags written on a step");
        }
        s
    }

    /// The FMI 3 state, set from outside as a master cannot (this FMU refuses
    /// fmi3EnterConfigurationMode, having no structural parameters).
    fn force_state(&self, state: Fmi3State) {
        fmi3_slave::handle::handle_mut::<PfcModel>(self.i)
            .expect("a live instance")
            .set_state(state);
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        // SAFETY: a live instance, freed once.
        unsafe { fmi3FreeInstance(self.i) };
    }
}

#[test]
fn inputs_set_and_read_back_on_the_fast_path() {
    let f = Fmu::stepping(false);
    assert_eq!(f.set(&[SETPOINT, POSITION], &[12.5, -3.25]), OK);
    assert_eq!(f.get(&[SETPOINT, POSITION]), [12.5, -3.25]);
    assert_eq!(f.set(&[POSITION], &[7.0]), OK);
    assert_eq!(f.get(&[POSITION, SETPOINT, POSITION]), [7.0, 12.5, 7.0]);
    assert!(errors().is_empty());
    // A value reference given twice: the last value stands.
    assert_eq!(f.set(&[SETPOINT, SETPOINT], &[1.0, 2.0]), OK);
    assert_eq!(f.get(&[SETPOINT]), [2.0]);
    // More values than the FMI 2 instance's fast path takes at once: the same rule.
    let vrs = [SETPOINT, POSITION, SETPOINT, POSITION, SETPOINT];
    assert_eq!(f.set(&vrs, &[1.0, 2.0, 3.0, 4.0, 5.0]), OK);
    assert_eq!(f.get(&[SETPOINT, POSITION]), [5.0, 4.0]);
    // Zero values: nothing to do, and NULL arrays are fine then.
    // SAFETY: a live instance; nothing is read or written.
    unsafe {
        assert_eq!(
            fmi3SetFloat64(f.i, std::ptr::null(), 0, std::ptr::null(), 0),
            OK
        );
        assert_eq!(
            fmi3GetFloat64(f.i, std::ptr::null(), 0, std::ptr::null_mut(), 0),
            OK
        );
    }
    // A step with these inputs, and the output read after it.
    let mut last = f64::NAN;
    assert_eq!(f.step_with(0.0, 0.01, Some(&mut last)), OK);
    assert_eq!(last, 0.01);
    let u = f.get(&[U])[0];
    assert!(u.is_finite());
    assert!(errors().is_empty());
}

#[test]
fn arrays_time_and_another_type_take_the_full_path() {
    let f = Fmu::stepping(false);
    assert_eq!(f.set(&[SETPOINT, POSITION], &[10.0, 1.0]), OK);
    assert_eq!(f.step_with(0.0, 0.01, Some(&mut 0.0)), OK);
    // An array: its value reference is its first element's, with nValues = its length.
    let (s, x_hat) = f.get_n(&[X_HAT], 8);
    assert_eq!(s, OK);
    assert!(x_hat.iter().all(|v| v.is_finite()), "{x_hat:?}");
    // `time` among scalars, read from the instance's communication point.
    assert_eq!(f.get(&[SETPOINT, TIME, TIME]), [10.0, 0.01, 0.01]);
    // With nValues = 1, the array's value reference is not its first element.
    let (s, out) = f.get_n(&[X_HAT], 1);
    assert_eq!(s, ERROR);
    assert!(out[0].is_nan(), "nothing written");
    assert_eq!(
        errors(),
        ["fmi3GetFloat64: nValues = 1, but the 1 value references have 8 values"]
    );
    // `time` cannot be set; nothing else of the call is written.
    let before = f.inputs();
    assert_eq!(f.set(&[SETPOINT, TIME], &[3.0, 1.0]), ERROR);
    assert_eq!(
        errors(),
        ["fmi3SetFloat64: time (independent) cannot be set"]
    );
    assert_eq!(f.inputs(), before);
    // An Int32 read or written with the Float64 accessors.
    let (s, out) = f.get_n(&[U, COINCIDENCE_HORIZON], 2);
    assert_eq!(s, ERROR);
    assert!(out.iter().all(|v| v.is_nan()), "nothing written");
    assert_eq!(
        errors(),
        ["fmi3GetFloat64: value reference 14 (coincidence_horizon) is of type Int32, not accessible with this function"]
    );
    assert_eq!(f.set(&[SETPOINT, COINCIDENCE_HORIZON], &[3.0, 4.0]), ERROR);
    assert_eq!(
        errors(),
        ["fmi3SetFloat64: value reference 14 (coincidence_horizon) is of type Int32, not accessible with this function"]
    );
    assert_eq!(f.inputs(), before);
    // The value reference that is not its FMI 2 one first of two, and last of three.
    let (s, out) = f.get_n(&[X_HAT, SETPOINT], 2);
    assert_eq!(s, ERROR);
    assert!(out.iter().all(|v| v.is_nan()), "nothing written");
    assert_eq!(
        errors(),
        ["fmi3GetFloat64: nValues = 2, but the 2 value references have 9 values"]
    );
    assert_eq!(f.set(&[TIME, SETPOINT], &[1.0, 3.0]), ERROR);
    assert_eq!(
        errors(),
        ["fmi3SetFloat64: time (independent) cannot be set"]
    );
    assert_eq!(f.set(&[SETPOINT, POSITION, TIME], &[3.0, 4.0, 1.0]), ERROR);
    assert_eq!(
        errors(),
        ["fmi3SetFloat64: time (independent) cannot be set"]
    );
    assert_eq!(f.inputs(), before);
    let (s, out) = f.get_n(&[SETPOINT, POSITION, X_HAT], 3);
    assert_eq!(s, ERROR);
    assert!(out.iter().all(|v| v.is_nan()), "nothing written");
    assert_eq!(
        errors(),
        ["fmi3GetFloat64: nValues = 3, but the 3 value references have 10 values"]
    );
    // An unknown value reference after a valid input.
    assert_eq!(f.set(&[SETPOINT, 1_000_000], &[5.0, 6.0]), ERROR);
    assert_eq!(
        errors(),
        ["fmi3SetFloat64: unknown value reference 1000000"]
    );
    assert_eq!(f.inputs(), before);
    let (s, _) = f.get_n(&[1_000_000], 1);
    assert_eq!(s, ERROR);
    assert_eq!(
        errors(),
        ["fmi3GetFloat64: unknown value reference 1000000"]
    );
}

#[test]
fn a_wrong_n_values_is_refused_and_changes_nothing() {
    let f = Fmu::stepping(false);
    assert_eq!(f.set(&[SETPOINT, POSITION], &[10.0, 20.0]), OK);
    let before = f.inputs();
    let values = [1.0, 2.0, 3.0];
    // Two value references (the fast path's test of the count), and one (tested apart
    // from the number of value references, before the fast path, in both functions).
    for (vrs, counts) in [
        (&[SETPOINT, POSITION][..], [0, 1, 3]),
        (&[SETPOINT], [0, 2, 3]),
    ] {
        let nvr = vrs.len();
        for n in counts {
            // SAFETY: a live instance; `values` has 3 elements, at least `n`.
            let s = unsafe { fmi3SetFloat64(f.i, vrs.as_ptr(), nvr, values.as_ptr(), n) };
            assert_eq!(s, ERROR, "nvr = {nvr}, nValues = {n}");
            assert_eq!(
                errors(),
                [format!(
                    "fmi3SetFloat64: nValues = {n}, but the {nvr} value references have {nvr} values"
                )]
            );
            assert_eq!(f.inputs(), before);
            let (s, out) = f.get_n(vrs, n);
            assert_eq!(s, ERROR, "nvr = {nvr}, nValues = {n}");
            assert!(out.iter().all(|v| v.is_nan()), "nothing written");
            assert_eq!(
                errors(),
                [format!(
                    "fmi3GetFloat64: nValues = {n}, but the {nvr} value references have {nvr} values"
                )]
            );
        }
    }
}

#[test]
fn a_refused_value_after_accepted_ones_changes_nothing() {
    let f = Fmu::stepping(false);
    assert_eq!(f.set(&[SETPOINT, POSITION], &[10.0, 20.0]), OK);
    let before = f.inputs();
    // Valid inputs stored by the FMI 2 instance's fast path, then an output it does not
    // take: the inputs are put back and the full path refuses the call with its message.
    assert_eq!(f.set(&[SETPOINT, POSITION, U], &[1.0, 2.0, 3.0]), ERROR);
    assert_eq!(errors(), ["fmi3SetFloat64: u (output) cannot be set"]);
    assert_eq!(f.inputs(), before);
    // The same with a non-finite value, and with a value reference given twice before it.
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        assert_eq!(
            f.set(&[SETPOINT, SETPOINT, POSITION], &[1.0, 2.0, bad]),
            ERROR
        );
        assert_eq!(
            errors(),
            [format!(
                "fmi3SetFloat64: position = {bad} refused: the value must be finite"
            )]
        );
        assert_eq!(f.inputs(), before);
    }
}

#[test]
fn parameters_and_logging_take_the_full_path() {
    let f = Fmu::stepping(false);
    // A tunable parameter with the inputs while stepping: retuned on the full path.
    assert_eq!(f.set(&[SETPOINT, ALPHA], &[50.0, 0.5]), OK);
    assert_eq!(f.get(&[ALPHA, SETPOINT]), [0.5, 50.0]);
    // A value the parameter's range refuses: the call changes nothing.
    assert_eq!(f.set(&[SETPOINT, ALPHA], &[60.0, 2.0]), ERROR);
    let errors_now = errors();
    assert_eq!(errors_now.len(), 1, "{errors_now:?}");
    assert!(
        errors_now[0].starts_with("fmi3SetFloat64: alpha = "),
        "{errors_now:?}"
    );
    assert_eq!(f.get(&[ALPHA, SETPOINT]), [0.5, 50.0]);
    // A fixed parameter while stepping is refused; a read of it is answered.
    assert_eq!(f.set(&[POSITION, SAMPLE_PERIOD], &[1.0, 0.02]), ERROR);
    assert_eq!(
        errors(),
        ["fmi3SetFloat64: sample_period is a fixed parameter and cannot be set after initialization"]
    );
    assert_eq!(f.get(&[SAMPLE_PERIOD]), [0.01]);
    drop(f);

    // With logging on, every call is logged in logCalls under its FMI 3 name, before its
    // refusal if any.
    let f = Fmu::stepping(true);
    assert_eq!(f.set(&[SETPOINT], &[1.0]), OK);
    assert_eq!(f.get(&[SETPOINT]), [1.0]);
    assert_eq!(f.step_with(0.0, 0.01, Some(&mut 0.0)), OK);
    let log = take_log();
    assert_eq!(
        log.iter().map(|(_, m, _)| m.as_str()).collect::<Vec<_>>(),
        ["logCalls"; 3]
    );
    assert_eq!(
        log.into_iter().map(|(_, _, m)| m).collect::<Vec<_>>(),
        ["fmi3SetFloat64", "fmi3GetFloat64", "fmi3DoStep"]
    );
    assert_eq!(f.set(&[U], &[1.0]), ERROR);
    assert_eq!(
        messages(),
        ["fmi3SetFloat64", "fmi3SetFloat64: u (output) cannot be set"]
    );
    // Logging turned off again: the calls are not logged.
    // SAFETY: a live instance, no categories.
    assert_eq!(
        unsafe { fmi3SetDebugLogging(f.i, false, 0, std::ptr::null()) },
        OK
    );
    take_log();
    assert_eq!(f.set(&[SETPOINT], &[2.0]), OK);
    assert_eq!(f.get(&[SETPOINT]), [2.0]);
    assert!(take_log().is_empty());
}

#[test]
fn null_and_misaligned_arrays_are_refused_as_before() {
    let f = Fmu::stepping(false);
    assert_eq!(f.set(&[SETPOINT, POSITION], &[1.0, 2.0]), OK);
    let before = f.inputs();
    let vrs = [SETPOINT, POSITION];
    let values = [3.0, 4.0];
    let mut out = [f64::NAN; 2];
    // SAFETY: a live instance; NULL arrays are not dereferenced.
    unsafe {
        assert_eq!(
            fmi3SetFloat64(f.i, vrs.as_ptr(), 2, std::ptr::null(), 2),
            ERROR
        );
        assert_eq!(
            fmi3SetFloat64(f.i, std::ptr::null(), 2, values.as_ptr(), 2),
            ERROR
        );
        assert_eq!(
            fmi3GetFloat64(f.i, vrs.as_ptr(), 2, std::ptr::null_mut(), 2),
            ERROR
        );
        assert_eq!(
            fmi3GetFloat64(f.i, std::ptr::null(), 2, out.as_mut_ptr(), 2),
            ERROR
        );
    }
    assert_eq!(
        errors(),
        [
            "fmi3SetFloat64: argument valueReferences or values is NULL",
            "fmi3SetFloat64: argument valueReferences or values is NULL",
            "fmi3GetFloat64: argument valueReferences or values is NULL",
            "fmi3GetFloat64: argument valueReferences or values is NULL",
        ]
    );
    assert!(out.iter().all(|v| v.is_nan()), "nothing written");
    assert_eq!(f.inputs(), before);
    // A misaligned value array is refused as NULL is (and nothing is read through it).
    let bytes = [0u8; 24];
    let misaligned = bytes.as_ptr().wrapping_add(1).cast::<f64>();
    let misaligned = if misaligned.is_aligned() {
        bytes.as_ptr().wrapping_add(2).cast::<f64>()
    } else {
        misaligned
    };
    // SAFETY: a live instance; the misaligned array is refused before any read.
    let s = unsafe { fmi3SetFloat64(f.i, vrs.as_ptr(), 2, misaligned, 2) };
    assert_eq!(s, ERROR);
    assert_eq!(
        errors(),
        ["fmi3SetFloat64: argument valueReferences or values is NULL"]
    );
    assert_eq!(f.inputs(), before);
    // NULL arrays with nValues != 0 but no value references: nValues is checked after
    // the arrays.
    // SAFETY: a live instance; NULL arrays of no value references.
    let s = unsafe { fmi3GetFloat64(f.i, std::ptr::null(), 0, out.as_mut_ptr(), 1) };
    assert_eq!(s, ERROR);
    assert_eq!(
        errors(),
        ["fmi3GetFloat64: nValues = 1, but the 0 value references have 0 values"]
    );
    // NULL instance.
    // SAFETY: NULL is refused before anything is read.
    let s = unsafe { fmi3SetFloat64(std::ptr::null_mut(), vrs.as_ptr(), 2, values.as_ptr(), 2) };
    assert_eq!(s, ERROR);
    assert!(take_log().is_empty());
}

#[test]
fn illegal_states_and_configuration_modes_are_refused_before_the_arguments() {
    // Instantiated: reading is illegal (and reported before the NULL array), setting is
    // legal.
    let f = Fmu::instantiated(false);
    let (s, out) = f.get_n(&[SETPOINT], 1);
    assert_eq!(s, ERROR);
    assert!(out[0].is_nan());
    // SAFETY: a live instance; the NULL array is not dereferenced.
    let s = unsafe { fmi3GetFloat64(f.i, &SETPOINT, 1, std::ptr::null_mut(), 1) };
    assert_eq!(s, ERROR);
    assert_eq!(
        errors(),
        [
            "fmi3GetFloat64: illegal call sequence: not allowed in state Instantiated",
            "fmi3GetFloat64: illegal call sequence: not allowed in state Instantiated",
        ]
    );
    assert_eq!(f.set(&[SETPOINT], &[4.0]), OK);
    assert_eq!(f.step_with(0.0, 0.01, Some(&mut 0.0)), ERROR);
    assert_eq!(
        errors(),
        ["fmi3DoStep: illegal call sequence: not allowed in state Instantiated"]
    );
    drop(f);

    // After fmi3Terminate, setting and stepping are illegal, reading is legal.
    let f = Fmu::stepping(false);
    assert_eq!(f.set(&[SETPOINT, POSITION], &[1.0, 2.0]), OK);
    // SAFETY: a live instance.
    assert_eq!(unsafe { fmi3Terminate(f.i) }, OK);
    // SAFETY: a live instance; the NULL array is not dereferenced.
    let s = unsafe { fmi3SetFloat64(f.i, [SETPOINT].as_ptr(), 1, std::ptr::null(), 1) };
    assert_eq!(s, ERROR);
    assert_eq!(f.set(&[SETPOINT], &[9.0]), ERROR);
    assert_eq!(f.step_with(0.0, 0.01, Some(&mut 0.0)), ERROR);
    assert_eq!(
        errors(),
        [
            "fmi3SetFloat64: illegal call sequence: not allowed in state Terminated",
            "fmi3SetFloat64: illegal call sequence: not allowed in state Terminated",
            "fmi3DoStep: illegal call sequence: not allowed in state Terminated",
        ]
    );
    assert_eq!(f.get(&[SETPOINT, POSITION]), [1.0, 2.0]);
    drop(f);

    // In a configuration mode only structural parameters are accessible, and this FMU has
    // none: scalars are refused there even though the FMI 2 instance would take them.
    for state in [Fmi3State::ReconfigurationMode, Fmi3State::ConfigurationMode] {
        let f = Fmu::stepping(false);
        assert_eq!(f.set(&[SETPOINT, POSITION], &[1.0, 2.0]), OK);
        f.force_state(state);
        let name = format!("{state:?}");
        let (s, out) = f.get_n(&[U], 1);
        assert_eq!(s, ERROR);
        assert!(out[0].is_nan());
        assert_eq!(f.set(&[SETPOINT], &[5.0]), ERROR);
        assert_eq!(
            errors(),
            [
                format!("fmi3GetFloat64: only structural parameters are accessible in {name}, and this FMU has none"),
                format!("fmi3SetFloat64: only structural parameters are accessible in {name}, and this FMU has none"),
            ]
        );
        f.force_state(Fmi3State::StepMode);
        assert_eq!(f.get(&[SETPOINT, POSITION]), [1.0, 2.0]);
    }
}

#[test]
fn do_step_refusals_and_out_arguments() {
    let f = Fmu::stepping(false);
    assert_eq!(f.set(&[SETPOINT, POSITION], &[10.0, 0.0]), OK);
    // A NULL out-argument: refused before stepping.
    assert_eq!(f.step_with(0.0, 0.01, None), ERROR);
    assert_eq!(errors(), ["fmi3DoStep: an output argument is NULL"]);
    let (mut event, mut stop, mut early, mut last) = (true, true, true, f64::NAN);
    for nulls in 0..3 {
        let p = |i: usize, b: &mut bool| {
            if i == nulls {
                std::ptr::null_mut()
            } else {
                b as *mut bool
            }
        };
        // SAFETY: a live instance, pointers to locals or NULL.
        let s = unsafe {
            fmi3DoStep(
                f.i,
                0.0,
                0.01,
                true,
                p(0, &mut event),
                p(1, &mut stop),
                p(2, &mut early),
                &mut last,
            )
        };
        assert_eq!(s, ERROR);
        assert_eq!(errors(), ["fmi3DoStep: an output argument is NULL"]);
    }
    assert!(last.is_nan(), "nothing written");
    assert!(event && stop && early, "no flag written");
    assert_eq!(f.get(&[TIME]), [0.0], "no step taken");
    // A step the FMI 2 instance refuses: the flags are written all the same.
    let (mut event, mut stop, mut early, mut last) = (true, true, true, f64::NAN);
    // SAFETY: a live instance, pointers to locals.
    let s = unsafe {
        fmi3DoStep(
            f.i, 0.5, 0.01, true, &mut event, &mut stop, &mut early, &mut last,
        )
    };
    assert_eq!(s, ERROR);
    assert!(!event && !stop && !early, "flags written on a refused step");
    assert_eq!(last, 0.0);
    assert_eq!(errors().len(), 1);
    // Refused steps write the flags and lastSuccessfulTime (the unchanged time).
    let mut last = f64::NAN;
    assert_eq!(f.step_with(0.5, 0.01, Some(&mut last)), ERROR);
    assert_eq!(last, 0.0);
    let e = errors();
    assert_eq!(e.len(), 1, "{e:?}");
    assert!(e[0].starts_with("fmi3DoStep: "), "{e:?}");
    assert_eq!(f.step_with(0.0, f64::NAN, Some(&mut last)), ERROR);
    assert_eq!(last, 0.0);
    assert_eq!(errors().len(), 1);
    // A step, then the next one from the new communication point.
    assert_eq!(f.step_with(0.0, 0.01, Some(&mut last)), OK);
    assert_eq!(last, 0.01);
    assert_eq!(f.step_with(0.01, 0.01, Some(&mut last)), OK);
    assert_eq!(last, 0.02);
    assert!(errors().is_empty());
}

/// A step that fmi3DoStep's fast path hands to the full path because the FMI 2 instance's
/// fast step declines it (another step size, a step from another time, a step of no
/// sample, a NaN size) gives the same status, the same error, the same out-arguments and
/// the same outputs as on an instance whose calls all take the full path (logCalls on).
#[test]
fn steps_the_fmi2_fast_step_declines_take_the_full_path() {
    let fast = Fmu::stepping(false);
    let full = Fmu::stepping(true);
    // (t, h) of each step: the first of a size fills the FMI 2 instance's step cache, the
    // ones after it take the fast path.
    let steps = [
        (0.0, 0.01),
        (0.01, 0.01),
        (0.02, 0.01),
        (0.5, 0.01),
        (0.03, 0.005),
        (0.035, 0.005),
        (0.04, 0.002),
        (0.042, 0.002),
        (0.044, f64::NAN),
        (0.044, 0.01),
        (0.054, 0.01),
        (0.063, 0.01),
        (0.064, 0.01),
    ];
    let mut statuses = Vec::new();
    for (k, &(t, h)) in steps.iter().enumerate() {
        let setpoint = 10.0 + k as f64;
        let run = |f: &Fmu| {
            assert_eq!(
                f.set(&[SETPOINT, POSITION], &[setpoint, 0.1 * k as f64]),
                OK
            );
            take_log();
            let (mut event, mut stop, mut early, mut last) = (true, true, true, f64::NAN);
            // SAFETY: a live instance, pointers to locals.
            let s = unsafe {
                fmi3DoStep(
                    f.i, t, h, true, &mut event, &mut stop, &mut early, &mut last,
                )
            };
            let e = errors();
            let outputs: Vec<u64> = f.get(&[TIME, U]).iter().map(|v| v.to_bits()).collect();
            take_log();
            (s, e, [event, stop, early], last.to_bits(), outputs)
        };
        let on_fast = run(&fast);
        let on_full = run(&full);
        assert_eq!(on_fast, on_full, "step {k} from {t} by {h}");
        assert_eq!(on_fast.2, [false; 3], "step {k}: flags written");
        statuses.push(on_fast.0);
    }
    // Refused steps (from 0.5, of NaN, from 0.063) and taken ones, the last at 0.074 s.
    assert_eq!(
        statuses,
        [OK, OK, OK, ERROR, OK, OK, OK, OK, ERROR, OK, OK, ERROR, OK]
    );
    assert_eq!(fast.get(&[TIME]), [0.074]);
}

/// fmi3DoStep's fast path takes a step only with every pointer argument non-NULL and
/// `lastSuccessfulTime` aligned; a misaligned `lastSuccessfulTime` (a step that leaves it
/// unwritten) and a NULL or misaligned instance go to the full path, with the same status,
/// errors, out-arguments and outputs as on an instance whose calls all take the full path.
#[test]
fn misaligned_and_null_pointers_of_do_step_take_the_full_path() {
    let fast = Fmu::stepping(false);
    let full = Fmu::stepping(true);
    // Room for an f64 at a misaligned address (one past an aligned one).
    let mut room = [0u64; 2];
    for (k, &t) in [0.0, 0.01, 0.02, 0.03].iter().enumerate() {
        let run = |f: &Fmu, room: &mut [u64; 2]| {
            assert_eq!(f.set(&[SETPOINT, POSITION], &[10.0 + k as f64, 0.0]), OK);
            take_log();
            *room = [u64::MAX; 2];
            let misaligned = room.as_mut_ptr().cast::<u8>().wrapping_add(1).cast::<f64>();
            assert!(!misaligned.is_aligned());
            let (mut event, mut stop, mut early) = (true, true, true);
            // SAFETY: a live instance, pointers to locals; the misaligned one is never
            // written.
            let s = unsafe {
                fmi3DoStep(
                    f.i, t, 0.01, true, &mut event, &mut stop, &mut early, misaligned,
                )
            };
            let e = errors();
            let outputs: Vec<u64> = f.get(&[TIME, U]).iter().map(|v| v.to_bits()).collect();
            take_log();
            (s, e, [event, stop, early], *room, outputs)
        };
        let on_fast = run(&fast, &mut room);
        let on_full = run(&full, &mut room);
        assert_eq!(on_fast, on_full, "step {k} from {t}");
        assert_eq!(on_fast.0, OK, "step {k}: taken");
        assert_eq!(on_fast.2, [false; 3], "step {k}: flags written");
        assert_eq!(
            on_fast.3,
            [u64::MAX; 2],
            "step {k}: lastSuccessfulTime not written"
        );
        assert!(on_fast.1.is_empty(), "{:?}", on_fast.1);
    }
    assert_eq!(fast.get(&[TIME]), [0.04]);
    // A NULL and a misaligned instance: refused (no instance to log to), nothing written.
    let handle = fast
        .i
        .cast::<u8>()
        .wrapping_add(1)
        .cast::<std::ffi::c_void>();
    for instance in [std::ptr::null_mut(), handle] {
        let (mut event, mut stop, mut early, mut last) = (true, true, true, f64::NAN);
        // SAFETY: NULL and a misaligned pointer are refused before anything is read.
        let s = unsafe {
            fmi3DoStep(
                instance, 0.04, 0.01, true, &mut event, &mut stop, &mut early, &mut last,
            )
        };
        assert_eq!(s, ERROR);
        assert!(event && stop && early && last.is_nan(), "nothing written");
    }
    assert_eq!(fast.get(&[TIME]), [0.04]);
    assert!(errors().is_empty());
}

/// fmi3SetFloat64's fast path leaves the test of [`Fmi3Table::is_direct`] to the FMI 2
/// instance's own fast path when every value reference that path stores is a direct
/// Float64 (`Handle::inputs_direct`): so it is for this model (its inputs setpoint and
/// position), and a value reference that is not direct (`time`, an array, a parameter) is
/// one that path declines.
#[test]
fn the_fmi2_fast_path_stores_direct_inputs_only() {
    use fmi3_slave::{Fmi3Table, Type};
    type Table = <PfcModel as fmi3_slave::Fmi3Model>::Fmi3Table;
    let f = Fmu::stepping(false);
    let handle = fmi3_slave::handle::handle_mut::<PfcModel>(f.i).expect("a live instance");
    let stored: Vec<u32> = handle.instance().fast_real_input_vrs().collect();
    assert_eq!(stored, [SETPOINT, POSITION]);
    assert!(stored.iter().all(|&vr| Table::is_direct(vr, Type::Float64)));
    assert!(handle.inputs_direct);
    for vr in [TIME, X_HAT, ALPHA, SAMPLE_PERIOD] {
        assert!(!stored.contains(&vr), "{vr}");
    }
    // Those value references, set alone, still take the full path and are refused or set
    // by it as before.
    let before = f.inputs();
    assert_eq!(f.set(&[X_HAT], &[1.0]), ERROR);
    assert_eq!(
        errors(),
        ["fmi3SetFloat64: nValues = 1, but the 1 value references have 8 values"]
    );
    assert_eq!(f.set(&[TIME], &[1.0]), ERROR);
    assert_eq!(
        errors(),
        ["fmi3SetFloat64: time (independent) cannot be set"]
    );
    assert_eq!(f.inputs(), before);
}

/// The FMI 3 fast paths test only the FMI 2 instance's bit of their call, which
/// `Handle::set_state` makes cover the FMI 3 state: in every FMI 3 state, with `logCalls`
/// off and on, each bit is open exactly when the FMI 3 call is legal there outside the
/// configuration modes, the FMI 2 call is legal in the FMI 2 instance's state, and
/// `logCalls` is off (and, for fmi3SetFloat64, `Handle::inputs_direct` holds). (The FMI 2 instance stays in stepComplete here: the FMI 3 state is
/// forced.)
#[test]
fn the_fmi2_bits_cover_the_fmi3_state() {
    use fmi2_slave::state::{allowed as fmi2_allowed, Call as Fmi2Call};
    use fmi3_slave::state::{allowed_outside_configuration, Call};
    let calls = [
        (Call::GetValues, Fmi2Call::GetReal),
        (Call::SetValues, Fmi2Call::SetReal),
        (Call::DoStep, Fmi2Call::DoStep),
    ];
    for logging_on in [false, true] {
        let f = Fmu::stepping(logging_on);
        if logging_on {
            let category = CString::new("logCalls").unwrap();
            let categories = [category.as_ptr()];
            // SAFETY: a live instance, one category.
            assert_eq!(
                unsafe { fmi3SetDebugLogging(f.i, true, 1, categories.as_ptr()) },
                OK
            );
        }
        let mut open_somewhere = [false; 3];
        // Every state, then step mode again: the bits open once more after Fatal.
        for state in Fmi3State::ALL.into_iter().chain([Fmi3State::StepMode]) {
            f.force_state(state);
            let handle = fmi3_slave::handle::handle_mut::<PfcModel>(f.i).expect("live");
            let phase = handle.instance().fmu_state().phase;
            for (k, &(call3, call2)) in calls.iter().enumerate() {
                let open = handle.instance().fast_path_open_for(call2);
                let expected = allowed_outside_configuration(call3, state)
                    && fmi2_allowed(call2, phase)
                    && !logging_on
                    && (call3 != Call::SetValues || handle.inputs_direct);
                assert_eq!(
                    open, expected,
                    "{call3:?} in {state:?}, logging {logging_on}"
                );
                open_somewhere[k] |= open;
            }
        }
        // Not a test of nothing: without logCalls each fast path is open in some state.
        assert_eq!(open_somewhere, [!logging_on; 3]);
        take_log();
    }
}
