//! FMI 2.0 Co-Simulation glue for sampled (discrete-time) models.
//!
//! A model is a value-reference table generated from its `modelDescription.xml`
//! (`codegen::variables` (feature `codegen`)), a data struct, and the [`Model`] trait: how to get and set each
//! variable, how to initialise, and what one sample does. Everything FMI is here and shared:
//!
//! - [`state`]: the FMI 2.0 state machine (which call is legal in which state);
//! - [`instance`]: one instance in safe Rust — variable access with FMI's causality and
//!   variability rules, drift-free sampling, FMU state;
//! - [`serialize`]: the versioned, checksummed FMU-state format;
//! - [`logger`]: log categories and the master's callback;
//! - [`exports`]: the bodies of the `extern "C"` fmi2* functions, generic over the model;
//!   `codegen::exports` writes the one-line `#[no_mangle]` wrappers for a model type;
//! - [`ffi`]: every raw-pointer operation and the panic boundary.
#![deny(missing_docs, unsafe_op_in_unsafe_fn)]

#[cfg(feature = "codegen")]
pub mod codegen;
pub mod exports;
pub mod ffi;
pub mod instance;
pub mod logger;
pub mod serialize;
pub mod state;
pub mod variables;

pub use fmi::fmi2::binding;
pub use instance::{Instance, Value};
pub use serialize::{Reader, Writer};
pub use variables::{Causality, Kind, Variability, VariableInfo};

/// An FMI status, as the safe layer returns it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Status {
    /// fmi2OK.
    Ok,
    /// fmi2Warning.
    Warning,
    /// fmi2Discard.
    Discard,
    /// fmi2Error: the call was refused and changed nothing.
    Error,
    /// fmi2Fatal: the instance is unusable.
    Fatal,
}

impl Status {
    /// The C value.
    pub fn to_fmi2(self) -> binding::fmi2Status {
        match self {
            Status::Ok => binding::fmi2Status_fmi2OK,
            Status::Warning => binding::fmi2Status_fmi2Warning,
            Status::Discard => binding::fmi2Status_fmi2Discard,
            Status::Error => binding::fmi2Status_fmi2Error,
            Status::Fatal => binding::fmi2Status_fmi2Fatal,
        }
    }
}

/// A sampled model behind an FMU.
///
/// The glue calls [`Model::sample`] at every sample instant
/// `t_k = start + k * sample_period` that a communication step `[t, t + h)` contains, with the
/// inputs as set before the step. Values are checked by the glue against the variable's
/// causality, variability and type, and Real values for finiteness, before the model sees
/// them.
pub trait Model: Clone + core::fmt::Debug + PartialEq + Sized + 'static {
    /// The generated variable enum.
    type Variable: Copy + core::fmt::Debug + 'static;
    /// The GUID of modelDescription.xml; fmi2Instantiate refuses any other.
    const GUID: &'static str;
    /// Version of [`Model::encode`]'s layout, checked when an FMU state is read back.
    const STATE_VERSION: u32;

    /// The variable with value reference `vr`.
    fn lookup(vr: u32) -> Option<&'static VariableInfo<Self::Variable>>;
    /// Every variable (for start values given by name).
    fn variables() -> &'static [VariableInfo<Self::Variable>];
    /// A model with every variable at its start value.
    fn new() -> Self;
    /// The current value of `variable`; an error message if it cannot be computed now.
    fn get(&self, variable: Self::Variable) -> Result<Value, String>;
    /// Model-specific checks of a value about to be set (ranges of integers and
    /// enumerations; real-valued ranges are checked at initialisation).
    fn check(&self, variable: Self::Variable, value: Value) -> Result<(), String>;
    /// Stores a checked value.
    fn set(&mut self, variable: Self::Variable, value: Value);
    /// fmi2ExitInitializationMode: validate the parameters and build what `sample` needs.
    fn initialize(&mut self) -> Result<(), String>;
    /// Whether [`Model::initialize`] has succeeded.
    fn is_initialized(&self) -> bool;
    /// Applies tunable parameters set while stepping; on error the glue discards this
    /// (cloned) model, so nothing changes.
    fn retune(&mut self) -> Result<(), String>;
    /// The sample period, s (positive once initialised).
    fn sample_period(&self) -> f64;
    /// One sample at `t_k`.
    fn sample(&mut self);
    /// Called at the end of every fmi2DoStep with whether the communication point has
    /// reached the next sample instant. A model whose outputs belong to the next sample
    /// (a plant: y(k+1) after latching u(k)) publishes them here; the default does nothing.
    fn end_of_step(&mut self, _next_sample_reached: bool) {}
    /// Writes the model's state (parameters included) for an FMU state.
    fn encode(&self, out: &mut Writer);
    /// Reads a state written by [`Model::encode`]; refuses anything that is not a valid model.
    fn decode(input: &mut Reader<'_>) -> Result<Self, String>;
}
