//! `pfc tune`: the swarm settings, the run and its summary.

use super::args::TuneArgs;
use super::check_experiment;
use crate::closed_loop::Experiment;
use crate::error::{write_output, Error, Result};
use crate::params::{load_params, to_toml};
use crate::tune::{summary_table, tune, TuneSettings, ALPHA_RANGE, N1_RANGE, POLE_RANGE};
use std::io::IsTerminal;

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
