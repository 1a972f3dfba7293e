//! Structure-aware: the fuzzer's bytes are XORed onto the payload of a valid PneumaticPFC
//! FMU state (first byte: which one; bytes past the payload extend it), and the header and
//! checksum are made right again, so that the model's decoding is what gets fuzzed. The
//! result is refused, or a state whose steps end and whose outputs stay finite.
#![no_main]

#[path = "common.rs"]
mod common;

use libfuzzer_sys::fuzz_target;
use std::sync::OnceLock;

use common::pfc;

use common::support::OUTPUTS;

/// Valid states: instantiated, stepping (plain and offset-free), terminated.
fn bases() -> &'static [Vec<u8>] {
    static BASES: OnceLock<Vec<Vec<u8>>> = OnceLock::new();
    BASES.get_or_init(|| {
        use pneumatic_pfc::fmi2::exports::*;
        let mut out = vec![pfc::Fmu::new().blob()];
        for offset_free in [0, 1] {
            let f = pfc::Fmu::new();
            assert_eq!(
                unsafe {
                    fmi2SetBoolean(f.c, &common::support::vr("offset_free"), 1, &offset_free)
                },
                common::OK
            );
            assert_eq!(f.init(), common::OK);
            let vrs = [1u32, 2];
            for k in 0..30 {
                let v = [100.0, k as f64];
                assert_eq!(
                    unsafe { fmi2SetReal(f.c, vrs.as_ptr(), 2, v.as_ptr()) },
                    common::OK
                );
                assert_eq!(
                    unsafe { fmi2DoStep(f.c, k as f64 * 0.01, 0.01, 1) },
                    common::OK
                );
            }
            out.push(f.blob());
            assert_eq!(unsafe { fmi2Terminate(f.c) }, common::OK);
            out.push(f.blob());
        }
        out
    })
}

fuzz_target!(|data: &[u8]| {
    let Some((&which, mask)) = data.split_first() else {
        return;
    };
    let base = &bases()[which as usize % bases().len()];
    let mut payload = common::payload(base).to_vec();
    for (i, &m) in mask.iter().enumerate() {
        match payload.get_mut(i) {
            Some(b) => *b ^= m,
            None => payload.push(m),
        }
    }
    let bytes = common::reseal(base, &payload);
    let f = pfc::Fmu::running();
    if f.restore(&bytes) {
        f.step_and_check(10, 0.01, &OUTPUTS);
    }
});
