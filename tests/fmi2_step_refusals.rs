//! What fmi2DoStep says when it cannot do what the master asked for as asked, through the
//! FMU's C exports: a controller update the core refuses (inputs near 1e308) refuses the
//! step, with a message naming the inputs and their values, and changes nothing; the first
//! step longer than the sample period returns fmi2Warning once per instance and logs how
//! many updates it performed with held inputs; the wrong-GUID message is plain text.
#![allow(unsafe_code)]

#[path = "support/mod.rs"]
mod support;

use fmi::fmi2::binding as fmi2;
use pneumatic_pfc::fmi2::exports::*;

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

use support::Running as Fmu;

/// An initialised instance "refusals" with `logging_on`, its log read.
fn running(logging_on: bool) -> Fmu {
    take_log();
    Fmu::named("refusals", logging_on)
}

/// `steps` closed-loop samples of `f` against a crude first-order plant from position `y`;
/// returns u after each, as bits.
fn run(f: &Fmu, steps: usize, mut y: f64) -> Vec<u64> {
    (0..steps)
        .map(|_| {
            f.inputs(100.0, y);
            assert_eq!(f.step(0.01), OK);
            let u = f.u();
            y += 0.05 * u;
            u.to_bits()
        })
        .collect()
}

#[test]
fn huge_inputs_refuse_the_step_naming_them_and_change_nothing() {
    let f = running(false);
    run(&f, 30, 0.0);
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
    let recovered = run(&f, 200, 3.0);
    assert_eq!(unsafe { fmi2SetFMUstate(f.c, before) }, OK);
    assert_eq!(f.time(), t);
    assert_eq!(recovered, run(&f, 200, 3.0));
    let mut before = before;
    assert_eq!(unsafe { fmi2FreeFMUstate(f.c, &mut before) }, OK);
}

#[test]
fn the_first_step_longer_than_the_sample_period_warns_once_per_instance() {
    let f = running(true);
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
    let quiet = running(false);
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
