//! PneumaticPFC: the Predictive Functional Control position controller of the
//! Intelligent Pneumatic Actuator as an FMI 2.0 Co-Simulation FMU.
//!
//! The control law is in the `pneumatic-pfc-core` crate (re-exported as [`pfc_core`]), which
//! has no FMI type in it. This crate adds the FMI model ([`fmi2`]: where each variable lives
//! and what a sample does) over the shared `fmi2_slave` glue, and the C API.
//! The same controller is also a C library: [`capi`], declared in `include/pneumatic_pfc.h`.
#![deny(missing_docs, unsafe_op_in_unsafe_fn)]

pub use pfc_core;

pub mod capi;
pub mod fmi2;
