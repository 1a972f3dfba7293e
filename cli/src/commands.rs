//! The command line: argument definitions (clap) and one function per subcommand.

use crate::closed_loop::{performance, run, Experiment, PlantKind};
use crate::csvlog::{parse_log, DEFAULT_TIME_TOLERANCE};
use crate::error::{read_input, write_output, Error, Result};
use crate::identify::{self, format_roots, ArxEstimate, IdentError, Structure};
use crate::params::{load_params, model_order, to_toml};
use crate::tune::{
    summary_table, tune, Objective, TuneSettings, ALPHA_RANGE, N1_RANGE, POLE_RANGE,
};
use clap::{Parser, Subcommand, ValueEnum};
use pfc_core::{PfcConfig, MAX_ORDER};
use std::io::IsTerminal;
use std::path::PathBuf;
use std::time::Duration;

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
    /// The PneumaticPFC FMU to start from (`make fmu` builds it).
    #[arg(long, default_value = "target/fmu/PneumaticPFC.fmu")]
    pub base: PathBuf,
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

fn line_range(lines: &[usize], from: usize, to: usize) -> String {
    format!("lines {}-{}", lines[from], lines[to - 1])
}

fn identify_error(name: &str, range: &str, e: IdentError) -> Error {
    match e {
        IdentError::Constant { signal, value } => Error::input(format!(
            "{name}, {range}: column {signal:?} is constant ({value}) over the estimation data: \
             there is no excitation to identify a model from (drive the actuator with e.g. a PRBS, \
             see `pfc prbs`)"
        )),
        other => Error::input(format!("{name}, {range}: {other}")),
    }
}

/// `pfc identify`.
pub fn identify_command(a: &IdentifyArgs) -> Result<()> {
    let name = a.log.display().to_string();
    if !(1..=MAX_ORDER).contains(&a.order) {
        return Err(Error::input(format!(
            "--order {} is out of range: allowed is 1 to {MAX_ORDER}",
            a.order
        )));
    }
    let nb = a.nb.unwrap_or(a.order);
    if a.delay == 0 || nb == 0 || a.delay + nb - 1 > MAX_ORDER {
        return Err(Error::input(format!(
            "--delay {} with nb = {nb} is out of range: allowed is delay >= 1, nb >= 1 and \
             delay + nb - 1 <= {MAX_ORDER} (the controller's largest order)",
            a.delay
        )));
    }
    if !(0.0..=0.9).contains(&a.validation) {
        return Err(Error::input(format!(
            "--validation {} is out of range: allowed is 0 to 0.9 (a fraction of the log)",
            a.validation
        )));
    }
    if !(a.time_tolerance > 0.0 && a.time_tolerance < 1.0) {
        return Err(Error::input(format!(
            "--time-tolerance {} is out of range: allowed is 0 < tolerance < 1",
            a.time_tolerance
        )));
    }
    let s = Structure {
        na: a.order,
        nb,
        delay: a.delay,
    };
    let text = read_input(&a.log, "log")?;
    let log = parse_log(&text, &name, a.time_tolerance)?;
    let n = log.len();
    let n_val = (n as f64 * a.validation).round() as usize;
    let n_est = n - n_val;
    let needed = identify::samples_needed(s);
    let val_needed = if n_val > 0 { s.order() + 2 } else { 0 };
    if n_est < needed || n_val < val_needed {
        return Err(Error::input(format!(
            "{name}, {}: {n} data rows are too few for order {} with delay {} and nb {}: the \
             estimation part needs at least {needed} rows ({} start-up + {} equations for {} \
             coefficients){}",
            line_range(&log.lines, 0, n),
            s.na,
            s.delay,
            s.nb,
            s.order(),
            s.parameters() + 1,
            s.parameters(),
            if n_val > 0 {
                format!(
                    " and the validation part ({:.0} %) at least {val_needed}",
                    a.validation * 100.0
                )
            } else {
                String::new()
            }
        )));
    }
    let est_range = line_range(&log.lines, 0, n_est);
    let (u_est, y_est) = (&log.u[..n_est], &log.y[..n_est]);
    let ls = identify::least_squares(s, u_est, y_est)
        .map_err(|e| identify_error(&name, &est_range, e))?;
    let mut stages = vec![("least squares", ls.clone())];
    if a.method == Method::Iv {
        match identify::instrumental_variables(&ls, u_est, y_est, IV_ITERATIONS) {
            Ok(iv) => {
                stages.push(("instrumental variables", iv.clone()));
                match identify::refined_instrumental_variables(&iv, u_est, y_est, RIV_ITERATIONS) {
                    Ok(riv) => stages.push(("refined instrumental variables", riv)),
                    Err(e) => {
                        eprintln!(
                            "pfc: warning: refined instrumental variables skipped ({e}); \
                         instrumental-variable estimate kept"
                        )
                    }
                }
            }
            Err(e) => eprintln!(
                "pfc: warning: instrumental-variable refinement skipped ({e}); \
                 least-squares estimate kept"
            ),
        }
    }
    // The stage whose free-run simulation fits the estimation data best (the output-error
    // criterion; a refinement that made things worse is not taken).
    let fits: Vec<f64> = stages
        .iter()
        .map(|(_, m)| identify::fit_over(m, u_est, y_est, 0))
        .map(|f| if f.is_nan() { f64::NEG_INFINITY } else { f })
        .collect();
    let chosen = (0..stages.len())
        .rev()
        .max_by(|&i, &j| fits[i].total_cmp(&fits[j]))
        .unwrap_or(0);
    let method = stages
        .iter()
        .zip(&fits)
        .enumerate()
        .map(|(i, ((n, _), f))| {
            format!(
                "{n} (fit {}){}",
                percent(*f),
                if i == chosen { " <- chosen" } else { "" }
            )
        })
        .collect::<Vec<_>>()
        .join(", ");
    let method_name = stages[chosen].0;
    let model = stages.swap_remove(chosen).1;

    println!(
        "log: {name}, {n} samples, sample period {} s",
        log.sample_period
    );
    println!(
        "model: na = {}, nb = {}, delay = {} (state order {}); estimation {est_range} ({n_est} \
         samples){}",
        s.na,
        s.nb,
        s.delay,
        s.order(),
        if n_val > 0 {
            format!(
                ", validation {} ({n_val} samples)",
                line_range(&log.lines, n_est, n)
            )
        } else {
            String::new()
        }
    );
    println!("method: {method}");
    print_model(&model);
    let fit_est = identify::fit_over(&model, u_est, y_est, 0);
    if n_val > 0 {
        let fit_val = identify::fit_over(&model, &log.u, &log.y, n_est);
        println!(
            "fit on validation data: {} (NRMSE, free-run simulation); on estimation data: {}",
            percent(fit_val),
            percent(fit_est)
        );
    } else {
        println!(
            "fit on estimation data: {} (NRMSE, free-run simulation; no validation split)",
            percent(fit_est)
        );
    }

    if let Some(out) = &a.output {
        let mut config = PfcConfig::paper();
        config.a = [0.0; MAX_ORDER];
        config.b = [0.0; MAX_ORDER];
        config.a[..model.a.len()].copy_from_slice(&model.a);
        config.b[..model.b.len()].copy_from_slice(&model.b);
        config.sample_period = log.sample_period;
        let header = vec![
            format!(
                "model identified by pfc identify from {name} (na {}, nb {}, delay {}, {})",
                s.na,
                s.nb,
                s.delay,
                method_name
            ),
            "controller parameters: the defaults of PfcConfig::paper() (the paper's set-up);"
                .to_string(),
            "u_min/u_max were inferred for the paper's actuator: set your valve's range, then run pfc tune"
                .to_string(),
        ];
        write_output(out, to_toml(&config, &header).as_bytes())?;
        if let Err(e) = crate::params::check_config(&config) {
            eprintln!(
                "pfc: warning: the controller refuses this model with the default parameters: {e}"
            );
        }
        println!("wrote {}", out.display());
    }
    Ok(())
}

/// A fit in percent; a diverging simulation is named as such.
fn percent(fit: f64) -> String {
    if fit.is_finite() && fit > -1000.0 {
        format!("{fit:.2} %")
    } else {
        "-inf % (the model's simulation diverges)".to_string()
    }
}

/// Basic instrumental-variable iterations of `identify --method iv`.
pub const IV_ITERATIONS: usize = 3;
/// Largest number of refined (prefiltered) instrumental-variable iterations.
pub const RIV_ITERATIONS: usize = 20;

fn print_model(m: &ArxEstimate) {
    println!("coefficients (± one standard error):");
    for (i, (v, sd)) in m.a.iter().zip(&m.a_std).enumerate() {
        println!("  a[{}] = {v:>14.7e}  ± {sd:.1e}", i + 1);
    }
    for (i, (v, sd)) in m.b.iter().zip(&m.b_std).enumerate() {
        if i + 1 < m.structure.delay {
            println!("  b[{}] = {:>14}  (delay)", i + 1, "0");
        } else {
            println!("  b[{}] = {v:>14.7e}  ± {sd:.1e}", i + 1);
        }
    }
    let poles = m.poles();
    let unstable = poles.iter().any(|p| p.norm() >= 1.0);
    println!(
        "poles: {}{}",
        format_roots(&poles),
        if unstable {
            "  (UNSTABLE: a pole on or outside the unit circle)"
        } else {
            "  (stable)"
        }
    );
    println!("zeros: {}", format_roots(&m.zeros()));
    let g = m.dc_gain();
    if g.is_finite() && g != 0.0 {
        println!(
            "DC gain: {g:.6} mm per unit of u (holding 100 mm takes u = {:.1})",
            100.0 / g
        );
    } else {
        println!("DC gain: {g} (integrating or zero-gain model)");
    }
}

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

/// `pfc tune`.
pub fn tune_command(a: &TuneArgs) -> Result<()> {
    let mut base = load_params(&a.params)?;
    if a.offset_free {
        base.offset_free = true;
    }
    check_experiment(a.setpoint, a.duration)?;
    if !(a.max_overshoot.is_finite() && a.max_overshoot >= 0.0) {
        return Err(Error::input(format!(
            "--max-overshoot {} is out of range: allowed is a percentage >= 0",
            a.max_overshoot
        )));
    }
    if !(1..=10_000).contains(&a.particles) {
        return Err(Error::input(format!(
            "--particles {} is out of range: allowed is 1 to 10000",
            a.particles
        )));
    }
    if a.iterations > 100_000 {
        return Err(Error::input(format!(
            "--iterations {} is out of range: allowed is 0 to 100000",
            a.iterations
        )));
    }
    if let Some(t) = a.threads {
        if t == 0 {
            return Err(Error::input(
                "--threads 0 is out of range: allowed is at least 1",
            ));
        }
        // Only fails when a pool already exists (never in this process).
        let _ = rayon::ThreadPoolBuilder::new()
            .num_threads(t)
            .build_global();
    }
    let settings = TuneSettings {
        experiment: Experiment {
            plant: a.plant,
            setpoint: a.setpoint,
            duration: a.duration,
        },
        objective: a.objective,
        max_overshoot: a.max_overshoot,
        seed: a.seed,
        particles: a.particles,
        iterations: a.iterations,
    };
    let bar = if std::io::stderr().is_terminal() {
        let bar = indicatif::ProgressBar::new((a.iterations + 1) as u64);
        bar.set_style(
            indicatif::ProgressStyle::with_template(
                "tuning {bar:40} {pos}/{len} swarm evaluations, {elapsed} ({msg})",
            )
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
        );
        bar
    } else {
        indicatif::ProgressBar::hidden()
    };
    let result = tune(&base, &settings, |done, _, best| {
        bar.set_position(done as u64);
        bar.set_message(format!(
            "best {} {:.4}{}",
            a.objective.name(),
            best.score.objective,
            if best.score.is_feasible() {
                ""
            } else {
                ", infeasible"
            }
        ));
    });
    bar.finish_and_clear();

    println!(
        "tuned on the {} plant: {} mm step, {} s; objective {}; %OS <= {}; offset-free {}",
        a.plant.name(),
        a.setpoint,
        a.duration,
        a.objective.name(),
        a.max_overshoot,
        if base.offset_free { "on" } else { "off" }
    );
    println!(
        "search: alpha {}..{}, n1 {}..{}, observer pole {}..{}; seed {}, {} particles x {} \
         iterations",
        ALPHA_RANGE.0,
        ALPHA_RANGE.1,
        N1_RANGE.0,
        N1_RANGE.1,
        POLE_RANGE.0,
        POLE_RANGE.1,
        a.seed,
        a.particles,
        a.iterations
    );
    let secs = result.elapsed.as_secs_f64();
    println!(
        "{} closed-loop simulations in {secs:.2} s on {} threads ({:.0} simulations/s)",
        result.evaluations,
        rayon::current_num_threads(),
        result.evaluations as f64 / secs.max(1e-9)
    );
    println!();
    print!("{}", summary_table(&result, a.objective));
    let best = result.best();
    if !best.score.is_feasible() {
        return Err(Error::failure(format!(
            "no candidate met %OS <= {}: relax --max-overshoot or check the model{}",
            a.max_overshoot,
            if a.output.is_some() {
                " (no parameter file written)"
            } else {
                ""
            }
        )));
    }
    if let Some(out) = &a.output {
        let tuned = best.apply(&base);
        let p = best.performance.expect("a feasible candidate has figures");
        let header = vec![
            format!(
                "tuned by pfc tune from {}: plant {}, objective {}, %OS <= {}, seed {}, {} particles x {} iterations",
                a.params.display(),
                a.plant.name(),
                a.objective.name(),
                a.max_overshoot,
                a.seed,
                a.particles,
                a.iterations
            ),
            format!(
                "step 0 -> {} mm: Tr {:.4} s, Ts {:.4} s, %OS {:.3}, Sse {:.2e} mm, ITAE {:.4}",
                a.setpoint, p.rise_time, p.settling_time, p.overshoot_percent, p.sse, p.itae
            ),
        ];
        write_output(out, to_toml(&tuned, &header).as_bytes())?;
        println!("\nwrote {}", out.display());
    }
    Ok(())
}

/// `pfc fmu`.
pub fn fmu_command(a: &FmuArgs) -> Result<()> {
    let config = load_params(&a.params)?;
    let source = a.params.display().to_string();
    let report = crate::fmu::package(&a.base, &a.output, &config, &source)?;
    println!(
        "wrote {} from {} (GUID {} unchanged, binary unchanged)",
        a.output.display(),
        a.base.display(),
        report.guid
    );
    println!(
        "{} parameters as start values in modelDescription.xml and {}",
        report.parameters,
        crate::fmu::START_VALUES
    );
    if report.changed.is_empty() {
        println!("no start value differs from the base FMU's");
    } else {
        println!("changed start values:");
        for (name, old, new) in &report.changed {
            println!("  {name:<20} {old:>22} -> {new}");
        }
    }
    if !report.documentation_missing.is_empty() {
        eprintln!(
            "pfc: warning: documentation/index.html has no row for {}; left as it was",
            report.documentation_missing.join(", ")
        );
    }
    println!(
        "validated: {}, {}, {} present; every start value equals the parameter file's",
        crate::fmu::MODEL_DESCRIPTION,
        crate::fmu::BINARY,
        crate::fmu::START_VALUES
    );
    Ok(())
}

/// `pfc simulate`.
pub fn simulate_command(a: &SimulateArgs) -> Result<()> {
    let config = load_params(&a.params)?;
    check_experiment(a.setpoint, a.duration)?;
    if a.plant == PlantKind::Realistic && !(0.0..=200.0).contains(&a.setpoint) {
        eprintln!(
            "pfc: warning: the realistic actuator's stroke is 0..200 mm; setpoint {} mm is outside it",
            a.setpoint
        );
    }
    let experiment = Experiment {
        plant: a.plant,
        setpoint: a.setpoint,
        duration: a.duration,
    };
    let r = run(&config, &experiment)
        .map_err(|e| Error::input(format!("{}: {e}", a.params.display())))?;
    let p = performance(&r);
    println!(
        "step 0 -> {} mm on the {} plant, {} s ({} samples), n1 = {}, alpha = {}, observer {}, \
         offset-free {}",
        a.setpoint,
        a.plant.name(),
        a.duration,
        r.position.len(),
        config.coincidence_horizon,
        config.alpha,
        crate::params::observer_name(config.observer),
        if config.offset_free { "on" } else { "off" }
    );
    println!("Tr  = {:.4} s   (rise time 10-90 %)", p.rise_time);
    println!("Ts  = {:.4} s   (2 % settling time)", p.settling_time);
    println!("%OS = {:.3} %", p.overshoot_percent);
    println!(
        "Sse = {:.3e} mm (setpoint - mean position of the last second)",
        p.sse
    );
    println!("ITAE = {:.4} mm s^2", p.itae);
    if let Some(path) = &a.csv {
        let mut s = String::from("time,setpoint,position,u\n");
        for k in 0..r.position.len() {
            s.push_str(&format!(
                "{:?},{:?},{:?},{:?}\n",
                k as f64 * r.sample_period,
                r.setpoint,
                r.position[k],
                r.u[k]
            ));
        }
        write_output(path, s.as_bytes())?;
        println!("wrote {}", path.display());
    }
    if let Some(path) = &a.plot {
        crate::plot::write_png(path, &r, (config.u_min, config.u_max))?;
        println!(
            "wrote {} (top: position y and setpoint r, mm; bottom: input u with its limits)",
            path.display()
        );
    }
    Ok(())
}

/// `pfc prbs`.
pub fn prbs_command(a: &PrbsArgs) -> Result<()> {
    let config = match &a.params {
        Some(p) => load_params(p)?,
        None => PfcConfig::paper(),
    };
    let ts = a.sample_period.unwrap_or(config.sample_period);
    if !(ts.is_finite() && ts > 0.0) {
        return Err(Error::input(format!(
            "--sample-period {ts} is out of range: allowed is > 0 s"
        )));
    }
    if !(1..=10_000_000).contains(&a.samples) {
        return Err(Error::input(format!(
            "--samples {} is out of range: allowed is 1 to 10000000",
            a.samples
        )));
    }
    if a.hold == 0 {
        return Err(Error::input(
            "--hold 0 is out of range: allowed is at least 1 sample",
        ));
    }
    for (flag, v) in [("--amplitude", a.amplitude), ("--offset", a.offset)] {
        if !v.is_finite() {
            return Err(Error::input(format!("{flag} {v} is not a finite number")));
        }
    }
    if !(a.noise.is_finite() && a.noise >= 0.0) {
        return Err(Error::input(format!(
            "--noise {} is out of range: allowed is a standard deviation >= 0 mm",
            a.noise
        )));
    }
    let u: Vec<f64> = crate::prbs::Prbs::new(a.seed, a.amplitude, a.offset, a.hold)
        .take(a.samples)
        .collect();
    let mut s = String::new();
    match a.plant {
        None => {
            s.push_str("time,u\n");
            for (k, uk) in u.iter().enumerate() {
                s.push_str(&format!("{:?},{uk:?}\n", k as f64 * ts));
            }
        }
        Some(kind) => {
            let y = crate::prbs::simulate_open_loop(kind, &config, &u, a.noise, a.seed + 1);
            s.push_str("time,u,y\n");
            for k in 0..u.len() {
                s.push_str(&format!("{:?},{:?},{:?}\n", k as f64 * ts, u[k], y[k]));
            }
        }
    }
    write_output(&a.output, s.as_bytes())?;
    println!(
        "wrote {}: {} samples at {ts} s, PRBS {} ± {} held {} samples (seed {}){}",
        a.output.display(),
        a.samples,
        a.offset,
        a.amplitude,
        a.hold,
        a.seed,
        match a.plant {
            Some(k) => format!(
                ", y simulated on the {} plant of order {} with {} mm noise",
                k.name(),
                model_order(&config),
                a.noise
            ),
            None => String::new(),
        }
    );
    Ok(())
}

/// `pfc bench-tune`.
pub fn bench_command(a: &BenchArgs) -> Result<()> {
    if !(a.seconds.is_finite() && a.seconds > 0.0 && a.seconds <= 3600.0) {
        return Err(Error::input(format!(
            "--seconds {} is out of range: allowed is 0 < seconds <= 3600",
            a.seconds
        )));
    }
    let config = match &a.params {
        Some(p) => load_params(p)?,
        None => PfcConfig::paper(),
    };
    let experiment = Experiment::paper(a.plant);
    let half = Duration::from_secs_f64(a.seconds / 2.0);
    let single = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .map_err(|e| Error::failure(format!("cannot start a thread pool: {e}")))?
        .install(|| crate::bench::measure(&config, &experiment, half));
    let all = crate::bench::measure(&config, &experiment, half);
    let steps = experiment.samples(config.sample_period) - 1;
    println!(
        "closed-loop step simulations ({steps} steps, {} plant, controller designed per run):",
        a.plant.name()
    );
    for t in [single, all] {
        println!(
            "  {:>2} thread{}: {:>9.0} simulations/s ({:.1} M control updates/s; {} runs in {:.2} s)",
            t.threads,
            if t.threads == 1 { " " } else { "s" },
            t.per_second(),
            t.per_second() * steps as f64 / 1e6,
            t.simulations,
            t.elapsed.as_secs_f64()
        );
    }
    println!(
        "  speed-up on all cores: {:.2}x",
        all.per_second() / single.per_second()
    );
    Ok(())
}
