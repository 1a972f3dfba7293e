//! The microcontroller C API on the host: caller-provided storage, refusals that change
//! nothing, and the same u sequence as `pfc_core` itself.

use pneumatic_pfc_embedded::*;
use std::ffi::CStr;
use std::ptr::{null, null_mut};

fn paper() -> PfcConfig {
    let mut cfg = std::mem::MaybeUninit::<PfcConfig>::uninit();
    assert_eq!(pfc_config_default(cfg.as_mut_ptr()), PfcStatus::PfcOk);
    // SAFETY: pfc_config_default returned PFC_OK, so it wrote the whole struct.
    unsafe { cfg.assume_init() }
}

fn storage() -> Box<PfcControllerStorage> {
    Box::new(PfcControllerStorage {
        opaque: [0; PFC_CONTROLLER_STORAGE_WORDS],
    })
}

fn init(s: &mut PfcControllerStorage, cfg: &PfcConfig, err: &mut PfcError) -> *mut PfcController {
    pfc_controller_init(
        (s as *mut PfcControllerStorage).cast(),
        std::mem::size_of::<PfcControllerStorage>(),
        cfg,
        err,
    )
}

fn message(err: &PfcError) -> String {
    String::from_utf8(err.message_bytes().collect()).unwrap()
}

#[test]
fn the_controller_lives_in_the_callers_storage_and_steps_like_pfc_core() {
    let mut s = storage();
    let mut err = PfcError::new();
    let c = init(&mut s, &paper(), &mut err);
    assert_eq!(
        c.cast::<u8>(),
        (&mut *s as *mut PfcControllerStorage).cast::<u8>()
    );
    assert_eq!(err.code, PfcStatus::PfcOk);
    assert!(pfc_controller_size() <= PFC_CONTROLLER_STORAGE_SIZE);

    let mut reference = pfc_core::PfcController::new(&pfc_core::PfcConfig::paper()).unwrap();
    let mut y = 0.0;
    for k in 0..300 {
        let r = if k < 150 { 100.0 } else { 30.0 };
        let mut u = f64::NAN;
        assert_eq!(pfc_controller_step(c, r, y, &mut u), PfcStatus::PfcOk);
        assert_eq!(
            u.to_bits(),
            reference.update(r, y).unwrap().to_bits(),
            "k = {k}"
        );
        y += 0.01 * u;
    }
    let (mut x, mut y_hat, mut d) = ([f64::NAN; PFC_MAX_ORDER], f64::NAN, f64::NAN);
    assert_eq!(
        pfc_controller_state_estimate(c, x.as_mut_ptr(), &mut y_hat),
        PfcStatus::PfcOk
    );
    assert_eq!(&x, reference.state_estimate());
    assert_eq!(
        pfc_controller_disturbance_estimate(c, &mut d),
        PfcStatus::PfcOk
    );
    assert_eq!(d, 0.0);
    let mut n1 = 0;
    assert_eq!(
        pfc_controller_coincidence_horizon(c, &mut n1),
        PfcStatus::PfcOk
    );
    assert_eq!(n1, 8);
    assert_eq!(pfc_controller_reset(c), PfcStatus::PfcOk);
    assert_eq!(
        pfc_controller_state_estimate(c, x.as_mut_ptr(), &mut y_hat),
        PfcStatus::PfcOk
    );
    assert_eq!(x, [0.0; PFC_MAX_ORDER]);
}

#[test]
fn unusable_storage_is_refused_and_left_untouched() {
    let cfg = paper();
    let mut err = PfcError::new();
    assert!(pfc_controller_init(null_mut(), 4096, &cfg, &mut err).is_null());
    assert_eq!(err.code, PfcStatus::PfcErrorNullArgument);

    let mut s = storage();
    s.opaque = [0xAAAA_AAAA_AAAA_AAAA; PFC_CONTROLLER_STORAGE_WORDS];
    let base = (&mut *s as *mut PfcControllerStorage).cast::<u8>();
    let small = pfc_controller_size() - 1;
    assert!(pfc_controller_init(base.cast(), small, &cfg, &mut err).is_null());
    assert_eq!(err.code, PfcStatus::PfcErrorInvalidStorage);
    assert!(message(&err).contains("storage"), "{}", message(&err));
    // Misaligned by one byte, with room enough.
    let odd = base.wrapping_add(1);
    assert!(pfc_controller_init(odd.cast(), small, &cfg, &mut err).is_null());
    assert_eq!(err.code, PfcStatus::PfcErrorInvalidStorage);
    assert!(s.opaque.iter().all(|&w| w == 0xAAAA_AAAA_AAAA_AAAA));
}

#[test]
fn storage_without_a_controller_is_no_handle() {
    let mut s = storage();
    let c = (&mut *s as *mut PfcControllerStorage).cast::<PfcController>();
    let mut u = 7.0;
    assert_eq!(
        pfc_controller_step(c, 1.0, 0.0, &mut u),
        PfcStatus::PfcErrorInvalidHandle
    );
    assert_eq!(u, 7.0);
    assert_eq!(
        pfc_controller_step(null_mut(), 1.0, 0.0, &mut u),
        PfcStatus::PfcErrorNullArgument
    );
    assert_eq!(pfc_controller_reset(c), PfcStatus::PfcErrorInvalidHandle);
}

#[test]
fn a_refused_configuration_keeps_the_controller_the_storage_held() {
    let mut s = storage();
    let mut err = PfcError::new();
    let c = init(&mut s, &paper(), &mut err);
    let mut u = 0.0;
    assert_eq!(pfc_controller_step(c, 100.0, 0.0, &mut u), PfcStatus::PfcOk);
    let before: Vec<u64> = s.opaque.to_vec();

    let mut bad = paper();
    bad.alpha = 2.0;
    assert!(init(&mut s, &bad, &mut err).is_null());
    assert_eq!(err.code, PfcStatus::PfcErrorInvalidConfig);
    assert!(message(&err).contains("alpha"), "{}", message(&err));
    // A C caller may put any number into the enum field.
    let mut raw = paper();
    // SAFETY: writes an integer of the enum's size into the field, as C may.
    unsafe {
        let field = std::ptr::addr_of_mut!(raw.observer).cast::<u8>();
        field.write(7);
    }
    assert!(init(&mut s, &raw, &mut err).is_null());
    assert_eq!(err.code, PfcStatus::PfcErrorInvalidConfig);
    assert!(message(&err).contains("observer = 7"), "{}", message(&err));
    let size = std::mem::size_of::<PfcControllerStorage>();
    let base = (&mut *s as *mut PfcControllerStorage).cast();
    assert!(pfc_controller_init(base, size, null(), &mut err).is_null());
    assert_eq!(err.code, PfcStatus::PfcErrorNullArgument);
    assert_eq!(s.opaque.to_vec(), before);

    let c = (&mut *s as *mut PfcControllerStorage).cast::<PfcController>();
    u = 12.5;
    assert_eq!(
        pfc_controller_step(c, f64::NAN, 0.0, &mut u),
        PfcStatus::PfcErrorInvalidInput
    );
    assert_eq!(
        pfc_controller_step(c, 1.0, f64::INFINITY, &mut u),
        PfcStatus::PfcErrorInvalidInput
    );
    assert_eq!(u, 12.5);
    assert_eq!(s.opaque.to_vec(), before);
    assert_eq!(
        pfc_controller_set_alpha(c, 0.0, &mut err),
        PfcStatus::PfcErrorInvalidConfig
    );
    assert_eq!(
        pfc_controller_set_input_limits(c, 5.0, -5.0, &mut err),
        PfcStatus::PfcErrorInvalidConfig
    );
    assert_eq!(s.opaque.to_vec(), before);
    assert_eq!(
        pfc_controller_set_input_limits(c, -10.0, 10.0, &mut err),
        PfcStatus::PfcOk
    );
    assert_eq!(pfc_controller_step(c, 100.0, 0.0, &mut u), PfcStatus::PfcOk);
    assert_eq!(u, 10.0);
}

#[test]
fn every_status_has_its_own_message() {
    let codes = [0, 1, 2, 3, 4, 6];
    let texts: std::collections::BTreeSet<String> = codes
        .iter()
        // SAFETY: pfc_status_message returns a static NUL-terminated string.
        .map(|&c| {
            unsafe { CStr::from_ptr(pfc_status_message(c)) }
                .to_string_lossy()
                .into_owned()
        })
        .collect();
    assert_eq!(texts.len(), codes.len());
    // SAFETY: as above.
    let five = unsafe { CStr::from_ptr(pfc_status_message(5)) };
    assert_eq!(five.to_str().unwrap(), "unknown status code");
}
