//! Raw and resealed bytes into fmi2DeSerializeFMUstate of a running PneumaticIPA (the plant
//! FMU, same glue, another model): refused, or a state whose steps end.
#![no_main]

#[path = "common.rs"]
mod common;

use libfuzzer_sys::fuzz_target;
use std::sync::OnceLock;

mod ipa {
    use super::common;
    crate::fmu_driver!(pneumatic_ipa::exports, pneumatic_ipa::variables::GUID);
}

fn base() -> &'static [u8] {
    static BASE: OnceLock<Vec<u8>> = OnceLock::new();
    BASE.get_or_init(|| {
        let f = ipa::Fmu::running();
        let u = [50.0];
        for k in 0..30 {
            assert_eq!(
                unsafe { pneumatic_ipa::exports::fmi2SetReal(f.c, &1, 1, u.as_ptr()) },
                common::OK
            );
            assert_eq!(
                unsafe { pneumatic_ipa::exports::fmi2DoStep(f.c, k as f64 * 0.01, 0.01, 1) },
                common::OK
            );
        }
        f.blob()
    })
}

fuzz_target!(|data: &[u8]| {
    let f = ipa::Fmu::running();
    // Odd first byte: the raw bytes; even: XORed onto a valid state's payload, resealed.
    let bytes = match data.split_first() {
        Some((&b, rest)) if b % 2 == 0 => {
            let mut payload = common::payload(base()).to_vec();
            for (i, &m) in rest.iter().enumerate() {
                match payload.get_mut(i) {
                    Some(p) => *p ^= m,
                    None => payload.push(m),
                }
            }
            common::reseal(base(), &payload)
        }
        _ => data.to_vec(),
    };
    if f.restore(&bytes) {
        // The plant's outputs follow its model, which may be unstable: only check that
        // every step ends and returns OK or Error.
        f.step_and_check(0, 0.01, &[2, 3]);
        let mut t = 0.0;
        let kind = fmi::fmi2::binding::fmi2StatusKind_fmi2LastSuccessfulTime;
        if unsafe { pneumatic_ipa::exports::fmi2GetRealStatus(f.c, kind, &mut t) } == common::OK {
            for _ in 0..10 {
                let s = unsafe { pneumatic_ipa::exports::fmi2DoStep(f.c, t, 0.01, 1) };
                assert!(s == common::OK || s == common::ERROR);
                t += 0.01;
            }
        }
    }
});
