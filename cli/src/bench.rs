//! Throughput of the tuner's inner loop: closed-loop step simulations per second, on one
//! thread and on all cores.

use crate::closed_loop::{performance, run, Experiment};
use pfc_core::PfcConfig;
use rayon::prelude::*;
use std::time::{Duration, Instant};

/// Simulations per batch (the unit of work between clock reads).
const BATCH: usize = 64;

/// One measurement.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Throughput {
    /// Threads used.
    pub threads: usize,
    /// Simulations completed.
    pub simulations: usize,
    /// Wall time.
    pub elapsed: Duration,
}

impl Throughput {
    /// Simulations per second.
    pub fn per_second(&self) -> f64 {
        self.simulations as f64 / self.elapsed.as_secs_f64()
    }
}

/// One simulation as the tuner runs it: design the controller, run the step, compute the
/// figures. Alpha varies with `i` so no two consecutive runs are identical.
fn one(base: &PfcConfig, experiment: &Experiment, i: usize) -> f64 {
    let config = PfcConfig {
        alpha: 0.85 + 0.1 * (i % 97) as f64 / 97.0,
        ..*base
    };
    match run(&config, experiment) {
        Ok(r) => performance(&r).itae,
        Err(_) => f64::INFINITY,
    }
}

/// Runs batches of simulations on the current rayon pool for at least `time`.
pub fn measure(base: &PfcConfig, experiment: &Experiment, time: Duration) -> Throughput {
    let started = Instant::now();
    let mut simulations = 0;
    let mut sink = 0.0;
    while started.elapsed() < time || simulations == 0 {
        sink += (0..BATCH)
            .into_par_iter()
            .map(|i| one(base, experiment, simulations + i))
            .sum::<f64>();
        simulations += BATCH;
    }
    std::hint::black_box(sink);
    Throughput {
        threads: rayon::current_num_threads(),
        simulations,
        elapsed: started.elapsed(),
    }
}
