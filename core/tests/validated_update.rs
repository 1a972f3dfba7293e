//! `PfcController::update_validated`, the update for inputs the caller has already found
//! finite: on every update path (the paper's model with either observer, plain, offset-free
//! and with the hold logic, and a model of another order, which takes the generic path) it
//! gives the checked `update`'s applied input, refusals and running state bit for bit for
//! finite inputs, and refuses a non-finite input all the same, with
//! `InputError::StateOverflow`, leaving the controller unchanged.

#[path = "common/lcg.rs"]
mod lcg;

use lcg::Lcg;
use pfc_core::{InputError, ObserverKind, PfcConfig, PfcController, MAX_ORDER};

/// Every configuration whose update path differs, and one whose `alpha^n1` underflows to
/// zero (so that `y` enters the law only through `(r - y) * 0`).
fn configs() -> Vec<PfcConfig> {
    let mut second_order_a = [0.0; MAX_ORDER];
    second_order_a[..2].copy_from_slice(&[-1.5, 0.56]);
    let mut second_order_b = [0.0; MAX_ORDER];
    second_order_b[..2].copy_from_slice(&[0.02, 0.01]);
    let mut out = Vec::new();
    for observer in [ObserverKind::ReducedOrder, ObserverKind::FullOrder] {
        for (offset_free, hold_band) in [(false, 0.0), (true, 0.0), (true, 0.05)] {
            let paper = PfcConfig {
                observer,
                offset_free,
                hold_band,
                ..PfcConfig::paper()
            };
            out.push(paper);
            out.push(PfcConfig {
                a: second_order_a,
                b: second_order_b,
                ..paper
            });
            out.push(PfcConfig {
                alpha: 1e-3,
                coincidence_horizon: 120,
                ..paper
            });
        }
    }
    out
}

/// Exact text of a controller (Debug distinguishes -0.0 from 0.0, `==` does not).
fn exact(c: &PfcController) -> String {
    format!("{c:?}")
}

#[test]
fn validated_update_matches_update_and_refuses_non_finite_inputs_unchanged() {
    const BAD: [f64; 3] = [f64::NAN, f64::INFINITY, f64::NEG_INFINITY];
    let configs = configs();
    assert_eq!(configs.len(), 18);
    let mut refused_overflow = 0;
    for (i, config) in configs.iter().enumerate() {
        let mut checked = PfcController::new(config).expect("valid configuration");
        let mut validated = checked.clone();
        let idle_hold = checked.dynamic_state().hold;
        let mut hold_ran = false;
        let mut rng = Lcg(0x5eed + i as u64);
        // A first-order plant with a quantized encoder (the hold logic's use), setpoint
        // steps, and now and then inputs near the limits of f64 that overflow the update.
        let mut y = 0.0;
        let mut setpoint = 40.0;
        for k in 0..600 {
            if k % 150 == 0 {
                setpoint = 100.0 * rng.next_uniform() - 20.0;
            }
            let (r, position) = if k % 97 == 50 {
                (1e308, -1e308)
            } else {
                (setpoint, (y * 100.0_f64).round() / 100.0)
            };
            // Non-finite inputs, in either or both places, at every sample: refused by the
            // overflow verdict, nothing changed.
            for bad in BAD {
                for (rb, yb) in [(bad, position), (r, bad), (bad, bad)] {
                    let before = exact(&validated);
                    assert_eq!(
                        validated.update_validated(rb, yb),
                        Err(InputError::StateOverflow),
                        "config {i}, sample {k}, inputs ({rb}, {yb})"
                    );
                    assert_eq!(exact(&validated), before, "config {i}, sample {k}");
                }
            }
            let a = checked.update(r, position);
            let b = validated.update_validated(r, position);
            assert_eq!(
                a.map(f64::to_bits),
                b.map(f64::to_bits),
                "config {i}, sample {k}"
            );
            assert_eq!(exact(&checked), exact(&validated), "config {i}, sample {k}");
            hold_ran |= checked.dynamic_state().hold != idle_hold;
            match a {
                Ok(u) => y += 0.2 * (0.6 * u - y) + 0.01 * (rng.next_uniform() - 0.5),
                Err(e) => {
                    assert_eq!(e, InputError::StateOverflow, "config {i}, sample {k}");
                    refused_overflow += 1;
                }
            }
        }
        // The runs with a hold band exercise the hold logic's state too.
        assert_eq!(
            hold_ran,
            config.offset_free && config.hold_band > 0.0,
            "config {i}"
        );
    }
    // The overflowing inputs were refused on every configuration (samples 50, 147, .., 535).
    assert_eq!(refused_overflow, 6 * configs.len());
}
