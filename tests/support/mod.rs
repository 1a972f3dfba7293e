//! Drives the controller FMU's C exports in-process, as a C master would after dlopen:
//! the test support shared by `tests/`, the benches (`benches/`, `bench/rust/`) and the
//! fuzz targets (`fuzz/`), each including this file with `#[path]`.
#![allow(dead_code, unsafe_code)]

use fmi::fmi2::binding::{self as fmi2, fmi2CallbackFunctions, fmi2Component};
use fmi2_slave::Causality;
use pneumatic_pfc::fmi2::exports::*;
use pneumatic_pfc::fmi2::variables::{lookup, VARIABLES};
use std::ffi::CString;

/// How many outputs modelDescription.xml declares.
pub const OUTPUT_COUNT: usize = {
    let mut n = 0;
    let mut i = 0;
    while i < VARIABLES.len() {
        if matches!(VARIABLES[i].causality, Causality::Output) {
            n += 1;
        }
        i += 1;
    }
    n
};

/// The value references of every output, in modelDescription.xml order, from the generated
/// variable table.
pub const OUTPUTS: [u32; OUTPUT_COUNT] = {
    let mut out = [0; OUTPUT_COUNT];
    let (mut i, mut n) = (0, 0);
    while i < VARIABLES.len() {
        if matches!(VARIABLES[i].causality, Causality::Output) {
            out[n] = VARIABLES[i].value_reference;
            n += 1;
        }
        i += 1;
    }
    out
};

/// fmi2Instantiate of a co-simulation instance `name` with this FMU's GUID, no resource
/// folder, and logging off; NULL if refused.
pub fn instantiate(name: &str, callbacks: &fmi2CallbackFunctions) -> fmi2Component {
    let name = CString::new(name).unwrap();
    let guid = CString::new(pneumatic_pfc::fmi2::variables::GUID).unwrap();
    // SAFETY: NUL-terminated strings and a callback struct that outlive the call.
    unsafe {
        fmi2Instantiate(
            name.as_ptr(),
            fmi2::fmi2Type_fmi2CoSimulation,
            guid.as_ptr(),
            std::ptr::null(),
            callbacks,
            0,
            0,
        )
    }
}

/// Callbacks with a C logger (the fmi crate's, which forwards to the `log` crate).
pub fn callbacks() -> Box<fmi2CallbackFunctions> {
    Box::new(fmi2CallbackFunctions {
        logger: Some(fmi2::logger::callback_logger_handler),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    })
}

/// The value reference of `name`.
pub fn vr(name: &str) -> u32 {
    let info = VARIABLES.iter().find(|v| v.name == name).expect("variable");
    assert!(lookup(info.value_reference).is_some());
    info.value_reference
}

/// An instance that is initialised and ready to step, with its callbacks kept alive.
pub struct Running {
    /// The component.
    pub c: fmi2Component,
    _callbacks: Box<fmi2CallbackFunctions>,
}

impl Running {
    /// Instantiates and initialises with default parameters.
    pub fn new() -> Self {
        let callbacks = callbacks();
        let c = instantiate("bench", &callbacks);
        assert!(!c.is_null());
        assert_eq!(
            unsafe { fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0) },
            fmi2::fmi2Status_fmi2OK
        );
        assert_eq!(
            unsafe { fmi2EnterInitializationMode(c) },
            fmi2::fmi2Status_fmi2OK
        );
        assert_eq!(
            unsafe { fmi2ExitInitializationMode(c) },
            fmi2::fmi2Status_fmi2OK
        );
        Running {
            c,
            _callbacks: callbacks,
        }
    }

    /// One co-simulation cycle: set setpoint and position, step `h` from `t`, get u.
    #[inline]
    pub fn cycle(
        &self,
        inputs: &[u32; 2],
        u: u32,
        setpoint: f64,
        position: f64,
        t: f64,
        h: f64,
    ) -> f64 {
        let values = [setpoint, position];
        let mut out = 0.0;
        let s1 = unsafe { fmi2SetReal(self.c, inputs.as_ptr(), 2, values.as_ptr()) };
        let s2 = unsafe { fmi2DoStep(self.c, t, h, 1) };
        let s3 = unsafe { fmi2GetReal(self.c, &u, 1, &mut out) };
        debug_assert_eq!((s1, s2, s3), (0, 0, 0));
        if s1 | s2 | s3 != 0 {
            return f64::NAN;
        }
        out
    }
}

impl Drop for Running {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.c) };
    }
}

/// Keeps the deliberate panics' messages out of the test output.
pub fn quiet_deliberate_panics() {
    let default = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        let deliberate = info
            .payload()
            .downcast_ref::<String>()
            .is_some_and(|m| m.starts_with("fault injection"));
        if !deliberate {
            default(info);
        }
    }));
}
