//! The paper's Table 1 (simulation): the closed loop on its own ARX model.
//! Run with `cargo test -p pneumatic-pfc-core --test table1 -- --nocapture` to see the table.

mod common;
use common::{paper_metrics, paper_step};
use pfc_core::paper::TABLE1;
use pfc_core::sim::ArxPlant;
use pfc_core::{ArxModel, DynamicState, ObserverKind, PfcConfig, PfcController};

#[path = "common/table1_reproduced.rs"]
mod table1_reproduced;
use table1_reproduced::{PIN_TOLERANCE, REPRODUCED};

/// The README's claim: every Tr and Ts within 3 % of the paper (2.94 % at worst).
const PAPER_TOLERANCE: f64 = 0.03;

fn rel(a: f64, b: f64) -> f64 {
    (a / b - 1.0).abs()
}

#[test]
fn table1_is_reproduced_within_three_percent_and_matches_its_pinned_values() {
    println!(
        "alpha | observer | Tr paper  Tr here  diff  | Ts paper  Ts here  diff  | %OS    | Sse mm"
    );
    let mut worst: f64 = 0.0;
    for (row, &(pin_alpha, pin_tr, pin_ts)) in TABLE1.iter().zip(&REPRODUCED) {
        let alpha = row.alpha;
        assert_eq!(alpha, pin_alpha);
        for (kind, paper) in [
            (ObserverKind::ReducedOrder, row.reduced),
            (ObserverKind::FullOrder, row.full),
        ] {
            let (tr_paper, ts_paper) = (paper.rise_time, paper.settling_time);
            let m = paper_metrics(alpha, kind);
            let (dtr, dts) = (rel(m.rise_time, tr_paper), rel(m.settling_time, ts_paper));
            println!(
                "{alpha:.2}  | {:<8} | {tr_paper:.4}   {:.4}  {:>4.1}% | {ts_paper:.4}   {:.4}  {:>4.1}% | {:.4} | {:.2e}",
                if kind == ObserverKind::FullOrder { "full" } else { "reduced" },
                m.rise_time,
                dtr * 100.0,
                m.settling_time,
                dts * 100.0,
                m.overshoot_percent,
                m.steady_state_error
            );
            assert!(
                (m.rise_time - pin_tr).abs() < PIN_TOLERANCE
                    && (m.settling_time - pin_ts).abs() < PIN_TOLERANCE,
                "alpha {alpha} {kind:?}: Tr {:.6} Ts {:.6}, reproduced before as {pin_tr} {pin_ts}",
                m.rise_time,
                m.settling_time
            );
            assert!(
                dtr < PAPER_TOLERANCE,
                "alpha {alpha} {kind:?}: Tr {} vs {tr_paper}",
                m.rise_time
            );
            assert!(
                dts < PAPER_TOLERANCE,
                "alpha {alpha} {kind:?}: Ts {} vs {ts_paper}",
                m.settling_time
            );
            assert!(
                m.overshoot_percent < 0.5,
                "alpha {alpha} {kind:?}: %OS {}",
                m.overshoot_percent
            );
            assert!(
                m.steady_state_error.abs() < 0.01,
                "alpha {alpha} {kind:?}: Sse {}",
                m.steady_state_error
            );
            worst = worst.max(dtr).max(dts);
        }
    }
    println!("largest relative difference: {:.2} %", worst * 100.0);
}

#[test]
fn alpha_one_leaves_the_actuator_at_rest() {
    for kind in [ObserverKind::ReducedOrder, ObserverKind::FullOrder] {
        let (y, u) = paper_step(1.0, kind);
        assert!(y.iter().all(|y| y.abs() < 1e-12), "{kind:?} moved");
        assert!(u.iter().all(|u| u.abs() < 1e-12), "{kind:?} actuated");
        let m = pfc_core::StepMetrics::from_response(&y, 0.01, 100.0);
        assert_eq!(
            (m.rise_time, m.settling_time, m.overshoot_percent),
            (0.0, 0.0, 0.0)
        );
        assert!((m.steady_state_error - 100.0).abs() < 1e-12);
    }
}

/// The true state of the observable canonical realisation (docs/paper-errata.md §1) of the
/// paper's model, from the ARX plant's histories: x1 = y(k),
/// x2 = -a2 y(k-1) - a3 y(k-2) + b2 u(k-1) + b3 u(k-2), x3 = -a3 y(k-1) + b3 u(k-1).
fn true_state(plant: &ArxPlant) -> [f64; 3] {
    let (a, b) = (ArxModel::PAPER_A, ArxModel::PAPER_B);
    let (y, u) = plant.history();
    [
        plant.output(),
        -a[1] * y[0] - a[2] * y[1] + b[1] * u[0] + b[2] * u[1],
        -a[2] * y[0] + b[2] * u[0],
    ]
}

/// docs/paper-errata.md §6: from rest the observer does not matter, so the Table 1 step is
/// run here with a wrong initial estimate. With every observer pole at p the estimation
/// error e(k) = x^(k) - x(k) obeys the characteristic polynomial of the error dynamics
/// (Cayley-Hamilton): (z - p)^3 for the full-order observer, (z - p)^2 for the unmeasured
/// states of the reduced-order one, whose x1 = y is exact. A wrong gain, a wrong pole or
/// an observer fed another input than the applied one breaks the recursion.
#[test]
fn started_off_rest_the_estimation_error_decays_with_the_observer_pole() {
    for kind in [ObserverKind::FullOrder, ObserverKind::ReducedOrder] {
        for pole in [0.0, 0.3, 0.5, 0.8] {
            let cfg = PfcConfig {
                observer: kind,
                observer_pole: pole,
                ..PfcConfig::paper()
            };
            let mut pfc = PfcController::new(&cfg).expect("valid configuration");
            let mut start = DynamicState::AT_REST;
            start.observer[..3].copy_from_slice(&[-30.0, 9.0, -6.0]);
            pfc.restore(&start);
            let mut plant = ArxPlant::new(&ArxModel::PAPER_A, &ArxModel::PAPER_B);
            let mut errors: Vec<[f64; 3]> = Vec::new();
            let mut y = Vec::new();
            for _ in 0..2001 {
                let x = true_state(&plant);
                let u = pfc.update(100.0, plant.output()).expect("finite");
                let x_hat = pfc.state_estimate();
                errors.push([x_hat[0] - x[0], x_hat[1] - x[1], x_hat[2] - x[2]]);
                y.push(plant.output());
                plant.advance(u);
            }
            let scale = errors[0].iter().fold(0.0_f64, |m, e| m.max(e.abs()));
            assert!(scale > 1.0, "{kind:?} {pole}: initial error {scale}");
            // (z - p)^n as e(k+n) = c1 e(k+n-1) + ... + cn e(k).
            let c: &[f64] = match kind {
                ObserverKind::FullOrder => &[3.0 * pole, -3.0 * pole * pole, pole.powi(3)],
                ObserverKind::ReducedOrder => &[2.0 * pole, -pole * pole],
            };
            let n = c.len();
            for k in 0..200 {
                for (i, &now) in errors[k + n].iter().enumerate() {
                    let predicted: f64 = c
                        .iter()
                        .enumerate()
                        .map(|(j, cj)| cj * errors[k + n - 1 - j][i])
                        .sum();
                    assert!(
                        (now - predicted).abs() < 1e-9 * scale,
                        "{kind:?} pole {pole}: e{}({}) = {now}, (z - p)^{n} predicts {predicted}",
                        i + 1,
                        k + n
                    );
                }
            }
            if kind == ObserverKind::ReducedOrder {
                assert!(errors.iter().all(|e| e[0] == 0.0), "x1 = y is measured");
            }
            // Deadbeat: exact after n samples; otherwise still wrong there.
            let late = errors[n].iter().fold(0.0_f64, |m, e| m.max(e.abs()));
            if pole == 0.0 {
                assert!(
                    late < 1e-9 * scale,
                    "{kind:?} deadbeat: error {late} at {n}"
                );
            } else {
                assert!(late > 1e-3, "{kind:?} pole {pole}: error {late} at {n}");
            }
            let m = pfc_core::StepMetrics::from_response(&y, 0.01, 100.0);
            assert!(
                m.steady_state_error.abs() < 0.01 && m.overshoot_percent < 0.5,
                "{kind:?} pole {pole}: {m:?}"
            );
        }
    }
}
