//! `pfc bench-tune`: closed-loop simulations per second.

use super::args::BenchArgs;
use crate::closed_loop::Experiment;
use crate::error::{Error, Result};
use crate::params::load_params;
use pfc_core::PfcConfig;
use std::time::Duration;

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
