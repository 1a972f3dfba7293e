//! The C API called from Rust, as C calls it: ownership, NULL arguments, refusals with
//! messages, non-finite inputs, online retuning, and the closed loop giving exactly the
//! core's numbers. `make c-test` runs the same checks from C (tests/c/api_errors.c).
#![allow(unsafe_code)]

use pfc_core::sim::ArxPlant;
use pfc_core::{PfcConfig as CoreConfig, PfcController as CoreController};
use pneumatic_pfc::capi::*;
use pneumatic_pfc::pfc_core;
use std::ffi::CStr;
use std::ptr::{null, null_mut};

fn default_config() -> PfcConfig {
    let mut cfg = std::mem::MaybeUninit::<PfcConfig>::uninit();
    assert_eq!(
        unsafe { pfc_config_default(cfg.as_mut_ptr()) },
        PfcStatus::PfcOk
    );
    // SAFETY: pfc_config_default wrote the whole struct.
    unsafe { cfg.assume_init() }
}

/// A controller that is freed when dropped.
struct Owned(*mut PfcController);

impl Owned {
    fn new(cfg: &PfcConfig) -> Result<Self, Box<PfcError>> {
        let mut err = Box::new(PfcError::new());
        let c = unsafe { pfc_controller_new(cfg, &mut *err) };
        if c.is_null() {
            Err(err)
        } else {
            assert_eq!(err.code, PfcStatus::PfcOk);
            assert_eq!(err.message(), "");
            Ok(Owned(c))
        }
    }

    fn step(&self, setpoint: f64, position: f64) -> Result<f64, PfcStatus> {
        let mut u = f64::NAN;
        match unsafe { pfc_controller_step(self.0, setpoint, position, &mut u) } {
            PfcStatus::PfcOk => Ok(u),
            status => Err(status),
        }
    }

    fn estimate(&self) -> ([f64; PFC_MAX_ORDER], f64) {
        let (mut x, mut y) = ([f64::NAN; PFC_MAX_ORDER], f64::NAN);
        assert_eq!(
            unsafe { pfc_controller_state_estimate(self.0, x.as_mut_ptr(), &mut y) },
            PfcStatus::PfcOk
        );
        (x, y)
    }
}

impl Drop for Owned {
    fn drop(&mut self) {
        unsafe { pfc_controller_free(self.0) };
    }
}

fn refusal(cfg: &PfcConfig) -> Box<PfcError> {
    match Owned::new(cfg) {
        Ok(_) => panic!("configuration {cfg:?} was accepted"),
        Err(e) => e,
    }
}

#[test]
fn default_config_is_the_cores_paper_config() {
    let cfg = default_config();
    let paper = CoreConfig::paper();
    assert_eq!(cfg.alpha, paper.alpha);
    assert_eq!(cfg.alpha, 0.9);
    assert_eq!(cfg.coincidence_horizon, 8);
    assert_eq!(cfg.observer, PfcObserverKind::PfcObserverReducedOrder);
    assert_eq!(cfg.observer_pole, paper.observer_pole);
    assert_eq!((cfg.u_min, cfg.u_max), (paper.u_min, paper.u_max));
    assert_eq!(cfg.sample_period, paper.sample_period);
    assert_eq!(cfg.offset_free, paper.offset_free);
    assert_eq!(cfg.order, 3);
    assert_eq!((cfg.a, cfg.b), (paper.a, paper.b));
}

#[test]
fn closed_loop_through_the_c_api_equals_the_core_bit_for_bit() {
    for observer in [
        PfcObserverKind::PfcObserverReducedOrder,
        PfcObserverKind::PfcObserverFullOrder,
    ] {
        let cfg = PfcConfig {
            observer,
            ..default_config()
        };
        let c = Owned::new(&cfg).unwrap();
        let mut core = CoreController::new(&CoreConfig {
            observer: match observer {
                PfcObserverKind::PfcObserverFullOrder => pfc_core::ObserverKind::FullOrder,
                PfcObserverKind::PfcObserverReducedOrder => pfc_core::ObserverKind::ReducedOrder,
            },
            ..CoreConfig::paper()
        })
        .unwrap();
        let (mut plant_c, mut plant_core) =
            (ArxPlant::new(&cfg.a, &cfg.b), ArxPlant::new(&cfg.a, &cfg.b));
        for k in 0..2001 {
            if k == 1000 {
                // Online retuning through both APIs at the same sample.
                assert_eq!(
                    unsafe { pfc_controller_set_alpha(c.0, 0.95, null_mut()) },
                    PfcStatus::PfcOk
                );
                core.set_alpha(0.95).unwrap();
            }
            let setpoint = if k < 1500 { 100.0 } else { 40.0 };
            let (y_c, y_core) = (plant_c.output(), plant_core.output());
            let u_c = c.step(setpoint, y_c).unwrap();
            let u_core = core.update(setpoint, y_core).unwrap();
            assert_eq!(u_c.to_bits(), u_core.to_bits(), "{observer:?} k = {k}");
            let (x, y_hat) = c.estimate();
            assert_eq!(&x, core.state_estimate());
            assert_eq!(y_hat, core.position_estimate());
            plant_c.advance(u_c);
            plant_core.advance(u_core);
            // Independently of the core: at rest at r the model holds u = r / G.
            if k == 1499 || k == 2000 {
                assert!(
                    (y_c - setpoint).abs() < 1e-6,
                    "{observer:?} k = {k}: y = {y_c}"
                );
                let hold = setpoint / PAPER_DC_GAIN;
                assert!((u_c - hold).abs() < 1e-6, "{observer:?} k = {k}: u = {u_c}");
            }
        }
    }
}

#[test]
fn alpha_out_of_range_is_refused_with_a_message_naming_alpha() {
    for alpha in [2.0, 0.0, -0.5, f64::NAN, f64::INFINITY] {
        let e = refusal(&PfcConfig {
            alpha,
            ..default_config()
        });
        assert_eq!(e.code, PfcStatus::PfcErrorInvalidConfig);
        assert!(e.message().contains("alpha"), "{}", e.message());
    }
    let e = refusal(&PfcConfig {
        alpha: 2.0,
        ..default_config()
    });
    assert_eq!(
        e.message(),
        "parameter alpha = 2 is out of range: allowed is 0 < alpha <= 1"
    );
}

#[test]
fn every_invalid_parameter_is_named_in_the_message() {
    let base = default_config();
    let cases: [(PfcConfig, &str); 7] = [
        (
            PfcConfig {
                observer_pole: 1.0,
                ..base
            },
            "observer_pole",
        ),
        (
            PfcConfig {
                u_min: 1.0,
                u_max: 1.0,
                ..base
            },
            "u_min",
        ),
        (
            PfcConfig {
                sample_period: -0.01,
                ..base
            },
            "sample_period",
        ),
        (
            PfcConfig {
                coincidence_horizon: 1001,
                ..base
            },
            "coincidence_horizon",
        ),
        (PfcConfig { order: 4, ..base }, "order"),
        (
            PfcConfig {
                a: [0.0; PFC_MAX_ORDER],
                b: [0.0; PFC_MAX_ORDER],
                ..base
            },
            "all zero",
        ),
        (
            PfcConfig {
                b: {
                    let mut b = base.b;
                    b[7] = f64::NAN;
                    b
                },
                ..base
            },
            "b[8]",
        ),
    ];
    for (cfg, word) in cases {
        let e = refusal(&cfg);
        assert_eq!(e.code, PfcStatus::PfcErrorInvalidConfig);
        assert!(e.message().contains(word), "{word}: {}", e.message());
    }
}

#[test]
fn order_zero_is_not_checked_and_a_matching_order_is_accepted() {
    let base = default_config();
    assert!(Owned::new(&PfcConfig { order: 0, ..base }).is_ok());
    assert!(Owned::new(&PfcConfig { order: 3, ..base }).is_ok());
    let e = refusal(&PfcConfig { order: 2, ..base });
    assert_eq!(
        e.message(),
        "parameter order = 2 does not match the order 3 implied by a[1..8], b[1..8]: \
         allowed is 0 (not checked) or 3"
    );
}

/// Writes `value` into the C `int` behind the `observer` field, as a C caller can.
fn with_raw_observer(cfg: &PfcConfig, value: i32) -> std::mem::MaybeUninit<PfcConfig> {
    let mut raw = std::mem::MaybeUninit::new(*cfg);
    // SAFETY: the field is a C enum, an int; this writes an int that is no variant, which
    // only the C side may do, and the struct is never read as a Rust value here.
    unsafe {
        std::ptr::addr_of_mut!((*raw.as_mut_ptr()).observer)
            .cast::<i32>()
            .write(value)
    };
    raw
}

#[test]
fn an_observer_value_that_is_no_observer_kind_is_refused_not_undefined_behaviour() {
    for value in [0, 3, -1, 7] {
        let raw = with_raw_observer(&default_config(), value);
        let mut err = PfcError::new();
        let c = unsafe { pfc_controller_new(raw.as_ptr(), &mut err) };
        assert!(c.is_null());
        assert_eq!(err.code, PfcStatus::PfcErrorInvalidConfig);
        assert!(
            err.message()
                .starts_with(&format!("parameter observer = {value} is out of range")),
            "{}",
            err.message()
        );
    }
    let raw = with_raw_observer(&default_config(), 1);
    let c = unsafe { pfc_controller_new(raw.as_ptr(), null_mut()) };
    assert!(!c.is_null());
    unsafe { pfc_controller_free(c) };
}

#[test]
fn offset_free_byte_other_than_0_or_1_is_refused() {
    let mut raw = std::mem::MaybeUninit::new(default_config());
    // SAFETY: as in with_raw_observer, for the one-byte bool.
    unsafe {
        std::ptr::addr_of_mut!((*raw.as_mut_ptr()).offset_free)
            .cast::<u8>()
            .write(2)
    };
    let mut err = PfcError::new();
    assert!(unsafe { pfc_controller_new(raw.as_ptr(), &mut err) }.is_null());
    assert_eq!(err.code, PfcStatus::PfcErrorInvalidConfig);
    assert!(err.message().contains("offset_free"), "{}", err.message());
}

#[test]
fn null_arguments_return_an_error_code_and_change_nothing() {
    let c = Owned::new(&default_config()).unwrap();
    let (mut u, mut y, mut d, mut n1) = (0.0, 0.0, 0.0, 0u32);
    let mut x = [0.0; PFC_MAX_ORDER];
    let mut err = PfcError::new();
    use PfcStatus::PfcErrorNullArgument as Null;

    assert_eq!(unsafe { pfc_config_default(null_mut()) }, Null);
    assert!(unsafe { pfc_controller_new(null(), &mut err) }.is_null());
    assert_eq!(err.code, Null);
    assert_eq!(err.message(), "argument cfg is NULL");
    assert!(unsafe { pfc_controller_new(null(), null_mut()) }.is_null());
    assert_eq!(
        unsafe { pfc_controller_step(null_mut(), 1.0, 0.0, &mut u) },
        Null
    );
    assert_eq!(
        unsafe { pfc_controller_step(c.0, 1.0, 0.0, null_mut()) },
        Null
    );
    assert_eq!(unsafe { pfc_controller_reset(null_mut()) }, Null);
    assert_eq!(
        unsafe { pfc_controller_set_alpha(null_mut(), 0.9, &mut err) },
        Null
    );
    assert_eq!(err.code, Null);
    assert_eq!(
        unsafe { pfc_controller_set_input_limits(null_mut(), -1.0, 1.0, null_mut()) },
        Null
    );
    assert_eq!(
        unsafe { pfc_controller_state_estimate(null(), x.as_mut_ptr(), &mut y) },
        Null
    );
    assert_eq!(
        unsafe { pfc_controller_state_estimate(c.0, null_mut(), &mut y) },
        Null
    );
    assert_eq!(
        unsafe { pfc_controller_state_estimate(c.0, x.as_mut_ptr(), null_mut()) },
        Null
    );
    assert_eq!(
        unsafe { pfc_controller_disturbance_estimate(null(), &mut d) },
        Null
    );
    assert_eq!(
        unsafe { pfc_controller_disturbance_estimate(c.0, null_mut()) },
        Null
    );
    assert_eq!(
        unsafe { pfc_controller_coincidence_horizon(null(), &mut n1) },
        Null
    );
    assert_eq!(
        unsafe { pfc_controller_coincidence_horizon(c.0, null_mut()) },
        Null
    );
    unsafe { pfc_controller_free(null_mut()) };

    // The controller is still at rest: its first step is the saturated one.
    assert_eq!(c.step(100.0, 0.0), Ok(315.0));
}

#[test]
fn non_finite_inputs_are_refused_and_leave_the_state_unchanged() {
    let c = Owned::new(&default_config()).unwrap();
    let twin = Owned::new(&default_config()).unwrap();
    for k in 0..30 {
        let y = k as f64;
        assert_eq!(c.step(100.0, y), twin.step(100.0, y));
    }
    let before = c.estimate();
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let mut u = -1.0;
        assert_eq!(
            unsafe { pfc_controller_step(c.0, bad, 30.0, &mut u) },
            PfcStatus::PfcErrorInvalidInput
        );
        assert_eq!(
            unsafe { pfc_controller_step(c.0, 100.0, bad, &mut u) },
            PfcStatus::PfcErrorInvalidInput
        );
        assert_eq!(u, -1.0, "the output must not be written");
    }
    // Finite but so large that the update overflows: refused the same way.
    for (r, y) in [(1e308, -1e308), (1e308, 30.0), (100.0, -1e308)] {
        let mut u = -1.0;
        assert_eq!(
            unsafe { pfc_controller_step(c.0, r, y, &mut u) },
            PfcStatus::PfcErrorInvalidInput,
            "setpoint {r}, position {y}"
        );
        assert_eq!(u, -1.0, "the output must not be written");
    }
    assert_eq!(c.estimate(), before);
    assert_eq!(c.step(100.0, 30.0), twin.step(100.0, 30.0));
    assert_eq!(c.estimate(), twin.estimate());
}

#[test]
fn a_refused_retuning_changes_nothing_and_a_valid_one_reports_ok() {
    let c = Owned::new(&default_config()).unwrap();
    let twin = Owned::new(&default_config()).unwrap();
    let mut err = PfcError::new();
    assert_eq!(
        unsafe { pfc_controller_set_alpha(c.0, 1.5, &mut err) },
        PfcStatus::PfcErrorInvalidConfig
    );
    assert_eq!(err.code, PfcStatus::PfcErrorInvalidConfig);
    assert!(err.message().contains("alpha"), "{}", err.message());
    assert_eq!(
        unsafe { pfc_controller_set_input_limits(c.0, f64::NAN, 1.0, &mut err) },
        PfcStatus::PfcErrorInvalidConfig
    );
    assert!(err.message().contains("u_min"), "{}", err.message());
    for k in 0..50 {
        assert_eq!(c.step(100.0, k as f64), twin.step(100.0, k as f64));
    }
    assert_eq!(
        unsafe { pfc_controller_set_alpha(c.0, 0.97, &mut err) },
        PfcStatus::PfcOk
    );
    assert_eq!((err.code, err.message().as_str()), (PfcStatus::PfcOk, ""));
    assert_ne!(c.step(100.0, 50.0), twin.step(100.0, 50.0));
}

#[test]
fn reset_returns_to_rest_and_keeps_the_retuned_limits() {
    let c = Owned::new(&default_config()).unwrap();
    c.step(100.0, 0.0).unwrap();
    c.step(100.0, 3.0).unwrap();
    assert_eq!(
        unsafe { pfc_controller_set_input_limits(c.0, -50.0, 50.0, null_mut()) },
        PfcStatus::PfcOk
    );
    assert_eq!(unsafe { pfc_controller_reset(c.0) }, PfcStatus::PfcOk);
    assert_eq!(c.estimate(), ([0.0; PFC_MAX_ORDER], 0.0));
    assert_eq!(c.step(100.0, 0.0), Ok(50.0));
}

#[test]
fn automatic_horizon_is_reported() {
    let c = Owned::new(&PfcConfig {
        coincidence_horizon: 0,
        ..default_config()
    })
    .unwrap();
    let mut n1 = 0;
    assert_eq!(
        unsafe { pfc_controller_coincidence_horizon(c.0, &mut n1) },
        PfcStatus::PfcOk
    );
    let core = CoreController::new(&CoreConfig {
        coincidence_horizon: 0,
        ..CoreConfig::paper()
    })
    .unwrap();
    assert_eq!(n1 as usize, core.coincidence_horizon());
    assert!(n1 >= 1);
}

/// The paper model's DC gain B(1)/A(1) written out from docs/paper-errata.md §1
/// (0.596 mm per unit of u), independently of the code under test.
const PAPER_DC_GAIN: f64 = (0.001269 + 0.0004517 - 0.0003498) / (1.0 - 1.932 + 1.092 - 0.1577);

/// Runs `c` for `samples` samples on the paper's plant with its gain scaled by `factor`,
/// setpoint 100 mm; returns the last position, u and disturbance estimate.
fn run_on_scaled_plant(c: &Owned, factor: f64, samples: usize) -> (f64, f64, f64) {
    let b: Vec<f64> = [0.001269, 0.0004517, -0.0003498]
        .iter()
        .map(|b| b * factor)
        .collect();
    let mut plant = ArxPlant::new(&[-1.932, 1.092, -0.1577], &b);
    let (mut y, mut u, mut d) = (0.0, 0.0, f64::NAN);
    for _ in 0..samples {
        y = plant.output();
        u = c.step(100.0, y).unwrap();
        assert_eq!(
            unsafe { pfc_controller_disturbance_estimate(c.0, &mut d) },
            PfcStatus::PfcOk
        );
        plant.advance(u);
    }
    (y, u, d)
}

#[test]
fn disturbance_estimate_is_zero_unless_offset_free() {
    // The plant's gain is 30 % low. The plain law stops short of 100 mm (a steady-state
    // error, docs/paper-errata.md §8) and reports d^ = 0. The offset-free law must
    // reach 100 mm with u = r / (0.7 G) and estimate the input disturbance that makes the
    // model's y = G (u + d) equal 100 mm: d = r / G - u = (r / G) (1 - 1 / 0.7) = -71.90.
    let plain = Owned::new(&default_config()).unwrap();
    let (y, u, d) = run_on_scaled_plant(&plain, 0.7, 3000);
    assert_eq!(d, 0.0, "plain law reports d^ = {d}");
    assert!(
        y < 99.0 && u.is_finite(),
        "plain law: y = {y}, no offset to remove?"
    );

    let offset_free = Owned::new(&PfcConfig {
        offset_free: true,
        ..default_config()
    })
    .unwrap();
    let (y, u, d) = run_on_scaled_plant(&offset_free, 0.7, 3000);
    let want_d = 100.0 / PAPER_DC_GAIN * (1.0 - 1.0 / 0.7);
    assert!((want_d + 71.90).abs() < 0.01, "hand value {want_d}");
    assert!(
        (d - want_d).abs() < 1e-6,
        "offset-free: d^ = {d}, want {want_d}"
    );
    assert!((y - 100.0).abs() < 1e-6, "offset-free: y = {y}");
    assert!(
        (u - 100.0 / (0.7 * PAPER_DC_GAIN)).abs() < 1e-6,
        "offset-free: u = {u}"
    );
}

#[test]
fn static_strings_are_nul_terminated_and_describe_every_status() {
    // SAFETY: both functions return static NUL-terminated strings (never NULL).
    let text = |p: *const std::ffi::c_char| unsafe { CStr::from_ptr(p) }.to_str().unwrap();
    assert_eq!(text(pfc_version()), env!("CARGO_PKG_VERSION"));
    assert_eq!(text(pfc_status_message(0)), "success");
    let unknown = text(pfc_status_message(42));
    assert!(unknown.contains("unknown"));
    for code in 1..=5 {
        let m = text(pfc_status_message(code));
        assert!(!m.is_empty() && m != unknown, "{code}: {m}");
    }
}
