//! Offset-free PFC: the observer estimates an input disturbance and the law cancels it.
//! `cargo test -p pneumatic-pfc-core --test offset_free -- --nocapture` prints the table of
//! steady-state errors, plain law beside offset-free law.

use pfc_core::actuator::{ActuatorEffects, ActuatorPlant};
use pfc_core::sim::{run_closed_loop, ArxPlant, Plant};
use pfc_core::{ArxModel, ObserverKind, PfcConfig, PfcController, StepMetrics};

const ALPHAS: [f64; 6] = [0.90, 0.95, 0.96, 0.97, 0.98, 0.99];
const OBSERVERS: [ObserverKind; 2] = [ObserverKind::ReducedOrder, ObserverKind::FullOrder];

/// A 0 -> 100 mm step of 20 s: the positions and the final disturbance estimate.
fn step(config: &PfcConfig, plant: &mut impl Plant) -> (Vec<f64>, f64) {
    let mut pfc = PfcController::new(config).expect("valid configuration");
    let mut y = Vec::new();
    run_closed_loop(&mut pfc, plant, 2001, |_| 100.0, |_, yk, _| y.push(yk)).expect("finite");
    (y, pfc.disturbance_estimate())
}

/// The steady-state error as the mean of the last second, mm.
fn sse_last_second(y: &[f64]) -> f64 {
    let tail = &y[y.len() - 100..];
    100.0 - tail.iter().sum::<f64>() / tail.len() as f64
}

fn config(alpha: f64, observer: ObserverKind, offset_free: bool) -> PfcConfig {
    PfcConfig {
        alpha,
        observer,
        offset_free,
        ..PfcConfig::paper()
    }
}

#[test]
fn nominal_plant_response_is_unchanged_by_offset_free() {
    for alpha in ALPHAS {
        for observer in OBSERVERS {
            let mut plant = ArxPlant::new(&ArxModel::PAPER_A, &ArxModel::PAPER_B);
            let (plain, _) = step(&config(alpha, observer, false), &mut plant);
            let mut plant = ArxPlant::new(&ArxModel::PAPER_A, &ArxModel::PAPER_B);
            let (offset_free, d) = step(&config(alpha, observer, true), &mut plant);
            let worst = plain
                .iter()
                .zip(&offset_free)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max);
            assert!(
                worst < 1e-9,
                "alpha {alpha} {observer:?}: responses differ by {worst}"
            );
            assert!(
                d.abs() < 1e-9,
                "no disturbance on the nominal plant, got {d}"
            );
        }
    }
}

/// The mismatched plants of the offset-free requirement: name, gain factor on b, effects.
fn mismatches() -> Vec<(&'static str, f64, ActuatorEffects)> {
    let none = ActuatorEffects::NONE;
    vec![
        ("gain -30 %", 0.7, none),
        ("gain +30 %", 1.3, none),
        (
            "dead band 10",
            1.0,
            ActuatorEffects {
                dead_band: 10.0,
                ..none
            },
        ),
        (
            "dead band 20",
            1.0,
            ActuatorEffects {
                dead_band: 20.0,
                ..none
            },
        ),
        (
            "quantization 0.01 mm",
            1.0,
            ActuatorEffects {
                quantization: 0.01,
                ..none
            },
        ),
        ("realistic preset", 1.0, ActuatorEffects::REALISTIC),
    ]
}

#[test]
fn offset_free_removes_the_steady_state_error_of_mismatched_plants() {
    println!("plant                  observer  alpha | Sse plain mm | Sse offset-free mm | %OS offset-free");
    for (name, gain, effects) in mismatches() {
        let b: Vec<f64> = ArxModel::PAPER_B.iter().map(|b| b * gain).collect();
        for observer in OBSERVERS {
            for alpha in ALPHAS {
                let mut plant = ActuatorPlant::new(&ArxModel::PAPER_A, &b, effects);
                let (plain, _) = step(&config(alpha, observer, false), &mut plant);
                let mut plant = ActuatorPlant::new(&ArxModel::PAPER_A, &b, effects);
                let (fixed, _) = step(&config(alpha, observer, true), &mut plant);
                let sse_plain = sse_last_second(&plain);
                let sse = sse_last_second(&fixed);
                let os = StepMetrics::from_response(&fixed, 0.01, 100.0).overshoot_percent;
                println!(
                    "{name:<22} {:<9} {alpha:.2}  | {sse_plain:>12.3} | {sse:>18.4} | {os:>6.3}",
                    if observer == ObserverKind::FullOrder {
                        "full"
                    } else {
                        "reduced"
                    }
                );
                assert!(
                    sse.abs() <= 0.05,
                    "{name}, {observer:?}, alpha {alpha}: Sse {sse}"
                );
                assert!(
                    os <= 2.0,
                    "{name}, {observer:?}, alpha {alpha}: overshoot {os} %"
                );
            }
        }
    }
}

/// The ARX model's DC gain B(1)/A(1), written out from docs/paper-errata.md §1 (0.596 mm
/// per unit of u), independently of the crate's model code.
const PAPER_DC_GAIN: f64 = (0.001269 + 0.0004517 - 0.0003498) / (1.0 - 1.932 + 1.092 - 0.1577);

#[test]
fn disturbance_estimate_stays_bounded_with_the_input_saturated() {
    // The end stop at 150 mm lies below the 0.596 * 315 = 187.75 mm that u_max can reach, and
    // the setpoint asks for 250 mm: u sits at u_max while the rod rests on the stop. Seen
    // through the model, y = G (u + d), so the estimate must settle at
    // d = 150 / G - u_max = -63.34 (the stop looks like a lost input), and no further: an
    // observer fed the unclipped u (wind-up) would settle elsewhere or diverge.
    const STOP: f64 = 150.0;
    let effects = ActuatorEffects {
        stroke: STOP,
        ..ActuatorEffects::NONE
    };
    for observer in OBSERVERS {
        let cfg = config(0.9, observer, true);
        let expected_d = STOP / PAPER_DC_GAIN - cfg.u_max;
        assert!((expected_d + 63.34).abs() < 0.01, "hand value {expected_d}");
        let mut pfc = PfcController::new(&cfg).expect("valid configuration");
        let mut plant = ActuatorPlant::new(&ArxModel::PAPER_A, &ArxModel::PAPER_B, effects);
        let mut d = Vec::new();
        let mut saturated = 0;
        run_closed_loop(
            &mut pfc,
            &mut plant,
            1000,
            |_| 250.0,
            |_, _, u| {
                saturated += usize::from(u == cfg.u_max);
            },
        )
        .expect("finite");
        // Record the estimate during a second saturated stretch, on the stop.
        for _ in 0..1000 {
            let y = plant.output();
            assert_eq!(y, STOP, "{observer:?}: the rod left the end stop");
            let u = pfc.update(250.0, y).expect("finite");
            plant.advance(u);
            d.push(pfc.disturbance_estimate());
            saturated += usize::from(u == cfg.u_max);
        }
        assert!(
            saturated > 1900,
            "{observer:?}: the input was saturated {saturated} of 2000 samples"
        );
        let worst = d.iter().fold(0.0_f64, |m, v| m.max((v - expected_d).abs()));
        assert!(
            worst < 0.01,
            "{observer:?}: d^ strayed {worst} from {expected_d} on the stop (last {})",
            d[d.len() - 1]
        );

        // Back to a reachable setpoint: no wound-up overshoot, settles to it.
        let mut y = Vec::new();
        for _ in 0..1000 {
            let yk = plant.output();
            y.push(yk);
            let u = pfc.update(100.0, yk).expect("finite");
            plant.advance(u);
        }
        let undershoot = 100.0 - y.iter().fold(f64::INFINITY, |m, &v| m.min(v));
        assert!(
            undershoot < 2.0,
            "{observer:?}: went {undershoot} mm below 100 mm on the way back"
        );
        assert!(
            sse_last_second(&y).abs() < 1e-3,
            "{observer:?}: Sse {}",
            sse_last_second(&y)
        );
        // Off the stop the plant is nominal again: the estimate returns to zero.
        assert!(
            pfc.disturbance_estimate().abs() < 1e-3,
            "{observer:?}: d^ {} after leaving the stop",
            pfc.disturbance_estimate()
        );
    }
}

/// The hold logic's frozen input is clipped to the input limits like the law's: a held input
/// restored from a saved state (any finite value) cannot take u past them.
#[test]
fn a_held_input_beyond_the_limits_is_clipped() {
    use pfc_core::hold::HoldMode;
    let config = PfcConfig {
        offset_free: true,
        hold_band: 0.01,
        ..PfcConfig::paper()
    };
    // A controller holding a piston at rest at the setpoint, 10 mm, with the input `held`.
    let held_at = |held: f64| {
        let mut pfc = PfcController::new(&config).expect("valid configuration");
        let mut state = pfc.dynamic_state();
        let hold = &mut state.hold;
        hold.mode = HoldMode::Hold;
        hold.started = true;
        hold.held_u = held;
        hold.setpoint = 10.0;
        hold.rest_setpoint = 10.0;
        hold.position = 10.0;
        hold.anchor = 10.0;
        hold.last_position = [10.0; 2];
        hold.still = 100;
        pfc.restore(&state);
        pfc.update(10.0, 10.0).expect("finite")
    };
    // Within the limits the held input is applied as it is (the hold path is taken) ...
    assert_eq!(held_at(-100.0), -100.0);
    assert_eq!(held_at(100.0), 100.0);
    // ... beyond them it is clipped.
    assert_eq!(held_at(-1e6), config.u_min);
    assert_eq!(held_at(1e6), config.u_max);
}
