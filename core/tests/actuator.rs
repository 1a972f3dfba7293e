//! The actuator model's effects, one at a time, and the Table 2 pattern of its realistic
//! preset. `cargo test -p pneumatic-pfc-core --test actuator -- --nocapture` prints it.

use pfc_core::actuator::{ActuatorEffects, ActuatorPlant};
use pfc_core::sim::{run_closed_loop, ArxPlant, Plant};
use pfc_core::{ArxModel, ObserverKind, PfcConfig, PfcController};

fn plant(effects: ActuatorEffects) -> ActuatorPlant {
    ActuatorPlant::new(&ArxModel::PAPER_A, &ArxModel::PAPER_B, effects)
}

/// Positions for a constant input held for `samples` samples.
fn open_loop(p: &mut impl Plant, u: f64, samples: usize) -> Vec<f64> {
    (0..samples)
        .map(|_| {
            let y = p.output();
            p.advance(u);
            y
        })
        .collect()
}

#[test]
fn no_effects_is_the_arx_model() {
    let mut arx = ArxPlant::new(&ArxModel::PAPER_A, &ArxModel::PAPER_B);
    let mut actuator = plant(ActuatorEffects::NONE);
    for k in 0..500 {
        let u = 100.0 * ((k / 50) % 2) as f64 - 30.0;
        assert_eq!(arx.output(), actuator.output(), "sample {k}");
        arx.advance(u);
        actuator.advance(u);
    }
}

#[test]
fn dead_band_swallows_small_commands_and_shifts_large_ones() {
    let db = ActuatorEffects {
        dead_band: 10.0,
        ..ActuatorEffects::NONE
    };
    assert!(open_loop(&mut plant(db), 9.9, 300)
        .iter()
        .all(|&y| y == 0.0));
    let shifted = open_loop(&mut plant(db), 60.0, 300);
    let reference = open_loop(&mut plant(ActuatorEffects::NONE), 50.0, 300);
    assert_eq!(shifted, reference);
}

#[test]
fn delay_shifts_the_response_by_whole_samples() {
    let delayed = open_loop(
        &mut plant(ActuatorEffects {
            delay_samples: 5,
            ..ActuatorEffects::NONE
        }),
        50.0,
        300,
    );
    let reference = open_loop(&mut plant(ActuatorEffects::NONE), 50.0, 300);
    assert!(delayed[..5].iter().all(|&y| y == 0.0));
    assert_eq!(&delayed[5..], &reference[..295]);
}

#[test]
fn stroke_and_quantization_limit_what_is_measured() {
    let fx = ActuatorEffects {
        stroke: 200.0,
        quantization: 0.01,
        ..ActuatorEffects::NONE
    };
    let y = open_loop(&mut plant(fx), 1000.0, 2000);
    assert!(y.iter().all(|&v| (0.0..=200.0).contains(&v)));
    assert_eq!(*y.last().unwrap(), 200.0, "held at the end stop");
    let mid = open_loop(&mut plant(fx), 55.5, 400);
    for v in mid {
        assert!(
            ((v / 0.01).round() * 0.01 - v).abs() < 1e-9,
            "{v} is not a multiple of 0.01 mm"
        );
    }
    let y = open_loop(&mut plant(fx), -100.0, 300);
    assert!(y.iter().all(|&v| v == 0.0), "held at the lower end stop");
}

#[test]
fn static_friction_holds_the_piston_until_the_force_exceeds_it() {
    let fx = ActuatorEffects {
        static_friction: 6.0,
        coulomb_friction: 4.0,
        ..ActuatorEffects::NONE
    };
    assert!(open_loop(&mut plant(fx), 5.9, 300)
        .iter()
        .all(|&y| y == 0.0));
    let moving = open_loop(&mut plant(fx), 50.0, 1000);
    // Moving, Coulomb friction costs 4 units: it settles where 46 units would hold it.
    // G = B(1)/A(1) = 0.596 mm per unit (docs/paper-errata.md §1), written out here.
    let dc_gain: f64 = (0.001269 + 0.0004517 - 0.0003498) / (1.0 - 1.932 + 1.092 - 0.1577);
    assert!((dc_gain - 0.596).abs() < 5e-4);
    let expected = 46.0 * dc_gain;
    assert!(
        (moving.last().unwrap() - expected).abs() < 0.05,
        "{} vs {expected}",
        moving.last().unwrap()
    );
}

#[test]
fn realistic_preset_shows_the_pattern_of_table2() {
    let alphas = [0.90, 0.95, 0.96, 0.97, 0.98, 0.99];
    let mut sse = [[0.0; 6]; 2];
    for (o, observer) in [ObserverKind::ReducedOrder, ObserverKind::FullOrder]
        .into_iter()
        .enumerate()
    {
        for (i, alpha) in alphas.into_iter().enumerate() {
            let cfg = PfcConfig {
                alpha,
                observer,
                ..PfcConfig::paper()
            };
            let mut pfc = PfcController::new(&cfg).expect("valid configuration");
            let mut p = plant(ActuatorEffects::REALISTIC);
            let mut last = 0.0;
            run_closed_loop(&mut pfc, &mut p, 2001, |_| 100.0, |_, y, _| last = y).expect("finite");
            sse[o][i] = 100.0 - last;
        }
    }
    println!("alpha | Sse reduced mm | Sse full mm   (paper Table 2: 0.45..6.48 / 0.56..9.30)");
    for (i, alpha) in alphas.iter().enumerate() {
        println!("{alpha:.2}  | {:>14.2} | {:>11.2}", sse[0][i], sse[1][i]);
        assert!(
            sse[0][i] < sse[1][i],
            "alpha {alpha}: reduced {} not below full {}",
            sse[0][i],
            sse[1][i]
        );
        assert!(
            sse[0][i] > 0.0,
            "alpha {alpha}: the preset should leave an offset"
        );
    }
    for row in &sse {
        assert!(
            row.windows(2).all(|w| w[0] < w[1]),
            "Sse does not grow with alpha: {row:?}"
        );
    }
}

#[test]
fn hysteresis_is_a_play_on_the_command() {
    let play = ActuatorEffects {
        hysteresis: 5.0,
        ..ActuatorEffects::NONE
    };
    // Within the play nothing reaches the valve.
    assert!(open_loop(&mut plant(play), 4.9, 300)
        .iter()
        .all(|&y| y == 0.0));
    // Beyond it the valve lags the command by the half-width: u = 60 acts as 55.
    let mut p = plant(play);
    let lagging = open_loop(&mut p, 60.0, 300);
    let reference = open_loop(&mut plant(ActuatorEffects::NONE), 55.0, 300);
    assert_eq!(lagging, reference);
    // Reversing by less than the full width (2 x 5) changes nothing: the valve stays at 55,
    // so the plant goes on exactly as if the command had stayed at 55.
    let mut held = p;
    let after_small_reversal = open_loop(&mut p, 50.5, 200);
    let steady = open_loop(&mut held, 60.0, 200);
    assert_eq!(after_small_reversal, steady);
    // Reversing by more moves the valve to command + half-width: u = 40 acts as 45, as on
    // a plant without play in the same state.
    let mut without_play = plant(ActuatorEffects::NONE);
    without_play.restore(&p.state()).expect("same delay");
    let reversed = open_loop(&mut p, 40.0, 200);
    assert_ne!(reversed, steady);
    assert_eq!(reversed, open_loop(&mut without_play, 45.0, 200));
}
