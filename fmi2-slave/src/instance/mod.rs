//! One FMU instance, in safe Rust: its life cycle through the state machine, sampling and
//! FMU state. Variable access with FMI's causality and variability rules is in `access.rs`,
//! start values given by name in `start_values.rs`. The C exports in [`crate::exports`] only
//! convert pointers and call these methods; nothing here touches a raw pointer.

mod access;
mod start_values;

use crate::callback::LoggerCallback;
use crate::fmu_state::{FmuState, Snapshot, SnapshotRegistry, MAX_SAMPLE_INDEX};
use crate::logger::{Category, Logger};
use crate::state::{allowed, Call, FmiState};
use crate::{Model, Status, VariableTable};

/// One FMU instance of model `M`.
#[derive(Debug)]
pub struct Instance<M: Model> {
    logger: Logger,
    logging_on: bool,
    /// The model as instantiated (its start values), for fmi2Reset.
    start: M,
    sim: FmuState<M>,
    /// The FMU states this instance handed out and has not freed.
    snapshots: SnapshotRegistry,
    /// Whether the warning about a step longer than the sample period was given (once per
    /// instance; fmi2Reset clears it).
    long_step_warned: bool,
    /// The name of a call in messages: the FMI 2 one ([`Call::name`]), or the one of
    /// another FMI version's glue that drives this instance ([`Instance::with_call_names`]).
    call_name: fn(Call) -> &'static str,
}

impl<M: Model> Instance<M> {
    /// A new instance (fmi2Instantiate after its arguments were checked) whose model starts
    /// as `start`.
    pub fn new(name: &str, logger: LoggerCallback, logging_on: bool, start: M) -> Self {
        Instance {
            logger: Logger::new(
                logger,
                name,
                logging_on,
                <M::Table as VariableTable>::LOG_CATEGORIES,
            ),
            logging_on,
            start: start.clone(),
            sim: FmuState::new(start),
            snapshots: SnapshotRegistry::default(),
            long_step_warned: false,
            call_name: Call::name,
        }
    }

    /// This instance with `names` naming its calls in messages (the FMI 3 glue gives the
    /// FMI 3 function that made each call).
    pub fn with_call_names(mut self, names: fn(Call) -> &'static str) -> Self {
        self.call_name = names;
        self
    }

    /// Logs, in the `logCalls` category, a call of another FMI version's glue that does not
    /// reach this instance's own calls (`function` is its name).
    pub fn log_other_call(&self, function: &str) {
        if self.logger.is_enabled(Category::Calls) {
            self.logger
                .log(Status::Ok, Category::Calls, format_args!("{function}"));
        }
    }

    /// Sets the names of [`Instance::with_call_names`] (for the calls to come).
    pub fn set_call_names(&mut self, names: fn(Call) -> &'static str) {
        self.call_name = names;
    }

    /// The state captured by an FMU state.
    pub fn fmu_state(&self) -> &FmuState<M> {
        &self.sim
    }

    /// Logs `message` in the error category.
    pub fn log_error(&self, message: std::fmt::Arguments<'_>) {
        self.logger.log(Status::Error, Category::Error, message);
    }

    /// Logs an error of `call` and returns `Status::Error`.
    pub fn refuse(&self, call: Call, message: std::fmt::Arguments<'_>) -> Status {
        self.log_error(format_args!("{}: {}", (self.call_name)(call), message));
        Status::Error
    }

    /// Checks that `call` is legal now; logs and returns `Err(Status::Error)` otherwise.
    ///
    /// On every call's hot path: inlined, with the logging and the refusal out of line.
    #[inline(always)]
    pub fn check_call(&self, call: Call) -> Result<(), Status> {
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
        self.logger.log(
            Status::Ok,
            Category::Calls,
            format_args!("{}", (self.call_name)(call)),
        );
    }

    /// Refuses `call`, which is illegal in the current state.
    #[cold]
    #[inline(never)]
    fn refuse_illegal(&self, call: Call) -> Status {
        self.refuse(
            call,
            format_args!(
                "illegal call sequence: not allowed in state {}",
                self.sim.phase.name()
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
        if let Err(s) = self.check_call(Call::SetDebugLogging) {
            return s;
        }
        match self.logger.set_categories(on, categories) {
            Ok(()) => Status::Ok,
            Err(name) => self.refuse(
                Call::SetDebugLogging,
                format_args!("unknown log category \"{name}\""),
            ),
        }
    }

    /// fmi2SetupExperiment. The stop time is not needed: the model runs as long as it is
    /// stepped.
    pub fn setup_experiment(&mut self, start_time: f64) -> Status {
        if let Err(s) = self.check_call(Call::SetupExperiment) {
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
        if let Err(s) = self.check_call(Call::EnterInitializationMode) {
            return s;
        }
        self.sim.phase = FmiState::InitializationMode;
        Status::Ok
    }

    /// fmi2ExitInitializationMode: initialises the model; an invalid configuration is
    /// refused with the model's message and the instance stays in initialization mode, so
    /// the parameter can be corrected.
    pub fn exit_initialization_mode(&mut self) -> Status {
        if let Err(s) = self.check_call(Call::ExitInitializationMode) {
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
        if let Err(s) = self.check_call(Call::Terminate) {
            return s;
        }
        self.sim.phase = FmiState::Terminated;
        Status::Ok
    }

    /// fmi2Reset: back to the freshly instantiated state (FMU states handed out stay valid).
    pub fn reset(&mut self) -> Status {
        if let Err(s) = self.check_call(Call::Reset) {
            return s;
        }
        self.sim = FmuState::new(self.start.clone());
        self.logger.reset(self.logging_on);
        self.long_step_warned = false;
        Status::Ok
    }

    /// The tolerance for comparing communication points with sample instants: float noise
    /// in `t + h`, far below any step or sample period.
    fn time_tolerance(&self, step: f64) -> f64 {
        1e-6 * step.min(self.sim.model.sample_period()) + 1e-12 * self.sim.time.abs()
    }

    /// fmi2DoStep: performs every sample whose instant `t_k = start + k * sample_period`
    /// lies in `[t, t + h)`, with the inputs as set before this call.
    ///
    /// A sample the model refuses refuses the step (fmi2Error, logged with the model's
    /// message): the model, the sample index and the communication point stay as before
    /// the call, so the master can set valid inputs and repeat the step. The first step of
    /// an instance that is longer than the sample period returns fmi2Warning and logs how
    /// many samples it performed with held inputs.
    #[inline]
    pub fn do_step(&mut self, t: f64, h: f64) -> Status {
        if let Err(s) = self.check_call(Call::DoStep) {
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
        // step of 1e300 s, or a subnormal sample period, would loop without end).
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
        let first = sim.next_sample;
        // The instant of sample `next_sample`, computed once per sample.
        let mut t_next = sim.start_time + first as f64 * ts;
        // A step of more than one sample keeps the model as it was, so that a refused
        // sample undoes the samples before it too (a step of one sample needs no copy: a
        // refused sample leaves the model unchanged).
        let before = if sim.start_time + (first + 1) as f64 * ts < end {
            Some(sim.model.clone())
        } else {
            None
        };
        while t_next < end {
            if let Err(e) = sim.model.sample() {
                if let Some(model) = before {
                    sim.model = model;
                }
                sim.next_sample = first;
                return self.refuse_sample(t, t_next, &e);
            }
            sim.next_sample += 1;
            t_next = sim.start_time + sim.next_sample as f64 * ts;
        }
        let next_reached = t_next <= t + h + tol;
        sim.model.end_of_step(next_reached);
        sim.time = t + h;
        if h > ts + tol && !self.long_step_warned {
            let updates = self.sim.next_sample - first;
            return self.warn_long_step(t, h, updates);
        }
        Status::Ok
    }

    /// Refuses the fmi2DoStep from `t` whose sample at `t_k` the model refused (`error`);
    /// the step changed nothing.
    #[cold]
    #[inline(never)]
    fn refuse_sample(&self, t: f64, t_k: f64, error: &M::SampleError) -> Status {
        self.refuse(
            Call::DoStep,
            format_args!(
                "the sample at t = {t_k} s was refused: {error}. The step changed nothing: \
                 the communication point is still t = {t} s; set valid inputs and repeat it"
            ),
        )
    }

    /// The one warning of an instance about a step longer than the sample period: the
    /// model performed `updates` samples in it with the inputs held.
    #[cold]
    #[inline(never)]
    fn warn_long_step(&mut self, t: f64, h: f64, updates: u64) -> Status {
        self.long_step_warned = true;
        let ts = self.sim.model.sample_period();
        self.logger.log(
            Status::Warning,
            Category::Warning,
            format_args!(
                "{}: communicationStepSize = {h} s is longer than sample_period = {ts} s: \
                 this step performed {updates} updates with the inputs held at their values of \
                 t = {t} s, so the model did not see a new input at every sample; step at most \
                 sample_period (this warning is given once per instance)",
                (self.call_name)(Call::DoStep)
            ),
        );
        Status::Warning
    }

    /// The current communication point, for fmi2GetRealStatus(fmi2LastSuccessfulTime) and
    /// the other status queries (`call`).
    pub fn last_successful_time(&self, call: Call) -> Result<f64, Status> {
        self.check_call(call)?;
        Ok(self.sim.time)
    }

    /// fmi2GetFMUstate: a new state, or `into` overwritten if it is one of ours.
    pub fn get_fmu_state(
        &mut self,
        into: Option<&mut Snapshot<M>>,
    ) -> Result<Option<Snapshot<M>>, Status> {
        self.check_call(Call::GetFmuState)?;
        match into {
            Some(s) => {
                s.0 = self.sim.clone();
                Ok(None)
            }
            None => Ok(Some(Snapshot(self.sim.clone()))),
        }
    }

    /// The FMU states this instance handed out and has not freed.
    pub fn snapshots(&self) -> &SnapshotRegistry {
        &self.snapshots
    }

    /// [`Instance::snapshots`], to register or forget one.
    pub fn snapshots_mut(&mut self) -> &mut SnapshotRegistry {
        &mut self.snapshots
    }

    /// fmi2SetFMUstate with a state already found to be ours.
    pub fn set_fmu_state(&mut self, snapshot: &Snapshot<M>) -> Status {
        if let Err(s) = self.check_call(Call::SetFmuState) {
            return s;
        }
        self.sim = snapshot.0.clone();
        Status::Ok
    }
}
