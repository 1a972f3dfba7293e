//! The Rust reference of `examples/c/closed_loop.c`: the same closed loop, printed in the
//! same trace format, so that `make c-test` can check that the C API gives the core's
//! numbers (`tests/c/compare_trace.awk`, to 1e-12).
//!
//! The paper's controller (alpha 0.90) against the paper's ARX plant, a 0 -> 100 mm step for
//! 2001 samples at 0.01 s; then alpha is retuned to 0.95 online, the controller reset and
//! the plant restarted at rest, and the step run again. Each run prints `run ALPHA`, one
//! line `K Y U` per sample and `metrics ALPHA TR TS OS SSE`.
//!
//! ```text
//! cargo run --release -p pneumatic-pfc-core --example closed_loop_reference
//! ```

use pfc_core::sim::ArxPlant;
use pfc_core::{PfcConfig, PfcController, StepMetrics};

const SAMPLES: usize = 2001;
const SETPOINT: f64 = 100.0;

fn run(controller: &mut PfcController, config: &PfcConfig, alpha: f64) {
    let mut plant = ArxPlant::new(&config.a, &config.b);
    let mut y = Vec::with_capacity(SAMPLES);
    println!("run {alpha:e}");
    for k in 0..SAMPLES {
        let position = plant.output();
        let u = controller
            .update(SETPOINT, position)
            .expect("finite inputs");
        println!("{k} {position:e} {u:e}");
        y.push(position);
        plant.advance(u);
    }
    let m = StepMetrics::from_response(&y, config.sample_period, SETPOINT);
    println!(
        "metrics {alpha:e} {:e} {:e} {:e} {:e}",
        m.rise_time, m.settling_time, m.overshoot_percent, m.steady_state_error
    );
}

fn main() {
    let config = PfcConfig {
        alpha: 0.90,
        ..PfcConfig::paper()
    };
    let mut controller = PfcController::new(&config).expect("the paper's configuration");
    run(&mut controller, &config, 0.90);
    controller.set_alpha(0.95).expect("valid alpha");
    controller.reset();
    run(&mut controller, &config, 0.95);
}
