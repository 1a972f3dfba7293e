//! Every way a configuration can be wrong is refused with its own [`ConfigError`] variant,
//! whose `Display` text names the parameter and the range it must lie in; online changes
//! and updates with bad values are refused and leave the controller as it was.

use pfc_core::model::{Mat, Vector};
use pfc_core::placement::place_observer_poles;
use pfc_core::{
    ArxModel, ConfigError, InputError, ObserverKind, PfcConfig, PfcController, MAX_ORDER,
};

/// The error `PfcController::new` refuses `config` with.
fn refused(config: &PfcConfig) -> ConfigError {
    match PfcController::new(config) {
        Ok(_) => panic!("configuration was accepted: {config:?}"),
        Err(e) => e,
    }
}

/// Asserts that the `Display` text of `error` contains every one of `parts`.
fn assert_message_names(error: &ConfigError, parts: &[&str]) {
    let message = error.to_string();
    for part in parts {
        assert!(
            message.contains(part),
            "message {message:?} of {error:?} does not name {part:?}"
        );
    }
}

/// The paper's configuration with `b` replaced (same `a`).
fn with_b(b: &[f64]) -> PfcConfig {
    let mut config = PfcConfig::paper();
    config.b = [0.0; MAX_ORDER];
    config.b[..b.len()].copy_from_slice(b);
    config
}

// ---- alpha -------------------------------------------------------------------------------

#[test]
fn alpha_zero_is_out_of_range() {
    let e = refused(&PfcConfig {
        alpha: 0.0,
        ..PfcConfig::paper()
    });
    assert_eq!(
        e,
        ConfigError::OutOfRange {
            parameter: "alpha",
            value: 0.0,
            allowed: "0 < alpha <= 1"
        }
    );
    assert_message_names(&e, &["alpha", "0 < alpha <= 1"]);
}

#[test]
fn alpha_above_one_is_out_of_range() {
    let e = refused(&PfcConfig {
        alpha: 1.5,
        ..PfcConfig::paper()
    });
    assert_eq!(
        e,
        ConfigError::OutOfRange {
            parameter: "alpha",
            value: 1.5,
            allowed: "0 < alpha <= 1"
        }
    );
    assert_message_names(&e, &["alpha", "1.5", "0 < alpha <= 1"]);
}

#[test]
fn alpha_nan_is_not_finite() {
    let e = refused(&PfcConfig {
        alpha: f64::NAN,
        ..PfcConfig::paper()
    });
    assert!(
        matches!(
            e,
            ConfigError::NotFinite {
                parameter: "alpha",
                ..
            }
        ),
        "{e:?}"
    );
    assert_message_names(&e, &["alpha", "finite", "0 < alpha <= 1"]);
}

// ---- observer pole -----------------------------------------------------------------------

#[test]
fn observer_pole_one_is_out_of_range() {
    let e = refused(&PfcConfig {
        observer_pole: 1.0,
        ..PfcConfig::paper()
    });
    assert_eq!(
        e,
        ConfigError::OutOfRange {
            parameter: "observer_pole",
            value: 1.0,
            allowed: "0 <= observer_pole < 1"
        }
    );
    assert_message_names(&e, &["observer_pole", "0 <= observer_pole < 1"]);
}

#[test]
fn negative_observer_pole_is_out_of_range() {
    let e = refused(&PfcConfig {
        observer_pole: -0.1,
        ..PfcConfig::paper()
    });
    assert_eq!(
        e,
        ConfigError::OutOfRange {
            parameter: "observer_pole",
            value: -0.1,
            allowed: "0 <= observer_pole < 1"
        }
    );
    assert_message_names(&e, &["observer_pole", "-0.1", "0 <= observer_pole < 1"]);
}

#[test]
fn observer_pole_nan_is_not_finite() {
    let e = refused(&PfcConfig {
        observer_pole: f64::NAN,
        ..PfcConfig::paper()
    });
    assert!(
        matches!(
            e,
            ConfigError::NotFinite {
                parameter: "observer_pole",
                ..
            }
        ),
        "{e:?}"
    );
    assert_message_names(&e, &["observer_pole", "finite", "0 <= observer_pole < 1"]);
}

// ---- input limits ------------------------------------------------------------------------

#[test]
fn input_limits_that_are_not_increasing_are_refused() {
    for (u_min, u_max) in [(10.0, 10.0), (10.0, -10.0)] {
        let e = refused(&PfcConfig {
            u_min,
            u_max,
            ..PfcConfig::paper()
        });
        assert_eq!(e, ConfigError::InputLimitsEmpty { u_min, u_max });
        assert_message_names(&e, &["u_min", "u_max", "u_min < u_max"]);
    }
}

#[test]
fn infinite_input_limit_is_not_finite() {
    for (u_min, u_max, name) in [
        (f64::NEG_INFINITY, 315.0, "u_min"),
        (-315.0, f64::INFINITY, "u_max"),
    ] {
        let e = refused(&PfcConfig {
            u_min,
            u_max,
            ..PfcConfig::paper()
        });
        assert!(
            matches!(e, ConfigError::NotFinite { parameter, .. } if parameter == name),
            "{e:?}"
        );
        assert_message_names(&e, &[name, "finite", "u_min < u_max"]);
    }
}

// ---- sample period -----------------------------------------------------------------------

#[test]
fn zero_sample_period_is_out_of_range() {
    let e = refused(&PfcConfig {
        sample_period: 0.0,
        ..PfcConfig::paper()
    });
    assert_eq!(
        e,
        ConfigError::OutOfRange {
            parameter: "sample_period",
            value: 0.0,
            allowed: "sample_period > 0 s"
        }
    );
    assert_message_names(&e, &["sample_period", "sample_period > 0 s"]);
}

#[test]
fn sample_period_nan_is_not_finite() {
    let e = refused(&PfcConfig {
        sample_period: f64::NAN,
        ..PfcConfig::paper()
    });
    assert!(
        matches!(
            e,
            ConfigError::NotFinite {
                parameter: "sample_period",
                ..
            }
        ),
        "{e:?}"
    );
    assert_message_names(&e, &["sample_period", "finite", "sample_period > 0 s"]);
}

// ---- model -------------------------------------------------------------------------------

#[test]
fn nan_coefficient_is_named_in_the_message() {
    let mut config = PfcConfig::paper();
    config.a[1] = f64::NAN; // a[2]: the coefficients are numbered from 1
    let e = refused(&config);
    assert!(
        matches!(
            e,
            ConfigError::NotFinite {
                parameter: "a[2]",
                ..
            }
        ),
        "{e:?}"
    );
    assert_message_names(&e, &["a[2]", "finite"]);

    let mut config = PfcConfig::paper();
    config.b[2] = f64::INFINITY;
    let e = refused(&config);
    assert!(
        matches!(
            e,
            ConfigError::NotFinite {
                parameter: "b[3]",
                ..
            }
        ),
        "{e:?}"
    );
    assert_message_names(&e, &["b[3]", "finite"]);
}

#[test]
fn all_zero_model_is_empty() {
    let config = PfcConfig {
        a: [0.0; MAX_ORDER],
        b: [0.0; MAX_ORDER],
        ..PfcConfig::paper()
    };
    let e = refused(&config);
    assert_eq!(e, ConfigError::EmptyModel);
    assert_message_names(
        &e,
        &["a[1..8]", "b[1..8]", "at least one non-zero coefficient"],
    );
}

#[test]
fn nine_coefficients_are_an_order_too_high() {
    let a = [0.1, -0.05, 0.02, 0.01, -0.01, 0.005, 0.002, 0.001, 0.0005];
    let b = [0.0; 9];
    let e = ArxModel::new(&a, &b).unwrap_err();
    assert_eq!(e, ConfigError::OrderTooHigh { order: 9 });
    assert_message_names(&e, &["order 9", "1 <= order <= 8"]);

    // A ninth entry that is zero is no ninth coefficient.
    let mut a8 = a;
    a8[8] = 0.0;
    assert_eq!(ArxModel::new(&a8, &b).map(|m| m.order()), Ok(8));
}

// ---- prediction gain and horizon ---------------------------------------------------------

#[test]
fn input_delay_beyond_the_horizon_gives_zero_prediction_gain() {
    // b = [0, 0, 1]: the input reaches the output after three samples, so H = 0 for n1 < 3.
    for n1 in [1, 2] {
        let e = refused(&PfcConfig {
            coincidence_horizon: n1,
            ..with_b(&[0.0, 0.0, 1.0])
        });
        assert_eq!(
            e,
            ConfigError::ZeroPredictionGain {
                coincidence_horizon: n1
            }
        );
        assert_message_names(
            &e,
            &[&format!("coincidence_horizon = {n1}"), "H = 0", "H != 0"],
        );
    }
    let accepted = PfcController::new(&PfcConfig {
        coincidence_horizon: 3,
        ..with_b(&[0.0, 0.0, 1.0])
    });
    assert!(accepted.is_ok(), "n1 = 3 reaches the input: {accepted:?}");
}

#[test]
fn zero_numerator_gives_zero_prediction_gain() {
    let config = with_b(&[]);
    let e = refused(&config);
    assert_eq!(
        e,
        ConfigError::ZeroPredictionGain {
            coincidence_horizon: config.coincidence_horizon
        }
    );
    assert_message_names(&e, &["coincidence_horizon", "H != 0"]);
}

#[test]
fn automatic_horizon_without_input_effect_finds_no_admissible_horizon() {
    let e = refused(&PfcConfig {
        coincidence_horizon: 0,
        ..with_b(&[])
    });
    assert_eq!(e, ConfigError::NoAdmissibleHorizon);
    assert_message_names(&e, &["coincidence_horizon = 0", "1..=50"]);
}

#[test]
fn coincidence_horizon_5000_is_out_of_range() {
    let e = refused(&PfcConfig {
        coincidence_horizon: 5000,
        ..PfcConfig::paper()
    });
    assert_eq!(
        e,
        ConfigError::OutOfRange {
            parameter: "coincidence_horizon",
            value: 5000.0,
            allowed: "0 (automatic) or 1 <= n1 <= 1000"
        }
    );
    assert_message_names(&e, &["coincidence_horizon", "5000", "1 <= n1 <= 1000"]);
}

// ---- observability -----------------------------------------------------------------------

// The controller always designs its observers for the observable canonical realisation of the
// ARX model: its observability matrix [C; C A; ...; C A^(n-1)] is unit lower triangular
// (C = e1, and A has an identity above its diagonal), so it is invertible for every a and b,
// and the reduced-order pair (Abb, Aab) is a shift seen through its first entry, observable
// too. `ConfigError::Unobservable` can therefore not come out of `PfcController::new`; the
// placement routine that raises it is tested directly.

#[test]
fn unobservable_pair_is_refused_by_pole_placement() {
    // Two decoupled modes, only the first one measured: the second one is invisible.
    let mut a = Mat::zeros();
    a[(0, 0)] = 0.9;
    a[(1, 1)] = 0.4;
    let mut c = Vector::zeros();
    c[0] = 1.0;
    for pole in [0.0, 0.5] {
        let e = place_observer_poles(&a, &c, 2, pole).unwrap_err();
        assert_eq!(e, ConfigError::Unobservable);
        assert_message_names(&e, &["a[i], b[i]", "not observable", "allowed is"]);
    }
    // Measuring the second mode as well makes the same pair observable.
    c[1] = 1.0;
    assert!(place_observer_poles(&a, &c, 2, 0.5).is_ok());
}

#[test]
fn model_with_a_cancelled_pole_is_still_observable() {
    // A = (1 - 0.5 z^-1)(1 - 0.3 z^-1), B = z^-1 (1 - 0.5 z^-1): the pole at 0.5 cancels,
    // which makes the canonical realisation uncontrollable but not unobservable.
    let config = PfcConfig {
        a: [-0.8, 0.15, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
        b: [1.0, -0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
        coincidence_horizon: 1,
        ..PfcConfig::paper()
    };
    for observer in [ObserverKind::FullOrder, ObserverKind::ReducedOrder] {
        let pfc = PfcController::new(&PfcConfig { observer, ..config });
        assert!(pfc.is_ok(), "{observer:?}: {pfc:?}");
    }
}

// ---- online changes and updates ----------------------------------------------------------

/// A controller of each observer kind, fixed and automatic horizon, after a few updates
/// (so that its running state is not the initial one).
fn running_controllers() -> Vec<PfcController> {
    let mut out = Vec::new();
    for observer in [ObserverKind::FullOrder, ObserverKind::ReducedOrder] {
        for coincidence_horizon in [8, 0] {
            let mut pfc = PfcController::new(&PfcConfig {
                observer,
                coincidence_horizon,
                ..PfcConfig::paper()
            })
            .expect("valid configuration");
            for k in 0..25 {
                pfc.update(100.0, 0.5 * k as f64).expect("finite inputs");
            }
            out.push(pfc);
        }
    }
    out
}

/// Runs the same updates on `a` and `b` and asserts that they answer alike.
fn assert_same_future(mut a: PfcController, mut b: PfcController) {
    for k in 0..50 {
        let y = 12.0 + 0.7 * k as f64;
        assert_eq!(a.update(80.0, y), b.update(80.0, y), "sample {k}");
    }
}

#[test]
fn refused_set_alpha_leaves_the_controller_unchanged() {
    for mut pfc in running_controllers() {
        let before = pfc.clone();
        for (alpha, expected) in [
            (
                0.0,
                ConfigError::OutOfRange {
                    parameter: "alpha",
                    value: 0.0,
                    allowed: "0 < alpha <= 1",
                },
            ),
            (
                1.5,
                ConfigError::OutOfRange {
                    parameter: "alpha",
                    value: 1.5,
                    allowed: "0 < alpha <= 1",
                },
            ),
        ] {
            assert_eq!(pfc.set_alpha(alpha), Err(expected));
            assert_eq!(pfc, before);
        }
        for alpha in [f64::NAN, f64::INFINITY] {
            let e = pfc.set_alpha(alpha).unwrap_err();
            assert!(
                matches!(
                    e,
                    ConfigError::NotFinite {
                        parameter: "alpha",
                        ..
                    }
                ),
                "{e:?}"
            );
            assert_eq!(pfc, before);
        }
        assert_same_future(pfc, before);
    }
}

#[test]
fn refused_set_input_limits_leaves_the_controller_unchanged() {
    for mut pfc in running_controllers() {
        let before = pfc.clone();
        for (u_min, u_max) in [(50.0, 50.0), (50.0, -50.0)] {
            assert_eq!(
                pfc.set_input_limits(u_min, u_max),
                Err(ConfigError::InputLimitsEmpty { u_min, u_max })
            );
            assert_eq!(pfc, before);
        }
        for (u_min, u_max, name) in [
            (f64::NAN, 50.0, "u_min"),
            (f64::NEG_INFINITY, 50.0, "u_min"),
            (-50.0, f64::NAN, "u_max"),
            (-50.0, f64::INFINITY, "u_max"),
        ] {
            let e = pfc.set_input_limits(u_min, u_max).unwrap_err();
            assert!(
                matches!(e, ConfigError::NotFinite { parameter, .. } if parameter == name),
                "{e:?}"
            );
            assert_eq!(pfc, before);
        }
        assert_same_future(pfc, before);
    }
}

#[test]
fn non_finite_update_inputs_are_refused_and_leave_the_state_unchanged() {
    for mut pfc in running_controllers() {
        let before = pfc.clone();
        let state = pfc.dynamic_state();
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            assert_eq!(pfc.update(bad, 10.0), Err(InputError::SetpointNotFinite));
            assert_eq!(pfc.dynamic_state(), state);
            assert_eq!(pfc.update(100.0, bad), Err(InputError::PositionNotFinite));
            assert_eq!(pfc.dynamic_state(), state);
            assert_eq!(pfc.update(bad, bad), Err(InputError::SetpointNotFinite));
            assert_eq!(pfc.dynamic_state(), state);
        }
        assert_eq!(pfc, before);
        assert_same_future(pfc, before);
    }
    for (e, name) in [
        (InputError::SetpointNotFinite, "setpoint"),
        (InputError::PositionNotFinite, "position"),
    ] {
        let message = e.to_string();
        assert!(
            message.contains(name) && message.contains("finite"),
            "{message:?}"
        );
    }
}
