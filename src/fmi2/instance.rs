//! One FMU instance, in safe Rust: the state machine, variable access, sampling and FMU
//! state. The C exports in [`crate::fmi2::exports`] only convert pointers and call these
//! methods; nothing here touches a raw pointer.

use super::logger::{Category, Logger};
use super::state::{allowed, Call, FmiState};
use super::variables::{lookup, Causality, Kind, Variability, Variable, VariableInfo};
use super::Status;
use crate::ffi::LoggerCallback;
use pfc_core::{ObserverKind, PfcConfig, PfcController};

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
pub struct Simulation {
    /// Where the instance is in the FMI state machine.
    pub phase: FmiState,
    /// The parameters as set (validated at fmi2ExitInitializationMode).
    pub config: PfcConfig,
    /// Input `setpoint`, mm.
    pub setpoint: f64,
    /// Input `position`, mm.
    pub position: f64,
    /// The controller, from fmi2ExitInitializationMode on.
    pub controller: Option<PfcController>,
    /// Start time from fmi2SetupExperiment, s.
    pub start_time: f64,
    /// The current communication point, s.
    pub time: f64,
    /// Index `k` of the next controller sample, at `start_time + k * sample_period`.
    pub next_sample: u64,
}

impl Simulation {
    /// The state of a freshly instantiated FMU: the start values of modelDescription.xml.
    pub fn new() -> Self {
        Simulation {
            phase: FmiState::Instantiated,
            config: PfcConfig::paper(),
            setpoint: 0.0,
            position: 0.0,
            controller: None,
            start_time: 0.0,
            time: 0.0,
            next_sample: 0,
        }
    }
}

impl Default for Simulation {
    fn default() -> Self {
        Self::new()
    }
}

/// An opaque FMU state handed out by fmi2GetFMUstate.
#[derive(Debug, Clone, PartialEq)]
pub struct Snapshot(pub Simulation);

/// One FMU instance.
#[derive(Debug)]
pub struct Instance {
    logger: Logger,
    logging_on: bool,
    sim: Simulation,
    /// Addresses of the FMU states this instance handed out and has not freed: a state
    /// pointer is only used after it is found here.
    snapshots: Vec<usize>,
}

impl Instance {
    /// A new instance (fmi2Instantiate after its arguments were checked).
    pub fn new(name: &str, logger: LoggerCallback, logging_on: bool) -> Self {
        Instance {
            logger: Logger::new(logger, name, logging_on),
            logging_on,
            sim: Simulation::new(),
            snapshots: Vec::new(),
        }
    }

    /// The state captured by an FMU state.
    pub fn simulation(&self) -> &Simulation {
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
    #[inline]
    pub fn check(&self, call: Call) -> Result<(), Status> {
        if self.logger.is_enabled(Category::Calls) {
            self.logger
                .log(Status::Ok, Category::Calls, format_args!("{}", call.name()));
        }
        if allowed(call, self.sim.phase) {
            Ok(())
        } else {
            Err(self.refuse(
                call,
                format_args!(
                    "illegal call sequence: not allowed in state {:?}",
                    self.sim.phase
                ),
            ))
        }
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

    /// fmi2SetupExperiment. The stop time is not needed: the controller runs as long as it
    /// is stepped.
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

    /// fmi2ExitInitializationMode: designs the controller from the parameters; an invalid
    /// configuration is refused with the core's message and the instance stays in
    /// initialization mode, so the parameter can be corrected.
    pub fn exit_initialization_mode(&mut self) -> Status {
        if let Err(s) = self.check(Call::ExitInitializationMode) {
            return s;
        }
        match PfcController::new(&self.sim.config) {
            Ok(controller) => {
                self.sim.controller = Some(controller);
                self.sim.time = self.sim.start_time;
                self.sim.next_sample = 0;
                self.sim.phase = FmiState::StepComplete;
                Status::Ok
            }
            Err(e) => self.refuse(Call::ExitInitializationMode, format_args!("{e}")),
        }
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
        self.sim = Simulation::new();
        self.logger.reset(self.logging_on);
        Status::Ok
    }

    /// The current value of `info`'s variable.
    fn value(&self, info: &VariableInfo) -> Result<Value, String> {
        let sim = &self.sim;
        let cfg = &sim.config;
        let ctrl = sim.controller.as_ref();
        Ok(match info.variable {
            Variable::Setpoint => Value::Real(sim.setpoint),
            Variable::Position => Value::Real(sim.position),
            Variable::U => Value::Real(ctrl.map_or(0.0, |c| c.last_input())),
            Variable::PositionEstimate => Value::Real(ctrl.map_or(0.0, |c| c.position_estimate())),
            Variable::XHat(i) => Value::Real(ctrl.map_or(0.0, |c| c.state_estimate()[i])),
            Variable::Alpha => Value::Real(cfg.alpha),
            Variable::CoincidenceHorizon => Value::Integer(cfg.coincidence_horizon as i32),
            Variable::CoincidenceHorizonUsed => {
                let n1 = match ctrl {
                    Some(c) => c.coincidence_horizon(),
                    // Initialization mode: design the law now to report its horizon.
                    None => PfcController::new(cfg)
                        .map_err(|e| format!("coincidence_horizon_used cannot be computed: {e}"))?
                        .coincidence_horizon(),
                };
                Value::Integer(n1 as i32)
            }
            Variable::Observer => Value::Integer(match cfg.observer {
                ObserverKind::FullOrder => 1,
                ObserverKind::ReducedOrder => 2,
            }),
            Variable::ObserverPole => Value::Real(cfg.observer_pole),
            Variable::UMin => Value::Real(cfg.u_min),
            Variable::UMax => Value::Real(cfg.u_max),
            Variable::SamplePeriod => Value::Real(cfg.sample_period),
            Variable::A(i) => Value::Real(cfg.a[i]),
            Variable::B(i) => Value::Real(cfg.b[i]),
            Variable::OffsetFree => Value::Boolean(cfg.offset_free),
            Variable::DisturbanceEstimate => {
                Value::Real(ctrl.map_or(0.0, |c| c.disturbance_estimate()))
            }
        })
    }

    /// Checks that `value` may be written to `info` now, without writing it.
    fn check_set(&self, info: &VariableInfo, value: Value) -> Result<(), String> {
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
        match (info.variable, value) {
            (_, Value::Real(v)) if !v.is_finite() => Err(format!(
                "{} = {v} refused: the value must be finite",
                info.name
            )),
            (Variable::CoincidenceHorizon, Value::Integer(n)) if n < 0 => Err(format!(
                "coincidence_horizon = {n} refused: allowed is 0 (automatic) or n1 >= 1"
            )),
            (Variable::Observer, Value::Integer(n)) if !(1..=2).contains(&n) => Err(format!(
                "observer = {n} refused: allowed is 1 (full order) or 2 (reduced order)"
            )),
            _ => Ok(()),
        }
    }

    /// Writes a value already checked by [`Instance::check_set`].
    fn store(&mut self, info: &VariableInfo, value: Value) {
        let sim = &mut self.sim;
        let cfg = &mut sim.config;
        match (info.variable, value) {
            (Variable::Setpoint, Value::Real(v)) => sim.setpoint = v,
            (Variable::Position, Value::Real(v)) => sim.position = v,
            (Variable::Alpha, Value::Real(v)) => cfg.alpha = v,
            (Variable::CoincidenceHorizon, Value::Integer(n)) => {
                cfg.coincidence_horizon = n as usize
            }
            (Variable::Observer, Value::Integer(n)) => {
                cfg.observer = if n == 1 {
                    ObserverKind::FullOrder
                } else {
                    ObserverKind::ReducedOrder
                }
            }
            (Variable::ObserverPole, Value::Real(v)) => cfg.observer_pole = v,
            (Variable::UMin, Value::Real(v)) => cfg.u_min = v,
            (Variable::UMax, Value::Real(v)) => cfg.u_max = v,
            (Variable::SamplePeriod, Value::Real(v)) => cfg.sample_period = v,
            (Variable::A(i), Value::Real(v)) => cfg.a[i] = v,
            (Variable::B(i), Value::Real(v)) => cfg.b[i] = v,
            (Variable::OffsetFree, Value::Boolean(v)) => cfg.offset_free = v,
            // Outputs and calculated parameters are refused by check_set; the exhaustive
            // match in `value` is what makes every new variable need handling.
            _ => {}
        }
    }

    /// Looks up `vr` and checks its type against the accessor `accepts`.
    fn variable(
        &self,
        vr: u32,
        accepts: fn(Kind) -> bool,
    ) -> Result<&'static VariableInfo, String> {
        let info = lookup(vr).ok_or_else(|| format!("unknown value reference {vr}"))?;
        if accepts(info.kind) {
            Ok(info)
        } else {
            Err(format!(
                "value reference {vr} ({}) is of type {:?}, not accessible with this function",
                info.name, info.kind
            ))
        }
    }

    /// fmi2Get{Real,Integer,Boolean}: fills `out` (same length as `vrs`) through `convert`.
    pub fn get<T>(
        &self,
        vrs: &[u32],
        out: &mut [T],
        accepts: fn(Kind) -> bool,
        convert: fn(Value) -> Option<T>,
    ) -> Status {
        if let Err(s) = self.check(Call::GetVariables) {
            return s;
        }
        for (&vr, slot) in vrs.iter().zip(out.iter_mut()) {
            let result = self
                .variable(vr, accepts)
                .and_then(|info| self.value(info))
                .and_then(|v| {
                    convert(v).ok_or_else(|| format!("value reference {vr} has another type"))
                });
            match result {
                Ok(v) => *slot = v,
                Err(msg) => return self.refuse(Call::GetVariables, format_args!("{msg}")),
            }
        }
        Status::Ok
    }

    /// fmi2Set{Real,Integer,Boolean}: all values are checked first; if any is refused,
    /// nothing is written. Tunable parameters set while stepping are applied to the running
    /// controller (re-designing the law when alpha changes).
    pub fn set<T: Copy>(
        &mut self,
        vrs: &[u32],
        values: &[T],
        accepts: fn(Kind) -> bool,
        wrap: fn(T) -> Value,
    ) -> Status {
        if let Err(s) = self.check(Call::SetVariables) {
            return s;
        }
        let mut retune = false;
        for (&vr, &v) in vrs.iter().zip(values) {
            let result = self
                .variable(vr, accepts)
                .and_then(|info| self.check_set(info, wrap(v)).map(|()| info));
            match result {
                Ok(info) => retune |= info.causality == Causality::Parameter,
                Err(msg) => return self.refuse(Call::SetVariables, format_args!("{msg}")),
            }
        }
        if retune && self.sim.phase == FmiState::StepComplete {
            return self.set_tunables(vrs, values, wrap);
        }
        for (&vr, &v) in vrs.iter().zip(values) {
            if let Some(info) = lookup(vr) {
                self.store(info, wrap(v));
            }
        }
        Status::Ok
    }

    /// Applies checked values that include tunable parameters while stepping: the new
    /// alpha and limits are tried on a copy of the controller first.
    fn set_tunables<T: Copy>(&mut self, vrs: &[u32], values: &[T], wrap: fn(T) -> Value) -> Status {
        let saved = (self.sim.config, self.sim.setpoint, self.sim.position);
        for (&vr, &v) in vrs.iter().zip(values) {
            if let Some(info) = lookup(vr) {
                self.store(info, wrap(v));
            }
        }
        let cfg = self.sim.config;
        let Some(mut controller) = self.sim.controller.clone() else {
            return Status::Ok;
        };
        let result = controller
            .set_input_limits(cfg.u_min, cfg.u_max)
            .and_then(|()| controller.set_alpha(cfg.alpha));
        match result {
            Ok(()) => {
                self.sim.controller = Some(controller);
                Status::Ok
            }
            Err(e) => {
                // Undo: inputs in the same call are refused with the parameters.
                (self.sim.config, self.sim.setpoint, self.sim.position) = saved;
                self.refuse(Call::SetVariables, format_args!("{e}; nothing was changed"))
            }
        }
    }

    /// The tolerance for comparing communication points with sample instants: float noise
    /// in `t + h`, far below any step or sample period.
    fn time_tolerance(&self, step: f64) -> f64 {
        1e-6 * step.min(self.sim.config.sample_period) + 1e-12 * self.sim.time.abs()
    }

    /// fmi2DoStep: performs every controller update whose sample instant
    /// `t_k = start + k * sample_period` lies in `[t, t + h)`, with the inputs as set before
    /// this call. `u` then holds the latest update's result until the next sample.
    #[inline]
    pub fn do_step(&mut self, t: f64, h: f64) -> Status {
        if let Err(s) = self.check(Call::DoStep) {
            return s;
        }
        if !(h > 0.0 && h.is_finite()) {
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
        let sim = &mut self.sim;
        let Some(controller) = sim.controller.as_mut() else {
            return Status::Error;
        };
        let ts = sim.config.sample_period;
        let end = t + h - tol;
        while sim.start_time + sim.next_sample as f64 * ts < end {
            // Inputs were checked finite when set, so the update cannot be refused.
            if controller.update(sim.setpoint, sim.position).is_err() {
                return Status::Error;
            }
            sim.next_sample += 1;
        }
        sim.time = t + h;
        Status::Ok
    }

    /// fmi2GetRealStatus(fmi2LastSuccessfulTime).
    pub fn last_successful_time(&self) -> Result<f64, Status> {
        self.check(Call::GetStatus)?;
        Ok(self.sim.time)
    }

    /// fmi2GetFMUstate: a new state, or `into` overwritten if it is one of ours.
    pub fn get_fmu_state(
        &mut self,
        into: Option<&mut Snapshot>,
    ) -> Result<Option<Snapshot>, Status> {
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
    pub fn set_fmu_state(&mut self, snapshot: &Snapshot) -> Status {
        if let Err(s) = self.check(Call::SetFmuState) {
            return s;
        }
        self.sim = snapshot.0.clone();
        Status::Ok
    }
}
