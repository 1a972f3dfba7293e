//! The paper's Table 1 (simulation): the closed loop on its own ARX model.
//! Run with `cargo test -p pneumatic-pfc-core --test table1 -- --nocapture` to see the table.

mod common;
use common::{paper_metrics, paper_step};
use pfc_core::paper::TABLE1;
use pfc_core::ObserverKind;

fn rel(a: f64, b: f64) -> f64 {
    (a / b - 1.0).abs()
}

#[test]
fn table1_is_reproduced_within_five_percent_for_both_observers() {
    println!(
        "alpha | observer | Tr paper  Tr here  diff  | Ts paper  Ts here  diff  | %OS    | Sse mm"
    );
    let mut worst: f64 = 0.0;
    for row in TABLE1 {
        let alpha = row.alpha;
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
                dtr < 0.05,
                "alpha {alpha} {kind:?}: Tr {} vs {tr_paper}",
                m.rise_time
            );
            assert!(
                dts < 0.05,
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
