//! The FMI 3.0 Co-Simulation state machine (FMI 3.0.2, sections 3.2 and 4.3): which function
//! may be called in which state. Every `fmi3*` export that takes an instance checks its call
//! against [`allowed`] first; the FMI 2 instance it drives then checks its own (always
//! consistent) state, see [`crate::handle`].
//!
//! The functions that do not apply to this FMU (Model Exchange, Scheduled Execution, clocks,
//! derivatives, per-element dependencies) are not calls of this table: they return fmi3Error
//! with their reason in every state.

use fmi2_slave::state::{Call as Fmi2Call, FmiState};

/// The state of an FMI 3 instance. Each state's value is its own bit in a set of states,
/// so that checking a call against a set of states is one bit test.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[repr(u16)]
pub enum Fmi3State {
    /// After fmi3InstantiateCoSimulation (or fmi3Reset).
    Instantiated = 1 << 0,
    /// Between fmi3EnterConfigurationMode and fmi3ExitConfigurationMode from Instantiated.
    ConfigurationMode = 1 << 1,
    /// Between fmi3EnterInitializationMode and fmi3ExitInitializationMode.
    InitializationMode = 1 << 2,
    /// Event mode (only with `eventModeUsed`): after fmi3ExitInitializationMode or
    /// fmi3EnterEventMode, until fmi3EnterStepMode.
    EventMode = 1 << 3,
    /// Step mode: fmi3DoStep is legal.
    StepMode = 1 << 4,
    /// Between fmi3EnterConfigurationMode and fmi3ExitConfigurationMode from StepMode.
    ReconfigurationMode = 1 << 5,
    /// After fmi3Terminate.
    Terminated = 1 << 6,
    /// After an internal failure (a panic): only fmi3FreeInstance is useful.
    Fatal = 1 << 7,
}

impl Fmi3State {
    /// Every state, in the order of the standard's state machine.
    pub const ALL: [Fmi3State; 8] = [
        Fmi3State::Instantiated,
        Fmi3State::ConfigurationMode,
        Fmi3State::InitializationMode,
        Fmi3State::EventMode,
        Fmi3State::StepMode,
        Fmi3State::ReconfigurationMode,
        Fmi3State::Terminated,
        Fmi3State::Fatal,
    ];

    /// The state's name in the FMI 3.0 standard, for messages.
    pub fn name(self) -> &'static str {
        match self {
            Fmi3State::Instantiated => "Instantiated",
            Fmi3State::ConfigurationMode => "ConfigurationMode",
            Fmi3State::InitializationMode => "InitializationMode",
            Fmi3State::EventMode => "EventMode",
            Fmi3State::StepMode => "StepMode",
            Fmi3State::ReconfigurationMode => "ReconfigurationMode",
            Fmi3State::Terminated => "Terminated",
            Fmi3State::Fatal => "Fatal",
        }
    }

    /// Whether this is ConfigurationMode or ReconfigurationMode, where only structural
    /// parameters are accessible (this FMU has none).
    #[inline]
    pub fn is_configuring(self) -> bool {
        const CONFIGURING: u16 =
            states(&[Fmi3State::ConfigurationMode, Fmi3State::ReconfigurationMode]);
        CONFIGURING & self.bit() != 0
    }

    /// This state's bit in a set of states: its value.
    #[inline(always)]
    const fn bit(self) -> u16 {
        self as u16
    }

    /// The FMI 3 state an FMI 2 instance's state corresponds to after fmi3SetFMUState or
    /// fmi3Reset (an FMU state taken in EventMode restores to StepMode: the model is the
    /// same in both, and this FMU never needs event handling).
    pub fn of_fmi2(state: FmiState) -> Self {
        match state {
            FmiState::Instantiated => Fmi3State::Instantiated,
            FmiState::InitializationMode => Fmi3State::InitializationMode,
            FmiState::StepComplete => Fmi3State::StepMode,
            FmiState::Terminated => Fmi3State::Terminated,
            FmiState::Fatal => Fmi3State::Fatal,
        }
    }
}

/// Every FMI 3.0 function of this FMU's state table. The typed accessors share one row:
/// every fmi3Get{Type} is [`Call::GetValues`], every fmi3Set{Type} [`Call::SetValues`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[allow(missing_docs)]
pub enum Call {
    SetDebugLogging,
    EnterConfigurationMode,
    ExitConfigurationMode,
    EnterInitializationMode,
    ExitInitializationMode,
    EnterEventMode,
    UpdateDiscreteStates,
    EnterStepMode,
    DoStep,
    Terminate,
    Reset,
    GetValues,
    SetValues,
    GetFmuState,
    SetFmuState,
    FreeFmuState,
    SerializedFmuStateSize,
    SerializeFmuState,
    DeserializeFmuState,
}

impl Call {
    /// The FMI function name, for log messages (the typed accessors by their family).
    pub fn name(self) -> &'static str {
        match self {
            Call::SetDebugLogging => "fmi3SetDebugLogging",
            Call::EnterConfigurationMode => "fmi3EnterConfigurationMode",
            Call::ExitConfigurationMode => "fmi3ExitConfigurationMode",
            Call::EnterInitializationMode => "fmi3EnterInitializationMode",
            Call::ExitInitializationMode => "fmi3ExitInitializationMode",
            Call::EnterEventMode => "fmi3EnterEventMode",
            Call::UpdateDiscreteStates => "fmi3UpdateDiscreteStates",
            Call::EnterStepMode => "fmi3EnterStepMode",
            Call::DoStep => "fmi3DoStep",
            Call::Terminate => "fmi3Terminate",
            Call::Reset => "fmi3Reset",
            Call::GetValues => "fmi3Get{Type}",
            Call::SetValues => "fmi3Set{Type}",
            Call::GetFmuState => "fmi3GetFMUState",
            Call::SetFmuState => "fmi3SetFMUState",
            Call::FreeFmuState => "fmi3FreeFMUState",
            Call::SerializedFmuStateSize => "fmi3SerializedFMUStateSize",
            Call::SerializeFmuState => "fmi3SerializeFMUState",
            Call::DeserializeFmuState => "fmi3DeserializeFMUState",
        }
    }
}

/// The set of `states` as a bit mask (see [`Fmi3State::bit`]).
const fn states(states: &[Fmi3State]) -> u16 {
    let mut mask = 0;
    let mut i = 0;
    while i < states.len() {
        mask |= states[i].bit();
        i += 1;
    }
    mask
}

/// Whether `call` is legal in `state` (FMI 3.0.2, the Co-Simulation state machine and the
/// common states). This FMU has no clocks, so the clock-activation and intermediate-update
/// modes do not occur; in the fatal state nothing but fmi3FreeInstance is legal.
///
/// fmi3EnterConfigurationMode is legal in Instantiated and StepMode by this table; the FMU
/// refuses it there with its own reason when it has no structural parameters (both of this
/// repository's FMUs), and fmi3EnterEventMode without `eventModeUsed`.
#[inline]
pub fn allowed(call: Call, state: Fmi3State) -> bool {
    legal_states(call) & state.bit() != 0
}

/// Whether `call` is legal in `state` and `state` is not a configuration mode (where only
/// structural parameters are accessible): the one bit test of a fast path, which leaves
/// every other case to its full path.
#[inline(always)]
pub fn allowed_outside_configuration(call: Call, state: Fmi3State) -> bool {
    const CONFIGURING: u16 =
        states(&[Fmi3State::ConfigurationMode, Fmi3State::ReconfigurationMode]);
    legal_states(call) & !CONFIGURING & state.bit() != 0
}

/// The states in which `call` is legal (see [`allowed`]), as a set of state bits.
#[inline(always)]
fn legal_states(call: Call) -> u16 {
    use Fmi3State::*;
    const LIVE: u16 = states(&[
        Instantiated,
        ConfigurationMode,
        InitializationMode,
        EventMode,
        StepMode,
        ReconfigurationMode,
        Terminated,
    ]);
    const FMU_STATE_SETTABLE: u16 = states(&[
        Instantiated,
        InitializationMode,
        EventMode,
        StepMode,
        Terminated,
    ]);
    const GETTABLE: u16 = states(&[
        ConfigurationMode,
        InitializationMode,
        EventMode,
        StepMode,
        ReconfigurationMode,
        Terminated,
    ]);
    const SETTABLE: u16 = states(&[
        Instantiated,
        ConfigurationMode,
        InitializationMode,
        EventMode,
        StepMode,
        ReconfigurationMode,
    ]);
    match call {
        Call::SetDebugLogging | Call::Reset => LIVE,
        Call::EnterConfigurationMode => states(&[Instantiated, StepMode]),
        Call::ExitConfigurationMode => states(&[ConfigurationMode, ReconfigurationMode]),
        Call::EnterInitializationMode => states(&[Instantiated]),
        Call::ExitInitializationMode => states(&[InitializationMode]),
        Call::EnterEventMode => states(&[StepMode]),
        Call::UpdateDiscreteStates | Call::EnterStepMode => states(&[EventMode]),
        Call::DoStep => states(&[StepMode]),
        Call::Terminate => states(&[EventMode, StepMode]),
        Call::GetValues => GETTABLE,
        Call::SetValues => SETTABLE,
        Call::GetFmuState
        | Call::SetFmuState
        | Call::FreeFmuState
        | Call::SerializedFmuStateSize
        | Call::SerializeFmuState
        | Call::DeserializeFmuState => FMU_STATE_SETTABLE,
    }
}

/// The FMI 3 function that makes each call of the FMI 2 instance it drives, for that
/// instance's messages ([`fmi2_slave::Instance::with_call_names`]).
pub fn fmi3_name(call: Fmi2Call) -> &'static str {
    match call {
        Fmi2Call::SetDebugLogging => "fmi3SetDebugLogging",
        Fmi2Call::SetupExperiment | Fmi2Call::EnterInitializationMode => {
            "fmi3EnterInitializationMode"
        }
        Fmi2Call::ExitInitializationMode => "fmi3ExitInitializationMode",
        Fmi2Call::Terminate => "fmi3Terminate",
        Fmi2Call::Reset => "fmi3Reset",
        Fmi2Call::GetReal => "fmi3GetFloat64",
        Fmi2Call::GetInteger => "fmi3GetInt32",
        Fmi2Call::GetBoolean => "fmi3GetBoolean",
        Fmi2Call::GetString => "fmi3GetString",
        Fmi2Call::SetReal | Fmi2Call::SetRealInputDerivatives => "fmi3SetFloat64",
        Fmi2Call::SetInteger => "fmi3SetInt32",
        Fmi2Call::SetBoolean => "fmi3SetBoolean",
        Fmi2Call::SetString => "fmi3SetString",
        Fmi2Call::GetFmuState => "fmi3GetFMUState",
        Fmi2Call::SetFmuState => "fmi3SetFMUState",
        Fmi2Call::FreeFmuState => "fmi3FreeFMUState",
        Fmi2Call::SerializedFmuStateSize => "fmi3SerializedFMUStateSize",
        Fmi2Call::SerializeFmuState => "fmi3SerializeFMUState",
        Fmi2Call::DeSerializeFmuState => "fmi3DeserializeFMUState",
        Fmi2Call::GetDirectionalDerivative => "fmi3GetDirectionalDerivative",
        Fmi2Call::GetRealOutputDerivatives => "fmi3GetOutputDerivatives",
        Fmi2Call::DoStep
        | Fmi2Call::CancelStep
        | Fmi2Call::GetStatus
        | Fmi2Call::GetRealStatus
        | Fmi2Call::GetIntegerStatus
        | Fmi2Call::GetBooleanStatus
        | Fmi2Call::GetStringStatus => "fmi3DoStep",
    }
}

/// [`fmi3_name`] for the enumeration accessors, which FMI 3 makes fmi3GetInt64 and
/// fmi3SetInt64.
pub fn fmi3_name_int64(call: Fmi2Call) -> &'static str {
    match call {
        Fmi2Call::GetInteger => "fmi3GetInt64",
        Fmi2Call::SetInteger => "fmi3SetInt64",
        other => fmi3_name(other),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const STATES: [Fmi3State; 8] = Fmi3State::ALL;

    /// Every call with the states the standard allows it in, written as lists: the
    /// specification the bit masks of [`allowed`] must equal.
    fn table() -> Vec<(Call, Vec<Fmi3State>)> {
        use Fmi3State::*;
        let live = vec![
            Instantiated,
            ConfigurationMode,
            InitializationMode,
            EventMode,
            StepMode,
            ReconfigurationMode,
            Terminated,
        ];
        let settable_state = vec![
            Instantiated,
            InitializationMode,
            EventMode,
            StepMode,
            Terminated,
        ];
        vec![
            (Call::SetDebugLogging, live.clone()),
            (Call::Reset, live),
            (Call::EnterConfigurationMode, vec![Instantiated, StepMode]),
            (
                Call::ExitConfigurationMode,
                vec![ConfigurationMode, ReconfigurationMode],
            ),
            (Call::EnterInitializationMode, vec![Instantiated]),
            (Call::ExitInitializationMode, vec![InitializationMode]),
            (Call::EnterEventMode, vec![StepMode]),
            (Call::UpdateDiscreteStates, vec![EventMode]),
            (Call::EnterStepMode, vec![EventMode]),
            (Call::DoStep, vec![StepMode]),
            (Call::Terminate, vec![EventMode, StepMode]),
            (
                Call::GetValues,
                vec![
                    ConfigurationMode,
                    InitializationMode,
                    EventMode,
                    StepMode,
                    ReconfigurationMode,
                    Terminated,
                ],
            ),
            (
                Call::SetValues,
                vec![
                    Instantiated,
                    ConfigurationMode,
                    InitializationMode,
                    EventMode,
                    StepMode,
                    ReconfigurationMode,
                ],
            ),
            (Call::GetFmuState, settable_state.clone()),
            (Call::SetFmuState, settable_state.clone()),
            (Call::FreeFmuState, settable_state.clone()),
            (Call::SerializedFmuStateSize, settable_state.clone()),
            (Call::SerializeFmuState, settable_state.clone()),
            (Call::DeserializeFmuState, settable_state),
        ]
    }

    /// Every [`Call`] variant, at the index [`index`] gives it.
    const EVERY_CALL: [Call; 19] = [
        Call::SetDebugLogging,
        Call::EnterConfigurationMode,
        Call::ExitConfigurationMode,
        Call::EnterInitializationMode,
        Call::ExitInitializationMode,
        Call::EnterEventMode,
        Call::UpdateDiscreteStates,
        Call::EnterStepMode,
        Call::DoStep,
        Call::Terminate,
        Call::Reset,
        Call::GetValues,
        Call::SetValues,
        Call::GetFmuState,
        Call::SetFmuState,
        Call::FreeFmuState,
        Call::SerializedFmuStateSize,
        Call::SerializeFmuState,
        Call::DeserializeFmuState,
    ];

    /// The position of `call` in [`EVERY_CALL`]. No wildcard arm: a new variant does not
    /// compile until it is listed here (and then in the table).
    fn index(call: Call) -> usize {
        match call {
            Call::SetDebugLogging => 0,
            Call::EnterConfigurationMode => 1,
            Call::ExitConfigurationMode => 2,
            Call::EnterInitializationMode => 3,
            Call::ExitInitializationMode => 4,
            Call::EnterEventMode => 5,
            Call::UpdateDiscreteStates => 6,
            Call::EnterStepMode => 7,
            Call::DoStep => 8,
            Call::Terminate => 9,
            Call::Reset => 10,
            Call::GetValues => 11,
            Call::SetValues => 12,
            Call::GetFmuState => 13,
            Call::SetFmuState => 14,
            Call::FreeFmuState => 15,
            Call::SerializedFmuStateSize => 16,
            Call::SerializeFmuState => 17,
            Call::DeserializeFmuState => 18,
        }
    }

    #[test]
    fn every_call_is_in_the_table_exactly_once_with_its_own_fmi3_name() {
        for (i, call) in EVERY_CALL.iter().enumerate() {
            assert_eq!(index(*call), i, "{call:?} listed out of place or twice");
        }
        let mut seen = [0usize; 19];
        for (call, _) in table() {
            seen[index(call)] += 1;
        }
        for (call, n) in EVERY_CALL.iter().zip(seen) {
            assert_eq!(n, 1, "{call:?} is in the table {n} times");
        }
        let mut names: Vec<&str> = EVERY_CALL.iter().map(|c| c.name()).collect();
        for (call, name) in EVERY_CALL.iter().zip(&names) {
            let variant = format!("{call:?}").to_lowercase();
            let name = name.strip_prefix("fmi3").expect("an fmi3 name");
            let name = name.replace("{Type}", "Values").to_lowercase();
            assert_eq!(name, variant);
        }
        names.sort_unstable();
        names.dedup();
        assert_eq!(names.len(), 19, "two calls share an FMI name");
    }

    #[test]
    fn allowed_matches_the_state_table_for_every_call_and_state() {
        for (call, legal) in &table() {
            for state in STATES {
                assert_eq!(
                    allowed(*call, state),
                    legal.contains(&state),
                    "{call:?} in {state:?}"
                );
            }
        }
    }

    #[test]
    fn the_fast_path_test_is_the_state_table_outside_the_configuration_modes() {
        for (call, legal) in &table() {
            for state in STATES {
                let configuring = matches!(
                    state,
                    Fmi3State::ConfigurationMode | Fmi3State::ReconfigurationMode
                );
                assert_eq!(
                    allowed_outside_configuration(*call, state),
                    legal.contains(&state) && !configuring,
                    "{call:?} in {state:?}"
                );
                assert_eq!(state.is_configuring(), configuring, "{state:?}");
            }
        }
    }

    #[test]
    fn every_state_has_a_bit_of_its_own() {
        let mut all = 0u16;
        for state in STATES {
            assert_eq!(state.bit().count_ones(), 1, "{state:?}");
            assert_eq!(all & state.bit(), 0, "{state:?} shares a bit");
            all |= state.bit();
        }
    }

    #[test]
    fn nothing_but_free_is_legal_after_a_fatal_error() {
        for call in EVERY_CALL {
            assert!(!allowed(call, Fmi3State::Fatal), "{call:?}");
        }
    }

    #[test]
    fn every_fmi2_state_restores_to_the_fmi3_state_with_the_same_calls_on_the_model() {
        // The FMI 2 instance must accept, in its state, every call the FMI 3 table allows
        // in the corresponding FMI 3 state and that reaches it.
        use fmi2_slave::state::allowed as allowed2;
        let pairs = [
            (Call::DoStep, Fmi2Call::DoStep),
            (Call::Terminate, Fmi2Call::Terminate),
            (Call::GetValues, Fmi2Call::GetReal),
            (Call::SetValues, Fmi2Call::SetReal),
            (Call::GetFmuState, Fmi2Call::GetFmuState),
            (
                Call::ExitInitializationMode,
                Fmi2Call::ExitInitializationMode,
            ),
            (Call::EnterInitializationMode, Fmi2Call::SetupExperiment),
            (Call::Reset, Fmi2Call::Reset),
        ];
        for s2 in [
            FmiState::Instantiated,
            FmiState::InitializationMode,
            FmiState::StepComplete,
            FmiState::Terminated,
        ] {
            let s3 = Fmi3State::of_fmi2(s2);
            for (c3, c2) in pairs {
                if allowed(c3, s3) {
                    assert!(
                        allowed2(c2, s2),
                        "{c3:?} in {s3:?} but {c2:?} not in {s2:?}"
                    );
                }
            }
        }
    }
}
