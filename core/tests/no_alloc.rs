//! A control update never allocates.
//!
//! This file installs a counting global allocator, so it holds a single test. The allocator
//! counts `alloc`, `alloc_zeroed` and `realloc` calls only while a counting window is open,
//! and only on the thread that opened it, so the test harness's own allocations (other
//! threads, output capture, result reporting) cannot interfere. Nothing inside the window
//! formats or asserts: results are gathered into plain values and checked after it closes.

use std::hint::black_box;

use pfc_core::actuator::{ActuatorEffects, ActuatorPlant};
use pfc_core::hold::HoldMode;
use pfc_core::sim::{ArxPlant, Plant};
use pfc_core::{ObserverKind, PfcConfig, PfcController};

#[path = "common/counting_alloc.rs"]
mod counting_alloc;
use counting_alloc::allocations_during;

#[test]
fn updates_do_not_allocate() {
    const UPDATES: usize = 10_000;

    // The counter itself works: a heap allocation inside a window is seen.
    let (_, seen) = allocations_during(|| black_box(Box::new(black_box(1.0f64))));
    assert_eq!(seen, 1, "the counting allocator missed a Box allocation");

    // Configuration may allocate nothing either, but it is not what is checked: build first.
    let mut controllers: Vec<PfcController> = [ObserverKind::ReducedOrder, ObserverKind::FullOrder]
        .into_iter()
        .flat_map(|observer| {
            [8, 0].map(|coincidence_horizon| {
                PfcController::new(&PfcConfig {
                    observer,
                    coincidence_horizon,
                    ..PfcConfig::paper()
                })
                .expect("valid configuration")
            })
        })
        .collect();

    for pfc in &mut controllers {
        let mut plant = ArxPlant::new(&pfc.config().a, &pfc.config().b);
        let ((sum, failures), allocations) = allocations_during(|| {
            // Setpoint steps between 100 and 20 mm every 5 s, so the position varies and the
            // input moves in and out of saturation.
            let (mut sum, mut failures) = (0.0f64, 0usize);
            for k in 0..UPDATES {
                let setpoint = if (k / 500) % 2 == 0 { 100.0 } else { 20.0 };
                match pfc.update(black_box(setpoint), black_box(plant.output())) {
                    Ok(u) => {
                        sum += u;
                        plant.advance(u);
                    }
                    Err(_) => failures += 1,
                }
            }
            (black_box(sum), failures)
        });
        let config = *pfc.config();
        assert_eq!(failures, 0, "{:?}: updates were refused", config.observer);
        assert!(sum.is_finite(), "{:?}: input sum {sum}", config.observer);
        assert_eq!(
            allocations, 0,
            "{:?}, coincidence_horizon {}: {UPDATES} updates allocated {allocations} times",
            config.observer, config.coincidence_horizon
        );

        // Refused updates and the online operations an FMU performs between updates.
        let (results, allocations) = allocations_during(|| {
            let refused =
                pfc.update(f64::NAN, 0.0).is_err() && pfc.update(0.0, f64::INFINITY).is_err();
            let saved = pfc.dynamic_state();
            let alpha = pfc.set_alpha(black_box(0.95)).is_ok();
            let limits = pfc
                .set_input_limits(black_box(-200.0), black_box(200.0))
                .is_ok();
            pfc.restore(&saved);
            pfc.reset();
            (refused, alpha, limits)
        });
        assert_eq!(results, (true, true, true), "{:?}", config.observer);
        assert_eq!(
            allocations, 0,
            "{:?}, coincidence_horizon {}: online changes allocated {allocations} times",
            config.observer, config.coincidence_horizon
        );
    }

    // Offset-free with the hold logic on a plant that sticks: every mode of the logic runs.
    for observer in [ObserverKind::ReducedOrder, ObserverKind::FullOrder] {
        let mut pfc = PfcController::new(&PfcConfig {
            observer,
            offset_free: true,
            hold_band: 0.01,
            ..PfcConfig::paper()
        })
        .expect("valid configuration");
        let mut plant =
            ActuatorPlant::new(&pfc.config().a, &pfc.config().b, ActuatorEffects::REALISTIC);
        let ((modes, failures), allocations) = allocations_during(|| {
            // Small steps between 10 and 10.1 mm every 10 s, where the piston sticks.
            let (mut modes, mut failures) = ([0usize; 3], 0usize);
            for k in 0..4 * UPDATES {
                let setpoint = if (k / 1000) % 2 == 0 { 10.0 } else { 10.1 };
                match pfc.update(black_box(setpoint), black_box(plant.output())) {
                    Ok(u) => plant.advance(u),
                    Err(_) => failures += 1,
                }
                modes[pfc.dynamic_state().hold.mode.code() as usize] += 1;
            }
            (black_box(modes), failures)
        });
        assert_eq!(
            failures, 0,
            "{observer:?} with the hold: updates were refused"
        );
        assert!(
            modes.iter().all(|&n| n > 0),
            "{observer:?}: samples in track, pulse, hold mode: {modes:?}"
        );
        assert_eq!(HoldMode::from_code(2), Some(HoldMode::Hold));
        assert_eq!(
            allocations, 0,
            "{observer:?} with the hold: updates allocated {allocations} times"
        );
    }
}
