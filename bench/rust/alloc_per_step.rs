//! Heap allocations per step after initialization, measured (not asserted): the core
//! control update for each observer, plain and offset-free, and the FMI cycle
//! fmi2SetReal + fmi2DoStep + fmi2GetReal through the FMU's C exports in-process.
//!
//! `tests/fmi_no_alloc.rs` and `core/tests/no_alloc.rs` assert that the count is 0; this
//! program prints it, one JSON object per line, for `bench/report.py`:
//!
//! ```text
//! cargo bench -p pneumatic-pfc --bench alloc_per_step
//! ```
//!
//! A counting global allocator forwards to `System` and counts `alloc`, `alloc_zeroed` and
//! `realloc` while a window is open on the measuring thread. A probe (one `Box` inside a
//! window) shows that the counter sees allocations.

#[path = "../../tests/support/mod.rs"]
mod support;

use std::hint::black_box;

use pfc_core::sim::ArxPlant;
use pfc_core::{ObserverKind, PfcConfig, PfcController};

#[path = "../../core/tests/common/counting_alloc.rs"]
mod counting_alloc;
use counting_alloc::allocations_during;

/// Samples per measurement.
const STEPS: usize = 100_000;

/// The setpoint schedule of the benchmarks: 100 mm and 20 mm alternating every 5 s.
fn setpoint(k: usize) -> f64 {
    if (k / 500) % 2 == 0 {
        100.0
    } else {
        20.0
    }
}

fn report(what: &str, variant: &str, allocations: usize) {
    println!(
        "{{\"what\": \"{what}\", \"variant\": \"{variant}\", \"steps\": {STEPS}, \
         \"allocations\": {allocations}, \"per_step\": {}}}",
        allocations as f64 / STEPS as f64
    );
}

fn main() {
    // `cargo bench` passes `--bench`; nothing else is accepted.
    if let Some(arg) = std::env::args().skip(1).find(|a| a != "--bench") {
        eprintln!("alloc_per_step: unexpected argument {arg:?}");
        std::process::exit(2);
    }

    let (_, probe) = allocations_during(|| black_box(Box::new(black_box(1.0f64))));
    report("probe: one Box", "-", probe);

    for (variant, observer, offset_free) in [
        ("reduced", ObserverKind::ReducedOrder, false),
        ("full", ObserverKind::FullOrder, false),
        ("reduced_offset_free", ObserverKind::ReducedOrder, true),
        ("full_offset_free", ObserverKind::FullOrder, true),
    ] {
        let config = PfcConfig {
            observer,
            offset_free,
            ..PfcConfig::paper()
        };
        let mut pfc = PfcController::new(&config).expect("valid configuration");
        let mut plant = ArxPlant::new(&config.a, &config.b);
        let (sum, allocations) = allocations_during(|| {
            let mut sum = 0.0;
            for k in 0..STEPS {
                let u = pfc
                    .update(black_box(setpoint(k)), black_box(plant.output()))
                    .unwrap_or(f64::NAN);
                sum += u;
                plant.advance(u);
            }
            sum
        });
        assert!(sum.is_finite(), "{variant}: the closed loop failed");
        report("core update", variant, allocations);
    }

    let fmu = support::Running::new();
    let inputs = [support::vr("setpoint"), support::vr("position")];
    let u = support::vr("u");
    let config = PfcConfig::paper();
    let mut plant = ArxPlant::new(&config.a, &config.b);
    let (sum, allocations) = allocations_during(|| {
        let mut sum = 0.0;
        for k in 0..STEPS {
            let u_k = fmu.cycle(
                &inputs,
                u,
                setpoint(k),
                plant.output(),
                k as f64 * 0.01,
                0.01,
            );
            sum += u_k;
            plant.advance(u_k);
        }
        sum
    });
    assert!(sum.is_finite(), "the FMI closed loop failed");
    report("FMI cycle", "reduced", allocations);
}
