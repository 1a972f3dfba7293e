//! Helpers shared by the core's integration tests.
#![allow(dead_code)]

use pfc_core::sim::{run_closed_loop, ArxPlant};
use pfc_core::{ObserverKind, PfcConfig, PfcController, StepMetrics};

/// The paper's experiment: a 0 -> 100 mm step for 20 s (2001 samples) on the paper's ARX
/// model as the plant. Returns the positions and the inputs.
pub fn paper_step(alpha: f64, observer: ObserverKind) -> (Vec<f64>, Vec<f64>) {
    let config = PfcConfig {
        alpha,
        observer,
        ..PfcConfig::paper()
    };
    step_response(&config, 2001)
}

/// A 0 -> 100 mm step of `config` on the ARX plant of its own model.
pub fn step_response(config: &PfcConfig, samples: usize) -> (Vec<f64>, Vec<f64>) {
    let mut pfc = PfcController::new(config).expect("valid configuration");
    let mut plant = ArxPlant::new(&config.a, &config.b);
    let (mut ys, mut us) = (Vec::new(), Vec::new());
    run_closed_loop(
        &mut pfc,
        &mut plant,
        samples,
        |_| 100.0,
        |_, y, u| {
            ys.push(y);
            us.push(u);
        },
    )
    .expect("finite inputs");
    (ys, us)
}

/// Step metrics of a paper experiment.
pub fn paper_metrics(alpha: f64, observer: ObserverKind) -> StepMetrics {
    let (y, _) = paper_step(alpha, observer);
    StepMetrics::from_response(&y, 0.01, 100.0)
}
