//! The FMI 2.0 Co-Simulation state machine (FMI 2.0.4, section 4.2.4): which function may be
//! called in which state. Every export checks its call against [`allowed`] first.

/// The state of an FMU instance.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FmiState {
    /// After fmi2Instantiate.
    Instantiated,
    /// Between fmi2EnterInitializationMode and fmi2ExitInitializationMode.
    InitializationMode,
    /// Initialised and ready to step ("slaveInitialized", step complete).
    StepComplete,
    /// After fmi2Terminate.
    Terminated,
    /// After an internal failure (a panic): only fmi2FreeInstance is useful.
    Fatal,
}

impl FmiState {
    /// The state's name in the FMI 2.0 standard's state machine, for messages.
    pub fn name(self) -> &'static str {
        match self {
            FmiState::Instantiated => "instantiated",
            FmiState::InitializationMode => "initializationMode",
            FmiState::StepComplete => "stepComplete",
            FmiState::Terminated => "terminated",
            FmiState::Fatal => "fatal",
        }
    }
}

/// Every FMI 2.0 common and co-simulation function that takes an instance.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[allow(missing_docs)]
pub enum Call {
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

impl Call {
    /// The FMI function name, for log messages.
    pub fn name(self) -> &'static str {
        match self {
            Call::SetDebugLogging => "fmi2SetDebugLogging",
            Call::SetupExperiment => "fmi2SetupExperiment",
            Call::EnterInitializationMode => "fmi2EnterInitializationMode",
            Call::ExitInitializationMode => "fmi2ExitInitializationMode",
            Call::Terminate => "fmi2Terminate",
            Call::Reset => "fmi2Reset",
            Call::GetReal => "fmi2GetReal",
            Call::GetInteger => "fmi2GetInteger",
            Call::GetBoolean => "fmi2GetBoolean",
            Call::GetString => "fmi2GetString",
            Call::SetReal => "fmi2SetReal",
            Call::SetInteger => "fmi2SetInteger",
            Call::SetBoolean => "fmi2SetBoolean",
            Call::SetString => "fmi2SetString",
            Call::GetFmuState => "fmi2GetFMUstate",
            Call::SetFmuState => "fmi2SetFMUstate",
            Call::FreeFmuState => "fmi2FreeFMUstate",
            Call::SerializedFmuStateSize => "fmi2SerializedFMUstateSize",
            Call::SerializeFmuState => "fmi2SerializeFMUstate",
            Call::DeSerializeFmuState => "fmi2DeSerializeFMUstate",
            Call::GetDirectionalDerivative => "fmi2GetDirectionalDerivative",
            Call::SetRealInputDerivatives => "fmi2SetRealInputDerivatives",
            Call::GetRealOutputDerivatives => "fmi2GetRealOutputDerivatives",
            Call::DoStep => "fmi2DoStep",
            Call::CancelStep => "fmi2CancelStep",
            Call::GetStatus => "fmi2GetStatus",
            Call::GetRealStatus => "fmi2GetRealStatus",
            Call::GetIntegerStatus => "fmi2GetIntegerStatus",
            Call::GetBooleanStatus => "fmi2GetBooleanStatus",
            Call::GetStringStatus => "fmi2GetStringStatus",
        }
    }
}

impl FmiState {
    /// This state's bit in a set of states.
    const fn bit(self) -> u8 {
        1 << self as u8
    }
}

/// The set of `states` as a bit mask (see [`FmiState::bit`]).
const fn states(states: &[FmiState]) -> u8 {
    let mut mask = 0;
    let mut i = 0;
    while i < states.len() {
        mask |= states[i].bit();
        i += 1;
    }
    mask
}

/// Whether `call` is legal in `state`. This FMU never runs a step asynchronously, so the
/// standard's stepInProgress, stepFailed and stepCanceled states do not occur, and
/// fmi2CancelStep (legal only in stepInProgress) is never legal. In the fatal state nothing
/// but fmi2FreeInstance is.
///
/// The sets are bit masks built at compile time, so the check is one AND on every call's
/// hot path.
#[inline]
pub fn allowed(call: Call, state: FmiState) -> bool {
    use FmiState::*;
    const EVERY_LIVE_STATE: u8 =
        states(&[Instantiated, InitializationMode, StepComplete, Terminated]);
    const INSTANTIATED: u8 = states(&[Instantiated]);
    const INITIALIZATION_MODE: u8 = states(&[InitializationMode]);
    const STEP_COMPLETE: u8 = states(&[StepComplete]);
    const STEP_COMPLETE_OR_TERMINATED: u8 = states(&[StepComplete, Terminated]);
    const INITIALIZED: u8 = states(&[InitializationMode, StepComplete, Terminated]);
    const BEFORE_TERMINATION: u8 = states(&[Instantiated, InitializationMode, StepComplete]);
    let legal = match call {
        Call::SetDebugLogging | Call::Reset => EVERY_LIVE_STATE,
        Call::SetupExperiment | Call::EnterInitializationMode => INSTANTIATED,
        Call::ExitInitializationMode => INITIALIZATION_MODE,
        Call::Terminate | Call::DoStep => STEP_COMPLETE,
        // The standard allows fmi2GetRealOutputDerivatives after fmi2Terminate too.
        Call::GetRealOutputDerivatives
        | Call::GetStatus
        | Call::GetRealStatus
        | Call::GetIntegerStatus
        | Call::GetBooleanStatus
        | Call::GetStringStatus => STEP_COMPLETE_OR_TERMINATED,
        Call::GetReal
        | Call::GetInteger
        | Call::GetBoolean
        | Call::GetString
        | Call::GetDirectionalDerivative => INITIALIZED,
        Call::SetReal
        | Call::SetInteger
        | Call::SetBoolean
        | Call::SetString
        | Call::SetRealInputDerivatives => BEFORE_TERMINATION,
        Call::GetFmuState
        | Call::SetFmuState
        | Call::FreeFmuState
        | Call::SerializedFmuStateSize
        | Call::SerializeFmuState
        | Call::DeSerializeFmuState => EVERY_LIVE_STATE,
        Call::CancelStep => 0,
    };
    legal & state.bit() != 0
}

#[cfg(test)]
mod tests {
    use super::*;

    const STATES: [FmiState; 5] = [
        FmiState::Instantiated,
        FmiState::InitializationMode,
        FmiState::StepComplete,
        FmiState::Terminated,
        FmiState::Fatal,
    ];

    /// Every call with the states the standard's table allows it in, written as lists: the
    /// specification the bit masks of [`allowed`] must equal.
    fn table() -> Vec<(Call, Vec<FmiState>)> {
        use FmiState::*;
        let live = vec![Instantiated, InitializationMode, StepComplete, Terminated];
        let initialized = vec![InitializationMode, StepComplete, Terminated];
        let before_termination = vec![Instantiated, InitializationMode, StepComplete];
        let stepping = vec![StepComplete, Terminated];
        vec![
            (Call::SetDebugLogging, live.clone()),
            (Call::Reset, live.clone()),
            (Call::SetupExperiment, vec![Instantiated]),
            (Call::EnterInitializationMode, vec![Instantiated]),
            (Call::ExitInitializationMode, vec![InitializationMode]),
            (Call::Terminate, vec![StepComplete]),
            (Call::DoStep, vec![StepComplete]),
            (
                Call::GetRealOutputDerivatives,
                vec![StepComplete, Terminated],
            ),
            (Call::GetStatus, stepping.clone()),
            (Call::GetRealStatus, stepping.clone()),
            (Call::GetIntegerStatus, stepping.clone()),
            (Call::GetBooleanStatus, stepping.clone()),
            (Call::GetStringStatus, stepping),
            (Call::GetReal, initialized.clone()),
            (Call::GetInteger, initialized.clone()),
            (Call::GetBoolean, initialized.clone()),
            (Call::GetString, initialized.clone()),
            (Call::GetDirectionalDerivative, initialized),
            (Call::SetReal, before_termination.clone()),
            (Call::SetInteger, before_termination.clone()),
            (Call::SetBoolean, before_termination.clone()),
            (Call::SetString, before_termination.clone()),
            (Call::SetRealInputDerivatives, before_termination),
            (Call::GetFmuState, live.clone()),
            (Call::SetFmuState, live.clone()),
            (Call::FreeFmuState, live.clone()),
            (Call::SerializedFmuStateSize, live.clone()),
            (Call::SerializeFmuState, live.clone()),
            (Call::DeSerializeFmuState, live),
            (Call::CancelStep, vec![]),
        ]
    }

    /// Every [`Call`] variant, at the index [`index`] gives it.
    const EVERY_CALL: [Call; 30] = [
        Call::SetDebugLogging,
        Call::SetupExperiment,
        Call::EnterInitializationMode,
        Call::ExitInitializationMode,
        Call::Terminate,
        Call::Reset,
        Call::GetReal,
        Call::GetInteger,
        Call::GetBoolean,
        Call::GetString,
        Call::SetReal,
        Call::SetInteger,
        Call::SetBoolean,
        Call::SetString,
        Call::GetFmuState,
        Call::SetFmuState,
        Call::FreeFmuState,
        Call::SerializedFmuStateSize,
        Call::SerializeFmuState,
        Call::DeSerializeFmuState,
        Call::GetDirectionalDerivative,
        Call::SetRealInputDerivatives,
        Call::GetRealOutputDerivatives,
        Call::DoStep,
        Call::CancelStep,
        Call::GetStatus,
        Call::GetRealStatus,
        Call::GetIntegerStatus,
        Call::GetBooleanStatus,
        Call::GetStringStatus,
    ];

    /// The position of `call` in [`EVERY_CALL`]. The match has no wildcard arm, so a new
    /// variant does not compile until it is listed here (and then in the table).
    fn index(call: Call) -> usize {
        match call {
            Call::SetDebugLogging => 0,
            Call::SetupExperiment => 1,
            Call::EnterInitializationMode => 2,
            Call::ExitInitializationMode => 3,
            Call::Terminate => 4,
            Call::Reset => 5,
            Call::GetReal => 6,
            Call::GetInteger => 7,
            Call::GetBoolean => 8,
            Call::GetString => 9,
            Call::SetReal => 10,
            Call::SetInteger => 11,
            Call::SetBoolean => 12,
            Call::SetString => 13,
            Call::GetFmuState => 14,
            Call::SetFmuState => 15,
            Call::FreeFmuState => 16,
            Call::SerializedFmuStateSize => 17,
            Call::SerializeFmuState => 18,
            Call::DeSerializeFmuState => 19,
            Call::GetDirectionalDerivative => 20,
            Call::SetRealInputDerivatives => 21,
            Call::GetRealOutputDerivatives => 22,
            Call::DoStep => 23,
            Call::CancelStep => 24,
            Call::GetStatus => 25,
            Call::GetRealStatus => 26,
            Call::GetIntegerStatus => 27,
            Call::GetBooleanStatus => 28,
            Call::GetStringStatus => 29,
        }
    }

    #[test]
    fn every_call_is_in_the_table_exactly_once_with_its_own_fmi_name() {
        for (i, call) in EVERY_CALL.iter().enumerate() {
            assert_eq!(index(*call), i, "{call:?} listed out of place or twice");
        }
        let mut seen = [0usize; 30];
        for (call, _) in table() {
            seen[index(call)] += 1;
        }
        for (call, n) in EVERY_CALL.iter().zip(seen) {
            assert_eq!(n, 1, "{call:?} is in the table {n} times");
        }
        let mut names: Vec<&str> = EVERY_CALL.iter().map(|c| c.name()).collect();
        for (call, name) in EVERY_CALL.iter().zip(&names) {
            let variant = format!("{call:?}").to_lowercase();
            assert_eq!(
                name.strip_prefix("fmi2").map(str::to_lowercase),
                Some(variant)
            );
        }
        names.sort_unstable();
        names.dedup();
        assert_eq!(names.len(), 30, "two calls share an FMI name");
    }

    #[test]
    fn allowed_matches_the_state_table_for_every_call_and_state() {
        let table = table();
        for (call, legal) in &table {
            for state in STATES {
                assert_eq!(
                    allowed(*call, state),
                    legal.contains(&state),
                    "{call:?} in {state:?}"
                );
            }
        }
    }
}
