//! The panic boundary of the fmi3* exports, with panics forced by the test-only feature
//! `fault-injection`: a panic in an fmi3* export (or in the work of the FMI 2 instance it
//! drives)
//! returns fmi3Fatal (NULL from fmi3InstantiateCoSimulation, nothing from fmi3FreeInstance),
//! the process lives on, the instance then refuses everything but fmi3FreeInstance, which
//! frees it, and other instances are untouched.
//!
//! `cargo test --features fault-injection --test reliability_panic_fmi3` (`make
//! reliability`, in a target directory of its own); without the feature this file is empty.
#![cfg(feature = "fault-injection")]
#![allow(unsafe_code)]

mod support;

use fmi::fmi3::binding::{fmi3FMUState, fmi3Instance, fmi3Status};
use fmi2_slave::fault;
use pneumatic_pfc::fmi2::fmi3_exports::*;
use pneumatic_pfc::fmi2::fmi3_variables::INSTANTIATION_TOKEN;
use std::ffi::CString;
use support::quiet_deliberate_panics;

const OK: fmi3Status = 0;
const ERROR: fmi3Status = 3;
const FATAL: fmi3Status = 4;

fn instantiate() -> fmi3Instance {
    let name = CString::new("panic").unwrap();
    let token = CString::new(INSTANTIATION_TOKEN).unwrap();
    // SAFETY: valid strings; no logger (allowed).
    unsafe {
        fmi3InstantiateCoSimulation(
            name.as_ptr(),
            token.as_ptr(),
            std::ptr::null(),
            false,
            false,
            false,
            false,
            std::ptr::null(),
            0,
            std::ptr::null_mut(),
            None,
            None,
        )
    }
}

fn initialized() -> fmi3Instance {
    let i = instantiate();
    assert!(!i.is_null());
    // SAFETY: a live instance.
    unsafe {
        assert_eq!(
            fmi3EnterInitializationMode(i, false, 0.0, 0.0, false, 0.0),
            OK
        );
        assert_eq!(fmi3ExitInitializationMode(i), OK);
    }
    i
}

fn step(i: fmi3Instance, k: usize) -> fmi3Status {
    let (mut a, mut b, mut c, mut t) = (false, false, false, 0.0);
    let vrs = [1u32, 2];
    let values = [100.0, k as f64 * 0.5];
    // SAFETY: a live (or fatal) instance, pointers to locals.
    unsafe {
        let s = fmi3SetFloat64(i, vrs.as_ptr(), 2, values.as_ptr(), 2);
        if s != OK {
            return s;
        }
        fmi3DoStep(
            i,
            k as f64 * 0.01,
            0.01,
            true,
            &mut a,
            &mut b,
            &mut c,
            &mut t,
        )
    }
}

/// Every kind of call with valid arguments on a fatal instance: all refused.
fn everything_is_refused(i: fmi3Instance) {
    let mut real = [0.0; 8];
    let mut state: fmi3FMUState = std::ptr::null_mut();
    // SAFETY: a fatal instance, pointers to locals.
    unsafe {
        assert_eq!(step(i, 0), ERROR);
        assert_eq!(fmi3GetFloat64(i, &5, 1, real.as_mut_ptr(), 8), ERROR);
        assert_eq!(fmi3GetFMUState(i, &mut state), ERROR);
        assert_eq!(fmi3Terminate(i), ERROR);
        assert_eq!(fmi3Reset(i), ERROR);
        assert_eq!(fmi3EnterEventMode(i), ERROR);
    }
    assert!(state.is_null());
}

#[test]
fn a_panic_in_an_fmi3_export_or_in_the_instance_it_drives_is_fatal_and_contained() {
    quiet_deliberate_panics();
    // "Instance::…": the trip points of the bodies' calls of the FMI 2 instance (the
    // model's work), after every FMI 3 check has passed; GetFloat64 reads the array x_hat
    // (value references translated), GetU the scalar u and SetFloat64 the two inputs (both
    // passed to the instance as they are, on the fast paths of fmi3GetFloat64 and
    // fmi3SetFloat64, whose own trip points are the FMI 3 names), GetInt32 the scalar
    // coincidence_horizon_used. "Instance::get_reals" and "Instance::set_reals" trip inside
    // the instance's Real accessors, which the scalar accesses and the array read call.
    for (armed, call) in [
        ("fmi3DoStep", "DoStep"),
        ("Instance::do_step", "DoStep"),
        ("fmi3GetFloat64", "GetFloat64"),
        ("Instance::get", "GetFloat64"),
        ("Instance::get", "GetU"),
        ("Instance::get_reals", "GetU"),
        ("Instance::get_reals", "GetFloat64"),
        ("fmi3GetFloat64", "GetU"),
        ("Instance::set", "SetFloat64"),
        ("Instance::set_reals", "SetFloat64"),
        ("fmi3SetFloat64", "SetFloat64"),
        ("Instance::get", "GetInt32"),
        ("fmi3GetFMUState", "GetFMUState"),
        ("fmi3Terminate", "Terminate"),
    ] {
        let other = initialized();
        let i = initialized();
        assert_eq!(step(i, 0), OK);
        fault::arm(armed);
        let mut real = [0.0; 8];
        let mut int = [0i32; 1];
        let mut state: fmi3FMUState = std::ptr::null_mut();
        let inputs = [1u32, 2];
        // SAFETY: live instances, pointers to locals.
        let status = unsafe {
            match call {
                "DoStep" => step(i, 1),
                "GetFloat64" => fmi3GetFloat64(i, &5, 1, real.as_mut_ptr(), 8),
                "GetU" => fmi3GetFloat64(i, &3, 1, real.as_mut_ptr(), 1),
                "SetFloat64" => fmi3SetFloat64(i, inputs.as_ptr(), 2, real.as_ptr(), 2),
                "GetInt32" => fmi3GetInt32(i, &15, 1, int.as_mut_ptr(), 1),
                "GetFMUState" => fmi3GetFMUState(i, &mut state),
                _ => fmi3Terminate(i),
            }
        };
        assert_eq!(status, FATAL, "{armed}");
        fault::disarm();
        everything_is_refused(i);
        // The other instance steps on.
        for k in 0..5 {
            assert_eq!(step(other, k), OK, "{armed}");
        }
        // SAFETY: both live; freeing the fatal one is what remains to do.
        unsafe {
            fmi3FreeInstance(i);
            fmi3FreeInstance(other);
        }
    }
}

#[test]
fn a_panic_in_instantiate_or_free_returns_null_or_nothing() {
    quiet_deliberate_panics();
    fault::arm("fmi3InstantiateCoSimulation");
    assert!(instantiate().is_null());
    let i = initialized();
    fault::arm("fmi3FreeInstance");
    // SAFETY: a live instance (the panic leaks it; the process lives).
    unsafe { fmi3FreeInstance(i) };
    let j = initialized();
    assert_eq!(step(j, 0), OK);
    // SAFETY: live.
    unsafe { fmi3FreeInstance(j) };
}
