//! Drives the controller FMU's C exports in-process, as a C master would after dlopen:
//! the test support shared by `tests/`, the benches (`benches/`, `bench/rust/`) and the
//! fuzz targets (`fuzz/`), each including this file with `#[path]`.
#![allow(dead_code, unsafe_code)]

use fmi::fmi2::binding::{self as fmi2, fmi2CallbackFunctions, fmi2Component, fmi2FMUstate};
use fmi2_slave::Causality;
use pneumatic_pfc::fmi2::exports::*;
use pneumatic_pfc::fmi2::variables::{lookup, VARIABLES};
use std::ffi::CString;

const OK: fmi2::fmi2Status = fmi2::fmi2Status_fmi2OK;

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
    instantiate_logging(name, callbacks, false)
}

/// [`instantiate`] with `loggingOn` = `logging_on`.
pub fn instantiate_logging(
    name: &str,
    callbacks: &fmi2CallbackFunctions,
    logging_on: bool,
) -> fmi2Component {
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
            i32::from(logging_on),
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

/// The value references of the parameters of `kind` (causality parameter), in
/// modelDescription.xml order, from the generated variable table.
pub fn parameters(kind: fmi2_slave::Kind) -> Vec<u32> {
    VARIABLES
        .iter()
        .filter(|v| matches!(v.causality, Causality::Parameter) && v.kind == kind)
        .map(|v| v.value_reference)
        .collect()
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
        Self::named("bench", false)
    }

    /// Instantiates as `name` with `loggingOn` = `logging_on`, sets up at t = 0 and
    /// initialises with default parameters.
    pub fn named(name: &str, logging_on: bool) -> Self {
        let callbacks = callbacks();
        let c = instantiate_logging(name, &callbacks, logging_on);
        assert!(!c.is_null());
        let running = Running {
            c,
            _callbacks: callbacks,
        };
        running.init();
        running
    }

    /// fmi2SetupExperiment at t = 0, fmi2EnterInitializationMode and
    /// fmi2ExitInitializationMode, each asserted fmi2OK.
    pub fn init(&self) {
        unsafe {
            assert_eq!(fmi2SetupExperiment(self.c, 0, 0.0, 0.0, 0, 0.0), OK);
            assert_eq!(fmi2EnterInitializationMode(self.c), OK);
            assert_eq!(fmi2ExitInitializationMode(self.c), OK);
        }
    }

    /// Sets setpoint and position (asserted fmi2OK).
    pub fn inputs(&self, setpoint: f64, position: f64) {
        let vrs = [vr("setpoint"), vr("position")];
        let v = [setpoint, position];
        assert_eq!(
            unsafe { fmi2SetReal(self.c, vrs.as_ptr(), 2, v.as_ptr()) },
            OK
        );
    }

    /// The current communication point (fmi2LastSuccessfulTime).
    pub fn time(&self) -> f64 {
        let mut t = f64::NAN;
        let s = unsafe {
            fmi2GetRealStatus(self.c, fmi2::fmi2StatusKind_fmi2LastSuccessfulTime, &mut t)
        };
        assert_eq!(s, OK);
        t
    }

    /// fmi2DoStep of `h` from the current communication point.
    pub fn step(&self, h: f64) -> fmi2::fmi2Status {
        unsafe { fmi2DoStep(self.c, self.time(), h, 1) }
    }

    /// Every output, as bits.
    pub fn outputs(&self) -> Vec<u64> {
        let mut v = [0.0; OUTPUTS.len()];
        let s = unsafe { fmi2GetReal(self.c, OUTPUTS.as_ptr(), OUTPUTS.len(), v.as_mut_ptr()) };
        assert_eq!(s, OK);
        v.iter().map(|x| x.to_bits()).collect()
    }

    /// The output u.
    pub fn u(&self) -> f64 {
        let (vu, mut u) = (vr("u"), f64::NAN);
        assert_eq!(unsafe { fmi2GetReal(self.c, &vu, 1, &mut u) }, OK);
        u
    }

    /// fmi2GetFMUstate of a new FMU state.
    pub fn snapshot(&self) -> fmi2FMUstate {
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(unsafe { fmi2GetFMUstate(self.c, &mut s) }, OK);
        s
    }

    /// fmi2SetFMUstate of `s`.
    pub fn restore(&self, s: fmi2FMUstate) {
        assert_eq!(unsafe { fmi2SetFMUstate(self.c, s) }, OK);
    }

    /// fmi2FreeFMUstate of `s`.
    pub fn free(&self, mut s: fmi2FMUstate) {
        assert_eq!(unsafe { fmi2FreeFMUstate(self.c, &mut s) }, OK);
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
