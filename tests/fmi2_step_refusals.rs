//! What fmi2DoStep says when it cannot do what the master asked for as asked, through the
//! FMU's C exports: a controller update the core refuses (inputs near 1e308) refuses the
//! step, with a message naming the inputs and their values, and changes nothing; the first
//! step longer than the sample period returns fmi2Warning once per instance and logs how
//! many updates it performed with held inputs; the wrong-GUID message is plain text.
#![allow(unsafe_code)]

#[path = "support/mod.rs"]
mod support;

use fmi::fmi2::binding::{self as fmi2, fmi2Component, fmi2FMUstate};
use pneumatic_pfc::fmi2::exports::*;
use support::{vr, OUTPUTS};

const OK: fmi2::fmi2Status = fmi2::fmi2Status_fmi2OK;
const WARNING: fmi2::fmi2Status = fmi2::fmi2Status_fmi2Warning;
const ERROR: fmi2::fmi2Status = fmi2::fmi2Status_fmi2Error;

#[path = "support/log_capture.rs"]
mod log_capture;

/// The messages logged since the last call, with their level.
fn take_log() -> Vec<(log::Level, String)> {
    log_capture::install_capture();
    log_capture::take_log()
}

struct Fmu {
    c: fmi2Component,
    _callbacks: Box<fmi2::fmi2CallbackFunctions>,
}

impl Fmu {
    /// Instantiated with `logging_on`, set up at t = 0 and initialised.
    fn running(logging_on: bool) -> Self {
        take_log();
        let callbacks = support::callbacks();
        let guid = std::ffi::CString::new(pneumatic_pfc::fmi2::variables::GUID).unwrap();
        let c = unsafe {
            fmi2Instantiate(
                c"refusals".as_ptr(),
                fmi2::fmi2Type_fmi2CoSimulation,
                guid.as_ptr(),
                std::ptr::null(),
                &*callbacks,
                0,
                i32::from(logging_on),
            )
        };
        assert!(!c.is_null());
        let f = Fmu {
            c,
            _callbacks: callbacks,
        };
        f.init();
        f
    }

    fn init(&self) {
        assert_eq!(
            unsafe { fmi2SetupExperiment(self.c, 0, 0.0, 0.0, 0, 0.0) },
            OK
        );
        assert_eq!(unsafe { fmi2EnterInitializationMode(self.c) }, OK);
        assert_eq!(unsafe { fmi2ExitInitializationMode(self.c) }, OK);
    }

    fn inputs(&self, setpoint: f64, position: f64) {
        let vrs = [vr("setpoint"), vr("position")];
        let v = [setpoint, position];
        assert_eq!(
            unsafe { fmi2SetReal(self.c, vrs.as_ptr(), 2, v.as_ptr()) },
            OK
        );
    }

    fn time(&self) -> f64 {
        let mut t = f64::NAN;
        let s = unsafe {
            fmi2GetRealStatus(self.c, fmi2::fmi2StatusKind_fmi2LastSuccessfulTime, &mut t)
        };
        assert_eq!(s, OK);
        t
    }

    fn step(&self, h: f64) -> fmi2::fmi2Status {
        unsafe { fmi2DoStep(self.c, self.time(), h, 1) }
    }

    /// Every output, as bits.
    fn outputs(&self) -> Vec<u64> {
        let mut v = [0.0; OUTPUTS.len()];
        let s = unsafe { fmi2GetReal(self.c, OUTPUTS.as_ptr(), OUTPUTS.len(), v.as_mut_ptr()) };
        assert_eq!(s, OK);
        v.iter().map(|x| x.to_bits()).collect()
    }

    fn u(&self) -> f64 {
        let (vu, mut u) = (vr("u"), f64::NAN);
        assert_eq!(unsafe { fmi2GetReal(self.c, &vu, 1, &mut u) }, OK);
        u
    }

    fn snapshot(&self) -> fmi2FMUstate {
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(unsafe { fmi2GetFMUstate(self.c, &mut s) }, OK);
        s
    }

    /// `steps` closed-loop samples against a crude first-order plant from position `y`;
    /// returns u after each, as bits.
    fn run(&self, steps: usize, mut y: f64) -> Vec<u64> {
        (0..steps)
            .map(|_| {
                self.inputs(100.0, y);
                assert_eq!(self.step(0.01), OK);
                let u = self.u();
                y += 0.05 * u;
                u.to_bits()
            })
            .collect()
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.c) };
    }
}

#[test]
fn huge_inputs_refuse_the_step_naming_them_and_change_nothing() {
    let f = Fmu::running(false);
    f.run(30, 0.0);
    let before = f.snapshot();
    let (t, outputs) = (f.time(), f.outputs());
    take_log();
    f.inputs(1e308, -1e308);
    assert_eq!(f.step(0.01), ERROR);
    let log = take_log();
    assert_eq!(log.len(), 1, "{log:?}");
    let (level, message) = &log[0];
    assert_eq!(*level, log::Level::Error);
    assert!(message.starts_with("fmi2DoStep: "), "{message}");
    for part in [
        "setpoint = 1e308 mm",
        "position = -1e308 mm",
        "changed nothing",
    ] {
        assert!(message.contains(part), "{message:?} lacks {part:?}");
    }
    assert_eq!(f.time(), t, "the communication point stays");
    assert_eq!(f.outputs(), outputs, "the outputs stay");
    // A step of several samples is refused as a whole.
    assert_eq!(f.step(0.05), ERROR);
    assert_eq!((f.time(), f.outputs()), (t, outputs));

    // Recovery: with sane inputs the instance continues exactly as it does from the state
    // before the huge inputs were set (the FMU state taken then), from the same time.
    let recovered = f.run(200, 3.0);
    assert_eq!(unsafe { fmi2SetFMUstate(f.c, before) }, OK);
    assert_eq!(f.time(), t);
    assert_eq!(recovered, f.run(200, 3.0));
    let mut before = before;
    assert_eq!(unsafe { fmi2FreeFMUstate(f.c, &mut before) }, OK);
}

#[test]
fn the_first_step_longer_than_the_sample_period_warns_once_per_instance() {
    let f = Fmu::running(true);
    f.inputs(100.0, 0.0);
    assert_eq!(f.step(0.01), OK, "h = Ts");
    assert_eq!(f.step(0.005), OK, "h < Ts");
    assert_eq!(f.step(0.005), OK);
    take_log();
    assert_eq!(f.step(0.03), WARNING, "h = 3 Ts");
    let warnings: Vec<_> = take_log()
        .into_iter()
        .filter(|(level, _)| *level == log::Level::Warn)
        .map(|(_, m)| m)
        .collect();
    assert_eq!(warnings.len(), 1, "{warnings:?}");
    for part in [
        "fmi2DoStep: ",
        "communicationStepSize = 0.03 s",
        "sample_period = 0.01 s",
        "performed 3 updates with the inputs held",
        "step at most sample_period",
    ] {
        assert!(
            warnings[0].contains(part),
            "{:?} lacks {part:?}",
            warnings[0]
        );
    }
    assert_eq!(f.step(0.03), OK, "once per instance");
    assert_eq!(f.step(0.02), OK);
    assert!(!take_log().iter().any(|(l, _)| *l == log::Level::Warn));
    // fmi2Reset gives a fresh instance, which warns again.
    assert_eq!(unsafe { fmi2Reset(f.c) }, OK);
    f.init();
    assert_eq!(f.step(0.02), WARNING);
    // The status does not depend on logging: without loggingOn nothing is logged, but the
    // master still learns it from fmi2Warning.
    let quiet = Fmu::running(false);
    take_log();
    assert_eq!(quiet.step(0.02), WARNING);
    assert!(take_log().is_empty());
}

#[test]
fn the_wrong_guid_message_is_plain_text() {
    take_log();
    let callbacks = support::callbacks();
    let c = unsafe {
        fmi2Instantiate(
            c"guid".as_ptr(),
            fmi2::fmi2Type_fmi2CoSimulation,
            c"{00000000-0000-0000-0000-000000000000}".as_ptr(),
            std::ptr::null(),
            &*callbacks,
            0,
            0,
        )
    };
    assert!(c.is_null());
    let log = take_log();
    let expected = format!(
        "fmuGUID \"{{00000000-0000-0000-0000-000000000000}}\" does not match this FMU's {}",
        pneumatic_pfc::fmi2::variables::GUID
    );
    assert!(
        log.iter().any(|(_, m)| m.contains(&expected)),
        "{log:?} lacks {expected}"
    );
    assert!(!log.iter().any(|(_, m)| m.contains("Some(")), "{log:?}");
}
