//! The arguments of every subcommand (clap definitions).

use crate::closed_loop::PlantKind;
use crate::csvlog::DEFAULT_TIME_TOLERANCE;
use crate::tune::Objective;
use clap::ValueEnum;
use std::path::PathBuf;

/// Estimation method.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Method {
    /// Least squares (SVD). Biased when the position measurement is noisy.
    Ls,
    /// Least squares, then instrumental variables with the simulated output of the model as
    /// instruments (consistent under measurement noise).
    Iv,
}

/// Arguments of `pfc identify`.
#[derive(Debug, clap::Args)]
pub struct IdentifyArgs {
    /// The log: CSV with a header row and columns time (s), u, y (mm), any order and case.
    pub log: PathBuf,
    /// Number of poles (na), 1 to 8.
    #[arg(long, default_value_t = 3)]
    pub order: usize,
    /// Input delay in samples (b[1..delay-1] are zero), at least 1.
    #[arg(long, default_value_t = 1)]
    pub delay: usize,
    /// Number of numerator coefficients (nb); default: the order (MATLAB's arx([na nb nk])).
    #[arg(long)]
    pub nb: Option<usize>,
    /// Fraction of the log, at its end, kept for validation (0 = fit on the estimation data).
    #[arg(long, default_value_t = 0.3, allow_negative_numbers = true)]
    pub validation: f64,
    /// Estimation method.
    #[arg(long, value_enum, default_value_t = Method::Iv)]
    pub method: Method,
    /// Allowed relative deviation of a time step from the log's step.
    #[arg(long, default_value_t = DEFAULT_TIME_TOLERANCE, allow_negative_numbers = true)]
    pub time_tolerance: f64,
    /// Write the parameter file (TOML) here.
    #[arg(short, long)]
    pub output: Option<PathBuf>,
}

/// Arguments of `pfc tune`.
#[derive(Debug, clap::Args)]
pub struct TuneArgs {
    /// Parameter file with the model and the starting controller parameters.
    #[arg(long)]
    pub params: PathBuf,
    /// Plant the candidates are tried on.
    #[arg(long, value_enum, default_value_t = PlantKind::Realistic)]
    pub plant: PlantKind,
    /// What to minimise.
    #[arg(long, value_enum, default_value_t = Objective::Itae)]
    pub objective: Objective,
    /// Largest overshoot allowed, %.
    #[arg(long, default_value_t = 1.0, allow_negative_numbers = true)]
    pub max_overshoot: f64,
    /// Seed of the random generator (same seed, same result).
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Particles in the swarm.
    #[arg(long, default_value_t = 24)]
    pub particles: usize,
    /// Swarm iterations after the initial evaluation.
    #[arg(long, default_value_t = 40)]
    pub iterations: usize,
    /// Tune with offset-free control on (and write it on).
    #[arg(long)]
    pub offset_free: bool,
    /// Setpoint of the step, mm.
    #[arg(long, default_value_t = 100.0, allow_negative_numbers = true)]
    pub setpoint: f64,
    /// Length of each simulation, s.
    #[arg(long, default_value_t = 20.0, allow_negative_numbers = true)]
    pub duration: f64,
    /// Worker threads (default: all cores).
    #[arg(long)]
    pub threads: Option<usize>,
    /// Write the best parameters here.
    #[arg(short, long)]
    pub output: Option<PathBuf>,
}

/// Arguments of `pfc fmu`.
#[derive(Debug, clap::Args)]
pub struct FmuArgs {
    /// Parameter file.
    #[arg(long)]
    pub params: PathBuf,
    /// The FMU to write.
    #[arg(short, long)]
    pub output: PathBuf,
    /// The PneumaticPFC FMU to start from (`make fmu` builds it). Without it: the
    /// environment variable PFC_BASE_FMU, then beside the pfc executable, then the
    /// checkout pfc was built in (see `pfc_cli::base_fmu`).
    #[arg(long)]
    pub base: Option<PathBuf>,
    /// The FMI version of the FMU to write, 2 or 3: which base FMU is looked for without
    /// --base (`fmi3/PneumaticPFC.fmu` in the same places for 3). With --base, the base's
    /// version decides, and a different --fmi-version is refused.
    #[arg(long, value_parser = clap::value_parser!(u8).range(2..=3))]
    pub fmi_version: Option<u8>,
}

/// Arguments of `pfc simulate`.
#[derive(Debug, clap::Args)]
pub struct SimulateArgs {
    /// Parameter file.
    #[arg(long)]
    pub params: PathBuf,
    /// Plant that closes the loop.
    #[arg(long, value_enum, default_value_t = PlantKind::Linear)]
    pub plant: PlantKind,
    /// Setpoint of the step from 0, mm.
    #[arg(long, default_value_t = 100.0, allow_negative_numbers = true)]
    pub setpoint: f64,
    /// Length of the run, s.
    #[arg(long, default_value_t = 20.0, allow_negative_numbers = true)]
    pub duration: f64,
    /// Write the response as CSV (time,setpoint,position,u).
    #[arg(long)]
    pub csv: Option<PathBuf>,
    /// Write a PNG plot of the response.
    #[arg(long)]
    pub plot: Option<PathBuf>,
}

/// Arguments of `pfc prbs`.
#[derive(Debug, clap::Args)]
pub struct PrbsArgs {
    /// The CSV to write.
    #[arg(short, long)]
    pub output: PathBuf,
    /// Number of samples.
    #[arg(long, default_value_t = 2000)]
    pub samples: usize,
    /// Sample period, s (taken from --params when given).
    #[arg(long, allow_negative_numbers = true)]
    pub sample_period: Option<f64>,
    /// Amplitude around the offset (units of u).
    #[arg(long, default_value_t = 200.0, allow_negative_numbers = true)]
    pub amplitude: f64,
    /// Level the PRBS switches around (units of u): an operating point.
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    pub offset: f64,
    /// Samples each PRBS bit is held.
    #[arg(long, default_value_t = 5)]
    pub hold: usize,
    /// Seed of the shift register (and, plus one, of the noise).
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Also simulate this plant and write its output y.
    #[arg(long, value_enum)]
    pub plant: Option<PlantKind>,
    /// Model of the simulated plant (default: the paper's).
    #[arg(long)]
    pub params: Option<PathBuf>,
    /// Standard deviation of white measurement noise on y, mm.
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    pub noise: f64,
}

/// Arguments of `pfc bench-tune`.
#[derive(Debug, clap::Args)]
pub struct BenchArgs {
    /// Seconds to measure (split between one thread and all cores).
    #[arg(long, default_value_t = 3.0, allow_negative_numbers = true)]
    pub seconds: f64,
    /// Plant of the simulations.
    #[arg(long, value_enum, default_value_t = PlantKind::Linear)]
    pub plant: PlantKind,
    /// Parameter file (default: the paper's set-up).
    #[arg(long)]
    pub params: Option<PathBuf>,
}
