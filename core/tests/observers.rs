//! The full- and the reduced-order observer against the true state of the paper's plant.
//!
//! The plant here is the observable canonical realisation of the paper's ARX model,
//! `x(k+1) = A x(k) + B u(k)`, `y(k) = x1(k)`, simulated in this file, so the true state
//! `x(k)` is known and can be compared with the estimate `x^(k)` the controller used at
//! sample `k` ([`PfcController::state_estimate`]). The input is the one the controller
//! computes (clipped to its limits) for a deterministic pseudo-random setpoint sequence.

mod common;

use common::step_response;
use pfc_core::model::Vector;
use pfc_core::{DynamicState, ObserverKind, PfcConfig, PfcController};

const KINDS: [ObserverKind; 2] = [ObserverKind::ReducedOrder, ObserverKind::FullOrder];

/// A wrong initial plant state, arbitrary and non-zero (mm for x1).
const PLANT_START: [f64; 3] = [20.0, -15.0, 4.0];

/// A wrong initial observer state (`x^` or `eta`), different from the plant's.
const OBSERVER_START: [f64; 3] = [31.0, 9.0, -6.0];

/// The paper's plant in its observable canonical state space (docs/paper-errata.md §1),
/// with the true state. The matrices are written out here from the transfer function, not
/// taken from the controller's own model, so a wrong realisation in the crate (the paper's
/// misprinted signs, say) cannot agree with itself:
/// `A = [1.932 1 0; -1.092 0 1; 0.1577 0 0]`, `B = [0.001269; 0.0004517; -0.0003498]`.
struct Plant {
    x: Vector,
}

const PLANT_A: [[f64; 3]; 3] = [[1.932, 1.0, 0.0], [-1.092, 0.0, 1.0], [0.1577, 0.0, 0.0]];
const PLANT_B: [f64; 3] = [0.001269, 0.0004517, -0.0003498];

impl Plant {
    fn paper(x0: &[f64]) -> Self {
        let mut x = Vector::zeros();
        x.as_mut_slice()[..x0.len()].copy_from_slice(x0);
        Plant { x }
    }

    fn output(&self) -> f64 {
        self.x[0]
    }

    fn advance(&mut self, u: f64) {
        let mut next = Vector::zeros();
        for i in 0..3 {
            next[i] = (0..3).map(|j| PLANT_A[i][j] * self.x[j]).sum::<f64>() + PLANT_B[i] * u;
        }
        self.x = next;
    }
}

/// Setpoint switching between 0 and 60 mm by a 7-bit maximal-length LFSR
/// (x^7 + x^6 + 1), holding each bit for 20 samples.
struct PrbsSetpoint {
    lfsr: u8,
    k: usize,
}

impl PrbsSetpoint {
    const HOLD: usize = 20;

    fn new() -> Self {
        PrbsSetpoint { lfsr: 0x5b, k: 0 }
    }

    fn next(&mut self) -> f64 {
        if self.k > 0 && self.k % Self::HOLD == 0 {
            let bit = ((self.lfsr >> 6) ^ (self.lfsr >> 5)) & 1;
            self.lfsr = ((self.lfsr << 1) | bit) & 0x7f;
        }
        self.k += 1;
        if self.lfsr & 1 == 1 {
            60.0
        } else {
            0.0
        }
    }
}

/// A controller on the paper's model with the given observer and pole, whose observer
/// starts from [`OBSERVER_START`].
fn controller(kind: ObserverKind, pole: f64) -> PfcController {
    let mut pfc = PfcController::new(&PfcConfig {
        observer: kind,
        observer_pole: pole,
        ..PfcConfig::paper()
    })
    .expect("valid configuration");
    let mut state = DynamicState::AT_REST;
    state.observer[..3].copy_from_slice(&OBSERVER_START);
    pfc.restore(&state);
    pfc
}

/// One closed-loop run of `samples` samples from [`PLANT_START`]; returns, per sample, the
/// estimation error norm `|x^(k) - x(k)|` and the true state norm `|x(k)|`.
fn estimation_errors(pfc: &mut PfcController, samples: usize) -> Vec<(f64, f64)> {
    let mut plant = Plant::paper(&PLANT_START);
    let mut setpoint = PrbsSetpoint::new();
    let mut out = Vec::with_capacity(samples);
    for _ in 0..samples {
        let y = plant.output();
        let u = pfc.update(setpoint.next(), y).expect("finite inputs");
        let estimate = pfc.state_estimate();
        let x_hat = Vector::from_fn(|i, _| estimate.get(i).copied().unwrap_or(0.0));
        out.push(((x_hat - plant.x).norm(), plant.x.norm()));
        plant.advance(u);
    }
    out
}

#[test]
fn both_observers_converge_to_the_true_state_from_a_wrong_estimate() {
    const SAMPLES: usize = 400;
    for kind in KINDS {
        for pole in [0.2, 0.5, 0.8] {
            let errors = estimation_errors(&mut controller(kind, pole), SAMPLES);
            let initial = errors[0].0;
            assert!(
                initial > 1.0,
                "{kind:?} pole {pole}: the initial estimate should be wrong, error {initial}"
            );
            // The error of a stable observer decays to rounding level; check the whole tail.
            let tail_worst = errors[SAMPLES - 50..]
                .iter()
                .map(|e| e.0)
                .fold(0.0, f64::max);
            assert!(
                tail_worst < 1e-6 * initial,
                "{kind:?} pole {pole}: error {tail_worst} after {SAMPLES} samples, initially {initial}"
            );
        }
    }
}

/// Checks that the estimate is exact (to 1e-9 relative) from sample `exact_from` on and
/// clearly wrong at sample `exact_from - 1`.
fn assert_deadbeat(kind: ObserverKind, exact_from: usize) {
    let errors = estimation_errors(&mut controller(kind, 0.0), 200);
    let initial = errors[0].0;
    assert!(initial > 1.0, "{kind:?}: initial error {initial}");
    for (k, &(error, state)) in errors.iter().enumerate() {
        let relative = error / initial.max(state);
        if k < exact_from {
            // A generic initial error needs every one of the observer's steps.
            assert!(
                relative > 1e-3,
                "{kind:?}: already exact at sample {k} (relative error {relative})"
            );
        } else {
            assert!(
                relative <= 1e-9,
                "{kind:?}: relative error {relative} at sample {k}, expected exact from {exact_from}"
            );
        }
    }
}

#[test]
fn reduced_observer_is_deadbeat_with_pole_zero() {
    // Observer of the n - 1 = 2 unmeasured states: exact after 2 samples.
    assert_deadbeat(ObserverKind::ReducedOrder, 2);
}

#[test]
fn full_observer_is_deadbeat_with_pole_zero() {
    // Observer of all n = 3 states: exact after 3 samples.
    assert_deadbeat(ObserverKind::FullOrder, 3);
}

#[test]
fn both_observers_give_the_same_response_from_rest() {
    // From rest both estimates are exact, so the observer cannot change the closed loop:
    // check it unconstrained (a linear loop, automatic horizon) and with the paper's limits.
    let unconstrained = PfcConfig {
        coincidence_horizon: 0,
        u_min: -1e12,
        u_max: 1e12,
        ..PfcConfig::paper()
    };
    for base in [unconstrained, PfcConfig::paper()] {
        for alpha in [0.90, 0.95, 0.99] {
            let mut reduced = base;
            reduced.alpha = alpha;
            reduced.observer = ObserverKind::ReducedOrder;
            let full = PfcConfig {
                observer: ObserverKind::FullOrder,
                ..reduced
            };
            let (y_red, u_red) = step_response(&reduced, 2001);
            let (y_full, u_full) = step_response(&full, 2001);
            for (name, reduced, full) in [("y", &y_red, &y_full), ("u", &u_red, &u_full)] {
                let peak = reduced.iter().fold(0.0f64, |m, v| m.max(v.abs()));
                assert!(peak > 1.0, "alpha {alpha}: {name} never moved");
                let worst = reduced
                    .iter()
                    .zip(full.iter())
                    .map(|(r, f)| (r - f).abs())
                    .fold(0.0, f64::max);
                assert!(
                    worst <= 1e-9 * peak,
                    "alpha {alpha}, limits {}..{}: {name} differs by {worst} (peak {peak})",
                    base.u_min,
                    base.u_max
                );
            }
        }
    }
}
