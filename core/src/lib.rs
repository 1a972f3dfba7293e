//! Predictive Functional Control (PFC) with a full- or reduced-order state observer, for a
//! plant given as an ARX model of order 1 to 8.
//!
//! This crate is the control law of PneumaticPFC, free of any FMI or C type: the FMU, the
//! C API and the tools are layers over it. It is `no_std` (disable the default `std`
//! feature) and never allocates.
//!
//! ```
//! use pfc_core::{PfcConfig, PfcController};
//! let mut pfc = PfcController::new(&PfcConfig::paper()).unwrap();
//! let u = pfc.update(100.0, 0.0).unwrap(); // setpoint 100 mm, measured 0 mm
//! assert_eq!(u, 315.0); // the step saturates the input at its (inferred) limit
//! ```
//!
//! Modules, in the order the law is built: [`model`] (ARX -> state space), [`law`] (PFC),
//! [`horizon`] (automatic coincidence horizon), [`placement`] and [`observer`],
//! [`controller`] (all of it together), [`metrics`] and [`sim`] (step metrics and a plain ARX
//! plant for closed-loop runs), and [`paper`] (the published tables).
#![cfg_attr(not(feature = "std"), no_std)]
#![deny(missing_docs, unsafe_code)]

pub mod actuator;
pub mod controller;
pub mod error;
pub mod hold;
pub mod horizon;
pub mod law;
pub mod metrics;
pub mod model;
pub mod observer;
pub mod paper;
pub mod params;
pub mod placement;
pub mod sim;

// The tests' deterministic randomness, shared with the integration tests.
#[cfg(test)]
#[path = "../tests/common/lcg.rs"]
mod lcg;

/// Largest supported ARX model order.
pub const MAX_ORDER: usize = 8;
/// Largest state dimension the observers work with: the model's states plus the
/// disturbance state of the offset-free observer.
pub const MAX_STATES: usize = MAX_ORDER + 1;
/// Longest coincidence horizon the automatic search (`coincidence_horizon = 0`) tries.
pub const MAX_SEARCHED_HORIZON: usize = 50;

pub use controller::{DynamicState, PfcController};
pub use error::{ConfigError, InputError};
pub use metrics::StepMetrics;
pub use model::ArxModel;
pub use observer::ObserverKind;
pub use params::{ParamValue, Parameter, PfcConfig, PARAMETERS};
