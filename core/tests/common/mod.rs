//! Helpers shared by the core's integration tests.
#![allow(dead_code)]

use pfc_core::sim::{run_closed_loop, ArxPlant};
use pfc_core::{ObserverKind, PfcConfig, PfcController, StepMetrics};

/// Rise and settling time `(Tr, Ts)` in seconds.
pub type Times = (f64, f64);

/// Table 1 of the paper: alpha, then (Tr, Ts) for the reduced- and the full-order observer.
pub const TABLE1: [(f64, Times, Times); 6] = [
    (0.90, (0.5665, 0.8166), (0.5665, 0.8163)),
    (0.95, (0.6379, 1.0493), (0.6379, 1.0485)),
    (0.96, (0.6953, 1.1874), (0.6949, 1.1863)),
    (0.97, (0.8130, 1.4394), (0.8122, 1.4378)),
    (0.98, (1.1080, 2.0030), (1.1066, 2.0004)),
    (0.99, (2.1909, 3.9114), (2.1878, 3.9058)),
];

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
