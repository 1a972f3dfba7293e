//! One FMU instance, in safe Rust: its life cycle through the state machine, sampling and
//! FMU state. Variable access with FMI's causality and variability rules is in `access.rs`,
//! start values given by name in `start_values.rs`. The C exports in [`crate::exports`] only
//! convert pointers and call these methods; nothing here touches a raw pointer.

mod access;
pub mod access_table;
mod start_values;

use crate::callback::LoggerCallback;
use crate::fmu_state::{FmuState, Snapshot, SnapshotRegistry, MAX_SAMPLE_INDEX};
use crate::logger::{Category, Logger};
use crate::state::{allowed, Call, FmiState};
use crate::{Model, Status, Var, VariableTable};
use access_table::AccessTable;

/// Whether `x` is positive and finite, `0 < x <= f64::MAX` (NaN is not), as one integer
/// comparison of its bits: the positive finite doubles, subnormals included, are the bit
/// patterns `1..=f64::MAX.to_bits()`; zero is 0, the negatives (and -0, negative NaNs) have
/// the sign bit set, and infinity and the positive NaNs lie above `f64::MAX`.
#[inline(always)]
fn positive_finite(x: f64) -> bool {
    x.to_bits().wrapping_sub(1) < f64::MAX.to_bits()
}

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
    /// What fmi2Get*/fmi2Set* may do with each value reference.
    access: AccessTable<Var<M>>,
    /// The name of a call in messages: the FMI 2 one ([`Call::name`]), or the one of
    /// another FMI version's glue that drives this instance ([`Instance::with_call_names`]).
    call_name: fn(Call) -> &'static str,
    /// What the fast path of fmi2DoStep needs, from the last step of the full path.
    step_cache: StepCache,
    /// Bit `i` for call `FAST_CALLS[i]` if a fast path may take it now:
    /// legal in the current state, with `logCalls` off, allowed by
    /// [`Instance::limit_fast_paths`] ([`Instance::fast_path_open`]).
    /// Recomputed by [`Instance::refresh_fast_calls`] wherever the state or the log
    /// categories change.
    fast_calls: u8,
    /// The bits of [`FAST_CALLS`] that the glue of another FMI version lets the fast paths
    /// take in its own state ([`Instance::limit_fast_paths`]); all of them otherwise.
    /// [`Instance::fast_calls`] holds none outside it.
    fast_allowed: u8,
}

/// The calls with a fast path: fmi2GetReal, fmi2SetReal and fmi2DoStep.
const FAST_CALLS: [Call; 3] = [Call::GetReal, Call::SetReal, Call::DoStep];

/// The bit of `call` in [`Instance::fast_calls`]: `1 << i` for `FAST_CALLS[i]`, 0 for a
/// call without a fast path (constant once inlined).
#[inline(always)]
const fn call_bit(call: Call) -> u8 {
    let mut i = 0;
    while i < FAST_CALLS.len() {
        if FAST_CALLS[i] as u8 == call as u8 {
            return 1 << i;
        }
        i += 1;
    }
    0
}

/// What the fast path of fmi2DoStep ([`Instance::do_step`]) reuses from the last step of
/// its full path: values that path computed from the start time, the sample period, the
/// sample index and the step size, each exactly as it computes them, so that the fast path's
/// decisions are the full path's. Emptied ([`StepCache::EMPTY`]) whenever the start time,
/// the model or the whole FMU state may change outside fmi2DoStep; empty, its NaNs fail
/// every comparison of the fast path, which then leaves the step to the full path.
///
/// The instants are those of the next sample index: every step that changes the index
/// either refills the cache (the full path) or moves it on (the fast path), and every
/// other change of the index (initialization, fmi2Reset, fmi2SetFMUstate) empties it.
#[derive(Debug, Clone, Copy)]
struct StepCache {
    /// The bits of the step size `h` the entries below hold for (a step of another size
    /// takes the full path). Only a step of at most one sample period is cached, so the
    /// fast path never is a long step.
    h_bits: u64,
    /// `1e-6 * min(h, sample_period)`: the part of [`Instance::time_tolerance`] that does
    /// not depend on the time.
    tol_h: f64,
    /// Every step end `t + h <= end_bound` is countable (below sample index 2^53): the
    /// full path's test `(t + h - start) / sample_period <= 2^53` was passed by
    /// `end_bound` itself, and both its operations are monotone.
    end_bound: f64,
    /// [`Instance::instant`] of the next sample index `k`.
    t_k: f64,
    /// [`Instance::instant`] of `k + 1`.
    t_k1: f64,
}

impl StepCache {
    /// No entries: every fmi2DoStep takes the full path (which fills the cache).
    const EMPTY: StepCache = StepCache {
        h_bits: f64::NAN.to_bits(),
        tol_h: f64::NAN,
        end_bound: f64::NAN,
        t_k: f64::NAN,
        t_k1: f64::NAN,
    };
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
            access: AccessTable::with_real_inputs(
                <M::Table as VariableTable>::all(),
                M::real_input_index,
            ),
            call_name: Call::name,
            step_cache: StepCache::EMPTY,
            fast_calls: 0,
            fast_allowed: u8::MAX,
        }
        .with_fast_calls()
    }

    /// This instance with [`Instance::fast_calls`] computed.
    fn with_fast_calls(mut self) -> Self {
        self.refresh_fast_calls();
        self
    }

    /// Recomputes [`Instance::fast_calls`]: after every change of the state or of the log
    /// categories.
    fn refresh_fast_calls(&mut self) {
        let calls_logged = self.logger.is_enabled(Category::Calls);
        self.fast_calls = FAST_CALLS
            .into_iter()
            .filter(|&call| allowed(call, self.sim.phase) && !calls_logged)
            .fold(0, |bits, call| bits | call_bit(call))
            & self.fast_allowed;
    }

    /// Lets the fast paths take only the calls (of fmi2GetReal, fmi2SetReal, fmi2DoStep)
    /// that `allows` accepts, until the next call of this: for the glue of another FMI
    /// version, whose fast path then needs no test of its own state, the bit
    /// [`Instance::fast_path_open_for`] gives covering it (it calls this with every change of
    /// its state). The full paths are not affected.
    pub fn limit_fast_paths(&mut self, allows: impl Fn(Call) -> bool) {
        self.fast_allowed = FAST_CALLS
            .into_iter()
            .filter(|&call| allows(call))
            .fold(0, |bits, call| bits | call_bit(call));
        self.refresh_fast_calls();
    }

    /// Whether a fast path may take `call` (fmi2GetReal, fmi2SetReal or fmi2DoStep) now: it
    /// is legal in the current state, `logCalls` is off and [`Instance::limit_fast_paths`]
    /// allows it; the one bit test of the fast paths, for the glue of another FMI version
    /// that leaves its own state test to that bit.
    #[inline(always)]
    pub fn fast_path_open_for(&self, call: Call) -> bool {
        self.fast_path_open(call)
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
        self.log_call_if_enabled(call);
        if allowed(call, self.sim.phase) {
            Ok(())
        } else {
            Err(self.refuse_illegal(call))
        }
    }

    /// The logging half of [`Instance::check_call`], for an export that has checked the
    /// state itself (before its arguments): logs `call` if `logCalls` is on.
    #[inline(always)]
    pub(crate) fn log_call_if_enabled(&self, call: Call) {
        if self.logger.is_enabled(Category::Calls) {
            self.log_call(call);
        }
    }

    /// Whether a fast path may take `call` (one of [`FAST_CALLS`]): it is legal now and
    /// `logCalls` is off (so the full path would neither refuse it for the state nor log
    /// it). One bit test, of the bits [`Instance::refresh_fast_calls`] keeps.
    #[inline(always)]
    pub(crate) fn fast_path_open(&self, call: Call) -> bool {
        let open = self.fast_calls & call_bit(call) != 0;
        debug_assert_eq!(
            open,
            FAST_CALLS.contains(&call)
                && allowed(call, self.sim.phase)
                && !self.logger.is_enabled(Category::Calls)
                && self.fast_allowed & call_bit(call) != 0,
            "fast_calls out of date for {call:?}"
        );
        open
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
        self.refresh_fast_calls();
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
        let result = self.logger.set_categories(on, categories);
        self.refresh_fast_calls();
        match result {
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
        self.step_cache = StepCache::EMPTY;
        Status::Ok
    }

    /// fmi2EnterInitializationMode.
    pub fn enter_initialization_mode(&mut self) -> Status {
        if let Err(s) = self.check_call(Call::EnterInitializationMode) {
            return s;
        }
        self.sim.phase = FmiState::InitializationMode;
        self.refresh_fast_calls();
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
        self.step_cache = StepCache::EMPTY;
        self.refresh_fast_calls();
        Status::Ok
    }

    /// fmi2Terminate.
    pub fn terminate(&mut self) -> Status {
        if let Err(s) = self.check_call(Call::Terminate) {
            return s;
        }
        self.sim.phase = FmiState::Terminated;
        self.refresh_fast_calls();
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
        self.step_cache = StepCache::EMPTY;
        self.refresh_fast_calls();
        Status::Ok
    }

    /// The tolerance for comparing communication points with sample instants: float noise
    /// in `t + h`, far below any step or sample period (`step` is not NaN).
    #[inline(always)]
    fn time_tolerance(&self, step: f64) -> f64 {
        let ts = self.sim.model.sample_period();
        1e-6 * if step < ts { step } else { ts } + 1e-12 * self.sim.time.abs()
    }

    /// The instant `start + k * sample_period` of sample `k`. The sample index is at most
    /// 2^53 (fmi2DoStep refuses steps beyond it, and FMU states that hold more), so it
    /// converts exactly through `i64`, which is one instruction (the clamp only keeps an
    /// index set from Rust past 2^63 from wrapping: any index past 2^53 gives an instant
    /// no step reaches).
    #[inline(always)]
    fn instant(&self, k: u64) -> f64 {
        let k = k.min(1 << 60) as i64 as f64;
        self.sim.start_time + k * self.sim.model.sample_period()
    }

    /// [`Instance::instant`] of a sample index `k < 2^60`, where its clamp does nothing:
    /// the same value, without the clamp's instructions.
    #[inline(always)]
    fn instant_below_2_60(&self, k: u64) -> f64 {
        debug_assert!(k < 1 << 60);
        self.sim.start_time + (k as i64 as f64) * self.sim.model.sample_period()
    }

    /// fmi2DoStep: performs every sample whose instant `t_k = start + k * sample_period`
    /// lies in `[t, t + h)`, with the inputs as set before this call.
    ///
    /// A sample the model refuses refuses the step (fmi2Error, logged with the model's
    /// message): the model, the sample index and the communication point stay as before
    /// the call, so the master can set valid inputs and repeat the step. The first step of
    /// an instance that is longer than the sample period returns fmi2Warning and logs how
    /// many samples it performed with held inputs.
    #[inline(always)]
    pub fn do_step(&mut self, t: f64, h: f64) -> Status {
        if self.fast_path_open(Call::DoStep) {
            if let Some(status) = self.fast_step(t, h) {
                return status;
            }
        }
        self.do_step_full(t, h)
    }

    /// The fast path of [`Instance::do_step`] for the glue of another FMI version whose fast
    /// path has found [`Instance::fast_path_open_for`] `Call::DoStep` true, with nothing done
    /// to this instance since: the same step without testing that bit again. `None` when the
    /// fast path declines the step, with nothing changed: the glue then takes its full path,
    /// which calls [`Instance::do_step`] (so the steps the fast path declines cost the glue
    /// nothing on its own fast path). Where the bit is not open, call [`Instance::do_step`].
    #[inline(always)]
    pub fn fast_step_open(&mut self, t: f64, h: f64) -> Option<Status> {
        debug_assert!(
            self.fast_path_open(Call::DoStep),
            "the caller tests the bit"
        );
        self.fast_step(t, h)
    }

    /// The full path of [`Instance::do_step`]: the state-machine check and the call's log,
    /// then [`Instance::full_step`] (out of line: the steps of a master that steps by a
    /// constant size take the fast path).
    #[inline(never)]
    fn do_step_full(&mut self, t: f64, h: f64) -> Status {
        if let Err(s) = self.check_call(Call::DoStep) {
            return s;
        }
        self.full_step(t, h)
    }

    /// [`Instance::do_step`] once the call is legal, with every check, refusal and warning.
    #[inline(always)]
    fn full_step(&mut self, t: f64, h: f64) -> Status {
        if !positive_finite(h) {
            return self.refuse_step_size(h);
        }
        let ts = self.sim.model.sample_period();
        let tol = self.time_tolerance(h);
        // Also refuses a t that is not finite: the current time and `tol` are finite, so
        // `|t - time|` is NaN or infinite then.
        let at_current_time = (t - self.sim.time).abs() <= tol;
        if !at_current_time {
            return self.refuse_communication_point(t);
        }
        // The end of the step must be a finite time at a countable sample index: past 2^53
        // the instants `start + k * Ts` are no longer exact and `k` itself would overflow (a
        // step of 1e300 s, or a subnormal sample period, would loop without end). An end
        // that is not finite gives an infinite index here.
        let t_end = t + h;
        let samples_to_end = (t_end - self.sim.start_time) / ts;
        let countable = samples_to_end <= MAX_SAMPLE_INDEX;
        if !countable {
            return self.refuse_step_end(t, h);
        }
        let end = t_end - tol;
        let first = self.sim.next_sample;
        let t_first = self.instant(first);
        // The first sample instant not performed by this step.
        let t_next = if t_first >= end {
            // A step shorter than the sample period between two samples.
            t_first
        } else {
            let t_second = self.instant(first + 1);
            if t_second >= end {
                // One sample: a refused sample leaves the model unchanged, so no copy is
                // needed.
                if let Err(e) = self.sim.model.sample() {
                    return self.refuse_sample(t, t_first, &e);
                }
                self.sim.next_sample = first + 1;
                t_second
            } else {
                match self.samples(t, end) {
                    Ok(t_next) => t_next,
                    Err(refused) => return refused,
                }
            }
        };
        let next_reached = t_next <= t_end + tol;
        self.sim.model.end_of_step(next_reached);
        self.sim.time = t_end;
        self.fill_step_cache(h);
        // `h <= ts` never is a long step (`ts + tol >= ts`): the test most steps end with.
        let ts = self.sim.model.sample_period();
        if h > ts && h > ts + tol && !self.long_step_warned {
            let updates = self.sim.next_sample - first;
            return self.warn_long_step(t, h, updates);
        }
        Status::Ok
    }

    /// The fast path of [`Instance::do_step`] for a call that is legal now with `logCalls`
    /// off ([`Instance::fast_path_open`]): a step of the size of
    /// the last one of the full path, from the current time, of at most one sample, decided
    /// with the values of [`StepCache`] instead of computing them again. `None` sends the
    /// step, unchanged, to the full path, which decides everything; every test here is one
    /// the full path makes, on the same values, so where this path decides, the full path
    /// decides the same and changes the instance the same way.
    #[inline(always)]
    fn fast_step(&mut self, t: f64, h: f64) -> Option<Status> {
        let cache = self.step_cache;
        // Same bits as a step size the full path accepted (so positive and finite), for
        // which `tol_h` holds, and at most one sample period (so never a long step).
        if h.to_bits() != cache.h_bits {
            return None;
        }
        // `time_tolerance(h)`, with its first term from the cache.
        let tol = cache.tol_h + 1e-12 * self.sim.time.abs();
        // At the current time, and an end known countable (NaN fails both).
        let at_current_time = (t - self.sim.time).abs() <= tol;
        let t_end = t + h;
        let countable = t_end <= cache.end_bound;
        if !(at_current_time && countable) {
            return None;
        }
        let end = t_end - tol;
        let t_next = if cache.t_k >= end {
            cache.t_k
        } else if cache.t_k1 >= end {
            if let Err(e) = self.sim.model.sample() {
                // `refuse_sample`'s status, fmi2Error, stated here (it is out of line): so a
                // caller sees that this path never gives fmi2Fatal.
                let refused = self.refuse_sample(t, cache.t_k, &e);
                debug_assert_eq!(refused, Status::Error);
                return Some(Status::Error);
            }
            // Below 2^53 - 1: `t_k < end <= end_bound`, 2^52 sample periods from the start.
            let k = self.sim.next_sample + 1;
            self.sim.next_sample = k;
            self.step_cache.t_k = cache.t_k1;
            self.step_cache.t_k1 = self.instant_below_2_60(k + 1);
            cache.t_k1
        } else {
            return None;
        };
        self.sim.model.end_of_step(t_next <= t_end + tol);
        self.sim.time = t_end;
        Some(Status::Ok)
    }

    /// Fills the [`StepCache`] after a step of size `h` of the full path (empty for a step
    /// longer than the sample period, which the fast path never takes).
    #[inline(never)]
    fn fill_step_cache(&mut self, h: f64) {
        let ts = self.sim.model.sample_period();
        let start = self.sim.start_time;
        // 2^52 sample periods from the start; used as a bound only if it passes the
        // full path's own test.
        let bound = start + 4_503_599_627_370_496.0 * ts;
        let k = self.sim.next_sample;
        self.step_cache = if h <= ts && (bound - start) / ts <= MAX_SAMPLE_INDEX && k < 1 << 53 {
            StepCache {
                h_bits: h.to_bits(),
                tol_h: 1e-6 * if h < ts { h } else { ts },
                end_bound: bound,
                t_k: self.instant(k),
                t_k1: self.instant(k + 1),
            }
        } else {
            StepCache::EMPTY
        };
    }

    /// Empties the [`StepCache`]: the model changed outside fmi2DoStep.
    pub(crate) fn forget_step_cache(&mut self) {
        self.step_cache = StepCache::EMPTY;
    }

    /// The samples of a step of more than one sample, from `next_sample` to the last
    /// instant before `end`; returns the first instant after them. The model is kept as it
    /// was, so that a refused sample undoes the samples before it too (the refusal is the
    /// `Err`).
    #[inline(never)]
    fn samples(&mut self, t: f64, end: f64) -> Result<f64, Status> {
        let first = self.sim.next_sample;
        let before = self.sim.model.clone();
        let mut t_next = self.instant(first);
        while t_next < end {
            if let Err(e) = self.sim.model.sample() {
                self.sim.model = before;
                self.sim.next_sample = first;
                return Err(self.refuse_sample(t, t_next, &e));
            }
            self.sim.next_sample += 1;
            t_next = self.instant(self.sim.next_sample);
        }
        Ok(t_next)
    }

    /// Refuses a communication step size `h` that is not positive and finite.
    #[cold]
    #[inline(never)]
    fn refuse_step_size(&self, h: f64) -> Status {
        self.refuse(
            Call::DoStep,
            format_args!("communicationStepSize = {h} refused: it must be positive and finite"),
        )
    }

    /// Refuses a communication point `t` that is not the current time.
    #[cold]
    #[inline(never)]
    fn refuse_communication_point(&self, t: f64) -> Status {
        self.refuse(
            Call::DoStep,
            format_args!(
                "currentCommunicationPoint = {t} refused: the current time is {}",
                self.sim.time
            ),
        )
    }

    /// Refuses a step from `t` of `h` that would end past sample index 2^53.
    #[cold]
    #[inline(never)]
    fn refuse_step_end(&self, t: f64, h: f64) -> Status {
        self.refuse(
            Call::DoStep,
            format_args!(
                "communicationStepSize = {h} refused: the step would end at t = {}, \
                 beyond sample index 2^53 of sample_period = {} s from startTime = {}",
                t + h,
                self.sim.model.sample_period(),
                self.sim.start_time
            ),
        )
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
        self.step_cache = StepCache::EMPTY;
        self.refresh_fast_calls();
        Status::Ok
    }
}

/// Boundary and special `f64` values for the tests of the bit-level checks of this module
/// and of `access`: signed zeros, subnormals, the normal range's ends, infinities and NaNs
/// (quiet, signalling, negative, all bits set).
#[cfg(test)]
pub(crate) const SPECIAL_F64S: [f64; 20] = [
    0.0,
    -0.0,
    f64::from_bits(1),
    -f64::from_bits(1),
    f64::MIN_POSITIVE,
    1e-300,
    0.01,
    1.0,
    -1.0,
    -1e308,
    1e300,
    f64::MAX,
    -f64::MAX,
    f64::from_bits(0x7fef_ffff_ffff_fffe),
    f64::INFINITY,
    f64::NEG_INFINITY,
    f64::NAN,
    -f64::NAN,
    f64::from_bits(0x7ff0_0000_0000_0001),
    f64::from_bits(u64::MAX),
];

// The workspace's test randomness (the core's tests' generator).
#[cfg(test)]
#[path = "../../../core/tests/common/lcg.rs"]
mod lcg;

#[cfg(test)]
mod tests {
    use super::lcg::Lcg;
    use super::{positive_finite, SPECIAL_F64S};

    /// The bit test decides as `0 < x <= f64::MAX` at every boundary and special value.
    #[test]
    fn positive_finite_is_the_float_comparison() {
        let specials = SPECIAL_F64S;
        for x in specials {
            assert_eq!(
                positive_finite(x),
                x > 0.0 && x <= f64::MAX,
                "{x:e} ({:#x})",
                x.to_bits()
            );
        }
        // A spread of bit patterns over the whole range (both signs, every exponent).
        let mut rng = Lcg(0x9e37_79b9_7f4a_7c15);
        for _ in 0..100_000 {
            let bits = rng.next_bits();
            let x = f64::from_bits(bits);
            assert_eq!(positive_finite(x), x > 0.0 && x <= f64::MAX, "{:#x}", bits);
        }
    }
}
