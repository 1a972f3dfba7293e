//! State-machine model test for the FMI 3.0 Co-Simulation interface: random sequences of
//! fmi3* calls through the C ABI of the PneumaticPFC exports, each status compared with a
//! small model written independently of the glue:
//!
//! - which call is legal in which state is the FMI 3.0 Co-Simulation state machine
//!   ([`legal`] below; ConfigurationMode is never reached, since this FMU has no structural
//!   parameters and refuses fmi3EnterConfigurationMode with that reason). A call it forbids
//!   must return fmi3Error with the message "illegal call sequence", and a call it allows
//!   must never be refused with that message;
//! - `eventModeUsed` (random per sequence): fmi3ExitInitializationMode goes to EventMode with
//!   it, to StepMode without; fmi3EnterEventMode is refused without it;
//! - the documented behaviour: a refused call changes nothing; NaN inputs, wrong `nValues`,
//!   out-of-range enumeration values and fixed parameters after initialization are refused;
//!   fmi3DoStep wants the current communication point and a positive, finite step, performs
//!   one controller update per sample instant in it and warns once about a step longer than
//!   the sample period; FMU states restore model and state (EventMode as StepMode), and
//!   serialized ones are checked completely before use;
//! - every value read back (`u`, the inputs, `time`, `observer`) equals the model's bit for
//!   bit; the model runs its own `pfc_core::PfcController`.
//!
//! `RELIABILITY_CASES` changes the number of sequences (`make reliability` runs it in
//! release).
#![allow(unsafe_code)]

use fmi::fmi3::binding::{fmi3FMUState, fmi3Instance, fmi3Status};
use pfc_core::{ObserverKind, PfcConfig, PfcController};
use pneumatic_pfc::fmi2::fmi3_exports as x;
use pneumatic_pfc::fmi2::fmi3_variables::INSTANTIATION_TOKEN;
use proptest::prelude::*;
use proptest::test_runner::{Config, TestCaseError, TestRunner};
use std::cell::RefCell;
use std::ffi::{c_char, c_void, CStr, CString};
use std::sync::atomic::{AtomicU64, Ordering};

/// The operations run by the model test (each one fmi3* call, or a few).
static OPERATIONS: AtomicU64 = AtomicU64::new(0);

const OK: fmi3Status = 0;
const WARNING: fmi3Status = 1;
const ERROR: fmi3Status = 3;
const TS: f64 = 0.01;
const VR_TIME: u32 = 0;
const VR_SETPOINT: u32 = 1;
const VR_POSITION: u32 = 2;
const VR_U: u32 = 3;
const VR_OBSERVER: u32 = 16;

thread_local! {
    static ERRORS: RefCell<Vec<String>> = const { RefCell::new(Vec::new()) };
}

/// The FMU's logger: keeps the error messages of this thread.
unsafe extern "C" fn log_message(
    _env: *mut c_void,
    status: fmi3Status,
    _category: *const c_char,
    message: *const c_char,
) {
    if status >= ERROR {
        // SAFETY: the FMU passes a NUL-terminated message.
        let text = unsafe { CStr::from_ptr(message) }
            .to_string_lossy()
            .into_owned();
        ERRORS.with(|e| e.borrow_mut().push(text));
    }
}

fn take_errors() -> Vec<String> {
    ERRORS.with(|e| std::mem::take(&mut *e.borrow_mut()))
}

/// The FMI 3.0 states this FMU can be in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum St {
    Instantiated,
    InitializationMode,
    EventMode,
    StepMode,
    Terminated,
}

/// The calls of the test.
#[derive(Debug, Clone)]
enum Op {
    EnterInit {
        start: f64,
        stop_before_start: bool,
    },
    ExitInit,
    EnterEventMode,
    UpdateDiscreteStates,
    EnterStepMode,
    DoStep {
        t_offset: f64,
        h: f64,
    },
    Terminate,
    Reset,
    GetFloat64 {
        wrong_n: bool,
    },
    SetInputs {
        setpoint: f64,
        position: f64,
    },
    SetObserver(i64),
    GetObserver,
    GetState,
    SetState(usize),
    FreeState(usize),
    SerializeRoundTrip {
        which: usize,
        corrupt: Option<usize>,
    },
    EnterConfigurationMode,
}

/// Which call is legal in which state (FMI 3.0.2, Co-Simulation), written out here.
fn legal(op: &Op, st: St) -> bool {
    use St::*;
    match op {
        Op::EnterInit { .. } => st == Instantiated,
        Op::ExitInit => st == InitializationMode,
        Op::EnterEventMode => st == StepMode,
        Op::UpdateDiscreteStates | Op::EnterStepMode => st == EventMode,
        Op::DoStep { .. } => st == StepMode,
        Op::Terminate => matches!(st, EventMode | StepMode),
        Op::Reset => true,
        Op::GetFloat64 { .. } | Op::GetObserver => st != Instantiated,
        Op::SetInputs { .. } | Op::SetObserver(_) => st != Terminated,
        Op::GetState | Op::SetState(_) | Op::FreeState(_) | Op::SerializeRoundTrip { .. } => true,
        Op::EnterConfigurationMode => matches!(st, Instantiated | StepMode),
    }
}

fn op_strategy() -> impl Strategy<Value = Op> {
    let real = prop_oneof![
        8 => -200.0f64..200.0,
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
    ];
    let step = prop_oneof![
        10 => Just(TS),
        2 => Just(2.0 * TS),
        2 => Just(3.0 * TS),
        1 => Just(0.0),
        1 => Just(-TS),
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
    ];
    prop_oneof![
        3 => (prop_oneof![Just(0.0), Just(1.5)], prop::bool::weighted(0.1))
            .prop_map(|(start, stop_before_start)| Op::EnterInit { start, stop_before_start }),
        3 => Just(Op::ExitInit),
        2 => Just(Op::EnterEventMode),
        2 => Just(Op::UpdateDiscreteStates),
        3 => Just(Op::EnterStepMode),
        20 => (prop_oneof![9 => Just(0.0), 1 => Just(TS)], step)
            .prop_map(|(t_offset, h)| Op::DoStep { t_offset, h }),
        1 => Just(Op::Terminate),
        1 => Just(Op::Reset),
        6 => prop::bool::weighted(0.1).prop_map(|wrong_n| Op::GetFloat64 { wrong_n }),
        10 => (real.clone(), real).prop_map(|(setpoint, position)| Op::SetInputs { setpoint, position }),
        2 => (1i64..=3).prop_map(Op::SetObserver),
        1 => Just(Op::GetObserver),
        2 => Just(Op::GetState),
        2 => (0usize..4).prop_map(Op::SetState),
        1 => (0usize..4).prop_map(Op::FreeState),
        2 => ((0usize..4), prop::option::weighted(0.5, 0usize..200))
            .prop_map(|(which, corrupt)| Op::SerializeRoundTrip { which, corrupt }),
        1 => Just(Op::EnterConfigurationMode),
    ]
}

/// The model of one instance.
#[derive(Debug, Clone)]
struct Sim {
    st: St,
    start: f64,
    time: f64,
    next_sample: u64,
    setpoint: f64,
    position: f64,
    observer: i64,
    ctrl: Option<PfcController>,
    u: f64,
}

impl Sim {
    fn new() -> Self {
        Sim {
            st: St::Instantiated,
            start: 0.0,
            time: 0.0,
            next_sample: 0,
            setpoint: 0.0,
            position: 0.0,
            observer: 2,
            ctrl: None,
            u: 0.0,
        }
    }
}

struct Harness {
    inst: fmi3Instance,
    event_mode: bool,
    sim: Sim,
    warned: bool,
    /// FMU states handed out, with the model at their capture.
    states: Vec<(fmi3FMUState, Sim)>,
}

impl Harness {
    fn new(event_mode: bool) -> Self {
        let name = CString::new("random").unwrap();
        let token = CString::new(INSTANTIATION_TOKEN).unwrap();
        // SAFETY: valid strings and a valid logger.
        let inst = unsafe {
            x::fmi3InstantiateCoSimulation(
                name.as_ptr(),
                token.as_ptr(),
                std::ptr::null(),
                false,
                false,
                event_mode,
                true,
                std::ptr::null(),
                0,
                std::ptr::null_mut(),
                Some(log_message),
                None,
            )
        };
        assert!(!inst.is_null());
        Harness {
            inst,
            event_mode,
            sim: Sim::new(),
            warned: false,
            states: Vec::new(),
        }
    }

    /// Runs `op`; checks the status and the values against the model.
    fn run(&mut self, op: &Op) -> Result<(), String> {
        take_errors();
        OPERATIONS.fetch_add(1, Ordering::Relaxed);
        let is_legal = legal(op, self.sim.st);
        let (status, expected) = self.call(op, is_legal)?;
        let errors = take_errors();
        let illegal_msg = errors.iter().any(|m| m.contains("illegal call sequence"));
        if !is_legal {
            if status != ERROR || !illegal_msg {
                return Err(format!(
                    "illegal in {:?} but status {status}, messages {errors:?}",
                    self.sim.st
                ));
            }
            return Ok(());
        }
        if illegal_msg {
            return Err(format!(
                "legal in {:?} but refused as illegal: {errors:?}",
                self.sim.st
            ));
        }
        if status != expected {
            return Err(format!(
                "status {status}, the model expects {expected} (state {:?}); messages {errors:?}",
                self.sim.st
            ));
        }
        if status == ERROR && errors.is_empty() {
            return Err("refused without a message".into());
        }
        Ok(())
    }

    /// Makes the call; returns its status and the status the model expects (updating the
    /// model when the call is legal).
    fn call(&mut self, op: &Op, is_legal: bool) -> Result<(fmi3Status, fmi3Status), String> {
        let inst = self.inst;
        let sim = &mut self.sim;
        // SAFETY (every call below): a live instance, pointers to locals of the right sizes.
        Ok(match op {
            Op::EnterInit {
                start,
                stop_before_start,
            } => {
                let stop = if *stop_before_start {
                    start - 1.0
                } else {
                    start + 10.0
                };
                let s =
                    unsafe { x::fmi3EnterInitializationMode(inst, false, 0.0, *start, true, stop) };
                let e = if *stop_before_start { ERROR } else { OK };
                if is_legal && e == OK {
                    sim.st = St::InitializationMode;
                    sim.start = *start;
                    sim.time = *start;
                }
                (s, e)
            }
            Op::ExitInit => {
                let s = unsafe { x::fmi3ExitInitializationMode(inst) };
                if is_legal {
                    let mut cfg = PfcConfig::paper();
                    cfg.observer = if sim.observer == 1 {
                        ObserverKind::FullOrder
                    } else {
                        ObserverKind::ReducedOrder
                    };
                    sim.ctrl = Some(PfcController::new(&cfg).map_err(|e| e.to_string())?);
                    sim.time = sim.start;
                    sim.next_sample = 0;
                    sim.st = if self.event_mode {
                        St::EventMode
                    } else {
                        St::StepMode
                    };
                }
                (s, OK)
            }
            Op::EnterEventMode => {
                let s = unsafe { x::fmi3EnterEventMode(inst) };
                let e = if self.event_mode { OK } else { ERROR };
                if is_legal && e == OK {
                    sim.st = St::EventMode;
                }
                (s, e)
            }
            Op::UpdateDiscreteStates => {
                let mut flags = [true; 5];
                let mut next = -1.0;
                let [a, b, c, d, f] = &mut flags;
                let s = unsafe { x::fmi3UpdateDiscreteStates(inst, a, b, c, d, f, &mut next) };
                if is_legal && s == OK && flags != [false; 5] {
                    return Err(format!("fmi3UpdateDiscreteStates flags {flags:?}"));
                }
                (s, OK)
            }
            Op::EnterStepMode => {
                let s = unsafe { x::fmi3EnterStepMode(inst) };
                if is_legal {
                    sim.st = St::StepMode;
                }
                (s, OK)
            }
            Op::DoStep { t_offset, h } => {
                let t = sim.time + t_offset;
                let (mut ev, mut term, mut early, mut last) = (true, true, true, -1.0);
                let s = unsafe {
                    x::fmi3DoStep(inst, t, *h, true, &mut ev, &mut term, &mut early, &mut last)
                };
                let valid = *t_offset == 0.0 && *h > 0.0 && h.is_finite();
                let mut e = if valid { OK } else { ERROR };
                if is_legal && valid {
                    let samples = (*h / TS).round() as u64;
                    let ctrl = sim.ctrl.as_mut().ok_or("stepping without a controller")?;
                    for _ in 0..samples {
                        sim.u = ctrl
                            .update(sim.setpoint, sim.position)
                            .map_err(|e| e.to_string())?;
                    }
                    sim.next_sample += samples;
                    sim.time = t + h;
                    if samples > 1 && !self.warned {
                        self.warned = true;
                        e = WARNING;
                    }
                }
                if is_legal && (ev || term || early || last.to_bits() != sim.time.to_bits()) {
                    return Err(format!(
                        "fmi3DoStep out-arguments {ev} {term} {early} {last} (time {})",
                        sim.time
                    ));
                }
                (s, e)
            }
            Op::Terminate => {
                let s = unsafe { x::fmi3Terminate(inst) };
                if is_legal {
                    sim.st = St::Terminated;
                }
                (s, OK)
            }
            Op::Reset => {
                let s = unsafe { x::fmi3Reset(inst) };
                *sim = Sim::new();
                self.warned = false;
                (s, OK)
            }
            Op::GetFloat64 { wrong_n } => {
                let vrs = [VR_U, VR_SETPOINT, VR_POSITION, VR_TIME];
                let mut out = [f64::NAN; 5];
                let n = if *wrong_n { 5 } else { 4 };
                let s = unsafe { x::fmi3GetFloat64(inst, vrs.as_ptr(), 4, out.as_mut_ptr(), n) };
                if is_legal && s == OK {
                    let want = [sim.u, sim.setpoint, sim.position, sim.time];
                    if out[..4]
                        .iter()
                        .zip(&want)
                        .any(|(a, b)| a.to_bits() != b.to_bits())
                    {
                        return Err(format!("values {:?}, model {want:?}", &out[..4]));
                    }
                }
                (s, if *wrong_n { ERROR } else { OK })
            }
            Op::SetInputs { setpoint, position } => {
                let vrs = [VR_SETPOINT, VR_POSITION];
                let values = [*setpoint, *position];
                let s = unsafe { x::fmi3SetFloat64(inst, vrs.as_ptr(), 2, values.as_ptr(), 2) };
                let finite = setpoint.is_finite() && position.is_finite();
                if is_legal && finite {
                    sim.setpoint = *setpoint;
                    sim.position = *position;
                }
                (s, if finite { OK } else { ERROR })
            }
            Op::SetObserver(v) => {
                let s = unsafe { x::fmi3SetInt64(inst, &VR_OBSERVER, 1, v, 1) };
                let settable = matches!(sim.st, St::Instantiated | St::InitializationMode);
                let e = if settable && (1..=2).contains(v) {
                    OK
                } else {
                    ERROR
                };
                if is_legal && e == OK {
                    sim.observer = *v;
                }
                (s, e)
            }
            Op::GetObserver => {
                let mut v = 0i64;
                let s = unsafe { x::fmi3GetInt64(inst, &VR_OBSERVER, 1, &mut v, 1) };
                if is_legal && v != sim.observer {
                    return Err(format!("observer {v}, model {}", sim.observer));
                }
                (s, OK)
            }
            Op::GetState => {
                let mut state: fmi3FMUState = std::ptr::null_mut();
                let s = unsafe { x::fmi3GetFMUState(inst, &mut state) };
                if is_legal {
                    self.states.push((state, sim.clone()));
                }
                (s, OK)
            }
            Op::SetState(i) => match self.states.get(*i) {
                Some((state, saved)) => {
                    let s = unsafe { x::fmi3SetFMUState(inst, *state) };
                    if is_legal {
                        *sim = saved.clone();
                        if sim.st == St::EventMode {
                            sim.st = St::StepMode;
                        }
                    }
                    (s, OK)
                }
                None => (
                    unsafe { x::fmi3SetFMUState(inst, std::ptr::null_mut()) },
                    ERROR,
                ),
            },
            Op::FreeState(i) => {
                if *i < self.states.len() {
                    let (mut state, _) = self.states.remove(*i);
                    let s = unsafe { x::fmi3FreeFMUState(inst, &mut state) };
                    if s == OK && !state.is_null() {
                        return Err("fmi3FreeFMUState left *FMUState set".into());
                    }
                    (s, OK)
                } else {
                    let mut null: fmi3FMUState = std::ptr::null_mut();
                    (unsafe { x::fmi3FreeFMUState(inst, &mut null) }, OK)
                }
            }
            Op::SerializeRoundTrip { which, corrupt } => {
                let Some((state, saved)) = self.states.get(*which).map(|(s, m)| (*s, m.clone()))
                else {
                    let mut size = 0usize;
                    return Ok((
                        unsafe {
                            x::fmi3SerializedFMUStateSize(inst, std::ptr::null_mut(), &mut size)
                        },
                        ERROR,
                    ));
                };
                let mut size = 0usize;
                let s = unsafe { x::fmi3SerializedFMUStateSize(inst, state, &mut size) };
                if !is_legal || s != OK {
                    return Ok((s, OK));
                }
                let mut bytes = vec![0u8; size];
                let s = unsafe { x::fmi3SerializeFMUState(inst, state, bytes.as_mut_ptr(), size) };
                if s != OK {
                    return Ok((s, OK));
                }
                if let Some(at) = corrupt {
                    let at = at % bytes.len();
                    bytes[at] ^= 0x41;
                }
                let mut new: fmi3FMUState = std::ptr::null_mut();
                let s = unsafe {
                    x::fmi3DeserializeFMUState(inst, bytes.as_ptr(), bytes.len(), &mut new)
                };
                if s == OK {
                    self.states.push((new, saved));
                } else if !new.is_null() {
                    return Err("a refused deserialization handed out a state".into());
                }
                (s, if corrupt.is_some() { ERROR } else { OK })
            }
            Op::EnterConfigurationMode => (unsafe { x::fmi3EnterConfigurationMode(inst) }, ERROR),
        })
    }
}

impl Drop for Harness {
    fn drop(&mut self) {
        // SAFETY: the instance is live; it frees its FMU states.
        unsafe { x::fmi3FreeInstance(self.inst) };
    }
}

#[test]
fn random_fmi3_call_sequences_follow_the_fmi3_state_machine() {
    let cases: u32 = std::env::var("RELIABILITY_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(if cfg!(debug_assertions) { 16 } else { 400 });
    let mut runner = TestRunner::new(Config {
        cases,
        failure_persistence: None,
        max_shrink_iters: 2048,
        ..Config::default()
    });
    let strategy = (
        any::<bool>(),
        prop::collection::vec(op_strategy(), 200..300),
    );
    let before = OPERATIONS.load(Ordering::Relaxed);
    let started = std::time::Instant::now();
    let result = runner.run(&strategy, |(event_mode, ops)| {
        let mut h = Harness::new(event_mode);
        for (i, op) in ops.iter().enumerate() {
            h.run(op)
                .map_err(|e| TestCaseError::fail(format!("call {i} ({op:?}): {e}")))?;
        }
        Ok(())
    });
    println!(
        "FMI 3 state-machine model test: {cases} sequences, {} operations, {:.1} s",
        OPERATIONS.load(Ordering::Relaxed) - before,
        started.elapsed().as_secs_f64()
    );
    if let Err(e) = result {
        panic!("{e}");
    }
}

#[test]
fn null_and_foreign_instances_are_refused_by_every_kind_of_call() {
    let mut fake = [0u64; 16];
    for inst in [std::ptr::null_mut(), fake.as_mut_ptr().cast::<c_void>()] {
        let (mut ev, mut term, mut early, mut last) = (false, false, false, 0.0);
        // SAFETY: the FMU must refuse these pointers without dereferencing more than the
        // marker of a live instance.
        unsafe {
            assert_eq!(
                x::fmi3DoStep(inst, 0.0, TS, true, &mut ev, &mut term, &mut early, &mut last),
                ERROR
            );
            assert_eq!(x::fmi3Reset(inst), ERROR);
            assert_eq!(x::fmi3EnterStepMode(inst), ERROR);
            let mut v = 0.0;
            assert_eq!(x::fmi3GetFloat64(inst, &VR_U, 1, &mut v, 1), ERROR);
            assert_eq!(x::fmi3EnterContinuousTimeMode(inst), ERROR);
            x::fmi3FreeInstance(inst);
        }
    }
}
