//! One FMU instance, in safe Rust: the state machine, variable access, sampling and FMU
//! state. The C exports in [`crate::exports`] only convert pointers and call these
//! methods; nothing here touches a raw pointer.

use crate::ffi::LoggerCallback;
use crate::logger::{Category, Logger};
use crate::state::{allowed, Call, FmiState};
use crate::variables::{Causality, Kind, Variability, VariableInfo};
use crate::{Model, Status, Var, VariableTable};

/// A variable's value, typed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Value {
    /// `fmi2Real`.
    Real(f64),
    /// `fmi2Integer` or enumeration.
    Integer(i32),
    /// `fmi2Boolean`.
    Boolean(bool),
}

/// Everything an FMU state (fmi2GetFMUstate, serialization) captures.
#[derive(Debug, Clone, PartialEq)]
pub struct Simulation<M> {
    /// Where the instance is in the FMI state machine.
    pub phase: FmiState,
    /// Start time from fmi2SetupExperiment, s.
    pub start_time: f64,
    /// The current communication point, s.
    pub time: f64,
    /// Index `k` of the next sample, at `start_time + k * sample_period`.
    pub next_sample: u64,
    /// The model.
    pub model: M,
}

impl<M: Model> Simulation<M> {
    /// A freshly instantiated FMU with the model at `start`.
    pub fn new(start: M) -> Self {
        Simulation {
            phase: FmiState::Instantiated,
            start_time: 0.0,
            time: 0.0,
            next_sample: 0,
            model: start,
        }
    }
}

/// An opaque FMU state handed out by fmi2GetFMUstate.
#[derive(Debug, Clone, PartialEq)]
pub struct Snapshot<M>(pub Simulation<M>);

/// The largest sample index `k` a step may reach: up to 2^53, `k` and the instants
/// `start + k * Ts` are exact in an f64; fmi2DoStep refuses steps that would go beyond it.
pub const MAX_SAMPLE_INDEX: f64 = 9_007_199_254_740_992.0;

/// One FMU instance of model `M`.
#[derive(Debug)]
pub struct Instance<M: Model> {
    logger: Logger,
    logging_on: bool,
    /// The model as instantiated (its start values), for fmi2Reset.
    start: M,
    sim: Simulation<M>,
    /// Addresses of the FMU states this instance handed out and has not freed: a state
    /// pointer is only used after it is found here.
    snapshots: Vec<usize>,
}

impl<M: Model> Instance<M> {
    /// A new instance (fmi2Instantiate after its arguments were checked) whose model starts
    /// as `start`.
    pub fn new(name: &str, logger: LoggerCallback, logging_on: bool, start: M) -> Self {
        Instance {
            logger: Logger::new(logger, name, logging_on),
            logging_on,
            start: start.clone(),
            sim: Simulation::new(start),
            snapshots: Vec::new(),
        }
    }

    /// The state captured by an FMU state.
    pub fn simulation(&self) -> &Simulation<M> {
        &self.sim
    }

    /// Logs `message` in the error category.
    pub fn log_error(&self, message: std::fmt::Arguments<'_>) {
        self.logger.log(Status::Error, Category::Error, message);
    }

    /// Logs an error of `call` and returns `Status::Error`.
    pub fn refuse(&self, call: Call, message: std::fmt::Arguments<'_>) -> Status {
        self.log_error(format_args!("{}: {}", call.name(), message));
        Status::Error
    }

    /// Checks that `call` is legal now; logs and returns `Err(Status::Error)` otherwise.
    ///
    /// On every call's hot path: inlined, with the logging and the refusal out of line.
    #[inline(always)]
    pub fn check(&self, call: Call) -> Result<(), Status> {
        if self.logger.is_enabled(Category::Calls) {
            self.log_call(call);
        }
        if allowed(call, self.sim.phase) {
            Ok(())
        } else {
            Err(self.refuse_illegal(call))
        }
    }

    /// Logs `call` in the `logCalls` category.
    #[cold]
    #[inline(never)]
    fn log_call(&self, call: Call) {
        self.logger
            .log(Status::Ok, Category::Calls, format_args!("{}", call.name()));
    }

    /// Refuses `call`, which is illegal in the current state.
    #[cold]
    #[inline(never)]
    fn refuse_illegal(&self, call: Call) -> Status {
        self.refuse(
            call,
            format_args!(
                "illegal call sequence: not allowed in state {:?}",
                self.sim.phase
            ),
        )
    }

    /// Marks the instance unusable after an internal failure.
    pub fn set_fatal(&mut self, what: &str) {
        self.sim.phase = FmiState::Fatal;
        self.logger.log(
            Status::Fatal,
            Category::Fatal,
            format_args!("{what}: internal error; the instance can only be freed"),
        );
    }

    /// fmi2SetDebugLogging.
    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> Status {
        if let Err(s) = self.check(Call::SetDebugLogging) {
            return s;
        }
        match self.logger.set_categories(on, categories) {
            Ok(()) => Status::Ok,
            Err(name) => self.refuse(
                Call::SetDebugLogging,
                format_args!("unknown log category {name:?}"),
            ),
        }
    }

    /// fmi2SetupExperiment. The stop time is not needed: the model runs as long as it is
    /// stepped.
    pub fn setup_experiment(&mut self, start_time: f64) -> Status {
        if let Err(s) = self.check(Call::SetupExperiment) {
            return s;
        }
        if !start_time.is_finite() {
            return self.refuse(
                Call::SetupExperiment,
                format_args!("startTime = {start_time} must be finite"),
            );
        }
        self.sim.start_time = start_time;
        self.sim.time = start_time;
        Status::Ok
    }

    /// fmi2EnterInitializationMode.
    pub fn enter_initialization_mode(&mut self) -> Status {
        if let Err(s) = self.check(Call::EnterInitializationMode) {
            return s;
        }
        self.sim.phase = FmiState::InitializationMode;
        Status::Ok
    }

    /// fmi2ExitInitializationMode: initialises the model; an invalid configuration is
    /// refused with the model's message and the instance stays in initialization mode, so
    /// the parameter can be corrected.
    pub fn exit_initialization_mode(&mut self) -> Status {
        if let Err(s) = self.check(Call::ExitInitializationMode) {
            return s;
        }
        let mut model = self.sim.model.clone();
        if let Err(e) = model.initialize() {
            return self.refuse(Call::ExitInitializationMode, format_args!("{e}"));
        }
        if !(model.sample_period() > 0.0 && model.sample_period().is_finite()) {
            return self.refuse(
                Call::ExitInitializationMode,
                format_args!("the sample period must be positive and finite"),
            );
        }
        self.sim.model = model;
        self.sim.time = self.sim.start_time;
        self.sim.next_sample = 0;
        self.sim.phase = FmiState::StepComplete;
        Status::Ok
    }

    /// fmi2Terminate.
    pub fn terminate(&mut self) -> Status {
        if let Err(s) = self.check(Call::Terminate) {
            return s;
        }
        self.sim.phase = FmiState::Terminated;
        Status::Ok
    }

    /// fmi2Reset: back to the freshly instantiated state (FMU states handed out stay valid).
    pub fn reset(&mut self) -> Status {
        if let Err(s) = self.check(Call::Reset) {
            return s;
        }
        self.sim = Simulation::new(self.start.clone());
        self.logger.reset(self.logging_on);
        Status::Ok
    }

    /// Checks that `value` may be written to `info` now, without writing it.
    #[inline(always)]
    fn check_set(&self, info: &VariableInfo<Var<M>>, value: Value) -> Result<(), String> {
        let phase = self.sim.phase;
        let settable = match (info.causality, info.variability) {
            (Causality::Input, _) | (Causality::Parameter, Variability::Tunable) => true,
            (Causality::Parameter, Variability::Fixed) => phase != FmiState::StepComplete,
            _ => false,
        };
        if !settable {
            return Err(match info.causality {
                Causality::Parameter => format!(
                    "{} is a fixed parameter and cannot be set after initialization",
                    info.name
                ),
                _ => format!("{} ({:?}) cannot be set", info.name, info.causality),
            });
        }
        if let Value::Real(v) = value {
            if !v.is_finite() {
                return Err(format!(
                    "{} = {v} refused: the value must be finite",
                    info.name
                ));
            }
        }
        self.sim
            .model
            .check(info.variable, value)
            .map_err(|e| format!("{} = {}", info.name, e))
    }

    /// Looks up `vr` and checks its type against the accessor `accepts`.
    #[inline]
    fn variable(
        &self,
        vr: u32,
        accepts: impl Fn(Kind) -> bool,
    ) -> Result<&'static VariableInfo<Var<M>>, String> {
        let info = M::Table::lookup(vr).ok_or_else(|| format!("unknown value reference {vr}"))?;
        if accepts(info.kind) {
            Ok(info)
        } else {
            Err(format!(
                "value reference {vr} ({}) is of type {:?}, not accessible with this function",
                info.name, info.kind
            ))
        }
    }

    /// fmi2Get{Real,Integer,Boolean,String}: fills `out` (same length as `vrs`) through
    /// `convert`.
    #[inline]
    pub fn get<T>(
        &self,
        call: Call,
        vrs: &[u32],
        out: &mut [T],
        accepts: impl Fn(Kind) -> bool + Copy,
        convert: impl Fn(Value) -> Option<T>,
    ) -> Status {
        if let Err(s) = self.check(call) {
            return s;
        }
        for (&vr, slot) in vrs.iter().zip(out.iter_mut()) {
            let result = self
                .variable(vr, accepts)
                .and_then(|info| self.sim.model.get(info.variable))
                .and_then(|v| {
                    convert(v).ok_or_else(|| format!("value reference {vr} has another type"))
                });
            match result {
                Ok(v) => *slot = v,
                Err(msg) => return self.refuse(call, format_args!("{msg}")),
            }
        }
        Status::Ok
    }

    /// fmi2Set{Real,Integer,Boolean,String}: all values are checked first; if any is
    /// refused, nothing is written. Tunable parameters set while stepping are applied to a
    /// copy of the model, which replaces it only if [`Model::retune`] accepts them.
    #[inline]
    pub fn set<T: Copy>(
        &mut self,
        call: Call,
        vrs: &[u32],
        values: &[T],
        accepts: impl Fn(Kind) -> bool + Copy,
        wrap: impl Fn(T) -> Value + Copy,
    ) -> Status {
        if let Err(s) = self.check(call) {
            return s;
        }
        let mut retune = false;
        for (&vr, &v) in vrs.iter().zip(values) {
            let result = self
                .variable(vr, accepts)
                .and_then(|info| self.check_set(info, wrap(v)).map(|()| info));
            match result {
                Ok(info) => retune |= info.causality == Causality::Parameter,
                Err(msg) => return self.refuse(call, format_args!("{msg}")),
            }
        }
        if retune && self.sim.phase == FmiState::StepComplete {
            let mut model = self.sim.model.clone();
            store(&mut model, vrs, values, wrap);
            if let Err(e) = model.retune() {
                return self.refuse(call, format_args!("{e}; nothing was changed"));
            }
            self.sim.model = model;
        } else {
            store(&mut self.sim.model, vrs, values, wrap);
        }
        Status::Ok
    }

    /// Applies start values given by name (`name = value` lines), before initialisation.
    /// Every name must be a parameter of the model; on error nothing is changed and the
    /// message names the line.
    pub fn apply_start_values(&mut self, text: &str) -> Result<(), String> {
        let mut model = self.sim.model.clone();
        for (number, line) in text.lines().enumerate() {
            let line = line.split('#').next().unwrap_or("").trim();
            if line.is_empty() {
                continue;
            }
            let at = |msg: String| format!("start values, line {}: {msg}", number + 1);
            let (name, value) = line
                .split_once('=')
                .ok_or_else(|| at(format!("expected `name = value`, found {line:?}")))?;
            let (name, value) = (name.trim(), value.trim());
            let info = M::Table::all()
                .iter()
                .find(|v| v.name == name)
                .ok_or_else(|| at(format!("unknown variable {name:?}")))?;
            if info.causality != Causality::Parameter {
                return Err(at(format!("{name} is not a parameter")));
            }
            let parsed = match info.kind {
                Kind::Real => value.parse().ok().map(Value::Real),
                Kind::Integer | Kind::Enumeration => value.parse().ok().map(Value::Integer),
                Kind::Boolean => match value {
                    "true" | "1" => Some(Value::Boolean(true)),
                    "false" | "0" => Some(Value::Boolean(false)),
                    _ => None,
                },
                Kind::String => None,
            }
            .ok_or_else(|| {
                at(format!(
                    "{value:?} is not a valid {:?} for {name}",
                    info.kind
                ))
            })?;
            if let Value::Real(v) = parsed {
                if !v.is_finite() {
                    return Err(at(format!("{name} = {v} must be finite")));
                }
            }
            model.check(info.variable, parsed).map_err(&at)?;
            model.set(info.variable, parsed);
        }
        self.start = model.clone();
        self.sim.model = model;
        Ok(())
    }

    /// The tolerance for comparing communication points with sample instants: float noise
    /// in `t + h`, far below any step or sample period.
    fn time_tolerance(&self, step: f64) -> f64 {
        1e-6 * step.min(self.sim.model.sample_period()) + 1e-12 * self.sim.time.abs()
    }

    /// fmi2DoStep: performs every sample whose instant `t_k = start + k * sample_period`
    /// lies in `[t, t + h)`, with the inputs as set before this call.
    #[inline]
    pub fn do_step(&mut self, t: f64, h: f64) -> Status {
        if let Err(s) = self.check(Call::DoStep) {
            return s;
        }
        // `0 < h < inf` is `h > 0 && h.is_finite()` (NaN fails both), in two comparisons.
        if !(h > 0.0 && h < f64::INFINITY) {
            return self.refuse(
                Call::DoStep,
                format_args!("communicationStepSize = {h} refused: it must be positive and finite"),
            );
        }
        let tol = self.time_tolerance(h);
        if !t.is_finite() || (t - self.sim.time).abs() > tol {
            return self.refuse(
                Call::DoStep,
                format_args!(
                    "currentCommunicationPoint = {t} refused: the current time is {}",
                    self.sim.time
                ),
            );
        }
        // The end of the step must be a finite time at a countable sample index: past 2^53
        // the instants `start + k * Ts` are no longer exact and `k` itself would overflow (a
        // step of 1e300 s, or a subnormal sample period, used to loop without end).
        let samples_to_end = (t + h - self.sim.start_time) / self.sim.model.sample_period();
        if !(t + h).is_finite() || samples_to_end > MAX_SAMPLE_INDEX {
            return self.refuse(
                Call::DoStep,
                format_args!(
                    "communicationStepSize = {h} refused: the step would end at t = {}, \
                     beyond sample index 2^53 of sample_period = {} s from startTime = {}",
                    t + h,
                    self.sim.model.sample_period(),
                    self.sim.start_time
                ),
            );
        }
        let sim = &mut self.sim;
        let ts = sim.model.sample_period();
        let end = t + h - tol;
        // The instant of sample `next_sample`, computed once per sample.
        let mut t_next = sim.start_time + sim.next_sample as f64 * ts;
        while t_next < end {
            sim.model.sample();
            sim.next_sample += 1;
            t_next = sim.start_time + sim.next_sample as f64 * ts;
        }
        let next_reached = t_next <= t + h + tol;
        sim.model.end_of_step(next_reached);
        sim.time = t + h;
        Status::Ok
    }

    /// The current communication point, for fmi2GetRealStatus(fmi2LastSuccessfulTime) and
    /// the other status queries (`call`).
    pub fn last_successful_time(&self, call: Call) -> Result<f64, Status> {
        self.check(call)?;
        Ok(self.sim.time)
    }

    /// fmi2GetFMUstate: a new state, or `into` overwritten if it is one of ours.
    pub fn get_fmu_state(
        &mut self,
        into: Option<&mut Snapshot<M>>,
    ) -> Result<Option<Snapshot<M>>, Status> {
        self.check(Call::GetFmuState)?;
        match into {
            Some(s) => {
                s.0 = self.sim.clone();
                Ok(None)
            }
            None => Ok(Some(Snapshot(self.sim.clone()))),
        }
    }

    /// Records that the FMU state at `address` belongs to this instance.
    pub fn register_snapshot(&mut self, address: usize) {
        self.snapshots.push(address);
    }

    /// Whether `address` is an FMU state this instance handed out and has not freed.
    pub fn owns_snapshot(&self, address: usize) -> bool {
        self.snapshots.contains(&address)
    }

    /// Forgets the FMU state at `address`; returns whether it was ours.
    pub fn unregister_snapshot(&mut self, address: usize) -> bool {
        match self.snapshots.iter().position(|&a| a == address) {
            Some(i) => {
                self.snapshots.swap_remove(i);
                true
            }
            None => false,
        }
    }

    /// Every FMU state still registered (to free them with the instance).
    pub fn take_snapshots(&mut self) -> Vec<usize> {
        std::mem::take(&mut self.snapshots)
    }

    /// fmi2SetFMUstate with a state already found to be ours.
    pub fn set_fmu_state(&mut self, snapshot: &Snapshot<M>) -> Status {
        if let Err(s) = self.check(Call::SetFmuState) {
            return s;
        }
        self.sim = snapshot.0.clone();
        Status::Ok
    }
}

/// Writes checked values into `model`.
#[inline(always)]
fn store<M: Model, T: Copy>(model: &mut M, vrs: &[u32], values: &[T], wrap: impl Fn(T) -> Value) {
    for (&vr, &v) in vrs.iter().zip(values) {
        if let Some(info) = M::Table::lookup(vr) {
            model.set(info.variable, wrap(v));
        }
    }
}
