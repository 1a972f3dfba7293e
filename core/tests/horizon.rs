//! The automatic coincidence horizon (`coincidence_horizon = 0`) on the paper's model.
//!
//! Rossiter's search taken literally picks `n1 = 1` here, a law that cancels the plant zero
//! at -0.732 and makes the input ring. The automatic choice must avoid it: its unconstrained
//! 0 -> 100 mm step has an input that never changes sign, while `n1 = 1` visibly rings, and
//! its closed loop is stable and reaches the setpoint.

mod common;

use common::step_response;
use nalgebra::Matrix3;
use pfc_core::{PfcConfig, PfcController};

const ALPHAS: [f64; 3] = [0.90, 0.95, 0.99];
const SAMPLES: usize = 2000;
const SETPOINT: f64 = 100.0; // common::step_response steps 0 -> 100 mm

/// The paper's model with `alpha` and `n1`, and limits far beyond anything the step needs.
fn unconstrained(alpha: f64, coincidence_horizon: usize) -> PfcConfig {
    PfcConfig {
        alpha,
        coincidence_horizon,
        u_min: -1e12,
        u_max: 1e12,
        ..PfcConfig::paper()
    }
}

/// The first sample at which `u` has the opposite sign of `u[0]`, if any.
fn first_sign_change(u: &[f64]) -> Option<usize> {
    let first = u[0].signum();
    u.iter().position(|v| v.signum() != first)
}

#[test]
fn automatic_horizon_is_not_the_naive_one_step_horizon() {
    for alpha in ALPHAS {
        let pfc = PfcController::new(&unconstrained(alpha, 0)).expect("valid configuration");
        let n1 = pfc.coincidence_horizon();
        assert!(n1 >= 1, "alpha {alpha}: n1 = {n1}");
        assert_ne!(n1, 1, "alpha {alpha}: the automatic search took n1 = 1");
    }
}

#[test]
fn automatic_horizon_input_never_changes_sign_unconstrained() {
    for alpha in ALPHAS {
        let (_, u) = step_response(&unconstrained(alpha, 0), SAMPLES);
        assert!(
            u[0] != 0.0,
            "alpha {alpha}: the step did not move the input"
        );
        assert_eq!(
            first_sign_change(&u),
            None,
            "alpha {alpha}: u changes sign, starting {:?}",
            &u[..6]
        );
    }
}

#[test]
fn naive_one_step_horizon_makes_the_input_ring() {
    // The counter-example the automatic choice must avoid: without it the test above could
    // not fail on this plant.
    for alpha in ALPHAS {
        let (_, u) = step_response(&unconstrained(alpha, 1), SAMPLES);
        assert!(
            first_sign_change(&u).is_some(),
            "alpha {alpha}: n1 = 1 did not ring, u starts {:?}",
            &u[..6]
        );
    }
}

#[test]
fn automatic_horizon_closed_loop_is_stable_and_reaches_the_setpoint() {
    for alpha in ALPHAS {
        let config = unconstrained(alpha, 0);
        let pfc = PfcController::new(&config).expect("valid configuration");

        // Nominal closed loop A - B (P - alpha^n1 C) / H of the third-order model.
        let ss = pfc.model().state_space();
        let closed = pfc.law().closed_loop_matrix(&ss);
        let closed: Matrix3<f64> = closed.fixed_view::<3, 3>(0, 0).into_owned();
        let radius = closed
            .complex_eigenvalues()
            .iter()
            .fold(0.0f64, |r, p| r.max(p.norm()));
        assert!(
            radius < 1.0,
            "alpha {alpha}: closed-loop spectral radius {radius} (n1 = {})",
            pfc.coincidence_horizon()
        );

        let (y, u) = step_response(&config, SAMPLES);
        let (y_end, u_end) = (y[SAMPLES - 1], u[SAMPLES - 1]);
        assert!(
            (y_end - SETPOINT).abs() <= 1e-6 * SETPOINT,
            "alpha {alpha}: y ends at {y_end}"
        );
        // Holding the setpoint takes u = r / G, G = B(1)/A(1) = 0.596 (docs/paper-errata.md
        // §1), written out here rather than taken from the model under test.
        let dc_gain: f64 = (0.001269 + 0.0004517 - 0.0003498) / (1.0 - 1.932 + 1.092 - 0.1577);
        assert!((dc_gain - 0.596).abs() < 5e-4);
        let u_hold = SETPOINT / dc_gain;
        assert!(
            (u_end - u_hold).abs() <= 1e-6 * u_hold,
            "alpha {alpha}: u ends at {u_end}, holding takes {u_hold}"
        );
    }
}
