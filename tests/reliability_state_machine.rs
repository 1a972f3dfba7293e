//! State-machine model test: random sequences of FMI 2.0 calls, through the C ABI of the
//! PneumaticPFC exports (as a master calls them after dlopen), each status compared with a
//! small model written independently of the glue:
//!
//! - which call is legal in which state is the FMI 2.0 standard's Co-Simulation table
//!   (FMI 2.0.4, section 4.2.4), [`LEGAL`] below, with the columns this FMU never reaches
//!   (stepInProgress, stepFailed, stepCanceled, error, fatal) left out. A call the table
//!   forbids must return fmi2Error with the message "illegal call sequence", and a call it
//!   allows must never be refused with that message: a wrong mask in `state.rs` is caught
//!   even for the functions that are refused either way (fmi2GetRealOutputDerivatives...);
//! - the FMU's documented behaviour: a refused call changes nothing and the instance stays
//!   in its state; fmi2ExitInitializationMode with an invalid configuration stays in
//!   initialization mode; fixed parameters cannot be set after initialization, tunable ones
//!   only to values the controller accepts; NaN and infinities are refused; fmi2DoStep wants
//!   the current communication point and a positive, finite step that ends at a countable
//!   sample index; FMU states belong to their instance, and serialized ones are checked
//!   completely before use;
//! - every value read back (parameters, inputs, outputs, fmi2LastSuccessfulTime) equals the
//!   model's bit for bit; the model runs its own `pfc_core::PfcController` at the sample
//!   instants `start + k * Ts`.
//!
//! Arguments are random too: NULL pointers, unknown value references, NaN, infinities,
//! subnormals, negative and zero step sizes, wrong communication points, foreign, stale and
//! fake FMU-state pointers, truncated, bit-flipped, extended and random serialized states.
//! At least 100 000 calls per run (`cargo test --release --test reliability_state_machine`;
//! `RELIABILITY_CASES` changes the number of sequences).
#![allow(unsafe_code)]

use fmi::fmi2::binding::{self as fmi2, fmi2CallbackFunctions, fmi2Component, fmi2FMUstate};
use pfc_core::{ObserverKind, PfcConfig, PfcController};
use pneumatic_pfc::fmi2::exports as x;
use pneumatic_pfc::fmi2::variables::GUID;
use proptest::prelude::*;
use proptest::test_runner::{Config, TestCaseError, TestRunner};
use std::ffi::{c_char, CStr, CString};
use std::sync::atomic::{AtomicU64, Ordering};

// ---------------------------------------------------------------------------------------
// Capturing the FMU's log messages: the fmi crate's C logger forwards them to `log`.

#[path = "support/log_capture.rs"]
mod log_capture;
use log_capture::install_capture;

/// The error messages logged since the last call.
fn take_errors() -> Vec<String> {
    log_capture::take_log()
        .into_iter()
        .filter(|(level, _)| *level == log::Level::Error)
        .map(|(_, m)| m)
        .collect()
}

// ---------------------------------------------------------------------------------------
// The standard's state machine.

/// The states of an FMI 2.0 Co-Simulation slave this FMU can be in (it never steps
/// asynchronously and never enters the error state: a refused call leaves it where it was).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum St {
    Instantiated,
    InitializationMode,
    StepComplete,
    Terminated,
}

/// The functions that take an instance, in the order of the standard's table.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum F {
    SetDebugLogging,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    GetReal,
    GetInteger,
    GetBoolean,
    GetString,
    SetReal,
    SetInteger,
    SetBoolean,
    SetString,
    GetFmuState,
    SetFmuState,
    FreeFmuState,
    SerializedFmuStateSize,
    SerializeFmuState,
    DeSerializeFmuState,
    GetDirectionalDerivative,
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    DoStep,
    CancelStep,
    GetStatus,
    GetRealStatus,
    GetIntegerStatus,
    GetBooleanStatus,
    GetStringStatus,
}

/// FMI 2.0.4, section 4.2.4, "Co-Simulation" state table: for each function, whether it may
/// be called in instantiated, initializationMode, stepComplete, terminated (the columns of
/// the reachable states, in that order). Written from the standard, not from `state.rs`.
const LEGAL: &[(F, [bool; 4])] = &[
    //                                   inst   init   stepC  term
    (F::SetDebugLogging, [true, true, true, true]),
    (F::SetupExperiment, [true, false, false, false]),
    (F::EnterInitializationMode, [true, false, false, false]),
    (F::ExitInitializationMode, [false, true, false, false]),
    (F::Terminate, [false, false, true, false]),
    (F::Reset, [true, true, true, true]),
    (F::GetReal, [false, true, true, true]),
    (F::GetInteger, [false, true, true, true]),
    (F::GetBoolean, [false, true, true, true]),
    (F::GetString, [false, true, true, true]),
    (F::SetReal, [true, true, true, false]),
    (F::SetInteger, [true, true, true, false]),
    (F::SetBoolean, [true, true, true, false]),
    (F::SetString, [true, true, true, false]),
    (F::GetFmuState, [true, true, true, true]),
    (F::SetFmuState, [true, true, true, true]),
    (F::FreeFmuState, [true, true, true, true]),
    (F::SerializedFmuStateSize, [true, true, true, true]),
    (F::SerializeFmuState, [true, true, true, true]),
    (F::DeSerializeFmuState, [true, true, true, true]),
    (F::GetDirectionalDerivative, [false, true, true, true]),
    (F::SetRealInputDerivatives, [true, true, true, false]),
    (F::GetRealOutputDerivatives, [false, false, true, true]),
    (F::DoStep, [false, false, true, false]),
    (F::CancelStep, [false, false, false, false]), // stepInProgress only
    (F::GetStatus, [false, false, true, true]),
    (F::GetRealStatus, [false, false, true, true]),
    (F::GetIntegerStatus, [false, false, true, true]),
    (F::GetBooleanStatus, [false, false, true, true]),
    (F::GetStringStatus, [false, false, true, true]),
];

fn legal(f: F, s: St) -> bool {
    let row = LEGAL
        .iter()
        .find(|(g, _)| *g == f)
        .expect("every function has a row");
    row.1[s as usize]
}

// ---------------------------------------------------------------------------------------
// The FMU's variables, from modelDescription.xml (written by hand, not the generated table).

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Ty {
    Real,
    Integer,
    Enumeration,
    Boolean,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Role {
    Input,
    Output,
    Tunable,
    Fixed,
    Calculated,
}

fn variable(vr: u32) -> Option<(Ty, Role)> {
    use Role::*;
    Some(match vr {
        1 | 2 => (Ty::Real, Input),
        3..=12 | 38 => (Ty::Real, Output),
        13 | 18 | 19 => (Ty::Real, Tunable),
        17 | 20..=36 | 39 => (Ty::Real, Fixed),
        14 => (Ty::Integer, Fixed),
        15 => (Ty::Integer, Calculated),
        16 => (Ty::Enumeration, Fixed),
        37 => (Ty::Boolean, Fixed),
        _ => return None,
    })
}

/// The accessor family of a Get/Set call.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Access {
    Real,
    Integer,
    Boolean,
    String,
}

impl Access {
    fn accepts(self, ty: Ty) -> bool {
        matches!(
            (self, ty),
            (Access::Real, Ty::Real)
                | (Access::Integer, Ty::Integer | Ty::Enumeration)
                | (Access::Boolean, Ty::Boolean)
        )
    }
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Val {
    Real(f64),
    Int(i32),
    Bool(bool),
}

const REALS: &[f64] = &[
    0.0,
    -0.0,
    0.9,
    0.5,
    1.0,
    1.0 - 1e-16,
    0.99,
    -0.5,
    1.5,
    315.0,
    -315.0,
    100.0,
    1e308,
    -1e308,
    5e-324,
    2.2250738585072014e-308,
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
    0.01,
    0.005,
    0.02,
    -1.932,
    1.092,
    -0.1577,
    0.001269,
    42.0,
    -7.5,
];
const INTEGERS: &[i32] = &[
    0,
    0,
    1,
    2,
    2,
    3,
    8,
    8,
    -1,
    50,
    1000,
    1001,
    i32::MAX,
    i32::MIN,
];
const BOOLEANS: &[i32] = &[0, 1, 2, -1];

/// Values that make sense for `vr` (so that sequences often reach step complete with a
/// variety of configurations), else none.
fn plausible_reals(vr: u32) -> &'static [f64] {
    match vr {
        1 | 2 => &[0.0, 50.0, 100.0, -20.0, 3.5],
        13 => &[0.5, 0.9, 0.7, 1.0, 1.0 - 1e-16, 0.99],
        17 => &[0.0, 0.5, 0.9],
        18 => &[-315.0, -100.0, 0.0],
        19 => &[315.0, 100.0, 1.0],
        20 => &[0.01, 0.005, 0.02],
        21 => &[-1.932, -1.9, -0.5],
        22 => &[1.092, 1.0, 0.0],
        23 => &[-0.1577, -0.1, 0.0],
        29 => &[0.001269, 0.002, 0.0],
        30 => &[0.0004517, 0.0, 0.001],
        31 => &[-0.0003498, 0.0],
        _ => &[],
    }
}

fn plausible_integers(vr: u32) -> &'static [i32] {
    match vr {
        14 => &[0, 8, 2, 1, 20],
        16 => &[1, 2],
        _ => &[],
    }
}

/// The value with index `i` for `vr`: two times in three a plausible one (if there are
/// any), else any of `all`, hostile ones included.
fn pick<T: Copy>(i: u8, plausible: &[T], all: &[T]) -> T {
    if i < 170 && !plausible.is_empty() {
        plausible[i as usize % plausible.len()]
    } else {
        all[i as usize % all.len()]
    }
}
const STARTS: &[f64] = &[0.0, 1.5, -2.25, 100.0, f64::NAN, f64::INFINITY, -0.0];
const STEPS: &[f64] = &[
    0.01,
    0.01,
    0.01,
    0.005,
    0.02,
    0.035,
    0.1,
    1.0,
    0.0,
    -0.0,
    -0.01,
    f64::NAN,
    f64::INFINITY,
    1e300,
    f64::MAX,
    5e-324,
];
const STATUS_KINDS: &[fmi2::fmi2StatusKind] = &[0, 1, 2, 3, 99];
const CATEGORIES: &[Option<&CStr>] = &[
    Some(c"logAll"),
    Some(c"logCalls"),
    Some(c"logStatusError"),
    Some(c"logStatusWarning"),
    Some(c"logStatusFatal"),
    Some(c"noSuchCategory"),
    None,
];

/// fmi2DoStep refuses a step whose end lies beyond this sample index: past 2^53 the sample
/// instants `start + k * Ts` are no longer exact (documented in RELIABILITY.md).
const MAX_SAMPLE_INDEX: f64 = 9_007_199_254_740_992.0;

// ---------------------------------------------------------------------------------------
// The model of one instance.

/// Everything an FMU state captures, in the model.
#[derive(Debug, Clone)]
struct Sim {
    st: St,
    start: f64,
    time: f64,
    next: u64,
    cfg: PfcConfig,
    setpoint: f64,
    position: f64,
    ctrl: Option<PfcController>,
}

/// The model's expectation for one call.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Exp {
    Ok,
    /// fmi2Warning: the first step of an instance longer than the sample period.
    Warning,
    Refused,
}

impl Sim {
    fn fresh() -> Self {
        Sim {
            st: St::Instantiated,
            start: 0.0,
            time: 0.0,
            next: 0,
            cfg: PfcConfig::paper(),
            setpoint: 0.0,
            position: 0.0,
            ctrl: None,
        }
    }

    fn get(&self, vr: u32) -> Result<Val, ()> {
        let c = &self.cfg;
        let ctrl = self.ctrl.as_ref();
        Ok(match vr {
            1 => Val::Real(self.setpoint),
            2 => Val::Real(self.position),
            3 => Val::Real(ctrl.map_or(0.0, |c| c.last_input())),
            4 => Val::Real(ctrl.map_or(0.0, |c| c.position_estimate())),
            5..=12 => Val::Real(ctrl.map_or(0.0, |c| c.state_estimate()[vr as usize - 5])),
            38 => Val::Real(ctrl.map_or(0.0, |c| c.disturbance_estimate())),
            13 => Val::Real(c.alpha),
            14 => Val::Int(c.coincidence_horizon as i32),
            15 => match ctrl {
                Some(k) => Val::Int(k.coincidence_horizon() as i32),
                None => match PfcController::new(c) {
                    Ok(k) => Val::Int(k.coincidence_horizon() as i32),
                    Err(_) => return Err(()),
                },
            },
            16 => Val::Int(match c.observer {
                ObserverKind::FullOrder => 1,
                ObserverKind::ReducedOrder => 2,
            }),
            17 => Val::Real(c.observer_pole),
            18 => Val::Real(c.u_min),
            19 => Val::Real(c.u_max),
            20 => Val::Real(c.sample_period),
            21..=28 => Val::Real(c.a[vr as usize - 21]),
            29..=36 => Val::Real(c.b[vr as usize - 29]),
            37 => Val::Bool(c.offset_free),
            39 => Val::Real(c.hold_band),
            _ => return Err(()),
        })
    }

    fn store(cfg: &mut PfcConfig, sim_inputs: &mut (f64, f64), vr: u32, v: Val) {
        match (vr, v) {
            (1, Val::Real(x)) => sim_inputs.0 = x,
            (2, Val::Real(x)) => sim_inputs.1 = x,
            (13, Val::Real(x)) => cfg.alpha = x,
            (14, Val::Int(n)) => cfg.coincidence_horizon = n as usize,
            (16, Val::Int(n)) => {
                cfg.observer = if n == 1 {
                    ObserverKind::FullOrder
                } else {
                    ObserverKind::ReducedOrder
                }
            }
            (17, Val::Real(x)) => cfg.observer_pole = x,
            (18, Val::Real(x)) => cfg.u_min = x,
            (19, Val::Real(x)) => cfg.u_max = x,
            (20, Val::Real(x)) => cfg.sample_period = x,
            (21..=28, Val::Real(x)) => cfg.a[vr as usize - 21] = x,
            (29..=36, Val::Real(x)) => cfg.b[vr as usize - 29] = x,
            (37, Val::Bool(b)) => cfg.offset_free = b,
            (39, Val::Real(x)) => cfg.hold_band = x,
            _ => unreachable!("checked before storing"),
        }
    }

    /// fmi2Set* of checked state: the documented rules of causality, variability and values.
    fn set(&mut self, access: Access, items: &[(u32, Val)]) -> Exp {
        let mut retune = false;
        for &(vr, v) in items {
            let Some((ty, role)) = variable(vr) else {
                return Exp::Refused;
            };
            if !access.accepts(ty) {
                return Exp::Refused;
            }
            match role {
                Role::Input => {}
                Role::Tunable => retune = true,
                Role::Fixed if self.st != St::StepComplete => {}
                Role::Fixed | Role::Output | Role::Calculated => return Exp::Refused,
            }
            match (vr, v) {
                (_, Val::Real(x)) if !x.is_finite() => return Exp::Refused,
                // A value invalid on its own is refused at the setter: alpha in (0, 1],
                // 0 <= coincidence_horizon <= 1000, observer 1 or 2, observer_pole in
                // [0, 1), sample_period > 0, hold_band in [0, 1000].
                (13, Val::Real(x)) if !(x > 0.0 && x <= 1.0) => return Exp::Refused,
                (14, Val::Int(n)) if !(0..=1000).contains(&n) => return Exp::Refused,
                (16, Val::Int(n)) if !(1..=2).contains(&n) => return Exp::Refused,
                (17, Val::Real(x)) if !(0.0..1.0).contains(&x) => return Exp::Refused,
                (20, Val::Real(x)) if x <= 0.0 => return Exp::Refused,
                (39, Val::Real(x)) if !(0.0..=1000.0).contains(&x) => return Exp::Refused,
                _ => {}
            }
        }
        let mut cfg = self.cfg;
        let mut inputs = (self.setpoint, self.position);
        for &(vr, v) in items {
            Self::store(&mut cfg, &mut inputs, vr, v);
        }
        if retune && self.st == St::StepComplete {
            // Online retuning: 0 < alpha <= 1 and u_min < u_max, else nothing changes.
            let alpha_ok = cfg.alpha > 0.0 && cfg.alpha <= 1.0;
            if !(alpha_ok && cfg.u_min < cfg.u_max) {
                return Exp::Refused;
            }
            let ctrl = self.ctrl.as_mut().expect("initialised");
            ctrl.set_input_limits(cfg.u_min, cfg.u_max).unwrap();
            ctrl.set_alpha(cfg.alpha).unwrap();
        }
        self.cfg = cfg;
        (self.setpoint, self.position) = inputs;
        Exp::Ok
    }

    /// fmi2DoStep of a legal call: the sample instants `start + k * Ts` in `[t, t + h)`, with
    /// float noise tolerated (1e-6 of the shorter of step and period, 1e-12 of the time).
    fn do_step(&mut self, t: f64, h: f64) -> Exp {
        if !(h > 0.0 && h.is_finite()) {
            return Exp::Refused;
        }
        let ts = self.cfg.sample_period;
        let tol = 1e-6 * h.min(ts) + 1e-12 * self.time.abs();
        if !t.is_finite() || (t - self.time).abs() > tol {
            return Exp::Refused;
        }
        let end = t + h;
        if !end.is_finite() || (end - self.start) / ts > MAX_SAMPLE_INDEX {
            return Exp::Refused;
        }
        let ctrl = self.ctrl.as_mut().expect("initialised");
        while self.start + self.next as f64 * ts < end - tol {
            // A refused update refuses the step, which changes nothing (the caller keeps
            // the state before the call).
            if ctrl.update(self.setpoint, self.position).is_err() {
                return Exp::Refused;
            }
            self.next += 1;
        }
        self.time = end;
        Exp::Ok
    }
}

// ---------------------------------------------------------------------------------------
// Random calls.

#[derive(Debug, Clone, Copy)]
enum Pick {
    /// The pointer argument itself is NULL.
    NullPointer,
    /// A NULL FMU state (`*FMUstate == NULL` where a pointer is passed).
    Null,
    /// One of this instance's live states.
    Live(u8),
    /// A live state of another instance.
    Foreign,
    /// A state this instance has freed.
    Stale(u8),
    /// A pointer that is no state at all (never dereferenced by a correct FMU).
    Fake,
}

#[derive(Debug, Clone, Copy)]
enum Blob {
    Valid(u8),
    OtherInstance,
    Truncated(u8, u16),
    BitFlip(u8, u16, u8),
    Extended(u8),
    Random(u16, u64),
    Empty,
    NullBytes(bool),
}

#[derive(Debug, Clone)]
enum Call {
    Instantiate {
        name: u8,
        kind: u8,
        guid: u8,
        resource: u8,
        callbacks: u8,
        logging_on: bool,
    },
    FreeInstance,
    SetDebugLogging {
        on: bool,
        categories: Vec<u8>,
        null_array: bool,
    },
    SetupExperiment {
        start: u8,
        stop_defined: bool,
    },
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    Get {
        access: Access,
        vrs: Vec<u32>,
        nulls: u8,
    },
    Set {
        access: Access,
        items: Vec<(u32, u8)>,
        nulls: u8,
    },
    GetFmuState(Pick),
    SetFmuState(Pick),
    FreeFmuState(Pick),
    SerializedSize(Pick, bool),
    Serialize(Pick, u8, bool),
    DeSerialize(Blob, Pick),
    Unsupported(u8),
    DoStep {
        t: u8,
        h: u8,
    },
    GetRealStatus(u8, bool),
    GetBooleanStatus(u8, bool),
    TypesPlatformAndVersion,
    /// What a master does to go back in time through bytes: fmi2GetFMUstate,
    /// fmi2SerializeFMUstate, fmi2DeSerializeFMUstate, fmi2SetFMUstate (each call checked).
    RoundTrip,
    /// What a master does before initialization: sets the coincidence horizon (0 =
    /// automatic, ...) and alpha (two checked calls, plausible values).
    Configure(u8, u8),
}

#[derive(Debug, Clone)]
struct Op {
    null_component: bool,
    call: Call,
}

fn vr_strategy() -> impl Strategy<Value = u32> {
    prop_oneof![
        3 => 1..=2u32,
        2 => prop::sample::select(vec![13u32, 18, 19]),
        1 => prop::sample::select(vec![14u32, 15, 16, 37]),
        4 => 0..=40u32,
        1 => prop::sample::select(vec![1000u32, u32::MAX]),
    ]
}

/// Value references for an accessor: mostly variables of its type.
fn vr_for(access: Access) -> BoxedStrategy<u32> {
    match access {
        Access::Integer => prop_oneof![
            3 => prop::sample::select(vec![14u32, 15, 16]),
            1 => vr_strategy(),
        ]
        .boxed(),
        Access::Boolean => prop_oneof![2 => Just(37u32), 1 => vr_strategy()].boxed(),
        Access::Real | Access::String => vr_strategy().boxed(),
    }
}

fn access_strategy() -> impl Strategy<Value = Access> {
    prop_oneof![
        6 => Just(Access::Real),
        2 => Just(Access::Integer),
        1 => Just(Access::Boolean),
        1 => Just(Access::String),
    ]
}

fn pick_strategy() -> impl Strategy<Value = Pick> {
    prop_oneof![
        1 => Just(Pick::NullPointer),
        2 => Just(Pick::Null),
        8 => any::<u8>().prop_map(Pick::Live),
        1 => Just(Pick::Foreign),
        1 => any::<u8>().prop_map(Pick::Stale),
        1 => Just(Pick::Fake),
    ]
}

fn blob_strategy() -> impl Strategy<Value = Blob> {
    prop_oneof![
        6 => any::<u8>().prop_map(Blob::Valid),
        1 => Just(Blob::OtherInstance),
        2 => (any::<u8>(), any::<u16>()).prop_map(|(i, n)| Blob::Truncated(i, n)),
        3 => (any::<u8>(), any::<u16>(), 0..8u8).prop_map(|(i, p, b)| Blob::BitFlip(i, p, b)),
        1 => any::<u8>().prop_map(Blob::Extended),
        1 => (any::<u16>(), any::<u64>()).prop_map(|(n, s)| Blob::Random(n, s)),
        1 => Just(Blob::Empty),
        1 => any::<bool>().prop_map(Blob::NullBytes),
    ]
}

fn call_strategy() -> impl Strategy<Value = Call> {
    // Mostly valid arguments (so that the instance under test exists most of the time),
    // else any combination.
    let arguments = prop_oneof![
        4 => (Just(0u8), Just(0u8), Just(0u8), 0..4u8, 0..2u8, any::<bool>()),
        1 => (0..4u8, 0..3u8, 0..3u8, 0..4u8, 0..4u8, any::<bool>()),
    ];
    let instantiate = arguments.prop_map(|(name, kind, guid, resource, callbacks, logging_on)| {
        Call::Instantiate {
            name,
            kind,
            guid,
            resource,
            callbacks,
            logging_on,
        }
    });
    let debug_logging = (
        any::<bool>(),
        prop::collection::vec(0..CATEGORIES.len() as u8, 0..3),
        prop::bool::weighted(0.1),
    )
        .prop_map(|(on, categories, null_array)| Call::SetDebugLogging {
            on,
            categories,
            null_array,
        });
    let get = access_strategy().prop_flat_map(|access| {
        (
            prop::collection::vec(vr_for(access), 0..4),
            prop_oneof![8 => Just(0u8), 1 => Just(1u8), 1 => Just(2u8)],
        )
            .prop_map(move |(vrs, nulls)| Call::Get { access, vrs, nulls })
    });
    let set = access_strategy().prop_flat_map(|access| {
        (
            prop::collection::vec((vr_for(access), any::<u8>()), 0..4),
            prop_oneof![8 => Just(0u8), 1 => Just(1u8), 1 => Just(2u8)],
        )
            .prop_map(move |(items, nulls)| Call::Set {
                access,
                items,
                nulls,
            })
    });
    prop_oneof![
        2 => instantiate,
        1 => Just(Call::FreeInstance),
        2 => debug_logging,
        4 => (0..STARTS.len() as u8, any::<bool>())
            .prop_map(|(start, stop_defined)| Call::SetupExperiment { start, stop_defined }),
        6 => Just(Call::EnterInitializationMode),
        6 => Just(Call::ExitInitializationMode),
        2 => Just(Call::Terminate),
        2 => Just(Call::Reset),
        12 => get,
        14 => set,
        4 => pick_strategy().prop_map(Call::GetFmuState),
        3 => pick_strategy().prop_map(Call::SetFmuState),
        2 => pick_strategy().prop_map(Call::FreeFmuState),
        1 => (pick_strategy(), prop::bool::weighted(0.1)).prop_map(|(p, n)| Call::SerializedSize(p, n)),
        3 => (pick_strategy(), 0..4u8, prop::bool::weighted(0.1))
            .prop_map(|(p, s, n)| Call::Serialize(p, s, n)),
        3 => (blob_strategy(), pick_strategy()).prop_map(|(b, p)| Call::DeSerialize(b, p)),
        3 => (0..7u8).prop_map(Call::Unsupported),
        20 => (prop_oneof![12 => Just(0u8), 1 => 1..9u8], 0..STEPS.len() as u8)
            .prop_map(|(t, h)| Call::DoStep { t, h }),
        2 => (0..STATUS_KINDS.len() as u8, prop::bool::weighted(0.1))
            .prop_map(|(k, n)| Call::GetRealStatus(k, n)),
        1 => (0..STATUS_KINDS.len() as u8, prop::bool::weighted(0.1))
            .prop_map(|(k, n)| Call::GetBooleanStatus(k, n)),
        1 => Just(Call::TypesPlatformAndVersion),
        3 => Just(Call::RoundTrip),
        3 => (0..170u8, 0..170u8).prop_map(|(n, a)| Call::Configure(n, a)),
    ]
}

fn op_strategy() -> impl Strategy<Value = Op> {
    (prop::bool::weighted(0.03), call_strategy()).prop_map(|(null_component, call)| Op {
        null_component,
        call,
    })
}

// ---------------------------------------------------------------------------------------
// Running the calls against the FMU and the model.

static CALLS: AtomicU64 = AtomicU64::new(0);
/// Calls checked against the model, by state (instantiated, initialization mode, step
/// complete, terminated) and outcome (OK, refused): the coverage the run prints.
static COVERAGE: [[AtomicU64; 2]; 4] = [const { [const { AtomicU64::new(0) }; 2] }; 4];

/// Counts one call of an export.
macro_rules! call {
    ($e:expr) => {{
        CALLS.fetch_add(1, Ordering::Relaxed);
        $e
    }};
}

fn fail(msg: String) -> TestCaseError {
    TestCaseError::fail(msg)
}

fn same(a: f64, b: f64) -> bool {
    a.to_bits() == b.to_bits()
}

fn guid() -> CString {
    CString::new(GUID).unwrap()
}

fn callbacks(with_logger: bool) -> Box<fmi2CallbackFunctions> {
    Box::new(fmi2CallbackFunctions {
        logger: if with_logger {
            Some(fmi2::logger::callback_logger_handler)
        } else {
            None
        },
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    })
}

/// A second, initialised instance: its FMU state is foreign to the one under test, and its
/// serialized state is a valid blob of another instance.
struct Other {
    c: fmi2Component,
    state: fmi2FMUstate,
    blob: Vec<u8>,
    sim: Sim,
    _callbacks: Box<fmi2CallbackFunctions>,
}

impl Other {
    fn new() -> Self {
        let callbacks = callbacks(true);
        let name = c"other";
        let c = unsafe {
            x::fmi2Instantiate(
                name.as_ptr(),
                fmi2::fmi2Type_fmi2CoSimulation,
                guid().as_ptr(),
                std::ptr::null(),
                &*callbacks,
                0,
                0,
            )
        };
        assert!(!c.is_null());
        let mut sim = Sim::fresh();
        assert_eq!(unsafe { x::fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0) }, 0);
        assert_eq!(unsafe { x::fmi2EnterInitializationMode(c) }, 0);
        assert_eq!(unsafe { x::fmi2ExitInitializationMode(c) }, 0);
        sim.st = St::StepComplete;
        sim.ctrl = Some(PfcController::new(&sim.cfg).unwrap());
        let vrs = [1u32, 2];
        let values = [50.0, 3.0];
        assert_eq!(
            unsafe { x::fmi2SetReal(c, vrs.as_ptr(), 2, values.as_ptr()) },
            0
        );
        assert_eq!(
            sim.set(Access::Real, &[(1, Val::Real(50.0)), (2, Val::Real(3.0))]),
            Exp::Ok
        );
        for _ in 0..3 {
            let t = sim.time;
            assert_eq!(unsafe { x::fmi2DoStep(c, t, 0.01, 1) }, 0);
            assert_eq!(sim.do_step(t, 0.01), Exp::Ok);
        }
        let mut state: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(unsafe { x::fmi2GetFMUstate(c, &mut state) }, 0);
        let mut size = 0usize;
        assert_eq!(
            unsafe { x::fmi2SerializedFMUstateSize(c, state, &mut size) },
            0
        );
        let mut blob = vec![0u8; size];
        assert_eq!(
            unsafe { x::fmi2SerializeFMUstate(c, state, blob.as_mut_ptr().cast(), size) },
            0
        );
        Other {
            c,
            state,
            blob,
            sim,
            _callbacks: callbacks,
        }
    }
}

impl Drop for Other {
    fn drop(&mut self) {
        unsafe { x::fmi2FreeInstance(self.c) };
    }
}

/// A fake FMU-state pointer: aligned, never handed out, never to be dereferenced.
const FAKE_STATE: usize = 0x7000_0000_0010;

struct Harness {
    c: fmi2Component,
    good_callbacks: Box<fmi2CallbackFunctions>,
    no_logger: Box<fmi2CallbackFunctions>,
    sim: Sim,
    logging_on: bool,
    /// Whether logStatusError is on (refusals are then explained in the log).
    error_log: bool,
    /// Whether the instance gave its one warning about a step longer than the sample
    /// period (an instance's, not an FMU state's: fmi2Reset clears it).
    long_step_warned: bool,
    /// Live FMU states of the instance under test: address and content.
    states: Vec<(usize, Sim)>,
    /// Addresses of FMU states it freed.
    stale: Vec<usize>,
    /// Serialized states and what they hold.
    blobs: Vec<(Vec<u8>, Sim)>,
    other: Other,
    /// Calls in a row made without an instance.
    null_streak: u32,
}

impl Harness {
    fn new() -> Self {
        let good_callbacks = callbacks(true);
        let c = unsafe {
            x::fmi2Instantiate(
                c"under test".as_ptr(),
                fmi2::fmi2Type_fmi2CoSimulation,
                guid().as_ptr(),
                std::ptr::null(),
                &*good_callbacks,
                0,
                0,
            )
        };
        assert!(!c.is_null());
        Harness {
            c,
            good_callbacks,
            no_logger: callbacks(false),
            sim: Sim::fresh(),
            logging_on: false,
            error_log: true,
            long_step_warned: false,
            states: Vec::new(),
            stale: Vec::new(),
            blobs: Vec::new(),
            other: Other::new(),
            null_streak: 0,
        }
    }

    /// A live state: the newest one half of the time (so that chains like get, serialize,
    /// deserialize, set are frequent), else any.
    fn live(&self, i: u8) -> Option<usize> {
        let n = self.states.len();
        (n > 0).then(|| self.states[if i < 128 { n - 1 } else { i as usize % n }].0)
    }

    /// The FMU-state pointer for `pick` (NULL for the pointer-to-pointer cases).
    fn state_of(&self, pick: Pick) -> fmi2FMUstate {
        let address = match pick {
            Pick::NullPointer | Pick::Null => 0,
            Pick::Live(i) => self.live(i).unwrap_or(0),
            Pick::Foreign => self.other.state as usize,
            Pick::Stale(i) if !self.stale.is_empty() => self.stale[i as usize % self.stale.len()],
            Pick::Stale(_) | Pick::Fake => FAKE_STATE,
        };
        address as fmi2FMUstate
    }

    fn own(&self, state: fmi2FMUstate) -> Option<usize> {
        let a = state as usize;
        self.states.iter().position(|(s, _)| *s == a)
    }

    fn register(&mut self, address: usize, sim: Sim) {
        self.stale.retain(|&s| s != address);
        self.states.push((address, sim));
    }

    fn forget_all_states(&mut self) {
        for (a, _) in self.states.drain(..) {
            self.stale.push(a);
        }
    }

    /// Compares a status with the model: `legal` from the standard's table, `expected` from
    /// the documented behaviour of a legal call.
    fn check(
        &self,
        f: F,
        name: &str,
        status: fmi2::fmi2Status,
        expected: Exp,
    ) -> Result<(), TestCaseError> {
        let errors = take_errors();
        if self.c.is_null() {
            return if status == fmi2::fmi2Status_fmi2Error {
                Ok(())
            } else {
                Err(fail(format!("{name} on a NULL instance returned {status}")))
            };
        }
        let state = self.sim.st;
        COVERAGE[state as usize][usize::from(status != fmi2::fmi2Status_fmi2OK)]
            .fetch_add(1, Ordering::Relaxed);
        let illegal = errors.iter().any(|m| m.contains("illegal call sequence"));
        if !legal(f, state) {
            if status != fmi2::fmi2Status_fmi2Error {
                return Err(fail(format!(
                    "{name} in {state:?} is illegal but returned {status}"
                )));
            }
            if self.error_log && !illegal {
                return Err(fail(format!(
                    "{name} in {state:?} is illegal but was refused with {errors:?}"
                )));
            }
            return Ok(());
        }
        if illegal {
            return Err(fail(format!(
                "{name} in {state:?} is legal but was refused as illegal: {errors:?}"
            )));
        }
        match expected {
            Exp::Ok if status != fmi2::fmi2Status_fmi2OK => Err(fail(format!(
                "{name} in {state:?}: expected fmi2OK, got {status}: {errors:?}"
            ))),
            Exp::Warning if status != fmi2::fmi2Status_fmi2Warning => Err(fail(format!(
                "{name} in {state:?}: expected fmi2Warning, got {status}: {errors:?}"
            ))),
            Exp::Refused if status != fmi2::fmi2Status_fmi2Error => Err(fail(format!(
                "{name} in {state:?}: expected fmi2Error, got {status}"
            ))),
            Exp::Refused if self.error_log && !errors.iter().any(|m| m.starts_with(name)) => {
                Err(fail(format!(
                    "{name} in {state:?} refused without a message naming it: {errors:?}"
                )))
            }
            _ => Ok(()),
        }
    }

    fn run(&mut self, op: &Op) -> Result<(), TestCaseError> {
        take_errors();
        // Without an instance every call is refused the same way: after a few such calls, a
        // new instance.
        if self.c.is_null() {
            self.null_streak += 1;
            if self.null_streak > 3 {
                self.call(&Call::Instantiate {
                    name: 0,
                    kind: 0,
                    guid: 0,
                    resource: 0,
                    callbacks: 0,
                    logging_on: false,
                })?;
            }
        } else {
            self.null_streak = 0;
        }
        let saved = (self.c, self.sim.st);
        let null_component = op.null_component && !matches!(op.call, Call::Instantiate { .. });
        if null_component {
            self.c = std::ptr::null_mut();
        }
        let result = self.call(&op.call);
        if null_component {
            self.c = saved.0;
            if self.sim.st != saved.1 {
                return Err(fail("a call on NULL changed the state".into()));
            }
        }
        result
    }

    fn call(&mut self, call: &Call) -> Result<(), TestCaseError> {
        let c = self.c;
        match call {
            Call::Instantiate {
                name,
                kind,
                guid: g,
                resource,
                callbacks,
                logging_on,
            } => {
                if !self.c.is_null() {
                    call!(unsafe { x::fmi2FreeInstance(self.c) });
                    self.forget_all_states();
                }
                let names: [Option<&CStr>; 4] = [Some(c"pfc"), Some(c""), Some(c" \t"), None];
                let kinds = [
                    fmi2::fmi2Type_fmi2CoSimulation,
                    fmi2::fmi2Type_fmi2ModelExchange,
                    7,
                ];
                let right = guid();
                let guids: [Option<&CStr>; 3] = [Some(&right), Some(c"{not-this-fmu}"), None];
                let resources: [Option<&CStr>; 4] = [
                    None,
                    Some(c"file:///nonexistent/resources"),
                    Some(c"http://example.invalid/r"),
                    Some(c""),
                ];
                let ptr = |s: Option<&CStr>| s.map_or(std::ptr::null(), |s| s.as_ptr());
                let functions: *const fmi2CallbackFunctions = match callbacks {
                    0 | 1 => &*self.good_callbacks,
                    2 => &*self.no_logger,
                    _ => std::ptr::null(),
                };
                let n = names[*name as usize % 4];
                let k = kinds[*kind as usize % 3];
                let gd = guids[*g as usize % 3];
                let expected = matches!(n, Some(s) if !s.to_bytes().iter().all(u8::is_ascii_whitespace))
                    && k == fmi2::fmi2Type_fmi2CoSimulation
                    && *g as usize % 3 == 0
                    && *callbacks <= 1;
                let new = call!(unsafe {
                    x::fmi2Instantiate(
                        ptr(n),
                        k,
                        ptr(gd),
                        ptr(resources[*resource as usize % 4]),
                        functions,
                        0,
                        i32::from(*logging_on),
                    )
                });
                take_errors();
                self.c = new;
                if new.is_null() == expected {
                    return Err(fail(format!(
                        "fmi2Instantiate({n:?}, {k}, {gd:?}, callbacks {callbacks}) gave {new:?}"
                    )));
                }
                self.sim = Sim::fresh();
                self.logging_on = *logging_on;
                self.error_log = true;
                self.long_step_warned = false;
                Ok(())
            }
            Call::FreeInstance => {
                call!(unsafe { x::fmi2FreeInstance(c) });
                if !c.is_null() {
                    self.forget_all_states();
                    self.c = std::ptr::null_mut();
                }
                take_errors();
                Ok(())
            }
            Call::SetDebugLogging {
                on,
                categories,
                null_array,
            } => {
                let names: Vec<Option<&CStr>> = categories
                    .iter()
                    .map(|&i| CATEGORIES[i as usize % CATEGORIES.len()])
                    .collect();
                let ptrs: Vec<*const c_char> = names
                    .iter()
                    .map(|s| s.map_or(std::ptr::null(), |s| s.as_ptr()))
                    .collect();
                let array = if *null_array {
                    std::ptr::null()
                } else {
                    ptrs.as_ptr()
                };
                let status =
                    call!(unsafe { x::fmi2SetDebugLogging(c, i32::from(*on), ptrs.len(), array) });
                let known = |s: &CStr| CATEGORIES[..5].iter().any(|k| k.is_some_and(|k| k == s));
                let expected = if names.is_empty() {
                    self.error_log_after(*on, &[]);
                    Exp::Ok
                } else if *null_array || names.iter().any(|n| n.is_none_or(|s| !known(s))) {
                    Exp::Refused
                } else {
                    let list: Vec<&CStr> = names.iter().map(|n| n.unwrap()).collect();
                    self.error_log_after(*on, &list);
                    Exp::Ok
                };
                // The message (if any) of this call was logged under the settings before it.
                self.check(F::SetDebugLogging, "fmi2SetDebugLogging", status, expected)
            }
            Call::SetupExperiment {
                start,
                stop_defined,
            } => {
                let s = STARTS[*start as usize % STARTS.len()];
                let status = call!(unsafe {
                    x::fmi2SetupExperiment(c, 1, 1e-6, s, i32::from(*stop_defined), s - 1.0)
                });
                let expected = if s.is_finite() { Exp::Ok } else { Exp::Refused };
                self.check(F::SetupExperiment, "fmi2SetupExperiment", status, expected)?;
                if self.legal_ok(F::SetupExperiment, status) {
                    self.sim.start = s;
                    self.sim.time = s;
                }
                Ok(())
            }
            Call::EnterInitializationMode => {
                let status = call!(unsafe { x::fmi2EnterInitializationMode(c) });
                self.check(
                    F::EnterInitializationMode,
                    "fmi2EnterInitializationMode",
                    status,
                    Exp::Ok,
                )?;
                if self.legal_ok(F::EnterInitializationMode, status) {
                    self.sim.st = St::InitializationMode;
                }
                Ok(())
            }
            Call::ExitInitializationMode => {
                let status = call!(unsafe { x::fmi2ExitInitializationMode(c) });
                let designed = PfcController::new(&self.sim.cfg).ok();
                let expected = if designed.is_some() {
                    Exp::Ok
                } else {
                    Exp::Refused
                };
                self.check(
                    F::ExitInitializationMode,
                    "fmi2ExitInitializationMode",
                    status,
                    expected,
                )?;
                if self.legal_ok(F::ExitInitializationMode, status) {
                    self.sim.st = St::StepComplete;
                    self.sim.ctrl = designed;
                    self.sim.time = self.sim.start;
                    self.sim.next = 0;
                }
                Ok(())
            }
            Call::Terminate => {
                let status = call!(unsafe { x::fmi2Terminate(c) });
                self.check(F::Terminate, "fmi2Terminate", status, Exp::Ok)?;
                if self.legal_ok(F::Terminate, status) {
                    self.sim.st = St::Terminated;
                }
                Ok(())
            }
            Call::Reset => {
                let status = call!(unsafe { x::fmi2Reset(c) });
                self.check(F::Reset, "fmi2Reset", status, Exp::Ok)?;
                if self.legal_ok(F::Reset, status) {
                    self.sim = Sim::fresh();
                    self.error_log = true;
                    self.long_step_warned = false;
                }
                Ok(())
            }
            Call::Get { access, vrs, nulls } => self.get(*access, vrs, *nulls),
            Call::Set {
                access,
                items,
                nulls,
            } => self.set(*access, items, *nulls),
            Call::GetFmuState(pick) => {
                let mut slot = self.state_of(*pick);
                let ptr: *mut fmi2FMUstate = if matches!(pick, Pick::NullPointer) {
                    std::ptr::null_mut()
                } else {
                    &mut slot
                };
                let before = slot;
                let status = call!(unsafe { x::fmi2GetFMUstate(c, ptr) });
                let expected = match pick {
                    Pick::NullPointer => Exp::Refused,
                    _ if before.is_null() || self.own(before).is_some() => Exp::Ok,
                    _ => Exp::Refused,
                };
                self.check(F::GetFmuState, "fmi2GetFMUstate", status, expected)?;
                if self.legal_ok(F::GetFmuState, status) {
                    if before.is_null() {
                        if slot.is_null() || self.own(slot).is_some() {
                            return Err(fail(format!("fmi2GetFMUstate gave {slot:?}")));
                        }
                        self.register(slot as usize, self.sim.clone());
                    } else {
                        if slot != before {
                            return Err(fail("fmi2GetFMUstate moved an existing state".into()));
                        }
                        let i = self.own(before).unwrap();
                        self.states[i].1 = self.sim.clone();
                    }
                } else if slot != before {
                    return Err(fail("a refused fmi2GetFMUstate wrote *FMUstate".into()));
                }
                Ok(())
            }
            Call::SetFmuState(pick) => {
                let state = self.state_of(*pick);
                let status = call!(unsafe { x::fmi2SetFMUstate(c, state) });
                let own = self.own(state);
                let expected = if own.is_some() { Exp::Ok } else { Exp::Refused };
                self.check(F::SetFmuState, "fmi2SetFMUstate", status, expected)?;
                if self.legal_ok(F::SetFmuState, status) {
                    self.sim = self.states[own.unwrap()].1.clone();
                }
                Ok(())
            }
            Call::FreeFmuState(pick) => {
                let mut slot = self.state_of(*pick);
                let before = slot;
                let ptr: *mut fmi2FMUstate = if matches!(pick, Pick::NullPointer) {
                    std::ptr::null_mut()
                } else {
                    &mut slot
                };
                let status = call!(unsafe { x::fmi2FreeFMUstate(c, ptr) });
                let own = self.own(before);
                let expected = match pick {
                    Pick::NullPointer => Exp::Refused,
                    _ if before.is_null() || own.is_some() => Exp::Ok,
                    _ => Exp::Refused,
                };
                self.check(F::FreeFmuState, "fmi2FreeFMUstate", status, expected)?;
                if self.legal_ok(F::FreeFmuState, status) {
                    if !slot.is_null() {
                        return Err(fail("fmi2FreeFMUstate left *FMUstate set".into()));
                    }
                    if let Some(i) = own {
                        let (a, _) = self.states.swap_remove(i);
                        self.stale.push(a);
                    }
                }
                Ok(())
            }
            Call::SerializedSize(pick, null_size) => {
                let state = self.state_of(*pick);
                let mut size = usize::MAX;
                let ptr: *mut usize = if *null_size {
                    std::ptr::null_mut()
                } else {
                    &mut size
                };
                let status = call!(unsafe { x::fmi2SerializedFMUstateSize(c, state, ptr) });
                let expected = if self.own(state).is_some() && !null_size {
                    Exp::Ok
                } else {
                    Exp::Refused
                };
                self.check(
                    F::SerializedFmuStateSize,
                    "fmi2SerializedFMUstateSize",
                    status,
                    expected,
                )?;
                if self.legal_ok(F::SerializedFmuStateSize, status) && !(64..4096).contains(&size) {
                    return Err(fail(format!("implausible FMU state size {size}")));
                }
                Ok(())
            }
            Call::Serialize(pick, size_choice, null_bytes) => {
                let state = self.state_of(*pick);
                let own = self.own(state);
                // The size as a master gets it (only for a state the FMU knows).
                let mut needed = 0usize;
                if own.is_some() && legal(F::SerializedFmuStateSize, self.sim.st) {
                    let s = call!(unsafe { x::fmi2SerializedFMUstateSize(c, state, &mut needed) });
                    self.check(
                        F::SerializedFmuStateSize,
                        "fmi2SerializedFMUstateSize",
                        s,
                        Exp::Ok,
                    )?;
                }
                let size = match size_choice {
                    0 | 1 => needed,
                    2 => needed + 7,
                    _ => needed.saturating_sub(1),
                };
                let mut buffer = vec![0xa5u8; size.max(1)];
                let ptr = if *null_bytes {
                    std::ptr::null_mut()
                } else {
                    buffer.as_mut_ptr().cast()
                };
                let status = call!(unsafe { x::fmi2SerializeFMUstate(c, state, ptr, size) });
                let fits = own.is_some() && size >= needed && needed > 0;
                let expected = if fits && !null_bytes {
                    Exp::Ok
                } else {
                    Exp::Refused
                };
                self.check(
                    F::SerializeFmuState,
                    "fmi2SerializeFMUstate",
                    status,
                    expected,
                )?;
                if self.legal_ok(F::SerializeFmuState, status) {
                    if buffer[needed..size].iter().any(|&b| b != 0xa5) {
                        return Err(fail("fmi2SerializeFMUstate wrote past the state".into()));
                    }
                    buffer.truncate(needed);
                    let content = self.states[own.unwrap()].1.clone();
                    if self.blobs.len() >= 8 {
                        self.blobs.remove(0);
                    }
                    self.blobs.push((buffer, content));
                }
                Ok(())
            }
            Call::DeSerialize(blob, pick) => self.deserialize(*blob, *pick),
            Call::Unsupported(which) => {
                let (f, name, status) = match which % 7 {
                    0 => (
                        F::GetDirectionalDerivative,
                        "fmi2GetDirectionalDerivative",
                        call!(unsafe {
                            x::fmi2GetDirectionalDerivative(
                                c,
                                std::ptr::null(),
                                0,
                                std::ptr::null(),
                                0,
                                std::ptr::null(),
                                std::ptr::null_mut(),
                            )
                        }),
                    ),
                    1 => (
                        F::SetRealInputDerivatives,
                        "fmi2SetRealInputDerivatives",
                        call!(unsafe {
                            x::fmi2SetRealInputDerivatives(
                                c,
                                [1u32].as_ptr(),
                                1,
                                [1i32].as_ptr(),
                                [1.0f64].as_ptr(),
                            )
                        }),
                    ),
                    2 => (
                        F::GetRealOutputDerivatives,
                        "fmi2GetRealOutputDerivatives",
                        call!(unsafe {
                            x::fmi2GetRealOutputDerivatives(
                                c,
                                [3u32].as_ptr(),
                                1,
                                [1i32].as_ptr(),
                                [0.0f64; 1].as_mut_ptr(),
                            )
                        }),
                    ),
                    3 => (
                        F::CancelStep,
                        "fmi2CancelStep",
                        call!(unsafe { x::fmi2CancelStep(c) }),
                    ),
                    4 => {
                        let mut v = 0;
                        (
                            F::GetStatus,
                            "fmi2GetStatus",
                            call!(unsafe { x::fmi2GetStatus(c, 0, &mut v) }),
                        )
                    }
                    5 => {
                        let mut v = 0;
                        (
                            F::GetIntegerStatus,
                            "fmi2GetIntegerStatus",
                            call!(unsafe { x::fmi2GetIntegerStatus(c, 0, &mut v) }),
                        )
                    }
                    _ => {
                        let mut v: fmi2::fmi2String = std::ptr::null();
                        (
                            F::GetStringStatus,
                            "fmi2GetStringStatus",
                            call!(unsafe { x::fmi2GetStringStatus(c, 1, &mut v) }),
                        )
                    }
                };
                self.check(f, name, status, Exp::Refused)
            }
            Call::DoStep { t, h } => {
                let h = STEPS[*h as usize % STEPS.len()];
                let now = self.sim.time;
                let t = match t {
                    0 => now,
                    1 => now + 0.5,
                    2 => now - 0.5,
                    3 => now + 1e-3,
                    4 => 0.0,
                    5 => f64::NAN,
                    6 => f64::INFINITY,
                    7 => f64::NEG_INFINITY,
                    _ => now - 1e-3,
                };
                let status = call!(unsafe { x::fmi2DoStep(c, t, h, 1) });
                let mut after = self.sim.clone();
                let expected = if legal(F::DoStep, self.sim.st) {
                    match after.do_step(t, h) {
                        Exp::Ok
                            if !self.long_step_warned
                                && h > after.cfg.sample_period + {
                                    1e-6 * h.min(after.cfg.sample_period)
                                        + 1e-12 * self.sim.time.abs()
                                } =>
                        {
                            Exp::Warning
                        }
                        other => other,
                    }
                } else {
                    Exp::Refused
                };
                self.check(F::DoStep, "fmi2DoStep", status, expected)?;
                if expected == Exp::Warning && status == fmi2::fmi2Status_fmi2Warning {
                    self.long_step_warned = true;
                }
                if self.legal_ok(F::DoStep, status) {
                    self.sim = after;
                }
                Ok(())
            }
            Call::GetRealStatus(kind, null) => {
                let kind = STATUS_KINDS[*kind as usize % STATUS_KINDS.len()];
                let mut v = f64::NAN;
                let ptr: *mut f64 = if *null { std::ptr::null_mut() } else { &mut v };
                let status = call!(unsafe { x::fmi2GetRealStatus(c, kind, ptr) });
                let expected = if kind == fmi2::fmi2StatusKind_fmi2LastSuccessfulTime && !null {
                    Exp::Ok
                } else {
                    Exp::Refused
                };
                self.check(F::GetRealStatus, "fmi2GetRealStatus", status, expected)?;
                if self.legal_ok(F::GetRealStatus, status) && !same(v, self.sim.time) {
                    return Err(fail(format!(
                        "fmi2LastSuccessfulTime is {v}, the model's time {}",
                        self.sim.time
                    )));
                }
                Ok(())
            }
            Call::GetBooleanStatus(kind, null) => {
                let kind = STATUS_KINDS[*kind as usize % STATUS_KINDS.len()];
                let mut v = 7;
                let ptr: *mut i32 = if *null { std::ptr::null_mut() } else { &mut v };
                let status = call!(unsafe { x::fmi2GetBooleanStatus(c, kind, ptr) });
                let expected = if kind == fmi2::fmi2StatusKind_fmi2Terminated && !null {
                    Exp::Ok
                } else {
                    Exp::Refused
                };
                self.check(
                    F::GetBooleanStatus,
                    "fmi2GetBooleanStatus",
                    status,
                    expected,
                )?;
                if self.legal_ok(F::GetBooleanStatus, status) && v != 0 {
                    return Err(fail(format!("fmi2Terminated is {v}")));
                }
                Ok(())
            }
            Call::Configure(n1, alpha) => {
                self.call(&Call::Set {
                    access: Access::Integer,
                    items: vec![(14, *n1)],
                    nulls: 0,
                })?;
                self.call(&Call::Set {
                    access: Access::Real,
                    items: vec![(13, *alpha)],
                    nulls: 0,
                })
            }
            Call::RoundTrip => {
                self.call(&Call::GetFmuState(Pick::Null))?;
                self.call(&Call::Serialize(Pick::Live(0), 0, false))?;
                self.call(&Call::DeSerialize(Blob::Valid(0), Pick::Null))?;
                self.call(&Call::SetFmuState(Pick::Live(0)))
            }
            Call::TypesPlatformAndVersion => {
                // SAFETY: both return static NUL-terminated strings.
                let (p, v) = unsafe {
                    (
                        CStr::from_ptr(call!(x::fmi2GetTypesPlatform())),
                        CStr::from_ptr(call!(x::fmi2GetVersion())),
                    )
                };
                if p != c"default" || v != c"2.0" {
                    return Err(fail(format!("platform {p:?}, version {v:?}")));
                }
                Ok(())
            }
        }
    }

    /// Whether a call that passed [`Harness::check`] succeeded (so the model applies it).
    fn legal_ok(&self, f: F, status: fmi2::fmi2Status) -> bool {
        // fmi2Warning only where `check` expected it (a long first step): it succeeded.
        !self.c.is_null()
            && legal(f, self.sim.st)
            && matches!(
                status,
                fmi2::fmi2Status_fmi2OK | fmi2::fmi2Status_fmi2Warning
            )
    }

    /// The logStatusError setting after a successful fmi2SetDebugLogging (only in a state
    /// where the call is legal; otherwise the FMU changes nothing).
    fn error_log_after(&mut self, on: bool, names: &[&CStr]) {
        if self.c.is_null() || !legal(F::SetDebugLogging, self.sim.st) {
            return;
        }
        if names.is_empty() {
            self.error_log = on;
        }
        for n in names {
            if *n == c"logAll" || *n == c"logStatusError" {
                self.error_log = on;
            }
        }
    }

    fn get(&mut self, access: Access, vrs: &[u32], nulls: u8) -> Result<(), TestCaseError> {
        let c = self.c;
        let n = vrs.len();
        let vr_ptr = if nulls == 1 {
            std::ptr::null()
        } else {
            vrs.as_ptr()
        };
        let null_values = nulls == 2;
        let expected_values: Result<Vec<Val>, ()> = if n > 0 && nulls != 0 {
            Err(())
        } else {
            vrs.iter()
                .map(|&vr| match variable(vr) {
                    Some((ty, _)) if access.accepts(ty) => self.sim.get(vr),
                    _ => Err(()),
                })
                .collect()
        };
        let expected = if expected_values.is_ok() {
            Exp::Ok
        } else {
            Exp::Refused
        };
        let (status, got): (_, Vec<Val>) = match access {
            Access::Real => {
                let mut out = vec![f64::NAN; n];
                let p = if null_values {
                    std::ptr::null_mut()
                } else {
                    out.as_mut_ptr()
                };
                let s = call!(unsafe { x::fmi2GetReal(c, vr_ptr, n, p) });
                (s, out.into_iter().map(Val::Real).collect())
            }
            Access::Integer => {
                let mut out = vec![i32::MIN + 7; n];
                let p = if null_values {
                    std::ptr::null_mut()
                } else {
                    out.as_mut_ptr()
                };
                let s = call!(unsafe { x::fmi2GetInteger(c, vr_ptr, n, p) });
                (s, out.into_iter().map(Val::Int).collect())
            }
            Access::Boolean => {
                let mut out = vec![7; n];
                let p = if null_values {
                    std::ptr::null_mut()
                } else {
                    out.as_mut_ptr()
                };
                let s = call!(unsafe { x::fmi2GetBoolean(c, vr_ptr, n, p) });
                (s, out.into_iter().map(|b| Val::Bool(b != 0)).collect())
            }
            Access::String => {
                let mut out: Vec<fmi2::fmi2String> = vec![std::ptr::null(); n];
                let p = if null_values {
                    std::ptr::null_mut()
                } else {
                    out.as_mut_ptr()
                };
                let s = call!(unsafe { x::fmi2GetString(c, vr_ptr, n, p) });
                (s, Vec::new())
            }
        };
        let (f, name) = match access {
            Access::Real => (F::GetReal, "fmi2GetReal"),
            Access::Integer => (F::GetInteger, "fmi2GetInteger"),
            Access::Boolean => (F::GetBoolean, "fmi2GetBoolean"),
            Access::String => (F::GetString, "fmi2GetString"),
        };
        self.check(f, name, status, expected)?;
        if self.legal_ok(f, status) {
            let expected_values = expected_values.unwrap();
            for ((vr, g), e) in vrs.iter().zip(&got).zip(&expected_values) {
                let equal = match (g, e) {
                    (Val::Real(a), Val::Real(b)) => same(*a, *b),
                    _ => g == e,
                };
                if !equal {
                    return Err(fail(format!(
                        "{name}(vr {vr}) = {g:?}, the model has {e:?} (state {:?})",
                        self.sim.st
                    )));
                }
            }
        }
        Ok(())
    }

    fn set(&mut self, access: Access, items: &[(u32, u8)], nulls: u8) -> Result<(), TestCaseError> {
        let c = self.c;
        let vrs: Vec<u32> = items.iter().map(|&(vr, _)| vr).collect();
        let n = vrs.len();
        let vr_ptr = if nulls == 1 {
            std::ptr::null()
        } else {
            vrs.as_ptr()
        };
        let null_values = nulls == 2;
        let reals: Vec<f64> = items
            .iter()
            .map(|&(vr, i)| pick(i, plausible_reals(vr), REALS))
            .collect();
        let integers: Vec<i32> = items
            .iter()
            .map(|&(vr, i)| pick(i, plausible_integers(vr), INTEGERS))
            .collect();
        let booleans: Vec<i32> = items
            .iter()
            .map(|&(_, i)| BOOLEANS[i as usize % BOOLEANS.len()])
            .collect();
        let model_items: Vec<(u32, Val)> = match access {
            Access::Real => vrs
                .iter()
                .zip(&reals)
                .map(|(&v, &x)| (v, Val::Real(x)))
                .collect(),
            Access::Integer => vrs
                .iter()
                .zip(&integers)
                .map(|(&v, &x)| (v, Val::Int(x)))
                .collect(),
            Access::Boolean => vrs
                .iter()
                .zip(&booleans)
                .map(|(&v, &x)| (v, Val::Bool(x != 0)))
                .collect(),
            Access::String => vrs.iter().map(|&v| (v, Val::Bool(false))).collect(),
        };
        let strings: Vec<*const c_char> = vec![c"text".as_ptr(); n];
        let status = match access {
            Access::Real => call!(unsafe {
                x::fmi2SetReal(
                    c,
                    vr_ptr,
                    n,
                    if null_values {
                        std::ptr::null()
                    } else {
                        reals.as_ptr()
                    },
                )
            }),
            Access::Integer => call!(unsafe {
                x::fmi2SetInteger(
                    c,
                    vr_ptr,
                    n,
                    if null_values {
                        std::ptr::null()
                    } else {
                        integers.as_ptr()
                    },
                )
            }),
            Access::Boolean => call!(unsafe {
                x::fmi2SetBoolean(
                    c,
                    vr_ptr,
                    n,
                    if null_values {
                        std::ptr::null()
                    } else {
                        booleans.as_ptr()
                    },
                )
            }),
            Access::String => call!(unsafe {
                x::fmi2SetString(
                    c,
                    vr_ptr,
                    n,
                    if null_values {
                        std::ptr::null()
                    } else {
                        strings.as_ptr()
                    },
                )
            }),
        };
        let (f, name) = match access {
            Access::Real => (F::SetReal, "fmi2SetReal"),
            Access::Integer => (F::SetInteger, "fmi2SetInteger"),
            Access::Boolean => (F::SetBoolean, "fmi2SetBoolean"),
            Access::String => (F::SetString, "fmi2SetString"),
        };
        let mut after = self.sim.clone();
        let expected = if n > 0 && nulls != 0 {
            Exp::Refused
        } else if legal(f, self.sim.st) && access != Access::String {
            after.set(access, &model_items)
        } else if n == 0 {
            Exp::Ok
        } else {
            Exp::Refused
        };
        self.check(f, name, status, expected)?;
        if self.legal_ok(f, status) {
            self.sim = after;
        }
        Ok(())
    }

    fn deserialize(&mut self, blob: Blob, pick: Pick) -> Result<(), TestCaseError> {
        let c = self.c;
        let valid = |i: u8, h: &Harness| -> (Vec<u8>, Sim) {
            if h.blobs.is_empty() {
                (h.other.blob.clone(), h.other.sim.clone())
            } else {
                let n = h.blobs.len();
                h.blobs[if i < 128 { n - 1 } else { i as usize % n }].clone()
            }
        };
        let (bytes, content): (Option<Vec<u8>>, Option<Sim>) = match blob {
            Blob::Valid(i) => {
                let (b, s) = valid(i, self);
                (Some(b), Some(s))
            }
            Blob::OtherInstance => (Some(self.other.blob.clone()), Some(self.other.sim.clone())),
            Blob::Truncated(i, n) => {
                let (mut b, _) = valid(i, self);
                b.truncate(n as usize % b.len());
                (Some(b), None)
            }
            Blob::BitFlip(i, p, bit) => {
                let (mut b, _) = valid(i, self);
                let at = p as usize % b.len();
                b[at] ^= 1 << bit;
                (Some(b), None)
            }
            Blob::Extended(i) => {
                let (mut b, _) = valid(i, self);
                b.push(0);
                (Some(b), None)
            }
            Blob::Random(n, seed) => {
                let mut s = seed | 1;
                let b = (0..n % 2048)
                    .map(|_| {
                        s ^= s << 13;
                        s ^= s >> 7;
                        s ^= s << 17;
                        s as u8
                    })
                    .collect();
                (Some(b), None)
            }
            Blob::Empty => (Some(Vec::new()), None),
            Blob::NullBytes(_) => (None, None),
        };
        let (ptr, size) = match (&bytes, blob) {
            (Some(b), _) => (b.as_ptr(), b.len()),
            (None, Blob::NullBytes(sized)) => (std::ptr::null(), if sized { 100 } else { 0 }),
            (None, _) => unreachable!(),
        };
        let mut slot = self.state_of(pick);
        let before = slot;
        let slot_ptr: *mut fmi2FMUstate = if matches!(pick, Pick::NullPointer) {
            std::ptr::null_mut()
        } else {
            &mut slot
        };
        let status = call!(unsafe { x::fmi2DeSerializeFMUstate(c, ptr.cast(), size, slot_ptr) });
        let expected = if content.is_some() && !matches!(pick, Pick::NullPointer) {
            Exp::Ok
        } else {
            Exp::Refused
        };
        self.check(
            F::DeSerializeFmuState,
            "fmi2DeSerializeFMUstate",
            status,
            expected,
        )?;
        if self.legal_ok(F::DeSerializeFmuState, status) {
            let content = content.unwrap();
            match self.own(before) {
                Some(i) => {
                    if slot != before {
                        return Err(fail("deserializing into a state moved it".into()));
                    }
                    self.states[i].1 = content;
                }
                None => {
                    if slot.is_null() || self.own(slot).is_some() {
                        return Err(fail(format!("fmi2DeSerializeFMUstate gave {slot:?}")));
                    }
                    self.register(slot as usize, content);
                }
            }
        } else if slot != before {
            return Err(fail(
                "a refused fmi2DeSerializeFMUstate wrote *FMUstate".into(),
            ));
        }
        Ok(())
    }
}

impl Drop for Harness {
    fn drop(&mut self) {
        unsafe { x::fmi2FreeInstance(self.c) };
    }
}

#[test]
fn random_fmi_call_sequences_follow_the_standard_state_machine() {
    install_capture();
    let cases: u32 = std::env::var("RELIABILITY_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(if cfg!(debug_assertions) { 8 } else { 400 });
    let mut runner = TestRunner::new(Config {
        cases,
        failure_persistence: None,
        max_shrink_iters: 4096,
        ..Config::default()
    });
    let before = CALLS.load(Ordering::Relaxed);
    let started = std::time::Instant::now();
    let result = runner.run(&prop::collection::vec(op_strategy(), 300..400), |ops| {
        let mut h = Harness::new();
        for (i, op) in ops.iter().enumerate() {
            h.run(op)
                .map_err(|e| fail(format!("call {i} ({op:?}): {e}")))?;
        }
        Ok(())
    });
    let calls = CALLS.load(Ordering::Relaxed) - before;
    println!(
        "state-machine model test: {cases} sequences, {calls} FMI calls, {:.1} s",
        started.elapsed().as_secs_f64()
    );
    for (name, counts) in [
        "instantiated",
        "initializationMode",
        "stepComplete",
        "terminated",
    ]
    .iter()
    .zip(&COVERAGE)
    {
        println!(
            "  in {name}: {} fmi2OK, {} refused",
            counts[0].load(Ordering::Relaxed),
            counts[1].load(Ordering::Relaxed)
        );
    }
    if let Err(e) = result {
        panic!("{e}");
    }
    if !cfg!(debug_assertions) {
        assert!(calls >= 100_000, "only {calls} calls");
    }
}

#[test]
fn the_legal_table_has_one_row_per_function() {
    assert_eq!(LEGAL.len(), 30);
    for (i, (f, _)) in LEGAL.iter().enumerate() {
        assert!(LEGAL[..i].iter().all(|(g, _)| g != f), "{f:?} twice");
    }
}

/// The error messages of one call on a fresh instance driven to `state` by `setup`.
fn errors_of(
    setup: impl Fn(fmi2Component),
    call: impl Fn(fmi2Component) -> fmi2::fmi2Status,
) -> (fmi2::fmi2Status, Vec<String>) {
    install_capture();
    let callbacks = callbacks(true);
    let c = unsafe {
        x::fmi2Instantiate(
            c"regression".as_ptr(),
            fmi2::fmi2Type_fmi2CoSimulation,
            guid().as_ptr(),
            std::ptr::null(),
            &*callbacks,
            0,
            0,
        )
    };
    assert!(!c.is_null());
    setup(c);
    take_errors();
    let status = call(c);
    let errors = take_errors();
    unsafe { x::fmi2FreeInstance(c) };
    (status, errors)
}

/// Regression: fmi2GetReal, fmi2SetReal, fmi2SetDebugLogging, fmi2GetFMUstate and
/// fmi2SetFMUstate looked at their pointer arguments before the state, so an illegal call
/// with a NULL argument was reported as "argument is NULL" instead of an illegal call.
#[test]
fn an_illegal_call_is_refused_as_illegal_even_with_null_arguments() {
    let terminated = |c: fmi2Component| {
        assert_eq!(unsafe { x::fmi2EnterInitializationMode(c) }, 0);
        assert_eq!(unsafe { x::fmi2ExitInitializationMode(c) }, 0);
        assert_eq!(unsafe { x::fmi2Terminate(c) }, 0);
    };
    let cases: [(&str, &dyn Fn(fmi2Component) -> fmi2::fmi2Status); 3] = [
        ("fmi2GetReal", &|c| unsafe {
            x::fmi2GetReal(c, std::ptr::null(), 1, std::ptr::null_mut())
        }),
        ("fmi2GetInteger", &|c| unsafe {
            x::fmi2GetInteger(c, std::ptr::null(), 2, std::ptr::null_mut())
        }),
        ("fmi2GetBoolean", &|c| unsafe {
            x::fmi2GetBoolean(c, std::ptr::null(), 1, std::ptr::null_mut())
        }),
    ];
    for (name, call) in cases {
        let (status, errors) = errors_of(|_| {}, call);
        assert_eq!(status, fmi2::fmi2Status_fmi2Error);
        assert!(
            errors
                .iter()
                .any(|m| m.starts_with(name) && m.contains("illegal call sequence")),
            "{name} in instantiated: {errors:?}"
        );
    }
    let (status, errors) = errors_of(terminated, |c| unsafe {
        x::fmi2SetReal(c, std::ptr::null(), 1, std::ptr::null())
    });
    assert_eq!(status, fmi2::fmi2Status_fmi2Error);
    assert!(
        errors.iter().any(|m| m.contains("illegal call sequence")),
        "fmi2SetReal after fmi2Terminate: {errors:?}"
    );
}

/// Regression: state.rs allowed fmi2GetRealOutputDerivatives in stepComplete only; the
/// standard's table allows it after fmi2Terminate too, where this FMU must refuse it as not
/// supported (maxOutputDerivativeOrder = 0), not as an illegal call.
#[test]
fn output_derivatives_after_terminate_are_unsupported_not_illegal() {
    let terminated = |c: fmi2Component| {
        assert_eq!(unsafe { x::fmi2EnterInitializationMode(c) }, 0);
        assert_eq!(unsafe { x::fmi2ExitInitializationMode(c) }, 0);
        assert_eq!(unsafe { x::fmi2Terminate(c) }, 0);
    };
    let (status, errors) = errors_of(terminated, |c| {
        let mut v = [0.0];
        unsafe { x::fmi2GetRealOutputDerivatives(c, [3].as_ptr(), 1, [1].as_ptr(), v.as_mut_ptr()) }
    });
    assert_eq!(status, fmi2::fmi2Status_fmi2Error);
    assert!(
        errors.iter().any(|m| m.contains("not supported"))
            && !errors.iter().any(|m| m.contains("illegal call sequence")),
        "{errors:?}"
    );
}
