//! Tuning throughput, measured without the `pfc` CLI: closed-loop step simulations per
//! second, one thread and all cores (`std::thread::available_parallelism`).
//!
//! One simulation is what a tuner's inner loop does: design a controller (alpha varies from
//! one simulation to the next, so the law is designed anew every time), run a 0 -> 100 mm
//! step for 2000 samples against the paper's ARX plant, and compute the ITAE. Every thread
//! runs batches of 16 simulations until the round's time is up; a round's rate is the
//! simulations completed over its wall time, and the printed rate is the median of the
//! rounds. `bench/report.py` uses this program when `pfc bench-tune` is not available:
//!
//! ```text
//! cargo bench -p pneumatic-pfc --bench tune_throughput -- [--seconds S] [--rounds R]
//! ```

use std::hint::black_box;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::time::{Duration, Instant};

use pfc_core::sim::ArxPlant;
use pfc_core::{PfcConfig, PfcController};

/// Samples per simulation.
const STEPS: usize = 2000;
/// Simulations between two looks at the clock.
const BATCH: usize = 16;

/// One simulation: design, 2000-sample step, ITAE (mm s^2).
fn simulate(i: usize) -> f64 {
    let config = PfcConfig {
        alpha: 0.85 + 0.1 * (i % 97) as f64 / 97.0,
        ..PfcConfig::paper()
    };
    let Ok(mut pfc) = PfcController::new(&config) else {
        return f64::INFINITY;
    };
    let mut plant = ArxPlant::new(&config.a, &config.b);
    let ts = config.sample_period;
    let mut itae = 0.0;
    for k in 0..STEPS {
        let y = plant.output();
        let Ok(u) = pfc.update(100.0, y) else {
            return f64::INFINITY;
        };
        itae += k as f64 * ts * (100.0 - y).abs() * ts;
        plant.advance(u);
    }
    itae
}

/// Simulations per second on `threads` threads over `time`.
fn rate(threads: usize, time: Duration) -> f64 {
    let done = AtomicUsize::new(0);
    let stop = AtomicBool::new(false);
    let started = Instant::now();
    std::thread::scope(|s| {
        for t in 0..threads {
            let (done, stop) = (&done, &stop);
            s.spawn(move || {
                let mut i = t * 1_000_003;
                let mut sink = 0.0;
                while !stop.load(Ordering::Relaxed) {
                    for _ in 0..BATCH {
                        sink += simulate(i);
                        i += 1;
                    }
                    done.fetch_add(BATCH, Ordering::Relaxed);
                    if started.elapsed() >= time {
                        stop.store(true, Ordering::Relaxed);
                    }
                }
                black_box(sink);
            });
        }
    });
    done.load(Ordering::Relaxed) as f64 / started.elapsed().as_secs_f64()
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

fn main() {
    let mut seconds = 1.0f64;
    let mut rounds = 3usize;
    let mut args = std::env::args().skip(1);
    while let Some(arg) = args.next() {
        let mut value = |name: &str| {
            args.next()
                .and_then(|v| v.parse::<f64>().ok())
                .filter(|v| v.is_finite() && *v > 0.0)
                .unwrap_or_else(|| {
                    eprintln!("tune_throughput: {name} needs a positive number");
                    std::process::exit(2)
                })
        };
        match arg.as_str() {
            "--bench" => {}
            "--seconds" => seconds = value("--seconds"),
            "--rounds" => rounds = value("--rounds") as usize,
            _ => {
                eprintln!("usage: tune_throughput [--seconds S] [--rounds R]");
                std::process::exit(2);
            }
        }
    }
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    let time = Duration::from_secs_f64(seconds);
    let single = median((0..rounds).map(|_| rate(1, time)).collect());
    let all = median((0..rounds).map(|_| rate(threads, time)).collect());
    println!(
        "{{\"source\": \"bench/rust/tune_throughput.rs\", \"steps\": {STEPS}, \"threads\": {threads}, \
         \"sims_per_s\": {all:.1}, \"single_thread_sims_per_s\": {single:.1}, \"rounds\": {rounds}, \
         \"seconds_per_round\": {seconds}}}"
    );
}
