//! The panic boundary, with panics forced inside the exports by the test-only feature
//! `fault-injection` (`fmi2_slave::fault`): a panic in an fmi2* export returns fmi2Fatal
//! (NULL from fmi2Instantiate, nothing from fmi2FreeInstance), the process lives on, the
//! instance then refuses everything but fmi2FreeInstance, which frees it, and other
//! instances are untouched. The same for the C API: PFC_ERROR_PANIC, the controller
//! poisoned, others fine.
//!
//! `cargo test --features fault-injection --test reliability_panic` (`make reliability`
//! builds it in a target directory of its own, so the feature never reaches the packaged
//! library); without the feature this file is empty.
#![cfg(feature = "fault-injection")]

mod support;
use support::quiet_deliberate_panics;

use fmi::fmi2::binding::{self as fmi2, fmi2Component, fmi2FMUstate};
use fmi2_slave::fault;
use pneumatic_pfc::capi::*;
use pneumatic_pfc::fmi2::exports::*;

const OK: fmi2::fmi2Status = fmi2::fmi2Status_fmi2OK;
const ERROR: fmi2::fmi2Status = fmi2::fmi2Status_fmi2Error;
const FATAL: fmi2::fmi2Status = fmi2::fmi2Status_fmi2Fatal;

fn cycle(c: fmi2Component, k: usize) -> f64 {
    let vrs = [1u32, 2];
    let values = [100.0, k as f64 * 0.5];
    assert_eq!(
        unsafe { fmi2SetReal(c, vrs.as_ptr(), 2, values.as_ptr()) },
        OK
    );
    assert_eq!(unsafe { fmi2DoStep(c, k as f64 * 0.01, 0.01, 1) }, OK);
    let mut u = f64::NAN;
    assert_eq!(unsafe { fmi2GetReal(c, &3, 1, &mut u) }, OK);
    u
}

/// Every function with valid arguments on an instance in the fatal state: all refused.
fn everything_is_refused(c: fmi2Component, state: fmi2FMUstate) {
    let vr = [1u32];
    let mut real = [0.0];
    let mut integer = [0];
    let mut boolean = [0];
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    let mut size = 0usize;
    let mut bytes = [0u8; 4096];
    let mut t = 0.0;
    let statuses = [
        ("fmi2SetDebugLogging", unsafe {
            fmi2SetDebugLogging(c, 1, 0, std::ptr::null())
        }),
        ("fmi2SetupExperiment", unsafe {
            fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0)
        }),
        ("fmi2EnterInitializationMode", unsafe {
            fmi2EnterInitializationMode(c)
        }),
        ("fmi2ExitInitializationMode", unsafe {
            fmi2ExitInitializationMode(c)
        }),
        ("fmi2GetReal", unsafe {
            fmi2GetReal(c, vr.as_ptr(), 1, real.as_mut_ptr())
        }),
        ("fmi2GetInteger", unsafe {
            fmi2GetInteger(c, [14].as_ptr(), 1, integer.as_mut_ptr())
        }),
        ("fmi2GetBoolean", unsafe {
            fmi2GetBoolean(c, [37].as_ptr(), 1, boolean.as_mut_ptr())
        }),
        ("fmi2SetReal", unsafe {
            fmi2SetReal(c, vr.as_ptr(), 1, [1.0].as_ptr())
        }),
        ("fmi2SetInteger", unsafe {
            fmi2SetInteger(c, [14].as_ptr(), 1, [8].as_ptr())
        }),
        ("fmi2SetBoolean", unsafe {
            fmi2SetBoolean(c, [37].as_ptr(), 1, [0].as_ptr())
        }),
        ("fmi2GetFMUstate", unsafe { fmi2GetFMUstate(c, &mut s) }),
        ("fmi2SetFMUstate", unsafe { fmi2SetFMUstate(c, state) }),
        ("fmi2SerializedFMUstateSize", unsafe {
            fmi2SerializedFMUstateSize(c, state, &mut size)
        }),
        ("fmi2SerializeFMUstate", unsafe {
            fmi2SerializeFMUstate(c, state, bytes.as_mut_ptr().cast(), bytes.len())
        }),
        ("fmi2DeSerializeFMUstate", unsafe {
            fmi2DeSerializeFMUstate(c, bytes.as_ptr().cast(), 100, &mut s)
        }),
        ("fmi2DoStep", unsafe { fmi2DoStep(c, 0.0, 0.01, 1) }),
        ("fmi2GetRealStatus", unsafe {
            fmi2GetRealStatus(c, fmi2::fmi2StatusKind_fmi2LastSuccessfulTime, &mut t)
        }),
        ("fmi2Terminate", unsafe { fmi2Terminate(c) }),
        ("fmi2Reset", unsafe { fmi2Reset(c) }),
    ];
    for (name, status) in statuses {
        assert_eq!(status, ERROR, "{name} after the panic");
    }
    assert!(s.is_null(), "no new FMU state");
    let mut state = state;
    assert_eq!(unsafe { fmi2FreeFMUstate(c, &mut state) }, ERROR);
}

#[test]
fn a_panic_inside_an_export_gives_fmi2fatal_and_leaves_only_fmi2freeinstance() {
    quiet_deliberate_panics();
    let bystander = support::Running::new();
    let witness = support::Running::new();
    for (k, export) in [
        "fmi2DoStep",
        "fmi2SetReal",
        "fmi2GetReal",
        "fmi2GetFMUstate",
        "fmi2SerializeFMUstate",
        "fmi2DeSerializeFMUstate",
        "fmi2Reset",
        "fmi2SetDebugLogging",
        "fmi2GetRealStatus",
    ]
    .into_iter()
    .enumerate()
    {
        let victim = support::Running::new();
        let c = victim.c;
        cycle(c, 0);
        let mut state: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(unsafe { fmi2GetFMUstate(c, &mut state) }, OK);
        let mut size = 0usize;
        assert_eq!(
            unsafe { fmi2SerializedFMUstateSize(c, state, &mut size) },
            OK
        );
        let mut bytes = vec![0u8; size];
        assert_eq!(
            unsafe { fmi2SerializeFMUstate(c, state, bytes.as_mut_ptr().cast(), size) },
            OK
        );

        fault::arm(export);
        let mut real = 0.0;
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        let status = match export {
            "fmi2DoStep" => unsafe { fmi2DoStep(c, 0.01, 0.01, 1) },
            "fmi2SetReal" => unsafe { fmi2SetReal(c, [1].as_ptr(), 1, [5.0].as_ptr()) },
            "fmi2GetReal" => unsafe { fmi2GetReal(c, [3].as_ptr(), 1, &mut real) },
            "fmi2GetFMUstate" => unsafe { fmi2GetFMUstate(c, &mut s) },
            "fmi2SerializeFMUstate" => unsafe {
                fmi2SerializeFMUstate(c, state, bytes.as_mut_ptr().cast(), size)
            },
            "fmi2DeSerializeFMUstate" => unsafe {
                fmi2DeSerializeFMUstate(c, bytes.as_ptr().cast(), size, &mut s)
            },
            "fmi2Reset" => unsafe { fmi2Reset(c) },
            "fmi2SetDebugLogging" => unsafe { fmi2SetDebugLogging(c, 1, 0, std::ptr::null()) },
            _ => unsafe {
                fmi2GetRealStatus(c, fmi2::fmi2StatusKind_fmi2LastSuccessfulTime, &mut real)
            },
        };
        assert_eq!(status, FATAL, "{export} with a panic inside");
        assert!(s.is_null(), "{export} handed out no state");
        everything_is_refused(c, state);
        // `victim` is dropped here: fmi2FreeInstance frees it and its FMU state.

        // The other instances never noticed.
        assert_eq!(
            cycle(bystander.c, k).to_bits(),
            cycle(witness.c, k).to_bits()
        );
    }
    // A fresh instance after all of this behaves like the first ones did.
    let fresh = support::Running::new();
    let check = support::Running::new();
    for k in 0..10 {
        assert_eq!(cycle(fresh.c, k).to_bits(), cycle(check.c, k).to_bits());
    }
}

#[test]
fn a_panic_in_fmi2instantiate_or_fmi2freeinstance_is_contained() {
    quiet_deliberate_panics();
    let callbacks = support::callbacks();
    let guid = std::ffi::CString::new(pneumatic_pfc::fmi2::variables::GUID).unwrap();
    let instantiate = || unsafe {
        fmi2Instantiate(
            c"contained".as_ptr(),
            fmi2::fmi2Type_fmi2CoSimulation,
            guid.as_ptr(),
            std::ptr::null(),
            &*callbacks,
            0,
            0,
        )
    };
    fault::arm("fmi2Instantiate");
    assert!(instantiate().is_null(), "a panic gives NULL");
    let c = instantiate();
    assert!(!c.is_null(), "the next fmi2Instantiate works");
    fault::arm("fmi2FreeInstance");
    unsafe { fmi2FreeInstance(c) }; // panics inside, returns normally, frees nothing
    assert_eq!(unsafe { fmi2EnterInitializationMode(c) }, OK, "still alive");
    unsafe { fmi2FreeInstance(c) };
}

#[test]
fn a_panic_inside_the_c_api_poisons_only_that_controller() {
    quiet_deliberate_panics();
    let mut cfg = std::mem::MaybeUninit::<PfcConfig>::uninit();
    assert_eq!(
        unsafe { pfc_config_default(cfg.as_mut_ptr()) },
        PfcStatus::PfcOk
    );
    // SAFETY: pfc_config_default wrote it completely.
    let cfg = unsafe { cfg.assume_init() };
    let mut err = PfcError::new();
    fault::arm("pfc_controller_new");
    assert!(unsafe { pfc_controller_new(&cfg, &mut err) }.is_null());
    assert_eq!(err.code, PfcStatus::PfcErrorPanic);

    let victim = unsafe { pfc_controller_new(&cfg, std::ptr::null_mut()) };
    let bystander = unsafe { pfc_controller_new(&cfg, std::ptr::null_mut()) };
    let witness = unsafe { pfc_controller_new(&cfg, std::ptr::null_mut()) };
    assert!(!victim.is_null() && !bystander.is_null() && !witness.is_null());
    let mut u = f64::NAN;
    fault::arm("pfc_controller_step");
    assert_eq!(
        unsafe { pfc_controller_step(victim, 100.0, 0.0, &mut u) },
        PfcStatus::PfcErrorPanic
    );
    assert!(u.is_nan(), "no output written");
    assert_eq!(
        unsafe { pfc_controller_step(victim, 100.0, 0.0, &mut u) },
        PfcStatus::PfcErrorPanic,
        "poisoned"
    );
    assert_eq!(
        unsafe { pfc_controller_reset(victim) },
        PfcStatus::PfcErrorPanic
    );
    let (mut x, mut y) = ([0.0; PFC_MAX_ORDER], 0.0);
    assert_eq!(
        unsafe { pfc_controller_state_estimate(victim, x.as_mut_ptr(), &mut y) },
        PfcStatus::PfcErrorPanic
    );
    unsafe { pfc_controller_free(victim) };
    for k in 0..100 {
        let (mut a, mut b) = (0.0, 0.0);
        assert_eq!(
            unsafe { pfc_controller_step(bystander, 100.0, k as f64, &mut a) },
            PfcStatus::PfcOk
        );
        assert_eq!(
            unsafe { pfc_controller_step(witness, 100.0, k as f64, &mut b) },
            PfcStatus::PfcOk
        );
        assert_eq!(a.to_bits(), b.to_bits());
    }
    unsafe { pfc_controller_free(bystander) };
    unsafe { pfc_controller_free(witness) };
}
