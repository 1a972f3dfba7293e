//! The command line: the `pfc` parser and its subcommands, one file each (`identify`,
//! `tune`, `fmu`, `simulate`, `prbs`, `bench`), with their arguments in `args`.

use crate::error::{Error, Result};
use clap::{Parser, Subcommand};

mod args;
mod bench;
mod fmu;
mod identify;
mod prbs;
mod simulate;
mod tune;

pub use args::{BenchArgs, FmuArgs, IdentifyArgs, Method, PrbsArgs, SimulateArgs, TuneArgs};
pub use bench::bench_command;
pub use fmu::fmu_command;
pub use identify::{identify_command, IV_ITERATIONS, RIV_ITERATIONS};
pub use prbs::prbs_command;
pub use simulate::simulate_command;
pub use tune::tune_command;

/// Commissioning tools for the PneumaticPFC position controller: identify your actuator,
/// tune the controller, check it in simulation and package it as an FMU.
#[derive(Debug, Parser)]
#[command(name = "pfc", version, about)]
pub struct Cli {
    /// The subcommand.
    #[command(subcommand)]
    pub command: Command,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Fit an ARX model to a logged time,u,y CSV and write a parameter file.
    Identify(IdentifyArgs),
    /// Tune alpha, n1 and the observer pole by Particle Swarm Optimization.
    Tune(TuneArgs),
    /// Write a PneumaticPFC FMU whose start values are the given parameters.
    Fmu(FmuArgs),
    /// Run a closed-loop step response and print its figures.
    Simulate(SimulateArgs),
    /// Write a PRBS excitation signal (time,u), or a simulated log (time,u,y).
    Prbs(PrbsArgs),
    /// Measure closed-loop step simulations per second (the tuner's inner loop).
    BenchTune(BenchArgs),
}

/// Parses the command line, runs the subcommand and returns the exit status.
pub fn main() -> i32 {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Identify(a) => identify_command(&a),
        Command::Tune(a) => tune_command(&a),
        Command::Fmu(a) => fmu_command(&a),
        Command::Simulate(a) => simulate_command(&a),
        Command::Prbs(a) => prbs_command(&a),
        Command::BenchTune(a) => bench_command(&a),
    };
    match result {
        Ok(()) => 0,
        Err(e) => {
            eprintln!("pfc: error: {e}");
            e.exit_code()
        }
    }
}

/// Checks the step experiment of `tune` and `simulate`.
fn check_experiment(setpoint: f64, duration: f64) -> Result<()> {
    if !setpoint.is_finite() {
        return Err(Error::input(format!(
            "--setpoint {setpoint} is not a finite number (mm)"
        )));
    }
    if !(duration.is_finite() && duration > 0.0 && duration <= 86_400.0) {
        return Err(Error::input(format!(
            "--duration {duration} is out of range: allowed is 0 < duration <= 86400 s"
        )));
    }
    Ok(())
}
