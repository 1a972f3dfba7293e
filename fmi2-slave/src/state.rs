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

/// Whether `call` is legal in `state`. This FMU never runs a step asynchronously, so the
/// standard's stepInProgress, stepFailed and stepCanceled states do not occur, and
/// fmi2CancelStep (legal only in stepInProgress) is never legal. In the fatal state nothing
/// but fmi2FreeInstance is.
pub fn allowed(call: Call, state: FmiState) -> bool {
    use FmiState::*;
    let mask: &[FmiState] = match call {
        Call::SetDebugLogging | Call::Reset => {
            &[Instantiated, InitializationMode, StepComplete, Terminated]
        }
        Call::SetupExperiment | Call::EnterInitializationMode => &[Instantiated],
        Call::ExitInitializationMode => &[InitializationMode],
        Call::Terminate | Call::DoStep | Call::GetRealOutputDerivatives => &[StepComplete],
        Call::GetStatus
        | Call::GetRealStatus
        | Call::GetIntegerStatus
        | Call::GetBooleanStatus
        | Call::GetStringStatus => &[StepComplete, Terminated],
        Call::GetReal
        | Call::GetInteger
        | Call::GetBoolean
        | Call::GetString
        | Call::GetDirectionalDerivative => &[InitializationMode, StepComplete, Terminated],
        Call::SetReal
        | Call::SetInteger
        | Call::SetBoolean
        | Call::SetString
        | Call::SetRealInputDerivatives => &[Instantiated, InitializationMode, StepComplete],
        Call::GetFmuState
        | Call::SetFmuState
        | Call::FreeFmuState
        | Call::SerializedFmuStateSize
        | Call::SerializeFmuState
        | Call::DeSerializeFmuState => {
            &[Instantiated, InitializationMode, StepComplete, Terminated]
        }
        Call::CancelStep => &[],
    };
    mask.contains(&state)
}
