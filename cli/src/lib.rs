//! `pfc`: commissioning tools for the PneumaticPFC controller.
//!
//! - [`identify`]: least-squares ARX identification (with an instrumental-variable
//!   refinement) from a logged `time,u,y` CSV, poles, zeros, DC gain and fit;
//! - [`tune`]: Particle Swarm Optimization of alpha, n1 and the observer pole against a
//!   closed-loop step on the design model or on the realistic actuator model;
//! - [`fmu`]: the PneumaticPFC FMU re-packaged with the parameters as start values (the base
//!   FMU found by [`base_fmu`]);
//! - [`closed_loop`] and [`plot`]: the step experiment, its figures, CSV and PNG;
//! - [`prbs`]: a PRBS excitation signal (and simulated logs for trying the tools);
//! - [`mod@bench`]: simulations per second of the tuner's inner loop.
//!
//! The command line itself is [`commands`]; every error of a subcommand is an
//! [`error::Error`] whose exit status is 2 for bad input, 1 otherwise.
#![deny(missing_docs)]

pub mod base_fmu;
pub mod bench;
pub mod closed_loop;
pub mod commands;
pub mod csvlog;
pub mod error;
pub mod fmu;
pub mod identify;
pub mod params;
pub mod plot;
pub mod prbs;
pub mod tune;
